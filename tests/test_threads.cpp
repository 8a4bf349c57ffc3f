// Thread-count independence of the force loop (framework/engine/scene.cpp): with
// N >= 512 the particles are cut into chunks of equal pair-loop cost, each
// chunk's pairs are summed apart (what they add to later chunks into a
// spill), and the spills are added in chunk order; the threads take runs of
// chunks by their measured speed. A run is then bit-reproducible at a given
// thread count, whichever thread took which chunk, and differs across thread
// counts by round-off only: each particle's force is the same set of terms
// summed in another order, a difference of a few eps of the largest term.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

using namespace coagulum;

namespace {

// 637 particles at phi = 0.40 in a 5 um x 2.5 um shear cell at G = 1e7 s^-1,
// all nine force plug-ins: above the 512 particles from which the pair loop
// runs in parallel, and sheared hard enough that contacts (with their
// springs) form within the 100 steps.
const char* kCell = R"(scenario: threads
seed: 5
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 5e-6, phi: 0.40, G: 1.0e7, min_gap: 1e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:                { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  hydration_wall:     { F0: 2e8, delta0: 3e-10 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:      { t_end: 1e-8, sample_dt: 1e-9 }
)";

constexpr int kSteps = 100;
constexpr double kDt = 1e-10;

#ifdef _OPENMP
// Restores the thread count on leaving a test.
struct ThreadCount {
  int saved = omp_get_max_threads();
  explicit ThreadCount(int n) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(saved); }
};
#endif

struct Run {
  State state;
  std::vector<double> history;
  std::size_t contacts = 0, max_contacts = 0;
};

// The scene stepped kSteps steps of kDt with `threads` OpenMP threads.
Run run(int threads) {
#ifdef _OPENMP
  ThreadCount tc(threads);
  REQUIRE(omp_get_max_threads() == threads);
#else
  (void)threads;
#endif
  const Scenario sc = parse_scenario(kCell, "<threads>");
  auto scene = Scene::build(compose(sc));
  REQUIRE(scene->state.size() == 637);
  auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  Run r;
  for (int k = 1; k <= kSteps; ++k) {
    in->advance_to(*scene, k * kDt);
    r.max_contacts = std::max(r.max_contacts, scene->contacts().size());
  }
  r.state = scene->state;
  r.history = scene->history;
  r.contacts = scene->contacts().size();
  return r;
}

// Largest |a - b| over a component.
double max_diff(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
  return (a - b).abs().maxCoeff();
}

bool identical(const Run& a, const Run& b) {
  return (a.state.x == b.state.x).all() && (a.state.y == b.state.y).all() &&
         (a.state.vx == b.state.vx).all() && (a.state.vy == b.state.vy).all() &&
         (a.state.omega == b.state.omega).all() && a.history == b.history && a.state.t == b.state.t;
}

}  // namespace

TEST_CASE("threads: the same thread count twice gives bit-identical runs") {
  for (int threads : {1, 2, 3}) {
    CAPTURE(threads);
    const Run a = run(threads), b = run(threads);
    CHECK(a.max_contacts > 0);  // contacts (and spring histories) took part
    CHECK(identical(a, b));
  }
}

TEST_CASE("threads: the forces do not depend on how the threads share the chunks") {
#ifdef _OPENMP
  // In 2D and in 3D: each thread sums its run of chunks from the last one
  // down, straight into the forces, and spills onto the later runs only.
  // The 3D cell: about 1760 spheres in 1.6 x 1.2 x 1.2 um, the same physics
  // with a low barrier so that contacts form. The last, about 10 000 discs:
  // 12 chunks of some 850 particles each.
  const std::vector<std::vector<std::string>> cells{
      {},
      {"domain.kind=shear_cell_3d", "domain.L=1.6e-6", "domain.H=1.2e-6", "domain.W=1.2e-6",
       "interactions.edl.psi0=-0.010"},
      {"domain.L=20e-6"}};
  for (const auto& sets : cells) {
    ThreadCount tc(2);
    const Scenario sc = parse_scenario(kCell, "<threads>", sets);
    CAPTURE(sets.size());
    auto scene = Scene::build(compose(sc));
    auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
    for (int k = 1; k <= kSteps; ++k) in->advance_to(*scene, k * kDt);
    REQUIRE(!scene->contacts().empty());
    const std::size_t n = scene->state.size();
    // Even, and far to either side: each thread's block differs.
    const std::vector<std::vector<double>> shares{{1, 1}, {30, 1}, {1, 30}};
    std::vector<Forces> f(shares.size());
    std::vector<std::size_t> split;
    for (std::size_t k = 0; k < shares.size(); ++k) {
      scene->share_chunks(n, shares[k]);
      split.push_back(scene->blocks(n, 2)[1]);
      std::vector<double> rate(scene->history.size());
      scene->compute(scene->state, scene->history.data(), f[k], rate.data());
    }
    CHECK(split[1] > split[0]);
    CHECK(split[2] < split[0]);
    for (std::size_t k = 1; k < shares.size(); ++k) {
      CAPTURE(k);
      CHECK((f[k].fx == f[0].fx).all());
      CHECK((f[k].fy == f[0].fy).all());
      CHECK((f[k].torque == f[0].torque).all());
      CHECK((f[k].fz == f[0].fz).all());
      CHECK((f[k].torque_x == f[0].torque_x).all());
      CHECK((f[k].torque_y == f[0].torque_y).all());
    }
    // And they are those of the serial loop up to the order of the sums.
    Forces serial;
    {
      ThreadCount one(1);
      scene->compute(scene->state, scene->history.data(), serial, nullptr);
    }
    const double scale = serial.fx.abs().maxCoeff() + serial.fy.abs().maxCoeff();
    CHECK(max_diff(f[0].fx, serial.fx) <= 1e-13 * scale);
    CHECK(max_diff(f[0].fy, serial.fy) <= 1e-13 * scale);
    CHECK(max_diff(f[0].torque, serial.torque) <= 1e-13 * serial.torque.abs().maxCoeff());
    if (scene->state.three_d()) {
      CHECK(f[0].fz.size() == static_cast<Eigen::Index>(n));
      CHECK(max_diff(f[0].fz, serial.fz) <= 1e-13 * scale);
    }
  }
#endif
}

TEST_CASE("threads: 1 and 2 threads agree up to round-off after 100 steps") {
#ifndef _OPENMP
  MESSAGE("built without OpenMP: nothing to compare");
#else
  // Tolerance 1e-12 of each component's scale: positions L, velocities the
  // top wall's speed V = G (L/2 - 2 R_p), spins the fluid's G/2. The runs
  // differ only in the order in which the same pair terms are added (rows in
  // one sum, or in per-thread buffers summed afterwards): a few eps of the
  // largest term in each force. In this overdamped suspension (drag relaxation
  // 0.58 ns, the run 10 ns) such a force error makes a velocity error of
  // about dF / (6 pi eta_F R_p) that relaxes instead of accumulating; contacts
  // (period ~6 ns) and the stiff spins (tau_rot = 0.18 ns) amplify it by
  // orders at most, not by the 1e4 that would reach 1e-12. Measured: positions
  // equal to the last bit (the difference is below a coordinate's rounding,
  // 1.7e-16 L), velocities ~1e-16 V, spins ~1e-15 G/2.
  const Run one = run(1);
  for (int threads : {2, 3}) {
    CAPTURE(threads);
    const Run many = run(threads);
    const double L = 5e-6, G = 1e7, R = 50e-9, V = G * (0.5 * L - 2 * R);
    const double dx =
        std::max(max_diff(one.state.x, many.state.x), max_diff(one.state.y, many.state.y)) / L;
    const double dv =
        std::max(max_diff(one.state.vx, many.state.vx), max_diff(one.state.vy, many.state.vy)) / V;
    const double dw = max_diff(one.state.omega, many.state.omega) / (0.5 * G);
    MESSAGE(
        fmt::format("{} threads vs 1: largest differences x {:.2e} L, v {:.2e} V, omega "
                    "{:.2e} G/2 (bit-identical: {}); {} contacts at the end (max {})",
                    threads, dx, dv, dw, identical(one, many), many.contacts, many.max_contacts));
    CHECK(many.max_contacts > 0);
    CHECK(many.contacts == one.contacts);
    CHECK(dx <= 1e-12);
    CHECK(dv <= 1e-12);
    CHECK(dw <= 1e-12);
  }
#endif
}

#ifdef _OPENMP
TEST_CASE("threads: a team smaller than asked for gives the forces of the serial loop") {
  // Inside an enclosing parallel region (nesting off) the force loop runs on
  // one thread although omp_get_max_threads() still says 2. Once, the buffer
  // of the absent second thread was added all the same: stale forces from an
  // earlier evaluation, or (never filled) a crash.
  const Scenario sc = parse_scenario(kCell, "<threads>");
  auto scene = Scene::build(compose(sc));
  auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  const State a = scene->state;
  in->advance_to(*scene, 20 * kDt);  // another state, with contacts
  REQUIRE(!scene->contacts().empty());
  const State b = scene->state;
  const int saved_levels = omp_get_max_active_levels();
  omp_set_max_active_levels(1);
  Forces serial, nested, earlier;
  {
    ThreadCount tc(1);
    scene->compute(b, scene->history.data(), serial, nullptr);
  }
  {
    ThreadCount tc(2);
    scene->compute(a, scene->history.data(), earlier, nullptr);  // fills both buffers
    int team = 0;
#pragma omp parallel num_threads(2)
    {
      if (omp_get_thread_num() == 0) {
        team = omp_get_num_threads();
        scene->compute(b, scene->history.data(), nested, nullptr);
      }
    }
    CHECK(team == 2);
  }
  omp_set_max_active_levels(saved_levels);
  // The same terms summed in another order: round-off of the largest force.
  const double scale = serial.fx.abs().maxCoeff() + serial.fy.abs().maxCoeff();
  const double torque_scale = serial.torque.abs().maxCoeff();
  CHECK(max_diff(nested.fx, serial.fx) <= 1e-13 * scale);
  CHECK(max_diff(nested.fy, serial.fy) <= 1e-13 * scale);
  CHECK(max_diff(nested.torque, serial.torque) <= 1e-13 * torque_scale);
}
#endif

TEST_CASE("threads: a run under OMP_THREAD_LIMIT below OMP_NUM_THREADS completes") {
  // The thread limit caps the team without changing omp_get_max_threads():
  // the program crashed here (SIGSEGV) when the absent threads' buffers were
  // added.
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("coagulum-threads-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = kCell;
  text.replace(text.find("t_end: 1e-8, sample_dt: 1e-9"), 28, "t_end: 4e-10, sample_dt: 2e-10");
  { std::ofstream(dir / "cell.yaml") << text; }
  const std::string cmd = fmt::format(
      "OMP_NUM_THREADS=2 OMP_THREAD_LIMIT=1 OMP_WAIT_POLICY=passive '{}' run '{}' --out '{}' "
      "> '{}' 2>&1",
      COAGULUM_EXE, (dir / "cell.yaml").string(), (dir / "out").string(), (dir / "log").string());
  const int status = std::system(cmd.c_str());
  std::ifstream log(dir / "log");
  const std::string out((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CAPTURE(out);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(fs::exists(dir / "out" / "summary.yaml"));
  std::error_code ec;
  fs::remove_all(dir, ec);
}
