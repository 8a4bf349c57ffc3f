#pragma once
// The collision test body shared by every integrator test
// (tests/test_integrator_*.cpp): the same checks, run under each integrator and
// setting, each with its own accuracy targets.
//
//   energy   conservative bounces (no normal_dissipation): psi0 = -60 mV and
//            Pe = 5 reflect the pair at the barrier; at twice the energy
//            prediction of Pe_c (psi0 = -30 mV unless set otherwise) the pair
//            crosses it, bounces in the JKR well and leaves again. Measured:
//            the largest |E(t) - E0| / E0 over the samples, until the pair is
//            back beyond h0;
//   times    advance_to lands exactly on irregular sample times (also one a
//            hair after the previous), and many short calls agree with one long
//            call;
//   pec      a short bisection (to 2e-3) lands near the energy prediction.
//
// The scenario is the two-particle test shortened for speed: vdw is cut at
// 30 nm instead of 200 nm and the pair starts 32 nm apart. The theory is
// computed on the same (force-shifted) profile, so the comparison is exact.
// `at_extremes` runs the body where the parameters are pushed hard: a run must
// either meet its targets or throw a coagulum::Error, never return a wrong
// answer silently.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/app/pec.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum::test {

struct Targets {
  double energy = 1e-6;    // max |dE|/E of the conservative bounce
  double pec = 3e-3;       // |Pe_c - theory| / theory after a bisection to 2e-3
  double times = 1e-6;     // disagreement of the gap, many calls vs one, in nm
  double momentum = 1e-6;  // |dL|/L0 of the oblique capture
};

// The shortened two-particle scenario with the given integrator (a YAML
// mapping) and overrides (`--set` syntax).
inline Scenario collision_scenario(const std::string& integrator,
                                   const std::vector<std::string>& sets = {},
                                   bool dissipation = true, bool tangential = false) {
  std::string text = R"(scenario: collision_test
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: free, h0: 32e-9, Pe: 10 }
interactions:
  vdw:    { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:    { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted: {}
)";
  if (dissipation) text += "  normal_dissipation: { alpha_f: 0.34 }\n";
  if (tangential) text += "  sliding: { mu_f: 0.3 }\n  rolling: { theta_crit: 0.01 }\n";
  text += "integrator: " + integrator + "\nrun: { t_end: 1e-6, sample_dt: 1e-8 }\n";
  return parse_scenario(text, "<collision_test>", sets);
}

inline double gap(const Scene& s) {
  double dx, dy;
  s.separation(s.state, 0, 1, dx, dy);
  return std::hypot(dx, dy) - 2 * s.medium().R_p;
}

inline double energy(const Scene& s) {
  return s.kinetic_energy(s.state) + s.potential_energy(s.state);
}

struct BounceResult {
  double max_rel_dE = 0, final_rel_dE = 0, min_gap = 0;
  bool rebounded = false, contact = false;
};

// Twice the energy prediction of Pe_c, or 5 where the profile has no barrier.
inline double crossing_Pe(const Scenario& sc) {
  try {
    return 2 * pec_theory(sc);
  } catch (const Error&) {
    return 5;
  }
}

// A conservative bounce: E0 at t = 0, then E at every sample until the pair is
// beyond h0 again and separating. through_contact: psi0 = -30 mV (unless `sets`
// says otherwise) and Pe = crossing_Pe; else psi0 = -60 mV and Pe = 5.
inline BounceResult conservative_bounce(const std::string& integrator,
                                        const std::vector<std::string>& sets,
                                        bool through_contact = false) {
  std::vector<std::string> all = {
      through_contact ? "interactions.edl.psi0=-0.03" : "interactions.edl.psi0=-0.06",
      "run.sample_dt=1e-9"};
  all.insert(all.end(), sets.begin(), sets.end());
  Scenario sc = collision_scenario(integrator, all, false);
  sc.domain.set("Pe", through_contact ? crossing_Pe(sc) : 5.0);
  auto scene = Scene::build(compose(sc));
  auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  const double E0 = energy(*scene), h0 = sc.domain["h0"], dt = sc.run["sample_dt"];
  BounceResult r;
  r.min_gap = gap(*scene);
  for (int k = 1; k <= 20000; ++k) {
    in->advance_to(*scene, k * dt);
    const double dE = std::fabs(energy(*scene) - E0) / E0;
    r.max_rel_dE = std::max(r.max_rel_dE, dE);
    r.final_rel_dE = dE;
    const double h = gap(*scene);
    r.min_gap = std::min(r.min_gap, h);
    r.contact = r.contact || !scene->contacts().empty();
    if (h > h0 && scene->state.vx[1] > scene->state.vx[0]) {
      r.rebounded = true;
      break;
    }
  }
  return r;
}

// advance_to on irregular times; returns the disagreement of the gap (in nm)
// between these many calls and one call to the last time, by which the pair is
// in contact.
inline double sample_times(const std::string& integrator, const std::vector<std::string>& sets) {
  Scenario sc = collision_scenario(integrator, sets);
  sc.domain.set("Pe", crossing_Pe(sc));  // in contact by the last time
  auto many = Scene::build(compose(sc)), one = Scene::build(compose(sc));
  auto in_many = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  auto in_one = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  std::vector<double> times;
  double t = 0;
  for (int k = 1; k <= 40; ++k) {
    t += 1.7e-9 + 3.1e-12 * (k % 7) + 1e-15 * k;  // never a multiple of any step
    times.push_back(t);
    if (k == 20) times.push_back(t += 1e-18);  // a hair after the previous one
  }
  std::uint64_t steps = 0;
  for (double tk : times) {
    in_many->advance_to(*many, tk);
    REQUIRE(many->state.t == tk);  // exactly, not approximately
    CHECK(in_many->steps() > steps);
    steps = in_many->steps();
  }
  in_many->advance_to(*many, times.back());  // asking again is a no-op
  CHECK(in_many->steps() == steps);
  in_one->advance_to(*one, times.back());
  REQUIRE(one->state.t == times.back());
  CHECK(gap(*one) < 0);
  return std::fabs(gap(*many) - gap(*one)) / 1e-9;
}

struct ObliqueResult {
  double dP = 0, dL = 0;  // |P| / (m v), |L - L0| / L0
  std::size_t contacts = 0, history = 0;
};

// An oblique capture with sliding and rolling (spring histories in the state,
// the state's size changing on contact): the pair, offset by 0.6 R_p across
// the line of approach at Pe = 50, must end bonded with its linear and angular
// momentum conserved.
inline ObliqueResult oblique_capture(const std::string& integrator,
                                     const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"domain.Pe=50"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Scenario sc = collision_scenario(integrator, all, true, true);
  auto scene = Scene::build(compose(sc));
  auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  State& s = scene->state;
  s.y[1] = 0.6 * sc.medium.R_p;
  const double m = sc.medium.mass(), I = sc.medium.inertia(), v = s.vx[0];
  auto L = [&] {
    double l = 0;
    for (std::size_t i = 0; i < 2; ++i)
      l += m * (s.x[i] * s.vy[i] - s.y[i] * s.vx[i]) + I * s.omega[i];
    return l;
  };
  const double L0 = L();
  for (int k = 1; k <= 200; ++k) in->advance_to(*scene, k * 2e-9);
  ObliqueResult r;
  r.dP = std::hypot(s.vx.sum(), s.vy.sum()) / std::fabs(v);
  r.dL = std::fabs(L() - L0) / std::fabs(L0);
  r.contacts = scene->contacts().size();
  r.history = scene->history.size();
  return r;
}

// An adaptive integrator keeps its own copy of the state between calls; when
// the scene is changed between calls (a particle moved by 1 nm) it must start
// from the scene, not from its copy. Returns the relative difference of the gap
// from a fresh integrator's run from the changed state (and checks that the
// change mattered).
inline double restart_on_change(const std::string& integrator) {
  const Scenario sc = collision_scenario(integrator);
  auto make = [&] {
    return Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  };
  auto a = Scene::build(compose(sc)), c = Scene::build(compose(sc)), u = Scene::build(compose(sc));
  auto in = make(), fresh = make(), unchanged = make();
  in->advance_to(*a, 1e-8);
  unchanged->advance_to(*u, 1e-8);
  a->state.x[0] -= 1e-9;
  c->state = a->state;
  in->advance_to(*a, 4.5e-8);
  fresh->advance_to(*c, 4.5e-8);
  unchanged->advance_to(*u, 4.5e-8);
  CHECK(std::fabs(gap(*u) - gap(*c)) > 1e-11);
  return std::fabs(gap(*a) - gap(*c)) / std::fabs(gap(*c));
}

inline PecResult short_pec(const std::string& integrator, const std::vector<std::string>& sets) {
  PecOptions opt;
  opt.rel_tol = 2e-3;
  opt.bracket = 0.01;
  return find_pec(collision_scenario(integrator, sets), opt);
}

// Every check of the body against the targets.
inline void collision_body(const std::string& integrator, const Targets& tg,
                           const std::vector<std::string>& sets = {}) {
  SUBCASE("a conservative bounce at the barrier conserves energy") {
    const BounceResult r = conservative_bounce(integrator, sets);
    MESSAGE(fmt::format("{}: max |dE|/E = {:.3e}, final {:.3e}, closest gap {:.4g} m", integrator,
                        r.max_rel_dE, r.final_rel_dE, r.min_gap));
    CHECK(r.rebounded);
    CHECK_FALSE(r.contact);
    CHECK(r.max_rel_dE < tg.energy);
  }
  SUBCASE("a conservative bounce through contact conserves energy") {
    const BounceResult r = conservative_bounce(integrator, sets, true);
    MESSAGE(
        fmt::format("{}: through contact, max |dE|/E = {:.3e}, final {:.3e}, closest gap "
                    "{:.4g} m",
                    integrator, r.max_rel_dE, r.final_rel_dE, r.min_gap));
    CHECK(r.rebounded);
    CHECK(r.contact);
    CHECK(r.max_rel_dE < tg.energy);
  }
  SUBCASE("sample times are hit exactly") {
    const double d = sample_times(integrator, sets);
    MESSAGE(fmt::format("{}: many calls vs one, gaps differ by {:.3e} nm", integrator, d));
    CHECK(d < tg.times);
  }
  SUBCASE("an oblique capture with sliding and rolling conserves momentum") {
    const ObliqueResult r = oblique_capture(integrator, sets);
    MESSAGE(fmt::format("{}: oblique capture, |P|/(m v) = {:.3e}, |dL|/L0 = {:.3e}", integrator,
                        r.dP, r.dL));
    CHECK(r.contacts == 1);
    CHECK(r.history == 2);
    CHECK(r.dP < 1e-9);
    CHECK(r.dL < tg.momentum);
  }
  SUBCASE("a short bisection finds Pe_c near the energy prediction") {
    const PecResult r = short_pec(integrator, sets);
    MESSAGE(fmt::format("{}: Pe_c = {:.6g}, theory {:.6g}, rel error {:.3e}, {} rhs evaluations",
                        integrator, r.Pe_c, r.Pe_c_theory, r.rel_error, r.rhs_evaluations));
    CHECK(r.rel_error < tg.pec);
  }
}

// The extreme parameter sets of the stability checks.
inline std::vector<std::vector<std::string>> extreme_sets() {
  return {{"material.E=1e9"},
          {"interactions.edl.kappa_inv=0.3e-9"},
          {"interactions.edl.psi0=-0.1"},
          {"material.gamma=30e-3"},
          {"material.E=1e9", "material.gamma=30e-3", "interactions.edl.kappa_inv=0.3e-9",
           "interactions.edl.psi0=-0.1"}};
}

inline std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

// Runs `check` and accepts either its passing or a coagulum::Error with a
// message; anything else fails.
template <class F>
void meets_targets_or_throws(const std::string& what, F&& check) {
  try {
    check();
  } catch (const Error& e) {
    MESSAGE(fmt::format("{}: refused with: {}", what, e.what()));
    CHECK(std::string(e.what()).size() > 20);
  }
}

// The body at the extremes: each check either meets its target or throws.
inline void at_extremes(const std::string& integrator, const Targets& tg) {
  for (const auto& sets : extreme_sets()) {
    const std::string what = integrator + " with " + joined(sets);
    CAPTURE(what);
    for (const bool through : {false, true})
      meets_targets_or_throws(what, [&] {
        const BounceResult r = conservative_bounce(integrator, sets, through);
        MESSAGE(fmt::format("{}: {}, max |dE|/E = {:.3e}", what,
                            through ? "through contact" : "at the barrier", r.max_rel_dE));
        CHECK(r.rebounded);
        CHECK(r.max_rel_dE < tg.energy);
      });
    meets_targets_or_throws(what, [&] {
      const double d = sample_times(integrator, sets);
      MESSAGE(fmt::format("{}: many calls vs one, gaps differ by {:.3e} nm", what, d));
      CHECK(d < tg.times);
    });
    meets_targets_or_throws(what, [&] {
      const PecResult r = short_pec(integrator, sets);
      MESSAGE(fmt::format("{}: Pe_c rel error {:.3e}", what, r.rel_error));
      CHECK(r.rel_error < tg.pec);
    });
  }
}

}  // namespace coagulum::test
