// brownian: thermal noise (MODEL.md §9) and its random numbers. Every thermal
// check compares with theory for free particles under the scene's linear drag
// (stokes_drag, fluid_torque) at the fluid's temperature, integrated by
// verlet with drag: exact (the exact Ornstein-Uhlenbeck step):
//   <m (v_k - u_k)^2> = kT per component, <I (w - w_F)^2> = kT,
//   <(v(0) - u)(v(t) - u)> = (kT/m) exp(-t/tau), tau = m/zeta, zeta = 6 pi eta R_p,
//   <dy^2>(t) = 2 D [t - tau (1 - exp(-t/tau))] (Ornstein-Fuerth), D = kT/zeta,
//   <dtheta^2>(t) = 2 D_r [t - tau_r (1 - exp(-t/tau_r))], D_r = kT/zeta_r,
//   zeta_r = pi eta (2 R_p)^3, tau_r = I/zeta_r,
// and no mean drift relative to the flow. The theory constants are computed
// here from the material and fluid values, not taken from the code.
#include <doctest/doctest.h>
#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/app/pec.hpp"
#include "framework/app/run.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/random.hpp"
#include "framework/engine/scene.hpp"
#include "framework/io/h5md.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

#ifdef _OPENMP
// Sets the OpenMP thread count for a scope.
struct ThreadCount {
  int saved = omp_get_max_threads();
  explicit ThreadCount(int n) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(saved); }
};
#endif

// The defaults of MODEL.md §1, written out: R_p = 50 nm, rho_p = 1050 kg m^-3,
// eta_F = 1 mPa s, T = 298.15 K.
constexpr double kR = 50e-9, kRho = 1050, kEta = 1e-3, kT_K = 298.15;
constexpr double kPi = 3.14159265358979323846;
constexpr double kBoltzmann = 1.380649e-23;
const double kT = kBoltzmann * kT_K;
const double kMass = 4.0 / 3.0 * kPi * kR * kR * kR * kRho;
const double kInertia = 0.4 * kMass * kR * kR;
const double kZeta = 6 * kPi * kEta * kR;
const double kZetaR = kPi * kEta * 8 * kR * kR * kR;
const double kTau = kMass / kZeta, kTauR = kInertia / kZetaR;
const double kD = kT / kZeta, kDr = kT / kZetaR;

// A dilute shear cell with only the fluid terms and the noise: phi = 0.05 in
// a 20 um x 10 um cell, 1273 particles, no wall terms (the rms displacement
// over a test, ~1 nm, is far below the distance to the walls).
std::string cell(double G,
                 const std::string& integrator = "{ kind: verlet, dt: 1e-11, drag: exact }",
                 const std::string& extra = "", double L = 20e-6, int seed = 9) {
  return fmt::format(
      "scenario: thermal\nseed: {}\n"
      "material: {{ R_p: {:.17g}, rho_p: {:.17g} }}\nfluid: {{ eta_F: {:.17g}, T: {:.17g} }}\n"
      "domain: {{ kind: shear_cell_2d, L: {:.17g}, phi: 0.05, G: {:.17g} }}\n"
      "interactions:\n  stokes_drag: {{}}\n  fluid_torque: {{}}\n  brownian: {{}}\n{}"
      "integrator: {}\nrun: {{ t_end: 2e-9, sample_dt: 1e-9 }}\n",
      seed, kR, kRho, kEta, kT_K, L, G, extra, integrator);
}

std::unique_ptr<Integrator> integrator_of(const Scenario& sc) {
  return Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
}

using test::Mean;

// The thermal statistics of a run of the cell at shear rate G, step dt.
struct Thermal {
  Mean ex, ey, ew;  // m (v_x - u_x)^2 / kT, m v_y^2 / kT, I (w - w_F)^2 / kT
  Mean mx, my;      // (v_x - u_x), v_y over sqrt(kT/m): the drift
  Mean dx2, dy2;    // displacement squared over a translational window / theory
  Mean dth2;  // angle (relative to the fluid's rotation) squared over a rotational window / theory
  Mean dy_mean;              // mean displacement in y over a window / its rms
  std::array<Mean, 3> vacf;  // <v(0) v(t)> m / kT at the lags below
  std::array<int, 3> lag{};
  double dt = 0;
};

// Runs the cell: equilibrates 20 tau, then `windows` translational windows
// of 10 tau, sampling velocities every 2 tau (v^2 then decorrelates to
// exp(-4)), and rotational windows of 10 tau_r along the way.
Thermal run_cell(double G, double dt, int windows) {
#ifdef _OPENMP
  // One thread: the run is the same at any count (checked below), and a
  // team's start-up every step would cost more than the steps themselves.
  ThreadCount tc(1);
#endif
  const Scenario sc = parse_scenario(cell(G), "<brownian>");
  auto scene = Scene::build(compose(sc));
  auto in = integrator_of(sc);
  State& s = scene->state;
  const std::size_t n = s.size();
  const Domain& dom = scene->domain();
  const double w_F = dom.fluid_rotation();
  const double L = dom.Lx();
  Thermal r;
  r.dt = dt;
  const int equil = static_cast<int>(std::lround(20 * kTau / dt));
  const int win = static_cast<int>(std::lround(10 * kTau / dt));
  const int win_r = static_cast<int>(std::lround(10 * kTauR / dt));
  const int every = static_cast<int>(std::lround(2 * kTau / dt));
  r.lag = {static_cast<int>(std::lround(0.5 * kTau / dt)), static_cast<int>(std::lround(kTau / dt)),
           static_cast<int>(std::lround(2 * kTau / dt))};
  long long step = 0;
  auto advance = [&] {
    ++step;
    in->advance_to(*scene, static_cast<double>(step) * dt);
  };
  for (int k = 0; k < equil; ++k) advance();
  const double sv = std::sqrt(kT / kMass);
  auto rel_vx = [&](std::size_t i) {
    double ux, uy;
    dom.fluid_velocity(s.x[i], s.y[i], ux, uy);
    return s.vx[i] - ux;
  };
  // Ornstein-Fuerth: the mean-squared displacement over t from equilibrium.
  auto msd = [](double D, double tau, double t) {
    return 2 * D * (t - tau * (1 - std::exp(-t / tau)));
  };
  const double msd_t = msd(kD, kTau, win * dt), msd_r = msd(kDr, kTauR, win_r * dt);
  std::vector<double> ux0(n), x0(n), y0(n), vx0(n), vy0(n), theta(n, 0.0), w_prev(n);
  for (std::size_t i = 0; i < n; ++i) w_prev[i] = s.omega[i];
  int rot_left = win_r;
  for (int w = 0; w < windows; ++w) {
    for (std::size_t i = 0; i < n; ++i) {
      x0[i] = s.x[i];
      y0[i] = s.y[i];
      vx0[i] = rel_vx(i) / sv;
      vy0[i] = s.vy[i] / sv;
    }
    // Unwrapped x displacement (G = 0 only: in shear x disperses).
    std::vector<double> xu(x0);
    for (int k = 1; k <= win; ++k) {
      advance();
      for (std::size_t i = 0; i < n; ++i) {
        // The angle as the drift steps advance it: theta += dt/2 (w_old + w_new) - w_F dt.
        theta[i] += 0.5 * dt * (w_prev[i] + s.omega[i]) - w_F * dt;
        w_prev[i] = s.omega[i];
      }
      if (--rot_left == 0) {
        for (std::size_t i = 0; i < n; ++i) {
          r.dth2.add(theta[i] * theta[i] / msd_r);
          theta[i] = 0;
        }
        rot_left = win_r;
      }
      for (int l = 0; l < 3; ++l)
        if (k == r.lag[l])
          for (std::size_t i = 0; i < n; ++i) {
            r.vacf[l].add(vy0[i] * s.vy[i] / sv);
            if (G == 0) r.vacf[l].add(vx0[i] * rel_vx(i) / sv);
          }
      if (k % every == 0)
        for (std::size_t i = 0; i < n; ++i) {
          const double ax = rel_vx(i), wr = s.omega[i] - w_F;
          r.ex.add(kMass * ax * ax / kT);
          r.ey.add(kMass * s.vy[i] * s.vy[i] / kT);
          r.ew.add(kInertia * wr * wr / kT);
          r.mx.add(ax / sv);
          r.my.add(s.vy[i] / sv);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double dy = s.y[i] - y0[i];
      r.dy2.add(dy * dy / msd_t);
      r.dy_mean.add(dy / std::sqrt(msd_t));
      if (G == 0) {
        const double dx = Scene::nearest_image(s.x[i] - x0[i], L, 1 / L);
        r.dx2.add(dx * dx / msd_t);
      }
    }
  }
  return r;
}

// |value - expected| within k standard errors, reported.
void check_within(const char* what, double value, double expected, double se, double k = 5) {
  MESSAGE(
      fmt::format("{}: {:.5f} (theory {:.5f}, standard error {:.5f})", what, value, expected, se));
  CHECK(std::abs(value - expected) <= k * se);
}

void check_thermal(double G) {
  CAPTURE(G);
  // dt = 1e-11 s: dt/tau = 0.017, dt/tau_r = 0.057. The step's own bias in
  // the long-time D is (x/2) coth(x/2) - 1 ~ x^2/12 for x = dt/tau (the drift
  // of the splitting integrates the velocity by the trapezoid): 2.4e-5 and
  // 2.7e-4, far below the statistical errors. The velocities are sampled
  // exactly by the OU step at any dt.
  const Thermal r = run_cell(G, 1e-11, 12);
  // Each sample of m v^2/kT has variance 2; samples 2 tau apart are
  // correlated by exp(-4) = 0.018 (translation) and less (rotation): the
  // standard error from the samples' own spread is accurate to ~2%.
  // In shear, v_x - u_x is driven also by -G v_y (the flow changes along the
  // path): <m (v_x - u_x)^2> = kT (1 + (G tau)^2/2) = kT (1 + 1.7e-7) at
  // G = 1e6 s^-1, and the step samples u at mid-drift, a further (G dt/2)^2.
  check_within("m (v_x - u_x)^2 / kT", r.ex.mean(), 1.0, r.ex.se());
  check_within("m v_y^2 / kT", r.ey.mean(), 1.0, r.ey.se());
  check_within("I (w - w_F)^2 / kT", r.ew.mean(), 1.0, r.ew.se());
  // Drift: the mean relative velocity, in units of the thermal speed; the
  // velocity samples 2 tau apart are correlated by exp(-2), which inflates
  // the variance of the mean by (1 + e^-2)/(1 - e^-2) = 1.31.
  const double inflate = std::sqrt((1 + std::exp(-2.0)) / (1 - std::exp(-2.0)));
  check_within("<v_x - u_x> / sqrt(kT/m)", r.mx.mean(), 0.0, inflate * r.mx.se());
  check_within("<v_y> / sqrt(kT/m)", r.my.mean(), 0.0, inflate * r.my.se());
  check_within("<dy> over 10 tau / rms", r.dy_mean.mean(), 0.0, r.dy_mean.se());
  // Mean-squared displacement over windows of 10 tau against Ornstein-Fuerth
  // (Stokes-Einstein D); Gaussian displacements: each dy^2 / theory has
  // variance 2, windows nearly independent (their displacements correlate by
  // ~tau/(2 * 9 tau)).
  check_within("<dy^2> / (2 D (t - tau (1 - e^-t/tau)))", r.dy2.mean(), 1.0, r.dy2.se());
  if (G == 0)
    check_within("<dx^2> / (2 D (t - tau (1 - e^-t/tau)))", r.dx2.mean(), 1.0, r.dx2.se());
  check_within("<dtheta^2> / (2 D_r (t - tau_r (1 - e^-t/tau_r)))", r.dth2.mean(), 1.0,
               r.dth2.se());
  // Velocity autocorrelation: each product of two unit normals correlated by
  // C has variance 1 + C^2.
  for (int l = 0; l < 3; ++l) {
    const double t = r.lag[l] * r.dt;
    check_within(fmt::format("C(t = {:.2f} tau)", t / kTau).c_str(), r.vacf[l].mean(),
                 std::exp(-t / kTau), r.vacf[l].se());
  }
}

}  // namespace

TEST_CASE("random: Philox4x32-10 reproduces the published known-answer vectors") {
  using random::philox4x32_10;
  // Random123's kat_vectors: counter (4 words), key (2 words), result.
  CHECK(philox4x32_10({0, 0, 0, 0}, {0, 0}) ==
        random::Counter{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u});
  CHECK(philox4x32_10({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu},
                      {0xffffffffu, 0xffffffffu}) ==
        random::Counter{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu});
  CHECK(philox4x32_10({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u},
                      {0xa4093822u, 0x299f31d0u}) ==
        random::Counter{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u});
}

TEST_CASE("random: the normals have the moments of a standard normal and no correlation") {
  // 4e5 particle-steps x 3 normals = 1.2e6 samples: standard errors of the
  // mean 1/sqrt(M) = 9.1e-4, of the variance sqrt(2/M) = 1.3e-3, of the
  // fourth moment sqrt(96/M) = 8.9e-3 (E z^8 - (E z^4)^2 = 105 - 9); of a
  // product of two independent normals 1/sqrt(M'). Bounds at 5 sigma.
  const random::Stream st(12345, 0x42524E);
  Mean m1, m2, m4, c01, c_step, c_part;
  double prev[3] = {0, 0, 0};
  for (std::uint64_t step = 0; step < 400; ++step)
    for (std::uint32_t p = 0; p < 1000; ++p) {
      double z[3];
      st.normals(step, p, z, 3);
      for (double v : z) {
        m1.add(v);
        m2.add(v * v);
        m4.add(v * v * v * v);
      }
      c01.add(z[0] * z[1]);
      if (p > 0) c_part.add(z[0] * prev[0]);  // neighbouring particles
      double q[3];
      st.normals(step + 1, p, q, 3);
      c_step.add(z[2] * q[2]);  // neighbouring steps
      std::copy(z, z + 3, prev);
    }
  const double M = m1.n;
  CHECK(std::abs(m1.mean()) <= 5 / std::sqrt(M));
  CHECK(std::abs(m2.mean() - 1) <= 5 * std::sqrt(2 / M));
  CHECK(std::abs(m4.mean() - 3) <= 5 * std::sqrt(96 / M));
  CHECK(std::abs(c01.mean()) <= 5 / std::sqrt(c01.n));
  CHECK(std::abs(c_part.mean()) <= 5 / std::sqrt(c_part.n));
  CHECK(std::abs(c_step.mean()) <= 5 / std::sqrt(c_step.n));
  // The tails: P(|z| > 3) = 0.0026998, binomial error.
  int above = 0;
  const int K = 400000;
  for (int k = 0; k < K / 4; ++k) {
    double z[4];
    st.normals(7, static_cast<std::uint32_t>(k), z, 4);
    for (double v : z) above += std::abs(v) > 3;
  }
  const double p3 = 0.0026997960632601866;
  CHECK(std::abs(above / double(K) - p3) <= 5 * std::sqrt(p3 * (1 - p3) / K));
}

TEST_CASE("random: a stream is a function of seed - particle and step alone") {
  const random::Stream a(1, 7), b(1, 7), c(2, 7), d(1, 8);
  double za[6], zb[6], zc[6], zd[6];
  a.normals(99, 5, za, 6);
  // The same numbers whatever was drawn before.
  b.normals(3, 1, zb, 6);
  b.normals(99, 5, zb, 6);
  c.normals(99, 5, zc, 6);
  d.normals(99, 5, zd, 6);
  for (int k = 0; k < 6; ++k) {
    CHECK(za[k] == zb[k]);
    CHECK(za[k] != zc[k]);  // another seed
    CHECK(za[k] != zd[k]);  // another purpose
  }
  // The first three of six are the three of three (a particle's numbers do
  // not depend on how many a step takes beyond them).
  double z3[3];
  a.normals(99, 5, z3, 3);
  for (int k = 0; k < 3; ++k) CHECK(z3[k] == za[k]);
  // Steps beyond 2^32 are distinct streams.
  double hi[3];
  a.normals(99 + (std::uint64_t{1} << 32), 5, hi, 3);
  CHECK(hi[0] != z3[0]);
}

TEST_CASE("brownian: an optional plug-in of its own kind - at most one per scene") {
  const Scenario sc = parse_scenario(cell(0), "<brownian>");
  const Composition c = compose(sc);
  CHECK(c.thermal_noise != nullptr);
  CHECK(c.size(PluginKind::noise) == 1);
  CHECK(std::string(kind_name(PluginKind::noise)) == "thermal noise");
  CHECK(Registry::global().find("brownian")->kind == PluginKind::noise);
  auto scene = Scene::build(compose(sc), false);
  REQUIRE(scene->thermal() != nullptr);
  CHECK(scene->thermal()->kT() == doctest::Approx(kT).epsilon(1e-14));
  // Without it the slot is empty and the scene has none.
  std::string without = cell(0);
  without.replace(without.find("  brownian: {}\n"), 15, "");
  const Composition c0 = compose(parse_scenario(without, "<none>"));
  CHECK(c0.thermal_noise == nullptr);
  CHECK(Scene::build(compose(parse_scenario(without, "<none>")), false)->thermal() == nullptr);
}

TEST_CASE("brownian: refused without stokes_drag and by integrators that cannot take noise") {
  std::string no_drag = cell(0);
  no_drag.replace(no_drag.find("  stokes_drag: {}\n"), 18, "");
  CHECK_THROWS_WITH_AS(parse_scenario(no_drag, "<nodrag>"),
                       doctest::Contains("interactions.brownian: thermal noise needs the "
                                         "translational drag"),
                       Error);
  const std::pair<const char*, const char*> refused[] = {
      {"{ kind: verlet, dt: 1e-11 }",
       "integrator 'verlet' cannot integrate the thermal noise of "
       "interactions.brownian: drag: explicit has no stochastic step; "
       "set integrator.drag: exact"},
      {"{ kind: rk, method: rk4, dt: 1e-11 }",
       "integrator 'rk' cannot integrate the thermal "
       "noise of interactions.brownian: it has no "
       "stochastic step; use integrator verlet with drag: "
       "exact"},
      {"{ kind: rk }",
       "integrator 'rk' cannot integrate the thermal noise of interactions.brownian: "
       "an adaptive ODE solver needs a smooth right-hand side"},
      {"{ kind: adams }",
       "integrator 'adams' cannot integrate the thermal noise of "
       "interactions.brownian: an adaptive ODE solver"},
  };
  for (const auto& r : refused) {
    const std::string integrator = r.first, why = r.second;
    CAPTURE(integrator);
    CHECK_THROWS_WITH_AS(parse_scenario(cell(0, integrator), "<refused>"),
                         doctest::Contains(why.c_str()), Error);
  }
  // An integrator built apart from the scenario refuses the scene when stepping.
  const Scenario sc = parse_scenario(cell(0), "<brownian>");
  auto scene = Scene::build(compose(sc), true);
  Params explicit_verlet = sc.integrator;
  explicit_verlet.set_str("drag", "explicit");
  auto in = Registry::global().make<Integrator>("verlet", explicit_verlet, sc.medium);
  CHECK_THROWS_WITH_AS(in->advance_to(*scene, 1e-11),
                       doctest::Contains("verlet: drag: explicit has no stochastic step"), Error);
}

TEST_CASE("brownian: pec refuses a two-particle test with thermal noise") {
  const Scenario sc = load_scenario(
      test::source_path("scenarios/two_particles.yaml"),
      {"interactions.brownian={}", "interactions.stokes_drag={}", "integrator.drag=exact"});
  CHECK_THROWS_WITH_AS(pec_theory(sc), doctest::Contains("interactions.brownian: pec bisects"),
                       Error);
}

TEST_CASE("brownian: equipartition - VACF - Stokes-Einstein D and D_r - no drift at G = 0") {
  check_thermal(0);
}

TEST_CASE("brownian: equipartition - VACF - D and D_r in y - no drift in shear") {
  check_thermal(1e6);
}

TEST_CASE("brownian: without fluid_torque the spin gets no noise") {
  std::string sc_text = cell(1e6);
  sc_text.replace(sc_text.find("  fluid_torque: {}\n"), 19, "");
  const Scenario sc = parse_scenario(sc_text, "<notorque>");
  auto scene = Scene::build(compose(sc));
  auto in = integrator_of(sc);
  const Eigen::ArrayXd w0 = scene->state.omega;
  const Eigen::ArrayXd vy0 = scene->state.vy;
  in->advance_to(*scene, 1e-10);
  CHECK((scene->state.omega == w0).all());  // no torque at all: the spin is kept
  CHECK((scene->state.vy != vy0).any());    // the translation is thermal
}

namespace {

State stepped(int threads, int steps) {
#ifdef _OPENMP
  ThreadCount tc(threads);
#else
  (void)threads;
#endif
  const Scenario sc = parse_scenario(cell(1e6), "<threads>");
  auto scene = Scene::build(compose(sc));
  REQUIRE(scene->state.size() >= 512);  // the per-particle loops run in parallel
  auto in = integrator_of(sc);
  for (int k = 1; k <= steps; ++k) in->advance_to(*scene, k * 1e-11);
  return scene->state;
}

bool same(const State& a, const State& b) {
  return a.t == b.t && (a.x == b.x).all() && (a.y == b.y).all() && (a.vx == b.vx).all() &&
         (a.vy == b.vy).all() && (a.omega == b.omega).all();
}
}  // namespace

TEST_CASE("brownian: a run is bit-identical at 1 and 2 threads") {
  const State one = stepped(1, 50);
#ifdef _OPENMP
  const State two = stepped(2, 50);
  CHECK(same(one, two));
#endif
  CHECK(same(one, stepped(1, 50)));
  // and another seed gives another run
  const Scenario other = parse_scenario(
      cell(1e6, "{ kind: verlet, dt: 1e-11, drag: exact }", "", 20e-6, 10), "<other>");
  auto scene = Scene::build(compose(other));
  auto in = integrator_of(other);
  for (int k = 1; k <= 50; ++k) in->advance_to(*scene, k * 1e-11);
  CHECK((scene->state.vy != one.vy).any());
}

TEST_CASE("brownian: a run continued with --resume is bit-identical to the straight run") {
  // The straight run to 4 ns, and a run to 2 ns continued with --resume to
  // 4 ns: the continuation draws the numbers of the steps the straight run
  // takes, from the saved step counter.
  test::TempDir dir;
  const std::string text = cell(1e6, "{ kind: verlet, dt: 1e-11, drag: exact }", "", 3e-6);
  const Scenario whole = parse_scenario(text, "<whole>", {"run.t_end=4e-9"});
  const Scenario half = parse_scenario(text, "<whole>", {"run.t_end=2e-9"});
  run_scenario(whole, test::options(dir.sub("whole")));
  run_scenario(half, test::options(dir.sub("split")));
  run_scenario(whole, test::options(dir.sub("split"), true));
  const Checkpoint a = read_checkpoint(dir.sub("whole/checkpoint.h5"));
  const Checkpoint b = read_checkpoint(dir.sub("split/checkpoint.h5"));
  CHECK(a.steps == 400);
  CHECK(b.steps == a.steps);
  CHECK(same(a.state, b.state));
  // The noise acted: velocities relative to the flow are thermal.
  CHECK(a.state.vy.abs().maxCoeff() > 0.1 * std::sqrt(kT / kMass));
}

TEST_CASE("brownian: drag: gjf at dt = 1.7 tau keeps kT/m and the Stokes-Einstein D") {
  // The step of the long-step runs (1e-9 s) is 1.7 tau and 5.7 tau_r, where
  // the splitting of drag: exact diffuses (x/2) coth(x/2) = 1.23 times too
  // fast (x = dt/tau); drag: gjf is built to give a free particle the exact
  // velocity variance and diffusion at any dt. G = 0, windows of 100 steps
  // (172 tau: the Ornstein-Fuerth offset tau/t is 0.6 %, within the
  // statistical error).
  auto run = [&](const std::string& drag) {
#ifdef _OPENMP
    ThreadCount tc(1);
#endif
    const double dt = 1e-9;
    const Scenario sc = parse_scenario(
        cell(0, fmt::format("{{ kind: verlet, dt: {:g}, drag: {} }}", dt, drag)), "<brownian>");
    auto scene = Scene::build(compose(sc));
    auto in = integrator_of(sc);
    State& s = scene->state;
    const std::size_t n = s.size();
    long long step = 0;
    auto advance = [&] { in->advance_to(*scene, static_cast<double>(++step) * dt); };
    for (int k = 0; k < 20; ++k) advance();
    Mean ey, ew, dy2;
    const int win = 100;
    const double msd = 2 * kD * (win * dt - kTau * (1 - std::exp(-win * dt / kTau)));
    const double w_F = scene->domain().fluid_rotation();
    for (int w = 0; w < 6; ++w) {
      const Eigen::ArrayXd y0 = s.y;
      for (int k = 1; k <= win; ++k) {
        advance();
        // Samples 4 steps apart: velocities then correlate by e^-6.9.
        if (k % 4 == 0)
          for (std::size_t i = 0; i < n; ++i) {
            ey.add(kMass * s.vy[i] * s.vy[i] / kT);
            const double wr = s.omega[i] - w_F;
            ew.add(kInertia * wr * wr / kT);
          }
      }
      for (std::size_t i = 0; i < n; ++i) dy2.add((s.y[i] - y0[i]) * (s.y[i] - y0[i]) / msd);
    }
    return std::array<Mean, 3>{ey, ew, dy2};
  };
  const auto g = run("gjf");
  check_within("gjf: m v_y^2 / kT", g[0].mean(), 1.0, g[0].se());
  check_within("gjf: I (w - w_F)^2 / kT", g[1].mean(), 1.0, g[1].se());
  check_within("gjf: <dy^2> / Ornstein-Fuerth", g[2].mean(), 1.0, g[2].se());
  // The other splitting at the same step: its diffusion is off by 23 %, far
  // beyond the error (the check can tell the two apart).
  const auto e = run("exact");
  MESSAGE(fmt::format("exact: <dy^2> / Ornstein-Fuerth {:.4f} +- {:.4f}", e[2].mean(), e[2].se()));
  CHECK(std::abs(e[2].mean() - 1.0) > 10 * e[2].se());
}
