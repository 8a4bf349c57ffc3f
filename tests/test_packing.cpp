// Random dense placement of equal spheres (framework/engine/packing.hpp):
// every pair's gap and every wall distance checked by an O(N^2) loop over
// Box3::separation (no cell grid, no pair list: nothing the placement uses),
// at phi = 0.5 with 10^4 spheres in a shear cell (walls in y) and in a
// periodic box, small boxes at phi = 0.3 (a Lees-Edwards box included),
// dilute boxes (placed by random sequential addition) and their pair density
// near contact, reproducibility from the seed, the spread of the centres over
// slabs, and the refusals.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "framework/api/box.hpp"
#include "framework/api/error.hpp"
#include "framework/engine/packing.hpp"

using namespace coagulum;

namespace {

using Vec3 = std::array<double, 3>;

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 5e-8, gap = 1e-9, d = 2 * R + gap;

// The volume of the box: periods times the spaces between the walls.
double volume(const Box3& box) {
  double v = 1;
  for (int k = 0; k < 3; ++k) v *= box.periodic(k) ? box.period(k) : box.hi(k) - box.lo(k);
  return v;
}

// The count of spheres of radius R filling `box` to phi.
std::size_t count_for(const Box3& box, double phi) {
  return static_cast<std::size_t>(std::llround(phi * volume(box) / (4.0 / 3.0 * kPi * R * R * R)));
}

// A cube of side L for n spheres at phi (the walled axis y spanning [lo, lo + L]).
double side_for(std::size_t n, double phi) {
  return std::cbrt(static_cast<double>(n) * 4.0 / 3.0 * kPi * R * R * R / phi);
}

// Every constraint of the placement, by brute force: the count, finite
// centres, periodic coordinates in [0, L), centres R + gap inside the walls,
// and every pair's surface gap (at the nearest image) at least gap. Returns
// the smallest pair gap found.
double check_placement(const Box3& box, const std::vector<Vec3>& p, std::size_t n, double radius,
                       double min_gap) {
  REQUIRE(p.size() == n);
  std::size_t bad_coordinate = 0, bad_wall = 0;
  for (const Vec3& x : p)
    for (int k = 0; k < 3; ++k) {
      const double c = x[static_cast<std::size_t>(k)];
      if (!std::isfinite(c)) ++bad_coordinate;
      if (box.periodic(k) && !(c >= 0 && c < box.period(k))) ++bad_coordinate;
      if (box.walled(k) &&
          !(c - box.lo(k) >= radius + min_gap && box.hi(k) - c >= radius + min_gap))
        ++bad_wall;
    }
  CHECK(bad_coordinate == 0);
  CHECK(bad_wall == 0);
  double closest = std::numeric_limits<double>::infinity();
  std::size_t too_close = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 s = box.separation(p[i], p[j]);
      const double h = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) - 2 * radius;
      closest = std::min(closest, h);
      if (!(h >= min_gap)) ++too_close;
    }
  CHECK(too_close == 0);
  return closest;
}

// Centres counted in `slabs` equal slabs of [a, b) along an axis; the largest
// deviation of a slab from the mean count, in units of the Poisson standard
// deviation sqrt(mean). A dense packing's number fluctuations are well below
// Poisson's (S(0) = (1 - phi)^4 / (1 + 2 phi)^2 = 0.016 at phi = 0.5,
// Carnahan-Starling), so 5 is a loose bound for a uniform spread.
double slab_deviation(const std::vector<Vec3>& p, int axis, double a, double b, int slabs) {
  std::vector<double> count(static_cast<std::size_t>(slabs), 0.0);
  for (const Vec3& x : p) {
    const double c = x[static_cast<std::size_t>(axis)];
    if (c < a || c >= b) continue;
    const auto s = static_cast<std::size_t>(std::floor((c - a) / (b - a) * slabs));
    count[std::min(s, count.size() - 1)] += 1;
  }
  double mean = 0;
  for (double c : count) mean += c / slabs;
  double worst = 0;
  for (double c : count) worst = std::max(worst, std::fabs(c - mean) / std::sqrt(mean));
  return worst;
}

}  // namespace

TEST_CASE("pack_spheres: 10^4 spheres at phi = 0.5 in a shear cell - walls in y") {
  const std::size_t n = 10000;
  const double L = side_for(n, 0.5);
  const Box3 box = Box3().with_period(0, L).with_walls(1, 0, L).with_period(2, L);
  REQUIRE(count_for(box, 0.5) == n);
  const std::vector<Vec3> p = pack_spheres(box, n, R, gap, 7);
  const double closest = check_placement(box, p, n, R, gap);
  MESSAGE("closest surface gap / min_gap = " << closest / gap);
  // Away from the walls (3 diameters) the centres fill the slabs evenly; along
  // the periodic axes everywhere.
  CHECK(slab_deviation(p, 1, 3 * d, L - 3 * d, 8) < 5);
  CHECK(slab_deviation(p, 0, 0, L, 10) < 5);
  CHECK(slab_deviation(p, 2, 0, L, 10) < 5);
}

TEST_CASE("pack_spheres: 10^4 spheres at phi = 0.5 in a periodic box") {
  const std::size_t n = 10000;
  const double L = side_for(n, 0.5);
  const Box3 box = Box3().with_period(0, L).with_period(1, L).with_period(2, L);
  const std::vector<Vec3> p = pack_spheres(box, n, R, gap, 11);
  check_placement(box, p, n, R, gap);
  for (int k = 0; k < 3; ++k) CHECK(slab_deviation(p, k, 0, L, 10) < 5);
}

TEST_CASE("pack_spheres: the same seed gives the same centres - another seed others") {
  const std::size_t n = 3000;
  const double L = side_for(n, 0.5);
  const Box3 box = Box3().with_period(0, L).with_walls(1, 0, L).with_period(2, L);
  const std::vector<Vec3> a = pack_spheres(box, n, R, gap, 42);
  const std::vector<Vec3> b = pack_spheres(box, n, R, gap, 42);
  const std::vector<Vec3> c = pack_spheres(box, n, R, gap, 43);
  REQUIRE(a.size() == n);
  REQUIRE(c.size() == n);
  CHECK(a == b);
  std::size_t same = 0;
  for (std::size_t i = 0; i < n; ++i) same += a[i] == c[i] ? 1 : 0;
  CHECK(same == 0);
  check_placement(box, c, n, R, gap);
}

TEST_CASE("pack_spheres: small boxes at phi = 0.3") {
  SUBCASE("periodic cubes") {
    for (std::size_t n : {1, 2, 5, 40, 300}) {
      CAPTURE(n);
      const double L = side_for(n, 0.3);
      const Box3 box = Box3().with_period(0, L).with_period(1, L).with_period(2, L);
      check_placement(box, pack_spheres(box, n, R, gap, n), n, R, gap);
    }
  }
  SUBCASE("shear cells with walls off the origin") {
    for (std::size_t n : {3, 20, 200}) {
      CAPTURE(n);
      const double L = side_for(n, 0.3);
      const Box3 box =
          Box3().with_period(0, 1.25 * L).with_walls(1, -0.3 * L, 0.7 * L).with_period(2, L / 1.25);
      check_placement(box, pack_spheres(box, n, R, gap, 3 + n), n, R, gap);
    }
  }
  SUBCASE("a slit two diameters wide") {
    const double H = 2 * d, L = 12 * d;
    const Box3 box = Box3().with_period(0, L).with_walls(1, 0, H).with_period(2, L);
    const std::size_t n = count_for(box, 0.3);
    check_placement(box, pack_spheres(box, n, R, gap, 5), n, R, gap);
  }
  SUBCASE("a Lees-Edwards box, its images offset along x") {
    const std::size_t n = 400;
    const double L = side_for(n, 0.3);
    const Box3 box =
        Box3().with_period(0, L).with_period(1, L).with_period(2, L).with_shear(1, 0, 0.37 * L);
    check_placement(box, pack_spheres(box, n, R, gap, 9), n, R, gap);
  }
  SUBCASE("no gap asked") {
    const std::size_t n = 500;
    const double L = side_for(n, 0.3);
    const Box3 box = Box3().with_period(0, L).with_walls(1, 0, L).with_period(2, L);
    check_placement(box, pack_spheres(box, n, R, 0.0, 2), n, R, 0.0);
  }
  SUBCASE("no spheres") {
    const Box3 box = Box3().with_period(0, d).with_period(1, d).with_period(2, d);
    CHECK(pack_spheres(box, 0, R, gap, 1).empty());
  }
}

TEST_CASE("pack_spheres: dilute boxes at phi = 0.05") {
  for (std::size_t n : {1, 7, 600}) {
    CAPTURE(n);
    const double L = side_for(n, 0.05);
    check_placement(Box3().with_period(0, L).with_period(1, L).with_period(2, L),
                    pack_spheres(Box3().with_period(0, L).with_period(1, L).with_period(2, L), n, R,
                                 30e-9, 100 + n),
                    n, R, 30e-9);
    const Box3 walls = Box3().with_period(0, L).with_walls(1, -0.2 * L, 0.8 * L).with_period(2, L);
    check_placement(walls, pack_spheres(walls, n, R, 30e-9, 200 + n), n, R, 30e-9);
    const Box3 sheared =
        Box3().with_period(0, L).with_period(1, L).with_period(2, L).with_shear(1, 0, 0.37 * L);
    check_placement(sheared, pack_spheres(sheared, n, R, 30e-9, 300 + n), n, R, 30e-9);
  }
}

// The start a dilute-limit measurement assumes (MODEL.md §8): pairs spread
// uniformly beyond the excluded diameter d0 = 2 R + min_gap. The pairs with
// centres in [d0, 1.1 d0) are counted against the uniform expectation E =
// N (N - 1) / 2 V times the shell's volume (E = 233 here, Poisson sigma 6.6 %).
// The hard-sphere pair density at contact exceeds the uniform one by O(phi):
// Carnahan-Starling's g(d0) = (1 - eta / 2) / (1 - eta)^3 = 1.12 at the
// excluded fraction eta = 0.044, an upper bound for the shell's mean. So the
// count must lie within 4 sigma of [1, 1.12] E. Pushing drawn overlaps apart
// instead puts them on the shell (2.0 E at these numbers).
TEST_CASE("pack_spheres: a dilute placement's pairs are uniform beyond the excluded diameter") {
  const std::size_t n = 4000;
  const double min_gap = 30e-9, d0 = 2 * R + min_gap, phi = 0.02;
  const double L = side_for(n, phi);
  const Box3 box = Box3().with_period(0, L).with_period(1, L).with_period(2, L);
  const std::vector<Vec3> p = pack_spheres(box, n, R, min_gap, 5);
  REQUIRE(p.size() == n);
  const double r1 = d0, r2 = 1.1 * d0;
  double shell = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3 s = box.separation(p[i], p[j]);
      const double r = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      if (r >= r1 && r < r2) shell += 1;
    }
  const double nn = static_cast<double>(n);
  const double E =
      nn * (nn - 1) / 2 / (L * L * L) * 4.0 / 3.0 * kPi * (r2 * r2 * r2 - r1 * r1 * r1);
  const double eta = phi * std::pow(d0 / (2 * R), 3);
  const double g_cs = (1 - eta / 2) / std::pow(1 - eta, 3);
  MESSAGE("pairs in the shell " << shell << ", uniform " << E << ", ratio " << shell / E
                                << ", Carnahan-Starling contact " << g_cs);
  CHECK(shell > E - 4 * std::sqrt(E));
  CHECK(shell < g_cs * E + 4 * std::sqrt(g_cs * E));
}

TEST_CASE("pack_spheres: what it refuses") {
  const std::size_t n = 10000;
  SUBCASE("phi = 0.7, at once") {
    const double L = side_for(n, 0.7);
    const Box3 box = Box3().with_period(0, L).with_walls(1, 0, L).with_period(2, L);
    CHECK_THROWS_WITH_AS(pack_spheres(box, n, R, gap, 1),
                         doctest::Contains("placing 10000 spheres at phi = 0.7 "), Error);
    CHECK_THROWS_WITH_AS(pack_spheres(box, n, R, gap, 1),
                         doctest::Contains("above phi = 0.6, the densest random placement"), Error);
  }
  SUBCASE("a slit too thin for the spheres asked: they jam") {
    // Centres confined to a layer 0.2 d thick: one flat close-packed layer
    // holds phi = (2 / sqrt 3) (pi / 6) d / H = 0.50 (with R ~ d / 2), a
    // buckled one little more; a random placement jams far below it.
    const double H = 1.2 * d, L = 40 * d;
    const Box3 box = Box3().with_period(0, L).with_walls(1, 0, H).with_period(2, L);
    const std::size_t m = count_for(box, 0.5);
    CHECK_THROWS_WITH_AS(pack_spheres(box, m, R, gap, 1), doctest::Contains("the spheres jammed"),
                         Error);
    CHECK_THROWS_WITH_AS(pack_spheres(box, m, R, gap, 1),
                         doctest::Contains("the densest placement reached being phi = "), Error);
  }
  SUBCASE("boxes that cannot take a sphere") {
    const Box3 open = Box3().with_period(0, 1e-6).with_period(2, 1e-6);
    CHECK_THROWS_WITH_AS(pack_spheres(open, 10, R, gap, 1), doctest::Contains("axis 1 is open"),
                         Error);
    const Box3 short_period =
        Box3().with_period(0, 0.99 * d).with_period(1, 1e-6).with_period(2, 1e-6);
    CHECK_THROWS_WITH_AS(pack_spheres(short_period, 1, R, gap, 1), doctest::Contains("the period"),
                         Error);
    const Box3 narrow =
        Box3().with_period(0, 1e-6).with_walls(1, 0, 2 * R + gap).with_period(2, 1e-6);
    CHECK_THROWS_WITH_AS(pack_spheres(narrow, 1, R, gap, 1),
                         doctest::Contains("the walls of axis 1"), Error);
    const Box3 half = Box3()
                          .with_period(0, 1e-6)
                          .with_walls(1, 0, std::numeric_limits<double>::infinity())
                          .with_period(2, 1e-6);
    CHECK_THROWS_WITH_AS(pack_spheres(half, 1, R, gap, 1), doctest::Contains("finite lo and hi"),
                         Error);
    const Box3 cube = Box3().with_period(0, 1e-6).with_period(1, 1e-6).with_period(2, 1e-6);
    CHECK_THROWS_AS(pack_spheres(cube, 1, 0.0, gap, 1), Error);
    CHECK_THROWS_AS(pack_spheres(cube, 1, R, -gap, 1), Error);
  }
}
