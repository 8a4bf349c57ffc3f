// shear_cell_2d (MODEL.md §2): random placement without contact up to
// phi = 0.49 at the paper's size, N = round(phi L (L/2) / (pi R_p^2)), the
// initial motion equal to the flow at each centre (v_F = G (y - R_p),
// Omega = -G/2), reproducible per seed, a clear and quick error for an area
// fraction beyond reach, and the two walls (y = 0 fixed, y = L/2 moving at
// G (L/2 - 2 R_p)). Every geometric check here is brute force over all pairs,
// independent of the cell grid the placement uses.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <regex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/engine/scene.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double eps = 2.220446049250313e-16;

struct Cell {
  double L = 12.5e-6, phi = 0.40, G = 6.4e4, min_gap = 1e-9, R = 50e-9;
  std::uint64_t seed = 1;
  double H() const { return 0.5 * L; }
  // MODEL.md §2: N = phi L (L/2) / (pi R_p^2), rounded to the nearest integer.
  std::size_t expected_count() const {
    return static_cast<std::size_t>(std::llround(phi * L * H() / (PI * R * R)));
  }
  std::string yaml() const {
    return fmt::format(
        "scenario: t\nseed: {}\nmaterial: {{ R_p: {:.17g} }}\nfluid: {{}}\n"
        "domain: {{ kind: shear_cell_2d, L: {:.17g}, phi: {:.17g}, G: {:.17g}, min_gap: {:.17g} "
        "}}\n"
        "interactions:\n  stokes_drag: {{}}\n",
        seed, R, L, phi, G, min_gap);
  }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// What a brute-force pass over all pairs and both walls finds.
struct Geometry {
  double min_pair_gap =
      std::numeric_limits<double>::infinity();  // least surface-surface gap over all pairs, m
  double min_wall_gap =
      std::numeric_limits<double>::infinity();  // least surface-wall gap over both walls, m
  std::size_t pairs_below = 0;                  // pairs closer than min_gap (beyond round-off)
  std::size_t walls_below = 0;                  // particles closer than min_gap to a wall
  std::size_t outside_x = 0;                    // centres outside [0, L)
  std::size_t near_across = 0;  // near pairs that are near only through the periodic image
};

Geometry inspect(const State& s, const Cell& c) {
  Geometry g;
  const std::size_t n = s.size();
  const double d_min = 2 * c.R + c.min_gap;
  // The gap is sqrt(dx^2 + dy^2) - 2 R: a few roundings of a length ~d_min.
  const double tol = 8 * eps * d_min;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.x[i] >= 0 && s.x[i] < c.L)) ++g.outside_x;
    const double wall_gap = std::min(s.y[i] - c.R, c.H() - s.y[i] - c.R);
    g.min_wall_gap = std::min(g.min_wall_gap, wall_gap);
    if (wall_gap < c.min_gap - tol) ++g.walls_below;
    for (std::size_t j = i + 1; j < n; ++j) {
      const double raw = s.x[j] - s.x[i];
      const double dx = raw - c.L * std::nearbyint(raw / c.L);  // minimum image in x
      const double dy = s.y[j] - s.y[i];
      const double gap = std::sqrt(dx * dx + dy * dy) - 2 * c.R;
      g.min_pair_gap = std::min(g.min_pair_gap, gap);
      if (gap < c.min_gap - tol) ++g.pairs_below;
      if (gap < 2 * c.R && std::fabs(raw) > 0.5 * c.L) ++g.near_across;
    }
  }
  return g;
}

std::unique_ptr<Scene> placed(const Cell& c) { return test::scene_from(c.yaml(), true); }

}  // namespace

TEST_CASE("shear_cell_2d: random placement reaches phi = 0.49 at L = 12.5 um without contact") {
  Cell c;
  c.phi = 0.49;
  const auto t0 = std::chrono::steady_clock::now();
  auto scene = placed(c);
  const double placing = seconds_since(t0);
  MESSAGE(
      fmt::format("placed {} particles at phi = 0.49 in {:.2f} s", scene->state.size(), placing));
  CHECK(placing < 20.0);  // "in seconds" (MODEL.md §2), loosely: sanitizer builds are slower

  const State& s = scene->state;
  REQUIRE(c.expected_count() == 4874);  // 0.49 * 12.5e-6 * 6.25e-6 / (pi (50e-9)^2) = 4873.6
  REQUIRE(s.size() == c.expected_count());
  const Geometry g = inspect(s, c);
  CAPTURE(g.min_pair_gap);
  CAPTURE(g.min_wall_gap);
  CHECK(g.pairs_below == 0);
  CHECK(g.walls_below == 0);
  CHECK(g.outside_x == 0);
  // The minimum image matters: some pairs are close only across x = 0 = L.
  CHECK(g.near_across > 0);
  // At this density the closest pair is near min_gap, not far from it: the
  // check above has something to bite on.
  CHECK(g.min_pair_gap < 2 * c.min_gap);

  // Spread over the whole cell: each quarter in x and each half in y holds its
  // share to within 10 % (a random sequential addition fluctuates less than a
  // Poisson process, whose standard deviation is 3 % of a quarter here).
  double quarter[4] = {}, lower = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    quarter[std::min(3, static_cast<int>(4 * s.x[i] / c.L))] += 1;
    if (s.y[i] < 0.5 * c.H()) lower += 1;
  }
  const double n = static_cast<double>(s.size());
  for (double q : quarter) CHECK(std::fabs(q - n / 4) < 0.1 * n / 4);
  CHECK(std::fabs(lower - n / 2) < 0.1 * n / 2);
}

TEST_CASE("shear_cell_2d: the particle count is round(phi L (L/2) / (pi R_p^2))") {
  for (auto [L, phi, R] : {std::tuple{12.5e-6, 0.40, 50e-9}, std::tuple{3.43e-6, 0.40, 50e-9},
                           std::tuple{5e-6, 0.4, 50e-9}, std::tuple{4e-6, 0.3, 80e-9},
                           std::tuple{2.5e-6, 0.05, 30e-9}}) {
    Cell c;
    c.L = L;
    c.phi = phi;
    c.R = R;
    CAPTURE(L);
    CAPTURE(phi);
    CAPTURE(R);
    auto scene = placed(c);
    CHECK(scene->state.size() == c.expected_count());
    CHECK(scene->domain().area() == doctest::Approx(L * L / 2).epsilon(4 * eps));
    const Geometry g = inspect(scene->state, c);
    CHECK(g.pairs_below == 0);
    CHECK(g.walls_below == 0);
    CHECK(g.outside_x == 0);
  }
  Cell paper;  // MODEL.md §1: the paper's "4000 particles"
  CHECK(paper.expected_count() == 3979);
  CHECK(placed(paper)->state.size() == 3979);
}

TEST_CASE("shear_cell_2d: min_gap is honoured between particles and from both walls") {
  // The gap acts like a larger radius R_p + min_gap/2 during placement, so the
  // reachable phi falls with it: 0.30 with a 20 nm gap is like 0.43 without.
  for (auto [gap, phi] : {std::pair{0.0, 0.49}, std::pair{1e-9, 0.49}, std::pair{5e-9, 0.42},
                          std::pair{20e-9, 0.30}}) {
    Cell c;
    c.L = 5e-6;
    c.phi = phi;
    c.min_gap = gap;
    CAPTURE(gap);
    auto scene = placed(c);
    REQUIRE(scene->state.size() == c.expected_count());
    const Geometry g = inspect(scene->state, c);
    CAPTURE(g.min_pair_gap);
    CAPTURE(g.min_wall_gap);
    CHECK(g.pairs_below == 0);
    CHECK(g.walls_below == 0);
    CHECK(g.min_pair_gap >= gap - 8 * eps * 2 * c.R);
  }
}

TEST_CASE("shear_cell_2d: each particle starts with the flow at its centre") {
  for (double G : {0.0, 6.4e4, 9.0e5, 1e7}) {
    Cell c;
    c.L = 5e-6;
    c.phi = 0.4;
    c.G = G;
    CAPTURE(G);
    auto scene = placed(c);
    const State& s = scene->state;
    REQUIRE(s.size() == c.expected_count());
    CHECK(s.t == 0.0);
    std::size_t off_vx = 0, off_vy = 0, off_spin = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      // v_F = G (y - y0) with y0 = R_p (MODEL.md §2): two roundings.
      const double u = G * (s.y[i] - c.R);
      if (!(std::fabs(s.vx[i] - u) <= 2 * eps * std::fabs(u))) ++off_vx;
      if (s.vy[i] != 0.0) ++off_vy;
      if (s.omega[i] != -0.5 * G) ++off_spin;  // the fluid's local rotation rate omega/2
    }
    CHECK(off_vx == 0);
    CHECK(off_vy == 0);
    CHECK(off_spin == 0);
    // The flow is a shear flow: the fastest particle is near the top.
    if (G > 0) CHECK(s.vx.maxCoeff() > 0.9 * G * (c.H() - 2 * c.R));
    CHECK(scene->domain().fluid_rotation() == -0.5 * G);
    CHECK(scene->domain().shear_rate() == G);
  }
}

TEST_CASE("shear_cell_2d: the same seed gives the same placement and another seed another") {
  Cell c;
  c.L = 5e-6;
  c.phi = 0.45;
  c.seed = 17;
  auto a = placed(c), b = placed(c);
  c.seed = 18;
  auto other = placed(c);
  REQUIRE(a->state.size() == b->state.size());
  REQUIRE(a->state.size() == other->state.size());
  CHECK((a->state.x == b->state.x).all());
  CHECK((a->state.y == b->state.y).all());
  CHECK((a->state.vx == b->state.vx).all());
  CHECK((a->state.omega == b->state.omega).all());
  // Another seed: (almost) every particle somewhere else.
  const auto moved = ((a->state.x != other->state.x) && (a->state.y != other->state.y)).count();
  CHECK(moved > static_cast<Eigen::Index>(0.99 * static_cast<double>(a->state.size())));
  // The scenario's seed is what decides: the domain placing with seed 17
  // directly, sorted as Scene::build sorts, again matches the first.
  c.seed = 17;
  auto again = test::scene_from(c.yaml(), false);
  again->domain().initialize(again->state, 17);
  CHECK_FALSE((again->state.x == a->state.x).all());  // placement order is not memory order
  again->sort_spatially();
  CHECK((again->state.x == a->state.x).all());
  CHECK((again->state.y == a->state.y).all());
  // Sorted: bands in y (as high as the interaction range), x increasing within a band.
  const State& s = a->state;
  const double band = 2 * a->medium().R_p + std::max(a->profile().range(), a->profile().h_x());
  const double y_lo = s.y.minCoeff();
  int out_of_order = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double b0 = std::floor((s.y[k - 1] - y_lo) / band),
                 b1 = std::floor((s.y[k] - y_lo) / band);
    if (b1 < b0 || (b1 == b0 && s.x[k] < s.x[k - 1])) ++out_of_order;
  }
  CHECK(out_of_order == 0);
}

TEST_CASE("shear_cell_2d: an area fraction beyond reach fails quickly and says what was reached") {
  Cell c;
  c.L = 2.5e-6;
  c.phi = 0.58;  // random sequential addition of disks saturates near 0.547
  REQUIRE(c.expected_count() == 231);
  const auto t0 = std::chrono::steady_clock::now();
  std::string what;
  try {
    placed(c);
    FAIL("phi = 0.58 was placed");
  } catch (const Error& e) {
    what = e.what();
  }
  const double took = seconds_since(t0);
  MESSAGE(fmt::format("gave up after {:.2f} s: {}", took, what));
  CHECK(took < 20.0);
  CHECK(what.find("domain") != std::string::npos);
  CHECK(what.find("phi = 0.58") != std::string::npos);  // what was asked
  const std::regex reached(R"(reached only phi = ([0-9.]+) \(([0-9]+) of ([0-9]+) particles\))");
  std::smatch m;
  REQUIRE(std::regex_search(what, m, reached));
  const double phi_reached = std::stod(m[1].str());
  const auto k = std::stoul(m[2].str()), n = std::stoul(m[3].str());
  CHECK(n == 231);
  CHECK(k < n);
  // The reported phi is that of the k particles placed (printed to 4 decimals),
  // and it is a plausible random-packing value: above the 0.49 that must be
  // reachable, below saturation.
  CHECK(std::fabs(phi_reached - static_cast<double>(k) * PI * c.R * c.R / (c.L * c.H())) <=
        0.5e-4 + 1e-12);
  CHECK(phi_reached > 0.49);
  CHECK(phi_reached < 0.55);

  // A cell of four times the area: four times the attempts before giving up
  // (2000 per particle), still seconds, not a hang. (At the paper's size the
  // same takes about 1.5 s in Release, 10 s under AddressSanitizer.)
  {
    Cell big;
    big.L = 5e-6;
    big.phi = 0.58;
    const auto t1 = std::chrono::steady_clock::now();
    CHECK_THROWS_WITH_AS(placed(big), doctest::Contains("reached only phi = 0.5"), Error);
    const double took_big = seconds_since(t1);
    MESSAGE(fmt::format("L = 5 um: gave up after {:.2f} s", took_big));
    CHECK(took_big < 20.0);
  }
}

TEST_CASE(
    "shear_cell_2d: bottom wall fixed at y = 0 and top wall at L/2 moving at G (L/2 - 2 R_p)") {
  for (auto [L, G, R] : {std::tuple{12.5e-6, 6.4e4, 50e-9}, std::tuple{12.5e-6, 9.0e5, 50e-9},
                         std::tuple{1.5e-6, 1e7, 50e-9}, std::tuple{4e-6, 2e5, 80e-9},
                         std::tuple{2e-6, 0.0, 50e-9}}) {
    Cell c;
    c.L = L;
    c.G = G;
    c.R = R;
    c.phi = 0.01;
    CAPTURE(L);
    CAPTURE(G);
    auto scene = test::scene_from(c.yaml(), false);
    const Domain& d = scene->domain();
    CHECK(d.periodic_x());
    CHECK(d.Lx() == L);
    const std::vector<Wall> w = d.walls();
    REQUIRE(w.size() == 2);
    CHECK(w[0].y == 0.0);
    CHECK(w[0].side == +1);  // particles live above it
    CHECK(w[0].vx == 0.0);
    CHECK(w[1].y == 0.5 * L);
    CHECK(w[1].side == -1);  // particles live below it
    const double V = G * (0.5 * L - 2 * R);
    CHECK(std::fabs(w[1].vx - V) <= 2 * eps * V);
    // Each wall moves with the fluid at the centre of a particle touching it:
    // v_F(R_p) = 0 and v_F(H - R_p) = V (MODEL.md §2).
    double ux, uy;
    d.fluid_velocity(0.3 * L, R, ux, uy);
    CHECK(ux == 0.0);
    CHECK(uy == 0.0);
    d.fluid_velocity(0.7 * L, 0.5 * L - R, ux, uy);
    CHECK(std::fabs(ux - V) <= 4 * eps * V);
    CHECK(uy == 0.0);
    // And the flow is linear in between, independent of x.
    d.fluid_velocity(0.1 * L, 0.25 * L, ux, uy);
    CHECK(std::fabs(ux - G * (0.25 * L - R)) <= 4 * eps * G * L);
  }
}

TEST_CASE("neighbour list: particles carried by the shear need no rebuild - and none is missed") {
  // Particles moved with the flow u_x = G y plus a small random motion of
  // their own: every pair inside the interaction range is in the list at
  // every step (brute force over all pairs), and the list is rebuilt only when
  // the motion of their own or the shear across a neighbour distance closes the skin.
  Cell c;
  c.L = 2e-6;
  c.phi = 0.4;
  c.G = 6.4e6;
  std::string yaml = c.yaml();
  yaml.replace(yaml.find("stokes_drag: {}"), 15, "vdw: {}\n  edl: {}\n  jkr_shifted: {}");
  auto scene = test::scene_from(yaml, true);
  State s = scene->state;
  const double G = c.G, dt = 1e-10, R2 = 2 * scene->medium().R_p;
  const double r_cut = R2 + std::max(scene->profile().range(), scene->profile().h_x());
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter(0, 2e-12);
  Forces f;
  std::uint64_t missing = 0;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) {
    s.t += dt;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.x[i] += G * s.y[i] * dt + jitter(rng);
      s.y[i] += jitter(rng);
    }
    scene->compute(s, nullptr, f, nullptr);  // rebuilds the list when it is stale
    const NeighborList<2>& nl = scene->neighbors();
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t j = i + 1; j < s.size(); ++j) {
        double dx, dy;
        scene->separation(s, i, j, dx, dy);
        if (dx * dx + dy * dy < r_cut * r_cut && !std::binary_search(nl.begin(i), nl.end(i), j))
          ++missing;
      }
  }
  CHECK(missing == 0);
  // The shear alone (G (r_cut + skin) dt = 9e-11 m per step against a skin of
  // 1e-8 m) allows about 110 steps per build here; with the absolute
  // displacement measured, the particles at the top (6.4 m/s at 1 um) would
  // force one every 8.
  CAPTURE(scene->neighbors().builds());
  CHECK(scene->neighbors().builds() < steps / 50);
}
