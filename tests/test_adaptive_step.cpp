// verlet with refine > 0: the step follows the state (StepGuard::level). The
// stiffness envelope it reads is checked against a dense scan of the profile
// made here; the adaptive scheme against fixed-step runs of the same scene at
// a much finer step (a capture, where the vdW slope at h_x is the stiffest
// the pair meets, and the quick start's sheared cell with contacts); the
// refusals against the rates that cause them; and a restored run against the
// uninterrupted one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/integrate/stiffness.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

const std::string kAll =
    "  vdw: {}\n  edl: {}\n  jkr_shifted: {}\n  normal_dissipation: {}\n  sliding: {}\n"
    "  rolling: {}\n  hydration_wall: {}\n  stokes_drag: {}\n  fluid_torque: {}\n";

std::unique_ptr<Integrator> integrator_of(const Scenario& sc) {
  return Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
}

// The pair of the free domain at rest at a gap of 8 nm with vdW and no
// barrier: it is pulled in, crosses h_x and settles on the JKR branch.
Scenario capture_scenario(const std::string& integrator) {
  return parse_scenario(
      "scenario: t\ndomain: { kind: free, h0: 8e-9, Pe: 0 }\ninteractions:\n"
      "  vdw: {}\n  jkr_shifted: {}\n  normal_dissipation: {}\n  stokes_drag: {}\n"
      "  fluid_torque: {}\nintegrator: " +
          integrator + "\n",
      "<test>");
}

// The surface gap of the pair at each of the times.
std::vector<double> capture(const std::string& integrator, const std::vector<double>& times,
                            std::string* report = nullptr) {
  const Scenario sc = capture_scenario(integrator);
  auto scene = Scene::build(compose(sc), true);
  auto in = integrator_of(sc);
  std::vector<double> h;
  for (double t : times) {
    in->advance_to(*scene, t);
    h.push_back(scene->state.x[1] - scene->state.x[0] - 2 * sc.medium.R_p);
  }
  if (report) *report = in->step_report();
  return h;
}

}  // namespace

TEST_CASE("the stiffness envelope bounds the profile's slope over every range of gaps") {
  auto scene = test::scene_from(
      "scenario: t\ndomain: { kind: shear_cell_2d, L: 3e-6, phi: 0.1, "
      "G: 1e5 }\ninteractions:\n" +
      kAll);
  const NormalProfile& p = scene->profile();
  const ode::StiffnessEnvelope env(p, scene->medium().R_p);
  const double lo = ode::scan_start(p), hi = p.range(), h_x = p.h_x();
  // The slope by central differences at a step unrelated to the envelope's grid.
  auto slope = [&](double h) { return std::fabs(p.force(h + 1e-14) - p.force(h - 1e-14)) / 2e-14; };
  // Its largest value on [a, b], scanned densely (kinks at h_x excepted: there
  // the two one-sided slopes are taken).
  auto scanned = [&](double a, double b) {
    double k = 0;
    const int n = 4000;
    for (int i = 0; i <= n; ++i) {
      const double h = a + (b - a) * i / n;
      if (std::fabs(h - h_x) > 1e-13) k = std::max(k, slope(h));
    }
    return k;
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int on_contact = 0, across = 0;
  for (int k = 0; k < 300; ++k) {
    // Ranges near contact, where the stiffness lives, and anywhere.
    const double span = k % 2 ? 0.3 * (h_x + 5e-9 - lo) : hi - lo;
    double a = lo + span * u(rng), b = a + (span / 10) * u(rng);
    b = std::min(b, hi);
    const double got = env.over(a, b);
    // A range that ends in contact sees the JKR branch only; the DLVO side
    // from h_x on counts for a range that reaches it, and over() then takes
    // everything out to the range.
    const double want = b < h_x ? scanned(a, b) : scanned(a, hi);
    CAPTURE(a);
    CAPTURE(b);
    CHECK(got >= want * (1 - 1e-6));
    (b < h_x ? on_contact : across) += 1;
  }
  CHECK(on_contact > 20);
  CHECK(across > 20);
  // The stiffest gap outside contact is just beyond h_x, the vdW slope where
  // JKR joins: the envelope from h_x on is that slope (to the grid's spacing).
  CHECK(env.over(h_x, INFINITY) ==
        doctest::Approx(scanned(h_x + 1e-13, h_x + 0.05e-9)).epsilon(0.02));
  // On the contact branch just inside h_x (x near x_lim, where dF/dh = 0) the
  // stiffness is far below it: the envelope keeps the two sides apart.
  CHECK(env.over(h_x - 0.01e-9, h_x - 1e-13) < 0.1 * env.over(h_x, INFINITY));
  CHECK(env.over(h_x - 0.01e-9, h_x - 1e-13) >= scanned(h_x - 0.01e-9, h_x - 1e-13));
  // Beyond the range nothing acts.
  CHECK(env.over(hi * 1.01, INFINITY) == 0.0);
  // Deeper than the table the profile's own slope there.
  CHECK(env.over(lo - 2e-9, lo - 1e-9) >= slope(lo - 2e-9) * (1 - 1e-3));
}

TEST_CASE("refine: a capture at dt = 1e-9 s takes the fine steps it needs where it needs them") {
  // The pair crosses h_x between 1.5 and 2 us.
  std::vector<double> times;
  for (int k = 1; k <= 10; ++k) times.push_back(0.25e-6 * k);
  // A fixed step of 1e-9 s is refused outright: the vdW slope at h_x asks for
  // dt omega = 5 there.
  CHECK_THROWS_WITH_AS(capture("{kind: verlet, dt: 1e-9, drag: gjf}", times),
                       doctest::Contains("pair stiffness"), Error);
  // Two levels (finest 2.5e-10 s) are not enough for that slope at max_dt_omega 1.
  CHECK_THROWS_WITH_AS(capture("{kind: verlet, dt: 1e-9, drag: gjf, refine: 2}", times),
                       doctest::Contains("raise refine"), Error);
  const std::vector<double> ref = capture("{kind: verlet, dt: 1e-11, drag: gjf}", times);
  // The same dynamics by the other splitting at its reference step.
  const std::vector<double> ref_exact = capture("{kind: verlet, dt: 1e-11, drag: exact}", times);
  std::string report;
  const std::vector<double> ada =
      capture("{kind: verlet, dt: 1e-9, drag: gjf, refine: 3}", times, &report);
  const std::vector<double> baoab =
      capture("{kind: verlet, dt: 1e-9, drag: exact, refine: 3}", times);
  CAPTURE(report);
  // The pair is still apart at 1.5 us and on the JKR branch at 2.5 us.
  CHECK(ref[5] > 1e-9);
  CHECK(ref.back() < 0);
  auto worst = [&](const std::vector<double>& h) {
    double e = 0;
    for (std::size_t k = 0; k < times.size(); ++k) e = std::max(e, std::fabs(h[k] - ref[k]));
    return e;
  };
  const double e_ada = worst(ada), e_baoab = worst(baoab), e_refs = worst(ref_exact);
  CAPTURE(e_ada);
  CAPTURE(e_baoab);
  CAPTURE(e_refs);
  // The two splittings agree at 1e-11 s (measured 1.4e-4 nm apart).
  CHECK(e_refs < 1e-3 * 1e-9);
  // Every level was used: coarse while the pair is far apart or settled,
  // fine through h_x.
  CHECK(report.find(" 0: 0 ") == std::string::npos);
  CHECK(report.find(" 3: 0;") == std::string::npos);
  // drag: gjf at 1e-9 s follows the reference to 1e-3 nm (measured 8e-6 nm);
  // the BAOAB splitting of drag: exact at the same steps drifts
  // (dt / 2 tau) coth(dt / 2 tau) = 1.23 times too fast and is nanometres
  // ahead (measured 6.9 nm).
  CHECK(e_ada < 1e-3 * 1e-9);
  CHECK(e_baoab > 1e-9);
}

TEST_CASE("refine: the sheared cell with contacts converges to the fine-step trajectory") {
  // 230 particles with all nine plug-ins at G = 6e5 s^-1 for 4e-7 s (contacts
  // forming and walls met), drag: gjf with refine 3 at dt = 1e-9 s and
  // 5e-10 s against a fixed step of 2.5e-11 s.
  auto run = [&](const std::string& integrator, std::string* report = nullptr) {
    Scenario sc = parse_scenario(
        "scenario: t\nseed: 3\ndomain: { kind: shear_cell_2d, L: 3e-6, phi: 0.4, G: 6e5 }\n"
        "interactions:\n" +
            kAll + "integrator: " + integrator + "\n",
        "<test>");
    auto scene = Scene::build(compose(sc), true);
    auto in = integrator_of(sc);
    in->advance_to(*scene, 4e-7);
    if (report) *report = in->step_report();
    return scene->state;
  };
  const State ref = run("{kind: verlet, dt: 2.5e-11, drag: gjf}");
  auto dist = [&](const State& a) {
    return std::sqrt(((a.x - ref.x).square() + (a.y - ref.y).square()).maxCoeff());
  };
  std::string report;
  const double e1 = dist(run("{kind: verlet, dt: 1e-9, drag: gjf, refine: 3}", &report));
  const double e2 = dist(run("{kind: verlet, dt: 5e-10, drag: gjf, refine: 2}"));
  const double e_fixed = dist(run("{kind: verlet, dt: 2e-10, drag: exact, max_dt_omega: 1.5}"));
  CAPTURE(report);
  CAPTURE(e1);
  CAPTURE(e2);
  CAPTURE(e_fixed);
  // Measured: 6.6e-14 m at 1e-9 s, 2.3e-14 m at 5e-10 s, and 1.9e-11 m for
  // drag: exact at a fixed 2e-10 s (its drift error, below).
  CHECK(e1 < 1e-12);
  CHECK(e2 < e1);
  CHECK(e1 < 0.1 * e_fixed);
}

TEST_CASE("refine: the 3D sheared cell with contacts converges to the fine-step trajectory") {
  // The same in 3D: 220 spheres in a 0.8 x 0.6 x 0.6 um shear_cell_3d at
  // phi = 0.4 with the nine plug-ins and twisting at G = 6e5 s^-1 for
  // 4e-7 s, the scheme of scenarios/paper_3d.yaml (drag: gjf, refine 3 at
  // 1e-9 s) against a fixed step of 2.5e-11 s.
  auto run = [&](const std::string& integrator, std::string* report = nullptr) {
    Scenario sc = parse_scenario(
        "scenario: t\nseed: 3\ndomain: { kind: shear_cell_3d, L: 0.8e-6, H: 0.6e-6, W: 0.6e-6, "
        "phi: 0.4, G: 6e5 }\ninteractions:\n" +
            kAll + "  twisting: {}\nintegrator: " + integrator + "\n",
        "<test>");
    auto scene = Scene::build(compose(sc), true);
    auto in = integrator_of(sc);
    in->advance_to(*scene, 4e-7);
    if (report) *report = in->step_report();
    return std::make_pair(scene->state, scene->contacts().size());
  };
  const auto [ref, ref_contacts] = run("{kind: verlet, dt: 2.5e-11, drag: gjf}");
  REQUIRE(ref.three_d());
  REQUIRE(ref.size() == 220);
  auto dist = [&](const State& a) {
    return std::sqrt(
        ((a.x - ref.x).square() + (a.y - ref.y).square() + (a.z - ref.z).square()).maxCoeff());
  };
  std::string report;
  const auto [s1, c1] = run("{kind: verlet, dt: 1e-9, drag: gjf, refine: 3}", &report);
  const auto [s2, c2] = run("{kind: verlet, dt: 5e-10, drag: gjf, refine: 2}");
  const auto [s_fixed, c_fixed] = run("{kind: verlet, dt: 2e-10, drag: exact, max_dt_omega: 1.5}");
  const double e1 = dist(s1), e2 = dist(s2), e_fixed = dist(s_fixed);
  CAPTURE(report);
  CAPTURE(e1);
  CAPTURE(e2);
  CAPTURE(e_fixed);
  CAPTURE(ref_contacts);
  // Contacts formed, and the same ones in every run.
  CHECK(ref_contacts >= 15);
  CHECK(c1 == ref_contacts);
  CHECK(c2 == ref_contacts);
  // Measured: 3.1e-11 m at 1e-9 s (the guard takes dt / 4 for nearly every
  // step: pairs pressed against the barrier at 1 nm), 3.1e-11 m at 5e-10 s,
  // and 2.3e-9 m for drag: exact at a fixed 2e-10 s. In 3D the difference to
  // the reference falls only like dt (1.4e-11 m at a fixed 2e-10 s, 9.6e-12 m
  // at 1e-10 s, 4.2e-12 m between 2.5e-11 and 1.25e-11 s): it comes with the
  // sliding term: without it (rolling alone changes nothing here, every spin
  // being the fluid's) the difference falls like dt^2, 2.1e-13 m at 2e-10 s
  // and 4.4e-14 m at 1e-10 s.
  CHECK(e1 < 1e-10);
  // Both runs take 2.5e-10 s for nearly every step (the guard's dt / 4 and
  // dt / 2), so they differ by the round-off of the trajectory alone
  // (measured: 1.3e-5 of e1), not by a step error.
  CHECK(std::fabs(e2 - e1) <= 0.01 * e1);
  CHECK(e1 < 0.05 * e_fixed);
}

TEST_CASE("refine: a restored run steps exactly as the uninterrupted one") {
  const std::string yaml =
      "scenario: t\nseed: 4\ndomain: { kind: shear_cell_2d, L: 3e-6, phi: 0.4, G: 6e5 }\n"
      "interactions:\n" +
      kAll + "integrator: {kind: verlet, dt: 1e-9, drag: gjf, refine: 3}\n";
  const Scenario sc = parse_scenario(yaml, "<test>");
  auto a = Scene::build(compose(sc), true);
  auto in_a = integrator_of(sc);
  in_a->advance_to(*a, 1.5e-7);
  // The restored copy: state, contacts and history, and the integrator's own.
  auto b = Scene::build(compose(sc), false);
  b->state = a->state;
  b->restore_contacts(a->contacts(), a->history);
  auto in_b = integrator_of(sc);
  in_b->restore_state(in_a->save_state(), in_a->steps());
  in_a->advance_to(*a, 3e-7);
  in_b->advance_to(*b, 3e-7);
  CHECK(in_b->steps() == in_a->steps());
  CHECK((b->state.x == a->state.x).all());
  CHECK((b->state.y == a->state.y).all());
  CHECK((b->state.vx == a->state.vx).all());
  CHECK((b->state.omega == a->state.omega).all());
  CHECK(b->history == a->history);
}
