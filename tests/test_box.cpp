// The box (framework/api/box.hpp) and the cell grid (framework/engine/cell_grid.hpp):
// the nearest image against a brute-force minimum over images, the domain
// rule of contains, wrapping, Lees-Edwards images on hand-computed cases, and
// the cell grid's pairs against an O(N^2) search in 2D and 3D, periodic,
// walled, sheared and sparse. Every reference here is computed independently
// of the code under test (floor and loops over images, no truncation trick).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "framework/api/box.hpp"
#include "framework/api/error.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/cell_grid.hpp"
#include "framework/engine/neighbors.hpp"
#include "framework/engine/scene.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// The image d + m L of smallest magnitude, m searched around -d / L.
double brute_image(double d, double L) {
  const double m0 = std::floor(-d / L);
  double best = d + m0 * L;
  for (double m = m0 - 3; m <= m0 + 3; m += 1) {
    const double c = d + m * L;
    if (std::fabs(c) < std::fabs(best)) best = c;
  }
  return best;
}

// Whether r is d + m L for an integer m (exactly as the box computes it,
// d - L k, up to the rounding of that subtraction).
bool is_image(double r, double d, double L) {
  const double m = std::round((r - d) / L);
  return std::fabs(d + m * L - r) <= 4 * eps * std::max(std::fabs(d), L);
}

using Pair = std::pair<std::uint32_t, std::uint32_t>;

// The squared distance between a and b at their nearest image: per axis the
// smallest square over the images of the brute_image search (the axes are
// independent), with Lees-Edwards images for each image count m along the
// gradient axis, whose flow component then moves by m offset.
template <int D>
double brute_distance2(const Box<D>& box, const std::array<double, D>& a,
                       const std::array<double, D>& b) {
  auto square = [](double v) { return v * v; };
  auto rest = [&](double flow_shift) {
    double s = 0;
    for (int k = 0; k < D; ++k) {
      if (box.sheared() && k == box.shear_gradient()) continue;
      double d = b[k] - a[k];
      if (box.sheared() && k == box.shear_flow()) d += flow_shift;
      s += square(box.periodic(k) ? brute_image(d, box.period(k)) : d);
    }
    return s;
  };
  if (!box.sheared()) return rest(0);
  const int g = box.shear_gradient();
  const double dg = b[g] - a[g], L = box.period(g);
  const double m0 = std::floor(-dg / L);
  double best = std::numeric_limits<double>::infinity();
  for (double m = m0 - 3; m <= m0 + 3; m += 1)
    best = std::min(best, square(dg + m * L) + rest(m * box.shear_offset()));
  return best;
}

// Random points in the box (periodic axes over their period and a bit
// beyond, to exercise wrapping; the others over [lo, hi]).
template <int D>
std::array<std::vector<double>, D> random_points(const Box<D>& box, const std::array<double, D>& lo,
                                                 const std::array<double, D>& hi, std::size_t n,
                                                 std::mt19937_64& rng) {
  std::array<std::vector<double>, D> p;
  for (int k = 0; k < D; ++k) {
    const double a = box.periodic(k) ? -0.3 * box.period(k) : lo[k];
    const double b = box.periodic(k) ? 1.3 * box.period(k) : hi[k];
    std::uniform_real_distribution<double> u(a, b);
    for (std::size_t i = 0; i < n; ++i) p[k].push_back(u(rng));
  }
  return p;
}

template <int D>
std::array<double, D> point(const std::array<std::vector<double>, D>& p, std::size_t i) {
  std::array<double, D> v;
  for (int k = 0; k < D; ++k) v[k] = p[k][i];
  return v;
}

// The pairs closer than r, O(N^2) over the brute-force images.
template <int D>
std::set<Pair> brute_pairs(const Box<D>& box, const std::array<std::vector<double>, D>& p,
                           double r) {
  std::set<Pair> out;
  const std::size_t n = p[0].size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (brute_distance2<D>(box, point<D>(p, i), point<D>(p, j)) < r * r)
        out.emplace(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  return out;
}

// The pairs closer than r among the grid's candidates (at the box's images),
// each found at most once.
template <int D>
std::set<Pair> grid_pairs(const Box<D>& box, const std::array<std::vector<double>, D>& p, double r,
                          double max_cells, bool& twice) {
  const std::size_t n = p[0].size();
  typename CellGrid<D>::Points pts;
  for (int k = 0; k < D; ++k) pts[k] = p[k].data();
  CellGrid<D> grid;
  grid.bin(box, pts, n, r, max_cells);
  std::set<Pair> out;
  twice = false;
  grid.for_each_candidate([&](std::size_t u, std::size_t v) {
    CHECK(u < v);
    const std::uint32_t i = grid.order()[u], j = grid.order()[v];
    const auto d = box.separation(point<D>(p, i), point<D>(p, j));
    double s = 0;
    for (int k = 0; k < D; ++k) s += d[k] * d[k];
    if (s < r * r && !out.emplace(std::min(i, j), std::max(i, j)).second) twice = true;
  });
  return out;
}

template <int D>
void check_grid(const Box<D>& box, const std::array<double, D>& lo, const std::array<double, D>& hi,
                std::size_t n, double r, std::uint64_t seed, double max_cells = 0) {
  std::mt19937_64 rng(seed);
  const auto p = random_points<D>(box, lo, hi, n, rng);
  bool twice = false;
  const auto found = grid_pairs<D>(
      box, p, r, max_cells > 0 ? max_cells : 2.0 * static_cast<double>(n) + 16, twice);
  const auto want = brute_pairs<D>(box, p, r);
  CAPTURE(n);
  CAPTURE(r);
  CHECK_FALSE(twice);
  CHECK(want.size() > 0);
  CHECK(found == want);
}

}  // namespace

TEST_CASE("box: the nearest image is the brute-force minimum over images") {
  std::mt19937_64 rng(11);
  for (const double L : {1.0, 12.5e-6, 3.0, 1e3}) {
    CAPTURE(L);
    const double inv = 1.0 / L;
    std::uniform_real_distribution<double> u(-5 * L, 5 * L);
    for (int t = 0; t < 20000; ++t) {
      const double d = u(rng);
      const double r = Box2::nearest_image(d, L, inv);
      CHECK(is_image(r, d, L));
      CHECK(std::fabs(r) <= std::fabs(brute_image(d, L)) + 4 * eps * std::max(std::fabs(d), L));
      CHECK(std::fabs(r) <= 0.5 * L * (1 + 4 * eps));
    }
    // Exactly half a period: either image, of magnitude L/2.
    CHECK(std::fabs(Box2::nearest_image(0.5 * L, L, inv)) == 0.5 * L);
    CHECK(std::fabs(Box2::nearest_image(-0.5 * L, L, inv)) == 0.5 * L);
    // Just inside and outside half a period.
    const double in = 0.5 * L * (1 - 1e-12), out = 0.5 * L * (1 + 1e-12);
    CHECK(Box2::nearest_image(in, L, inv) == in);
    CHECK(Box2::nearest_image(-in, L, inv) == -in);
    CHECK(Box2::nearest_image(out, L, inv) == out - L);
    CHECK(Box2::nearest_image(-out, L, inv) == L - out);
    // Far multiples of the period.
    for (const double m : {1.0, -1.0, 7.0, 1e6, -1e9, 3e12}) {
      for (const double f : {0.0, 0.3, -0.3, 0.49, -0.49}) {
        const double d = m * L + f * L;
        const double r = Box2::nearest_image(d, L, inv);
        CAPTURE(m);
        CAPTURE(f);
        CHECK(is_image(r, d, L));
        CHECK(std::fabs(r - f * L) <= 8 * eps * std::fabs(d));
        CHECK(std::fabs(r) <= std::fabs(brute_image(d, L)) + 4 * eps * std::fabs(d));
      }
    }
  }
}

TEST_CASE("box: the nearest image is d - L m with m = d / L rounded by adding 1.5 * 2^52") {
  // The pair loop rests on this exact sequence of operations: q = d inv_L,
  // m = (q + 1.5 * 2^52) - 1.5 * 2^52, d - L m. Away from a half period it
  // takes the same m as the truncation of q +- 0.5 that earlier versions
  // used, so that every result stays the same.
  std::mt19937_64 rng(3);
  const double L = 12.5e-6, inv = 1.0 / L;
  std::uniform_real_distribution<double> u(-3 * L, 3 * L);
  int compared = 0;
  for (int t = 0; t < 10000; ++t) {
    const double d = u(rng);
    const double q = d * inv;
    volatile double big = 6755399441055744.0;  // kept from folding
    const double m = (q + big) - big;
    CHECK(Box2::nearest_image(d, L, inv) == d - L * m);
    CHECK(Scene::nearest_image(d, L, inv) == d - L * m);
    CHECK(Box2::periods(d, inv) == m);
    const double frac = std::fabs(q - std::floor(q) - 0.5);
    if (frac > 1e-9) {
      ++compared;
      const auto k = static_cast<std::int64_t>(q + (q >= 0 ? 0.5 : -0.5));
      CHECK(m == static_cast<double>(k));
    }
  }
  CHECK(compared > 9990);
  // At a half exactly (a period of 4, so that every quotient is exact) the
  // halves go to the even integer: 2 stays, 6 becomes -2, -2 stays; either
  // is an image of magnitude L / 2.
  CHECK(Box2::nearest_image(2.0, 4.0, 0.25) == 2.0);
  CHECK(Box2::nearest_image(6.0, 4.0, 0.25) == -2.0);
  CHECK(Box2::nearest_image(-2.0, 4.0, 0.25) == -2.0);
}

TEST_CASE("box: separation images the periodic axes only") {
  const Box2 b = Box2{}.with_period(0, 10.0).with_walls(1, 0.0, 5.0);
  CHECK(b.periodic(0));
  CHECK(b.walled(1));
  CHECK(b.period(0) == 10.0);
  CHECK(b.inverse_period(0) == 1.0 / 10.0);
  CHECK(b.period(1) == 0.0);
  const Box2::Vec d = b.separation({9.0, 1.0}, {1.0, 4.5});
  CHECK(d[0] == 2.0);
  CHECK(d[1] == 3.5);
  const Box2::Vec e = Box2{}.separation({9.0, 1.0}, {1.0, 4.5});
  CHECK(e[0] == -8.0);
  CHECK(e[1] == 3.5);
  const Box3 c = Box3{}.with_period(0, 4.0).with_walls(1, -1.0, 1.0).with_period(2, 2.0);
  const Box3::Vec f = c.separation({0.5, 0.0, 1.9}, {3.5, 0.75, 0.1});
  CHECK(f[0] == -1.0);
  CHECK(f[1] == 0.75);
  CHECK(std::fabs(f[2] - 0.2) <= 4 * eps);
  CHECK_THROWS_AS((void)Box2{}.with_period(0, 0.0), Error);
  CHECK_THROWS_AS((void)Box2{}.with_period(2, 1.0), Error);
  CHECK_THROWS_AS((void)Box2{}.with_walls(1, 1.0, 1.0), Error);
  CHECK_THROWS_AS((void)Box2{}.with_period(0, 1.0).with_shear(1, 0, 0.5), Error);
}

TEST_CASE("box: contains is the domain's wall rule: on the inner side of both walls") {
  const double H = 6.25e-6;
  const Box2 b = Box2{}.with_period(0, 2 * H).with_walls(1, 0.0, H);
  // The rule Domain::contains had: side (y - y_wall) >= 0 for each wall.
  auto rule = [&](double y) { return 1 * (y - 0.0) >= 0 && -1 * (y - H) >= 0; };
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  for (const double y : {0.0, -0.0, H, std::nextafter(H, 2 * H), std::nextafter(0.0, -1.0), 0.5 * H,
                         -1e300, 1e300, nan, inf, -inf, std::nextafter(H, 0.0), 1e-300}) {
    CAPTURE(y);
    CHECK(b.contains({0.3 * H, y}) == rule(y));
  }
  // A periodic or open axis is never left, whatever the coordinate.
  CHECK(b.contains({-1e30, 0.5 * H}));
  CHECK(b.contains({nan, 0.5 * H}));
  CHECK(Box2{}.contains({1e300, -1e300}));
  // The shear cell states its box; its walls and contains follow from it.
  const Scenario sc = load_scenario(test::source_path("scenarios/quickstart.yaml"));
  auto scene = Scene::build(compose(sc), false);
  const Domain& d = scene->domain();
  const Box2 cell = d.box();
  CHECK(cell.periodic(0));
  CHECK(cell.walled(1));
  CHECK(cell.period(0) == d.Lx());
  CHECK(d.periodic_x());
  REQUIRE(d.walls().size() == 2);
  CHECK(cell.lo(1) == d.walls()[0].y);
  CHECK(cell.hi(1) == d.walls()[1].y);
  CHECK(scene->box().period(0) == d.Lx());
  for (const double y : {0.0, cell.hi(1), -1e-12, cell.hi(1) * (1 + 1e-12), nan})
    CHECK(d.contains(0.0, y) == cell.contains({0.0, y}));
}

TEST_CASE("box: wrap takes periodic coordinates into the period and counts the periods") {
  const double L = 12.5e-6;
  const Box2 b = Box2{}.with_period(0, L).with_walls(1, 0.0, 1.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-50 * L, 50 * L);
  for (int t = 0; t < 10000; ++t) {
    const double x = u(rng);
    const double w = b.wrap(0, x);
    CHECK(w >= 0);
    CHECK(w < L);
    Box2::Vec p{x, 2.0};
    const auto m = b.wrap(p);
    CHECK(p[0] == w);
    CHECK(p[1] == 2.0);  // a walled axis is not wrapped
    CHECK(m[1] == 0);
    CHECK(std::fabs(x - static_cast<double>(m[0]) * L - w) <= 64 * eps * L);
  }
  for (const double x : {-1e-30, -0.0, 0.0, L, -L, std::nextafter(L, 0.0), 3 * L}) {
    CAPTURE(x);
    const double w = b.wrap(0, x);
    CHECK(w >= 0);
    CHECK(w < L);
  }
  CHECK(b.wrap(0, -1e-30) == 0.0);
  CHECK(b.wrap(1, 7.5) == 7.5);
}

TEST_CASE("box: Lees-Edwards images on hand-computed cases") {
  // Period 10 along x (flow), 4 along y (gradient), images one period up
  // shifted by +3 in x.
  const Box2 b = Box2{}.with_period(0, 10.0).with_period(1, 4.0).with_shear(1, 0, 3.0);
  CHECK(b.sheared());
  CHECK(b.shear_gradient() == 1);
  CHECK(b.shear_flow() == 0);
  CHECK(b.shear_offset() == 3.0);
  // b - a = (1, 3): the image one period down, (2 - 3, 3.5 - 4) = (-1, -0.5),
  // is the nearest: separation (-2, -1), not (1, 3) or the unsheared (1, -1).
  Box2::Vec d = b.separation({1.0, 0.5}, {2.0, 3.5});
  CHECK(d[0] == -2.0);
  CHECK(d[1] == -1.0);
  // And the other way round.
  d = b.separation({2.0, 3.5}, {1.0, 0.5});
  CHECK(d[0] == 2.0);
  CHECK(d[1] == 1.0);
  // Within the box (no crossing) the offset plays no part.
  d = b.separation({1.0, 1.0}, {2.5, 2.0});
  CHECK(d[0] == 1.5);
  CHECK(d[1] == 1.0);
  // Two periods down: the flow moves by -2 offsets, then the x image.
  // b - a = (0.5, 8.5): m = 2, (0.5 - 6, 0.5) = (-5.5, 0.5), x image -> 4.5.
  d = b.separation({0.0, 0.0}, {0.5, 8.5});
  CHECK(d[0] == 4.5);
  CHECK(d[1] == 0.5);
  // An offset of a whole period along the flow is no offset.
  const Box2 whole = b.with_shear_offset(10.0);
  d = whole.separation({1.0, 0.5}, {2.0, 3.5});
  CHECK(d[0] == 1.0);
  CHECK(d[1] == -1.0);
  // Wrapping across the gradient faces: one period up moves x by -3.
  Box2::Vec p{1.0, 5.0};
  auto m = b.wrap(p);
  CHECK(m[1] == 1);
  CHECK(m[0] == -1);  // 1 - 3 = -2, then +10
  CHECK(p[0] == 8.0);
  CHECK(p[1] == 1.0);
  p = {9.5, -0.5};  // one period down: x + 3 = 12.5 -> 2.5
  m = b.wrap(p);
  CHECK(m[1] == -1);
  CHECK(m[0] == 1);
  CHECK(p[0] == 2.5);
  CHECK(p[1] == 3.5);
  // A wrapped point is an image of the original: the separation to any
  // point is unchanged.
  const Box2::Vec q{4.0, 2.0};
  const Box2::Vec s1 = b.separation(q, {1.0, 5.0}), s2 = b.separation(q, {8.0, 1.0});
  CHECK(std::fabs(s1[0] - s2[0]) <= 16 * eps);
  CHECK(std::fabs(s1[1] - s2[1]) <= 16 * eps);
  // In 3D: gradient y, flow x, z plainly periodic.
  const Box3 c =
      Box3{}.with_period(0, 10.0).with_period(1, 4.0).with_period(2, 6.0).with_shear(1, 0, 3.0);
  const Box3::Vec e = c.separation({1.0, 0.5, 5.5}, {2.0, 3.5, 0.5});
  CHECK(e[0] == -2.0);
  CHECK(e[1] == -1.0);
  CHECK(e[2] == 1.0);
  CHECK_THROWS_AS((void)b.with_walls(1, 0.0, 4.0), Error);
  CHECK_THROWS_AS((void)Box2{}.with_period(0, 1.0).with_shear_offset(1.0), Error);
}

TEST_CASE("box: Lees-Edwards separation is the brute-force nearest image for close pairs") {
  std::mt19937_64 rng(17);
  for (const double offset : {0.0, 1.3, 7.77, -2.5, 31.0}) {
    const Box3 b = Box3{}.with_period(0, 10.0).with_period(1, 4.0).with_period(2, 6.0).with_shear(
        1, 0, offset);
    std::uniform_real_distribution<double> ux(-10, 20), uy(-4, 8), uz(-6, 12);
    int close = 0;
    for (int t = 0; t < 20000; ++t) {
      const Box3::Vec a{ux(rng), uy(rng), uz(rng)}, q{ux(rng), uy(rng), uz(rng)};
      const double want = brute_distance2<3>(b, a, q);
      if (want >= 1.9 * 1.9) continue;  // below half the smallest period
      ++close;
      const Box3::Vec d = b.separation(a, q);
      CHECK(std::fabs(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - want) <= 1e-12);
    }
    CHECK(close > 100);
  }
}

TEST_CASE("cell grid: finds exactly the pairs of a brute-force search in 2D") {
  const double L = 12.5e-6, H = 6.25e-6, r = 0.25e-6;
  const Box2 cell = Box2{}.with_period(0, L).with_walls(1, 0.0, H);
  check_grid<2>(cell, {0.0, 0.0}, {L, H}, 2000, r, 1);
  check_grid<2>(Box2{}, {-1.0, 2.0}, {-1.0 + L, 2.0 + H}, 2000, r, 2);  // open
  check_grid<2>(Box2{}.with_period(0, L).with_period(1, H), {}, {}, 2000, r, 3);
  // Periods of fewer than three cells: one cell along them.
  check_grid<2>(Box2{}.with_period(0, 2.5 * r).with_walls(1, 0.0, H), {0.0, 0.0}, {0.0, H}, 300, r,
                4);
  check_grid<2>(Box2{}.with_period(0, 0.9 * r).with_period(1, 1.5 * r), {}, {}, 60, r, 5);
  // Sparse: widened cells (at most 20 cells for 500 points over 2500 r).
  check_grid<2>(Box2{}.with_period(0, 1e3 * r), {0.0, 0.0}, {0.0, 1e3 * r}, 500, 40 * r, 6, 20);
}

TEST_CASE("cell grid: finds exactly the pairs of a brute-force search in 3D") {
  const double L = 4e-6, H = 2e-6, r = 0.3e-6;
  const Box3 cell = Box3{}.with_period(0, L).with_walls(1, 0.0, H).with_period(2, L);
  check_grid<3>(cell, {0.0, 0.0, 0.0}, {L, H, L}, 1500, r, 7);
  check_grid<3>(Box3{}, {0.0, 0.0, 0.0}, {L, H, L}, 1500, r, 8);
  check_grid<3>(Box3{}.with_period(0, L).with_period(1, H).with_period(2, 0.5 * r), {}, {}, 300, r,
                9);
  check_grid<3>(Box3{}.with_period(2, 200 * r), {0.0, 0.0, 0.0}, {200 * r, 200 * r, 0.0}, 800,
                10 * r, 10, 50);
}

TEST_CASE("cell grid: finds exactly the pairs of a brute-force search across Lees-Edwards images") {
  const double r = 0.5;
  for (const double offset : {0.0, 0.37, 2.5, 9.99, -4.2, 123.4}) {
    CAPTURE(offset);
    const Box2 b = Box2{}.with_period(0, 10.0).with_period(1, 4.0).with_shear(1, 0, offset);
    check_grid<2>(b, {}, {}, 600, r, 21);
    // Gradient and flow axes of one cell, and a flow axis of three.
    check_grid<2>(Box2{}.with_period(0, 10.0).with_period(1, 1.2).with_shear(1, 0, offset), {}, {},
                  200, r, 22);
    check_grid<2>(Box2{}.with_period(0, 1.6).with_period(1, 4.0).with_shear(1, 0, offset), {}, {},
                  200, r, 23);
    const Box3 c =
        Box3{}.with_period(0, 6.0).with_period(1, 3.0).with_period(2, 4.0).with_shear(1, 0, offset);
    check_grid<3>(c, {}, {}, 700, r, 24);
  }
}

TEST_CASE("cell grid: the neighbour list in 3D lists every pair within its range") {
  std::mt19937_64 rng(31);
  const Box3 b = Box3{}.with_period(0, 5.0).with_walls(1, 0.0, 2.0).with_period(2, 4.0);
  const auto p = random_points<3>(b, {0.0, 0.0, 0.0}, {5.0, 2.0, 4.0}, 800, rng);
  NeighborList<3> nl;
  nl.configure(0.4, 0.1, b);
  nl.build(0.0, {p[0].data(), p[1].data(), p[2].data()}, 800);
  std::set<Pair> listed;
  for (std::size_t i = 0; i < nl.rows(); ++i)
    for (const std::uint32_t* q = nl.begin(i); q != nl.end(i); ++q)
      listed.emplace(static_cast<std::uint32_t>(i), *q);
  CHECK(listed == brute_pairs<3>(b, p, 0.5));
  CHECK_FALSE(nl.stale(0.0, {p[0].data(), p[1].data(), p[2].data()}, 800));
}

TEST_CASE("cell grid: the near entries are the listed pairs within r_near - with their pairs") {
  std::mt19937_64 rng(37);
  const Box3 b = Box3{}.with_period(0, 5.0).with_walls(1, 0.0, 2.0).with_period(2, 4.0);
  const auto p = random_points<3>(b, {0.0, 0.0, 0.0}, {5.0, 2.0, 4.0}, 800, rng);
  NeighborList<3> nl;
  nl.configure(0.4, 0.1, b, 0.0, 0.25);
  nl.build(0.0, {p[0].data(), p[1].data(), p[2].data()}, 800);
  const std::vector<std::uint32_t>& near = nl.near();
  const auto& pairs = nl.near_pairs();
  REQUIRE(pairs.size() == near.size());
  CHECK(std::is_sorted(near.begin(), near.end()));
  std::set<Pair> found;
  for (std::size_t e = 0; e < near.size(); ++e) {
    CHECK(pairs[e][0] == nl.rows_of_entries()[near[e]]);
    CHECK(pairs[e][1] == nl.begin(0)[near[e]]);
    found.emplace(pairs[e][0], pairs[e][1]);
  }
  const std::set<Pair> want = brute_pairs<3>(b, p, 0.25);
  CHECK(want.size() > 10);
  CHECK(found == want);
}

TEST_CASE("cell grid: a position that is not finite is refused with the neighbour search's words") {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -inf}) {
    std::vector<double> x{0.0, 1e-6, bad}, y{0.0, 0.0, 1e-6};
    CellGrid<2> grid;
    CellGrid<2>::Guard guard;
    guard.where = "the neighbour search at t = 1.000000e-06 s";
    try {
      grid.bin(Box2{}.with_period(0, 1e-5), {x.data(), y.data()}, 3, 1e-7, 64, guard);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(std::string(e.what()) ==
            "the neighbour search at t = 1.000000e-06 s met particle positions that are not "
            "finite or not finitely far apart: the integration has become unstable (use a "
            "smaller dt or tighter tolerances)");
    }
    State s;
    s.resize(3);
    s.x << 0.0, 1e-6, 2e-6;
    s.y << 0.0, 0.0, 1e-6;
    s.y[1] = bad;
    s.t = 2e-6;
    NeighborList<2> nl;
    nl.configure(1e-7, 1e-8, Box2{});
    try {
      nl.build(s);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(std::string(e.what()).find("the neighbour search at t = 2.000000e-06 s met particle "
                                       "positions that are not finite") == 0);
    }
  }
  // Finite but not finitely far apart.
  std::vector<double> x{-1.5e308, 1.5e308}, y{0.0, 0.0};
  CellGrid<2> grid;
  try {
    grid.bin(Box2{}, {x.data(), y.data()}, 2, 1.0, 64);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("not finitely far apart") != std::string::npos);
  }
}
