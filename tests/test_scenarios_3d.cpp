// The 3D scenarios shipped in scenarios/: they load, compose, and place their
// spheres (paper_3d: 10013 at phi = 0.40) with every surface gap at least
// min_gap (and R + min_gap from the walls where there are walls), checked
// here pair by pair on a brute-force sweep in x; paper_3d_seeded's seed
// aggregates bonded at the primary minimum.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "framework/app/initial.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

// bonds: the pairs of seed aggregates, closer than min_gap at the contact
// model's primary minimum (zero for a random start).
void check_scenario(const std::string& rel, std::size_t n_expected, std::size_t bonds = 0) {
  CAPTURE(rel);
  const Scenario sc = load_scenario(test::source_path(rel));
  auto scene = build_scene(sc, compose(sc));
  const State& s = scene->state;
  REQUIRE(s.three_d());
  CHECK(s.size() == n_expected);
  const double R = sc.medium.R_p, gap = sc.domain["min_gap"];
  const Box3 box = scene->box3();
  double least = INFINITY;
  std::set<std::pair<std::size_t, std::size_t>> bonded;  // a pair met twice through its image once
  const double h_bond = bonds ? scene->profile().contact()->constants().h_primary_min : 0;
  if (box.walled(1))
    for (std::size_t i = 0; i < s.size(); ++i) {
      CHECK(s.y[i] >= R + gap * (1 - 1e-9));
      CHECK(s.y[i] <= box.hi(1) - R - gap * (1 - 1e-9));
    }
  // Sorted by wrapped x (with images of the first 2R + gap past the period),
  // each centre meets only those within 2R + gap further on.
  const double reach = 2 * R + gap, L = box.period(0);
  std::vector<std::pair<double, std::size_t>> by_x;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = box.wrap(0, s.x[i]);
    by_x.emplace_back(x, i);
    if (x < reach) by_x.emplace_back(x + L, i);
  }
  std::sort(by_x.begin(), by_x.end());
  for (std::size_t a = 0; a < by_x.size(); ++a)
    for (std::size_t b = a + 1; b < by_x.size() && by_x[b].first - by_x[a].first < reach; ++b)
      if (by_x[a].second != by_x[b].second) {
        const double r = std::sqrt(scene->distance2(s, by_x[a].second, by_x[b].second));
        if (bonds && std::abs(r - 2 * R - h_bond) < 1e-15) {
          bonded.emplace(std::minmax(by_x[a].second, by_x[b].second));
          continue;
        }
        least = std::min(least, r);
      }
  MESSAGE(rel << ": " << s.size() << " spheres, least surface gap " << (least - 2 * R) << " m");
  // In memory order: bands in y as high as the interaction range, rows in z
  // as deep within a band, x increasing within a row.
  const double band = 2 * R + std::max(scene->profile().range(), scene->profile().h_x());
  const double y_lo = s.y.minCoeff(), z_lo = s.z.minCoeff();
  auto key = [&](std::size_t k) {
    return std::array<double, 3>{std::floor((s.y[k] - y_lo) / band),
                                 std::floor((s.z[k] - z_lo) / band), s.x[k]};
  };
  int out_of_order = 0;
  for (std::size_t k = 1; k < s.size(); ++k) out_of_order += key(k) < key(k - 1);
  CHECK(out_of_order == 0);
  CHECK(least - 2 * R >= gap * (1 - 1e-9));
  CHECK(bonded.size() == bonds);
  CHECK(scene->contacts().size() == bonds);
}

}  // namespace

TEST_CASE("scenarios: quickstart_3d and paper_3d place their spheres at the least gap") {
  check_scenario("scenarios/quickstart_3d.yaml", 440);
  check_scenario("scenarios/paper_3d.yaml", 10013);
}

TEST_CASE("scenarios: paper_3d_seeded places its seeds and packs the rest around them") {
  // 50 doublets (1 bond each) and 50 compact triplets (3 bonds each).
  check_scenario("scenarios/paper_3d_seeded.yaml", 10013, 50 * 1 + 50 * 3);
}

TEST_CASE("scenarios: the dilute 3D scenes - bulk and between walls - place their spheres") {
  check_scenario("scenarios/dilute_vdw_3d.yaml", 1935);
  check_scenario("scenarios/dilute_vdw_3d_walls.yaml", 2301);
}
