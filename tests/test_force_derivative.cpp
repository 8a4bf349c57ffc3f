// F = -dU/dh for every registered non-contact term and wall term, and for the
// joined normal profile on both of its branches, against a numerical derivative
// of the energy. The registry is iterated, so a new plug-in is covered without
// touching this file.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

struct Derivative {
  double value = 0;
  double error = 0;  // the extrapolation's own error estimate
};

// dU/dh by central differences, Richardson-extrapolated over a shrinking step
// (Ridders' scheme): the step starts at `step` and shrinks by 1.4 each round;
// each column of the tableau removes the next even power of the step; stops when
// the estimate's error starts to grow (round-off taking over).
Derivative derivative(const std::function<double(double)>& U, double h, double step) {
  constexpr int n = 12;
  constexpr double shrink = 1.4, shrink2 = shrink * shrink;
  double a[n][n];
  Derivative best;
  best.error = HUGE_VAL;
  double s = step;
  a[0][0] = (U(h + s) - U(h - s)) / (2 * s);
  for (int i = 1; i < n; ++i) {
    s /= shrink;
    a[0][i] = (U(h + s) - U(h - s)) / (2 * s);
    double fac = shrink2;
    for (int j = 1; j <= i; ++j) {
      a[j][i] = (a[j - 1][i] * fac - a[j - 1][i - 1]) / (fac - 1);
      fac *= shrink2;
      const double err =
          std::max(std::fabs(a[j][i] - a[j - 1][i]), std::fabs(a[j][i] - a[j - 1][i - 1]));
      if (err <= best.error) {
        best.error = err;
        best.value = a[j][i];
      }
    }
    if (std::fabs(a[i][i] - a[i - 1][i - 1]) >= 2 * best.error) break;
  }
  return best;
}

// The tolerance on F + dU/dh, relative to |F|. A Richardson-extrapolated
// central difference in double reaches ~1e-11 on smooth functions; 1e-8 keeps
// a wide margin while an analytic force that is not the derivative of the
// energy (a wrong factor, a sign, a missing term) is off by far more.
constexpr double rtol = 1e-8;

// Checks F = -dU/dh at h. `step` is the largest difference step allowed (the
// function must be smooth on [h - step, h + step]); the length over which a
// term varies is not known in general, so the step is cut by four until the
// extrapolation's own error estimate says the derivative is well determined:
// to 1e-9 of itself (where the energy is a small difference of larger raw
// energies, as near a cutoff, their round-off limits it to ~1e-10).
void check_force_is_minus_dU(const std::function<double(double)>& U,
                             const std::function<double(double)>& F, double h, double step) {
  const double f = F(h);
  Derivative d;
  bool converged = false;
  for (int k = 0; k < 20 && !converged; ++k, step /= 4) {
    d = derivative(U, h, step);
    converged = d.error <= 1e-9 * std::fabs(d.value);
  }
  CAPTURE(h);
  CAPTURE(step);
  CAPTURE(f);
  CAPTURE(-d.value);
  CAPTURE(d.error);
  // The derivative itself must be well determined (the energy is smooth here)...
  CHECK(converged);
  // ...and agree with the analytic force.
  CHECK(std::fabs(f + d.value) <= rtol * std::fabs(f) + 4 * d.error);
}

// Load the out-of-tree example too, so that a plug-in from a library is covered.
void load_example() {
  PluginTrust t;
  t.libraries = {COAGULUM_EXAMPLE_PLUGIN};
  Registry::global().set_trust(t);
  Registry::global().load_library(COAGULUM_EXAMPLE_PLUGIN);
}

}  // namespace

TEST_CASE("every registered non-contact term: F = -dU/dh from contact to its cutoff") {
  load_example();
  std::set<std::string> seen;
  for (const PluginInfo* info : Registry::global().all()) {
    if (info->kind != PluginKind::normal) continue;
    CAPTURE(info->name);
    const auto t =
        Registry::global().make<NormalTerm>(info->name, Params::defaults(info->schema), Medium{});
    const double hc = t->h_cut();
    REQUIRE(hc > 0);
    for (double frac : {0.003, 0.01, 0.03, 0.1, 0.3, 0.6, 0.9}) {
      const double h = frac * hc;
      check_force_is_minus_dU([&](double x) { return t->energy(x); },
                              [&](double x) { return t->force(x); }, h, 0.25 * std::min(h, hc - h));
    }
    seen.insert(info->name);
  }
  // The iteration is not vacuous: the built-in terms and the example are there.
  for (const char* name : {"vdw", "edl", "example_exponential"}) {
    CAPTURE(name);
    CHECK(seen.count(name) == 1);
  }
}

TEST_CASE("every registered wall term: F = -dU/dH over its range") {
  load_example();
  std::set<std::string> seen;
  for (const PluginInfo* info : Registry::global().all()) {
    if (info->kind != PluginKind::wall) continue;
    CAPTURE(info->name);
    const auto t =
        Registry::global().make<WallTerm>(info->name, Params::defaults(info->schema), Medium{});
    const double range = t->range();
    REQUIRE(range > 0);
    for (double frac : {1e-4, 0.003, 0.01, 0.03, 0.1, 0.3, 0.6, 0.9}) {
      const double H = frac * range;
      check_force_is_minus_dU([&](double x) { return t->energy(x); },
                              [&](double x) { return t->force(x); }, H, 0.5 * H);
    }
    seen.insert(info->name);
  }
  CHECK(seen.count("hydration_wall") == 1);
}

TEST_CASE("the joined normal profile of two_particles: F = -dU/dh on both branches") {
  const auto scene = Scene::build(
      compose(load_scenario(test::source_path("scenarios/two_particles.yaml"))), false);
  const NormalProfile& p = scene->profile();
  const double hx = p.h_x();
  REQUIRE(hx > 0);
  // Kinks: h_x (the join), the two cutoffs (30 nm, 200 nm); the vdw pole at 0
  // bounds the step on the non-contact branch.
  const std::vector<double> kinks = {hx, 30e-9, 200e-9};
  auto step_at = [&](double h) {
    double d = HUGE_VAL;
    for (double k : kinks) d = std::min(d, std::fabs(h - k));
    if (h > hx) d = std::min(d, h);
    return 0.25 * std::min(d, 1e-9);
  };
  auto U = [&](double x) { return p.energy(x); };
  auto F = [&](double x) { return p.force(x); };
  int contact = 0, noncontact = 0;
  for (double h : {-3.5e-9, -3.3e-9, -3e-9, -2e-9, -1e-9, -0.3e-9, 0.0, 0.2e-9, hx - 0.02e-9}) {
    CHECK(h < hx);
    check_force_is_minus_dU(U, F, h, step_at(h));
    ++contact;
  }
  for (double h : {hx + 0.02e-9, 0.3e-9, 0.5e-9, 0.6e-9, 0.75e-9, 1e-9, 1.2e-9, 2e-9, 5e-9, 10e-9,
                   20e-9, 29e-9, 31e-9, 50e-9, 100e-9, 150e-9, 190e-9}) {
    CHECK(h > hx);
    check_force_is_minus_dU(U, F, h, step_at(h));
    ++noncontact;
  }
  CHECK(contact == 9);
  CHECK(noncontact == 17);
}

TEST_CASE("the unshifted JKR profile (contact model alone): F = -dU/dh below h_x") {
  const auto scene = test::scene_from(R"(scenario: jkr_alone
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: free, h0: 250e-9, Pe: 10 }
interactions:
  jkr_shifted: {}
)");
  const NormalProfile& p = scene->profile();
  const double hx = p.h_x();
  auto U = [&](double x) { return p.energy(x); };
  auto F = [&](double x) { return p.force(x); };
  for (double h : {-4e-9, -3e-9, -1e-9, 0.0, 0.5e-9, hx - 0.05e-9})
    check_force_is_minus_dU(U, F, h, 0.25 * std::min(hx - h, 1e-9));
}
