#include "framework/app/pec.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum {

namespace {

void require_two_particle_test(const Scenario& sc) {
  if (sc.domain_kind != "free")
    throw Error(
        fmt::format("{}: pec needs the two-particle test (domain.kind: free), not domain '{}'",
                    sc.source, sc.domain_kind));
  for (const auto& [name, params] : sc.interactions)
    if (Registry::global().find(name)->kind == PluginKind::noise)
      throw Error(fmt::format(
          "{}: interactions.{}: pec bisects deterministic two-body trials, which thermal noise "
          "would randomise; leave {} out of the two-particle test",
          sc.source, name, name));
}

}  // namespace

double pec_theory(const Scenario& sc) {
  require_two_particle_test(sc);
  const auto scene = Scene::build(compose(sc), false);
  const NormalProfile& p = scene->profile();
  if (!p.contact())
    throw Error(
        fmt::format("{}: pec needs a contact model (jkr_shifted) to tell a capture", sc.source));
  const Barrier b = p.barrier(true);
  if (!b.exists)
    throw Error(
        fmt::format("{}: the pair profile has no barrier, so every approach is captured (Pe_c = 0)",
                    sc.source));
  const double h0 = sc.domain["h0"];
  if (!(h0 > p.range()))
    throw Error(fmt::format(
        "{}: domain.h0 = {:g} m lies within the interaction range {:g} m; start the pair beyond "
        "every cutoff",
        sc.source, h0, p.range()));
  return (b.U - p.energy(h0)) / (2 * sc.medium.kT());
}

Trial collide(const Scenario& base, double Pe, const PecOptions& opt) {
  require_two_particle_test(base);
  if (!(Pe > 0)) throw Error(fmt::format("pec: a trial needs Pe > 0, got {}", Pe));
  Scenario sc = base;  // the trial's own scenario: domain.Pe = Pe
  sc.domain.set("Pe", Pe);
  Composition parts = compose(sc);
  std::unique_ptr<Integrator> integrator = std::move(parts.integrator);
  const auto scene = Scene::build(std::move(parts));
  if (scene->state.size() != 2)
    throw Error(fmt::format("pec: the domain placed {} particles, not 2", scene->state.size()));
  const Medium& m = sc.medium;
  const NormalProfile& prof = scene->profile();
  if (!prof.contact())
    throw Error(
        fmt::format("{}: pec needs a contact model (jkr_shifted) to tell a capture", sc.source));
  const double h0 = sc.domain["h0"], h_x = prof.h_x(), U_x = prof.energy(h_x);
  const double chunk = sc.run["sample_dt"];
  const double v = std::sqrt(2 * Pe * m.kT() / m.mass());
  const double t_max = opt.t_max > 0 ? opt.t_max : 50 * h0 / (2 * v) + sc.run["t_end"];
  const State& s = scene->state;
  const std::uint64_t rhs0 = scene->rhs_evaluations();
  for (long long k = 1;; ++k) {
    const double t = std::min(t_max, static_cast<double>(k) * chunk);
    integrator->advance_to(*scene, t);
    double dx, dy;
    scene->separation(s, 0, 1, dx, dy);
    const double r = std::hypot(dx, dy), h = r - 2 * m.R_p;
    const double dvx = s.vx[1] - s.vx[0], dvy = s.vy[1] - s.vy[0];
    const double v_sep = (dvx * dx + dvy * dy) / r;  // > 0: separating
    // Kinetic energy of the relative motion: total minus that of the centre of mass.
    const double vcx = 0.5 * (s.vx[0] + s.vx[1]), vcy = 0.5 * (s.vy[0] + s.vy[1]);
    const double E_rel =
        scene->kinetic_energy(s) - m.mass() * (vcx * vcx + vcy * vcy) + prof.energy(h);
    if (!std::isfinite(E_rel))
      throw Error(
          fmt::format("pec: the state became non-finite at t = {:.6e} s (Pe = {})", s.t, Pe));
    Trial tr;
    tr.Pe = Pe;
    tr.t_decided = s.t;
    tr.steps = integrator->steps();
    tr.rhs_evaluations = scene->rhs_evaluations() - rhs0;
    if (h > h0 && v_sep > 0) {
      tr.outcome = Outcome::rebound;
      return tr;
    }
    if (h < h_x && E_rel < U_x) {
      tr.outcome = Outcome::capture;
      return tr;
    }
    if (t >= t_max)
      throw Error(fmt::format(
          "pec: the collision at Pe = {} was neither captured nor rebounded by t = {:.3e} s "
          "(gap {:.4g} m, separating at {:.4g} m/s); raise --t-max",
          Pe, t, h, v_sep));
  }
}

PecResult find_pec(const Scenario& sc, const PecOptions& opt) {
  if (!(opt.rel_tol > 0 && opt.rel_tol < 1))
    throw Error(fmt::format("pec: the relative tolerance must lie in (0, 1), got {}", opt.rel_tol));
  if (!(opt.bracket > 0 && opt.bracket < 1))
    throw Error(fmt::format("pec: the bracket must lie in (0, 1), got {}", opt.bracket));
  const auto t0 = std::chrono::steady_clock::now();
  PecResult r;
  r.integrator = sc.integrator_kind;
  if (sc.integrator.has_str("method")) r.integrator += " " + sc.integrator.str("method");
  r.Pe_c_theory = pec_theory(sc);
  auto run = [&](double Pe) {
    if (static_cast<int>(r.trials.size()) >= opt.max_trials)
      throw Error(fmt::format("pec: no decision after {} trials", opt.max_trials));
    const Trial t = collide(sc, Pe, opt);
    r.trials.push_back(t);
    r.rhs_evaluations += t.rhs_evaluations;
    r.steps += t.steps;
    return t.outcome;
  };
  const double th = r.Pe_c_theory;
  // An asymmetric first bracket, so that the prediction is not one of the
  // bisection's own points (it would then sit on the final bracket's edge and
  // rel_error would read the bracket's half-width whatever the dynamics did).
  r.lo = th * (1 - opt.bracket);
  r.hi = th * (1 + 0.618034 * opt.bracket);
  while (run(r.lo) == Outcome::capture) {
    r.hi = r.lo;
    r.lo *= 0.5;
    if (r.lo < 1e-3 * th)
      throw Error(fmt::format("pec: captured even at Pe = {:.4g} (theory {:.4g})", r.hi, th));
  }
  while (run(r.hi) == Outcome::rebound) {
    r.lo = r.hi;
    r.hi *= 2;
    if (r.hi > 1e3 * th)
      throw Error(fmt::format(
          "pec: no capture up to Pe = {:.4g} (theory {:.4g}); without dissipation in contact "
          "(normal_dissipation) every pair that enters contact leaves it again",
          r.lo, th));
  }
  while (r.hi - r.lo > opt.rel_tol * 0.5 * (r.hi + r.lo)) {
    const double mid = 0.5 * (r.lo + r.hi);
    (run(mid) == Outcome::capture ? r.hi : r.lo) = mid;
    ++r.bisections;
  }
  r.Pe_c = 0.5 * (r.lo + r.hi);
  r.rel_error = std::fabs(r.Pe_c - th) / th;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<std::pair<std::string, std::string>> pec_report(const PecResult& r) {
  auto num = [](double x) { return fmt::format("{:.10g}", x); };
  return {{"integrator", r.integrator},
          {"Pe_c", num(r.Pe_c)},
          {"Pe_c_theory", num(r.Pe_c_theory)},
          {"rel_error", fmt::format("{:.3e}", r.rel_error)},
          {"bracket", fmt::format("{:.10g} {:.10g}", r.lo, r.hi)},
          {"theory_in_bracket", r.lo <= r.Pe_c_theory && r.Pe_c_theory <= r.hi ? "true" : "false"},
          {"rhs_evaluations", std::to_string(r.rhs_evaluations)},
          {"steps", std::to_string(r.steps)},
          {"wall_s", fmt::format("{:.3f}", r.wall_s)},
          {"bisections", std::to_string(r.bisections)},
          {"trials", std::to_string(r.trials.size())}};
}

}  // namespace coagulum
