// The pair loop's batches (framework/engine/pair_batch.hpp): the separations
// and the tabulated F/r, eight entries at a time with AVX-512F, four with
// AVX2 and one at a time, against Box::separation and
// NormalProfile::PairTable themselves, bit for bit; and whole runs, 2D and
// 3D, each way, bit for bit.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/pair_batch.hpp"
#include "framework/engine/scene.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

// Restores the widest batches on leaving a test.
struct SimdSwitch {
  ~SimdSwitch() { set_pair_lanes(8); }
};
// The ways compared: one, four (AVX2) and eight (AVX-512F) entries at a
// time, each where the processor has it (otherwise the next narrower).
constexpr int kWays = 3;
void use_way(int way) { set_pair_lanes(way == 0 ? 1 : way == 1 ? 4 : 8); }
std::string ways_here() {
  std::string s = "one at a time";
  for (int way = 1; way < kWays; ++way) {
    use_way(way);
    s += pair_lanes() == 8 ? ", eight at a time" : pair_lanes() == 4 ? ", four at a time" : "";
  }
  set_pair_lanes(8);
  return s;
}

// Exact equality, a NaN equal to a NaN.
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// A batch of m random pairs of n random points in [0, L)^D (y in [0, H)),
// its particle numbers followed by three of particle 0 (as a neighbour
// list ends).
template <int D>
struct Points {
  std::vector<double> x, y, z;
  std::vector<std::uint32_t> i, j;
  PairBatch batch;
};
template <int D>
Points<D> random_points(std::size_t n, std::size_t m, double L, double H, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, L), uy(0, H);
  Points<D> p;
  for (std::size_t k = 0; k < n; ++k) {
    p.x.push_back(ux(rng));
    p.y.push_back(uy(rng));
    p.z.push_back(D == 3 ? ux(rng) : 0.0);
  }
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(n - 1));
  for (std::size_t k = 0; k < m; ++k) {
    p.i.push_back(pick(rng));
    p.j.push_back(pick(rng));
  }
  p.i.insert(p.i.end(), PairBatch::kLanes - 1, 0);
  p.j.insert(p.j.end(), PairBatch::kLanes - 1, 0);
  p.batch.m = m;
  p.batch.i = p.i.data();
  p.batch.j = p.j.data();
  return p;
}

// The separations both ways equal Box::separation's, bit for bit.
template <int D>
void check_separations(const Box<D>& box, double L, double H, unsigned seed) {
  SimdSwitch restore;
  // m = 253: a batch that does not end on a multiple of four or eight.
  Points<D> p = random_points<D>(500, 253, L, H, seed);
  const PairImages im = PairImages::of(box);
  std::vector<PairBatch> out(kWays);
  for (int way = 0; way < kWays; ++way) {
    use_way(way);
    out[way] = p.batch;
    separations(out[way], p.x.data(), p.y.data(), p.z.data(), im);
  }
  int wrong = 0;
  for (std::size_t k = 0; k < p.batch.m; ++k) {
    const std::size_t i = p.batch.i[k], j = p.batch.j[k];
    typename Box<D>::Vec a, b;
    a[0] = p.x[i], a[1] = p.y[i], b[0] = p.x[j], b[1] = p.y[j];
    if constexpr (D == 3) a[2] = p.z[i], b[2] = p.z[j];
    const typename Box<D>::Vec d = box.separation(a, b);
    const double dz = D == 3 ? d[D - 1] : 0.0;
    const double r2 = D == 3 ? d[0] * d[0] + d[1] * d[1] + dz * dz : d[0] * d[0] + d[1] * d[1];
    for (const PairBatch& o : out)
      if (!(same(o.dx[k], d[0]) && same(o.dy[k], d[1]) && same(o.dz[k], dz) && same(o.r2[k], r2)))
        ++wrong;
  }
  CHECK(wrong == 0);
}

}  // namespace

TEST_CASE("pair batch: separations eight - four and one at a time are Box::separation's") {
  const std::string ways = "ways here: " + ways_here();
  MESSAGE(ways);
  const double L = 2e-6, H = 1e-6;
  SUBCASE("2D: periodic in x, walls in y") {
    check_separations<2>(Box2().with_period(0, L).with_walls(1, 0, H), L, H, 1);
  }
  SUBCASE("3D shear cell: periodic in x and z, walls in y") {
    check_separations<3>(Box3().with_period(0, L).with_walls(1, 0, H).with_period(2, L), L, H, 2);
  }
  SUBCASE("3D Lees-Edwards: periodic, images offset along x across the y faces") {
    const Box3 le = Box3().with_period(0, L).with_period(1, H).with_period(2, L);
    for (double offset : {0.0, 0.37e-6, 1.9e-6, -5.3e-6})
      check_separations<3>(le.with_shear(1, 0, offset), L, H, 3);
  }
}

TEST_CASE("pair batch: the table's F/r times d eight - four and one at a time") {
  SimdSwitch restore;
  // vdW and the double layer with different cutoffs: a table of two
  // segments; the separations from below the table to beyond the range.
  auto scene = test::scene_from(
      "scenario: t\ndomain: {kind: free}\ninteractions:\n  vdw: {h_cut: 30e-9}\n"
      "  edl: {h_cut: 12e-9}\n  jkr_shifted: {}\n");
  const NormalProfile& profile = scene->profile();
  const NormalProfile::PairTable table = profile.pair_table();
  REQUIRE(table.segments == 2);
  const double R2 = table.R2, r_max = R2 + profile.range(), r2_max = r_max * r_max;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> h(profile.h_x() - 2e-9, profile.range() + 5e-9),
      dir(-1, 1);
  PairBatch in;
  in.m = 255;
  for (std::size_t k = 0; k < in.m; ++k) {
    // A direction, scaled to the centre distance R2 + h (some exactly at
    // the table's start and at the range).
    double v[3] = {dir(rng), dir(rng), dir(rng)};
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double r = k == 7 ? R2 + profile.h_x() : k == 8 ? r_max : R2 + h(rng);
    in.dx[k] = v[0] * r / n;
    in.dy[k] = v[1] * r / n;
    in.dz[k] = v[2] * r / n;
    in.r2[k] = in.dx[k] * in.dx[k] + in.dy[k] * in.dy[k] + in.dz[k] * in.dz[k];
  }
  std::vector<PairBatch> out(kWays, in);
  for (int way = 0; way < kWays; ++way) {
    use_way(way);
    REQUIRE(scale_by_normal(out[way], table, table.seg[0].s0, r2_max));
  }
  int below = 0, covered = 0, beyond = 0, wrong = 0;
  const double s0 = table.seg[0].s0;
  for (std::size_t k = 0; k < in.m; ++k) {
    const double r2 = in.r2[k];
    // What the batch must hold: d as it was, (F/r) d from the table, or +0.
    (r2 < s0 ? below : r2 < r2_max ? covered : beyond) += 1;
    auto plus_zero = [](double v) { return v == 0.0 && !std::signbit(v); };
    for (const PairBatch& o : out) {
      bool ok;
      if (r2 < s0) {
        ok = o.dx[k] == in.dx[k] && o.dy[k] == in.dy[k] && o.dz[k] == in.dz[k];
      } else if (r2 < r2_max) {
        const double G = table(r2);
        ok = o.dx[k] == G * in.dx[k] && o.dy[k] == G * in.dy[k] && o.dz[k] == G * in.dz[k];
      } else {
        ok = plus_zero(o.dx[k]) && plus_zero(o.dy[k]) && plus_zero(o.dz[k]);
      }
      if (!ok) ++wrong;
    }
  }
  CAPTURE(below);
  CAPTURE(covered);
  CAPTURE(beyond);
  CHECK(below > 0);
  CHECK(covered > 200);
  CHECK(beyond > 0);
  CHECK(wrong == 0);
  // Both segments met: pairs on either side of the double layer's cutoff.
  const double s1 = table.seg[1].s0;
  int first = 0, second = 0;
  for (std::size_t k = 0; k < in.m; ++k)
    if (in.r2[k] >= s0 && in.r2[k] < r2_max) (in.r2[k] < s1 ? first : second) += 1;
  CHECK(first > 20);
  CHECK(second > 20);
}

TEST_CASE("pair batch: runs eight - four and one at a time are bit-identical in 2D and 3D") {
  SimdSwitch restore;
  // Sheared hard with a low barrier: contacts and their springs form
  // within the steps. 3D: a shear cell and a Lees-Edwards box.
  const std::string common = R"(seed: 3
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:                { psi0: -0.005, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:      { t_end: 1e-8, sample_dt: 1e-9 }
)";
  const std::vector<std::string> domains{
      "domain: { kind: shear_cell_2d, L: 3e-6, phi: 0.40, G: 1.0e7, min_gap: 1e-9 }\n",
      "domain: { kind: shear_cell_3d, L: 1.0e-6, H: 0.6e-6, W: 0.6e-6, phi: 0.40, G: 1.0e7, "
      "min_gap: 1e-9 }\n",
      "domain: { kind: lees_edwards_3d, L: 0.8e-6, H: 0.8e-6, W: 0.6e-6, phi: 0.40, G: 1.0e7, "
      "min_gap: 1e-9 }\n"};
  for (const std::string& domain : domains) {
    CAPTURE(domain);
    std::string text = "scenario: batch\n" + domain + common;
    if (domain.find("_3d") != std::string::npos) {
      const std::string after = "  fluid_torque:       {}\n";
      text.insert(text.find(after) + after.size(), "  twisting:           { mu_f: 0.3 }\n");
    }
    const Scenario sc = parse_scenario(text, "<batch>");
    std::vector<State> end(kWays);
    std::vector<std::vector<double>> history(kWays);
    std::size_t most_contacts = 0;
    for (int way = 0; way < kWays; ++way) {
      use_way(way);
      auto scene = Scene::build(compose(sc));
      auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
      for (int k = 1; k <= 150; ++k) {
        in->advance_to(*scene, k * 1e-10);
        most_contacts = std::max(most_contacts, scene->contacts().size());
      }
      end[way] = scene->state;
      history[way] = scene->history;
    }
    CHECK(most_contacts > 0);
    for (int way = 1; way < kWays; ++way) {
      CAPTURE(way);
      const State &a = end[0], &b = end[way];
      CHECK((a.x == b.x).all());
      CHECK((a.y == b.y).all());
      CHECK((a.vx == b.vx).all());
      CHECK((a.vy == b.vy).all());
      CHECK((a.omega == b.omega).all());
      if (a.three_d()) {
        CHECK((a.z == b.z).all());
        CHECK((a.vz == b.vz).all());
        CHECK((a.omega_x == b.omega_x).all());
        CHECK((a.omega_y == b.omega_y).all());
      }
      CHECK(history[0] == history[way]);
    }
  }
}
