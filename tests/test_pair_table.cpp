// numerics.pair_table: the tabulated non-contact force the pair loop reads
// (F/r against the squared centre distance), against the analytic
// force-shifted sum it replaces.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "tests/support.hpp"

using namespace coagulum;

namespace {

std::unique_ptr<Scene> scene_with(int per_block, const std::string& extra = "") {
  return test::scene_from(
      fmt::format("scenario: t\ndomain: {{kind: free}}\ninteractions:\n  vdw: {{}}\n  edl: {{{}}}\n"
                  "  jkr_shifted: {{}}\nnumerics: {{pair_table: {}}}\n",
                  extra, per_block));
}

}  // namespace

TEST_CASE("pair table: within 1e-11 F_C of the analytic force at the default resolution") {
  auto s = test::scene_from(
      "scenario: t\ndomain: {kind: free}\ninteractions:\n  vdw: {}\n  edl: {}\n  jkr_shifted: "
      "{}\n");
  const NormalProfile& p = s->profile();
  REQUIRE(p.tabulated());
  const double F_C = p.contact()->constants().F_C;
  // Random separations from h_x to the cutoff, uniform in log(h - h_x).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(std::log(1e-14), std::log(p.range() - p.h_x()));
  double worst = 0;
  for (int k = 0; k < 100000; ++k) {
    const double h = p.h_x() + std::exp(u(rng));
    worst = std::max(worst, std::fabs(p.pair_force(h) - p.noncontact_force(h)));
  }
  CAPTURE(worst / F_C);
  CHECK(worst < 1e-11 * F_C);
  CHECK(p.table_error().max_abs < 1e-11 * F_C);
  // Exactly zero beyond the cutoff, exact at both ends.
  CHECK(std::fabs(p.pair_force(p.range())) <= 1e-13 * F_C);
  CHECK(p.pair_force(p.range() * 1.5) == 0.0);
  CHECK(p.pair_force(p.h_x()) == doctest::Approx(p.noncontact_force(p.h_x())).epsilon(1e-14));
}

TEST_CASE("pair table: the error falls as the fourth power of the node spacing") {
  double prev = 0;
  for (int n : {16, 32, 64, 128}) {
    const double e = scene_with(n)->profile().table_error().max_abs;
    CAPTURE(n);
    CAPTURE(e);
    if (prev > 0) CHECK(prev / e == doctest::Approx(16).epsilon(0.25));
    prev = e;
  }
}

TEST_CASE("pair table: off at 0 - and never without a contact model") {
  CHECK_FALSE(scene_with(0)->profile().tabulated());
  auto s =
      test::scene_from("scenario: t\ndomain: {kind: free}\ninteractions:\n  vdw: {}\n  edl: {}\n");
  CHECK_FALSE(s->profile().tabulated());
  // Off, pair_force is the analytic force itself (through F/r times r).
  auto off = scene_with(0);
  const NormalProfile& p = off->profile();
  for (double h : {0.3e-9, 1e-9, 5e-9, 29e-9})
    CHECK(p.pair_force(h) == doctest::Approx(p.noncontact_force(h)).epsilon(4e-16));
}

TEST_CASE("pair table: a kink inside the table (edl cut at 10 nm) stays within 1e-11 F_C") {
  auto s = scene_with(256, "h_cut: 10e-9");
  const NormalProfile& p = s->profile();
  CHECK(p.table_error().max_abs < 1e-11 * p.contact()->constants().F_C);
  CHECK(p.pair_force(10e-9 + 1e-12) == doctest::Approx(p.noncontact_force(10e-9 + 1e-12)));
}

TEST_CASE("pair table: the scene's pair force is the table's") {
  // Two particles at a gap of 0.9 nm: the force on each is the tabulated one.
  auto s = test::scene_from(
      "scenario: t\ndomain: {kind: free, h0: 0.9e-9, Pe: 0}\ninteractions:\n  vdw: {}\n"
      "  edl: {}\n  jkr_shifted: {}\n",
      true);
  Forces f;
  s->compute(s->state, s->history.data(), f, nullptr);
  CHECK(f.fx[0] == doctest::Approx(-s->profile().pair_force(0.9e-9)).epsilon(1e-12));
  CHECK(f.fx[1] == -f.fx[0]);
}

TEST_CASE(
    "pair table: a power of two per octave reads its interval off the bits - the same numbers") {
  // With 2^k intervals per octave the lookup takes the interval and the
  // fraction in it from the mantissa of q directly; the general way
  // multiplies by the count and converts. Both must give the same value,
  // bit for bit.
  auto s = scene_with(256);
  const NormalProfile& p = s->profile();
  const NormalProfile::PairTable fast = p.pair_table();
  REQUIRE(fast.shift == 8);
  NormalProfile::PairTable general = fast;
  general.shift = -1;
  const double R2 = fast.R2;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(std::log(1e-14), std::log(p.range() - p.h_x()));
  int nonzero = 0;
  for (int k = 0; k < 100000; ++k) {
    const double r = R2 + p.h_x() + std::exp(u(rng));
    const double a = fast(r * r), b = general(r * r);
    CHECK(std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b));
    nonzero += a != 0;
  }
  CHECK(nonzero > 99000);
  // A count that is not a power of two takes the general way, as accurate.
  auto t = scene_with(300);
  CHECK(t->profile().pair_table().shift == -1);
  CHECK(t->profile().table_error().max_abs < 1e-11 * t->profile().contact()->constants().F_C);
}
