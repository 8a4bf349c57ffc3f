// verlet with drag: exact: the linear fluid drag (stokes_drag, fluid_torque)
// split off and integrated exactly, which lifts the dt < 2 tau_rot limit.
// Checked against the closed-form motion of a particle relaxing towards the
// shear flow, v(t) = u + (v0 - u) exp(-t/tau), x(t) = x0 + u t + (v0 - u) tau
// (1 - exp(-t/tau)), and against the explicit scheme on a many-particle scene.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <random>
#include <string>

#include "framework/api/constants.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

const double G = 6.4e4;

Scenario cell_scenario(const std::string& integrator, const std::string& interactions) {
  return parse_scenario("scenario: t\ndomain: { kind: shear_cell_2d, L: 12.5e-6, phi: 0.1, G: " +
                            fmt::format("{:.17g}", G) + " }\ninteractions:\n" + interactions +
                            "integrator: " + integrator + "\n",
                        "<test>");
}

std::unique_ptr<Integrator> integrator_of(const Scenario& sc) {
  return Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
}

const char* drag_only = "  stokes_drag: {}\n  fluid_torque: {}\n";

// One particle at height y with velocity (vx0, 0) and spin w0, advanced to t.
struct Free {
  double x, vx, vy, omega;
};
Free relax_one(const std::string& integrator, double y, double vx0, double w0, double t,
               int calls = 1) {
  const Scenario sc = cell_scenario(integrator, drag_only);
  auto scene = Scene::build(compose(sc), false);
  scene->state.resize(1);
  scene->state.x[0] = 1e-6;
  scene->state.y[0] = y;
  scene->state.vx[0] = vx0;
  scene->state.omega[0] = w0;
  auto in = integrator_of(sc);
  for (int k = 1; k <= calls; ++k) in->advance_to(*scene, t * k / calls);
  return {scene->state.x[0], scene->state.vx[0], scene->state.vy[0], scene->state.omega[0]};
}

}  // namespace

TEST_CASE("exact drag: velocity and spin relax exactly at dt far beyond 2 tau_rot") {
  const Scenario sc = cell_scenario("{kind: verlet}", drag_only);
  const Medium& m = sc.medium;
  const double tau = m.mass() / (6 * pi * m.eta_F * m.R_p);
  const double tau_rot = m.inertia() / (8 * pi * m.eta_F * m.R_p * m.R_p * m.R_p);
  const double y = 2e-6, u = G * (y - m.R_p), w_F = -G / 2;
  const double vx0 = u + 0.3, w0 = 5e5, t = 8e-9;
  // dt = 1e-9 s is 5.7 tau_rot: explicit Verlet is refused there.
  CHECK_THROWS_WITH_AS(relax_one("{kind: verlet, dt: 1e-9}", y, vx0, w0, t),
                       doctest::Contains("rotational drag"), Error);
  const Free f = relax_one("{kind: verlet, dt: 1e-9, drag: exact}", y, vx0, w0, t);
  const double e = std::exp(-t / tau), er = std::exp(-t / tau_rot);
  CHECK(std::fabs(f.vx - (u + (vx0 - u) * e)) <= 1e-13 * std::fabs(vx0));
  CHECK(f.vy == 0.0);
  CHECK(std::fabs(f.omega - (w_F + (w0 - w_F) * er)) <= 1e-12 * std::fabs(w0));
  // The position: second order in dt (the drift is split around the relaxation).
  auto x_err = [&](const std::string& dt) {
    const Free g = relax_one("{kind: verlet, dt: " + dt + ", drag: exact}", y, vx0, w0, t);
    return std::fabs(g.x - (1e-6 + u * t + (vx0 - u) * tau * (1 - e)));
  };
  const double e1 = x_err("1e-9"), e2 = x_err("5e-10"), e4 = x_err("2.5e-10");
  CAPTURE(e1);
  CAPTURE(e2);
  CAPTURE(e4);
  CHECK(e1 > 0);
  CHECK(e1 / e2 == doctest::Approx(4).epsilon(0.1));
  CHECK(e2 / e4 == doctest::Approx(4).epsilon(0.1));
  // At dt = 0.43 tau the error is a small part of the distance the slip
  // carries the particle, (v0 - u) tau (measured: 1.5 %; 23 % at dt = 1.7 tau).
  CHECK(e4 < 0.03 * std::fabs((vx0 - u) * tau));
}

TEST_CASE("exact drag: many short calls equal one long call on the step grid") {
  const Scenario sc = cell_scenario("{kind: verlet}", drag_only);
  const double y = 1e-6, u = G * (y - sc.medium.R_p);
  const Free one = relax_one("{kind: verlet, dt: 5e-10, drag: exact}", y, u - 0.2, 1e5, 1e-8, 1);
  const Free many = relax_one("{kind: verlet, dt: 5e-10, drag: exact}", y, u - 0.2, 1e5, 1e-8, 4);
  CHECK(many.x == doctest::Approx(one.x).epsilon(1e-14));
  CHECK(many.vx == doctest::Approx(one.vx).epsilon(1e-14));
  CHECK(many.omega == doctest::Approx(one.omega).epsilon(1e-14));
}

TEST_CASE("exact drag: the forces it kicks with leave out exactly the drag terms") {
  const Scenario sc = cell_scenario("{kind: verlet, drag: exact}", drag_only);
  auto scene = Scene::build(compose(sc), false);
  scene->state.resize(1);
  scene->state.y[0] = 2e-6;
  scene->state.vx[0] = 1.0;
  scene->state.omega[0] = 1e6;
  Forces f;
  scene->compute(scene->state, nullptr, f, nullptr);
  CHECK(f.fx[0] != 0.0);
  CHECK(f.torque[0] != 0.0);
  scene->set_exact_drag(true);
  scene->compute(scene->state, nullptr, f, nullptr);
  CHECK(f.fx[0] == 0.0);
  CHECK(f.fy[0] == 0.0);
  CHECK(f.torque[0] == 0.0);
  const Scene::LinearDrag d = scene->linear_drag();
  const Medium& m = sc.medium;
  CHECK(d.c_v == doctest::Approx(6 * pi * m.eta_F * m.R_p).epsilon(1e-15));
  CHECK(d.c_w == doctest::Approx(8 * pi * m.eta_F * std::pow(m.R_p, 3)).epsilon(1e-15));
}

TEST_CASE("exact drag: the sheared paper scene converges at second order") {
  // 230 particles, all nine plug-ins, G = 6e5 s^-1, 2e-7 s (2 000 steps at
  // 1e-10 s, contacts forming): the exact-drag scheme at dt = 2e-10 s and
  // 1e-10 s against explicit Verlet at 5e-11 s (itself 1.2e-13 m from 2.5e-11 s).
  // Measured: 6.4e-12 m and 1.6e-12 m (explicit Verlet at 1e-10 s: 2.4e-13 m).
  const std::string all =
      "  vdw: {}\n  edl: {}\n  jkr_shifted: {}\n  normal_dissipation: {}\n  sliding: {}\n"
      "  rolling: {}\n  hydration_wall: {}\n  stokes_drag: {}\n  fluid_torque: {}\n";
  auto run = [&](const std::string& integrator) {
    Scenario sc = parse_scenario(
        "scenario: t\nseed: 3\ndomain: { kind: shear_cell_2d, L: 3e-6, phi: 0.4, G: 6e5 }\n"
        "interactions:\n" +
            all + "integrator: " + integrator + "\n",
        "<test>");
    auto scene = Scene::build(compose(sc), true);
    auto in = integrator_of(sc);
    in->advance_to(*scene, 2e-7);
    return scene->state;
  };
  const State fine = run("{kind: verlet, dt: 5e-11}");
  auto dist = [&](const State& a) {
    return std::sqrt(((a.x - fine.x).square() + (a.y - fine.y).square()).maxCoeff());
  };
  const double e2 = dist(run("{kind: verlet, dt: 2e-10, drag: exact}"));
  const double e1 = dist(run("{kind: verlet, dt: 1e-10, drag: exact}"));
  CAPTURE(e2);
  CAPTURE(e1);
  CHECK(e2 / e1 == doctest::Approx(4).epsilon(0.25));
  CHECK(e2 < 3e-4 * 50e-9);
}

TEST_CASE("the wall guard looks at the particle nearest a wall - not at zero gap") {
  // hydration_wall's stiffness is 31.4 N/m at zero gap (dt omega = 1 at
  // dt = 1.3e-10 s) and e^-10 of that at 3 nm.
  const char* wall = "  hydration_wall: {}\n  stokes_drag: {}\n  fluid_torque: {}\n";
  auto advance = [&](double gap) {
    const Scenario sc = cell_scenario("{kind: verlet, dt: 4e-10, drag: exact}", wall);
    auto scene = Scene::build(compose(sc), false);
    scene->state.resize(1);
    scene->state.y[0] = sc.medium.R_p + gap;
    scene->state.vx[0] = 0;
    auto in = integrator_of(sc);
    in->advance_to(*scene, 4e-9);
  };
  CHECK_NOTHROW(advance(3e-9));
  CHECK_THROWS_WITH_AS(advance(0.0), doctest::Contains("wall stiffness"), Error);
}

TEST_CASE("every particle term obeys the linear law of the coefficients it reports") {
  // The fused drag loop and the exact-drag scheme use c_v and c_w in place of
  // add(): F = c_v (u - v), M = c_w (w_F - w) must be what add() computes.
  const Scenario sc = cell_scenario("{kind: verlet}", drag_only);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (const PluginInfo* info : Registry::global().all()) {
    if (info->kind != PluginKind::particle) continue;
    auto t = Registry::global().make<ParticleTerm>(info->name, Params::defaults(info->schema),
                                                   sc.medium);
    const double cv = t->translational_coefficient(), cw = t->rotational_coefficient();
    if (cv == 0 && cw == 0) continue;  // reports none: always evaluated through add()
    ++checked;
    for (int k = 0; k < 100; ++k) {
      ParticleSample p{u(rng), u(rng), 1e6 * u(rng), u(rng), u(rng), 1e6 * u(rng)};
      double fx = 0, fy = 0, m = 0;
      t->add(p, fx, fy, m);
      CAPTURE(info->name);
      CHECK(fx == doctest::Approx(cv * (p.ux - p.vx)).epsilon(1e-14));
      CHECK(fy == doctest::Approx(cv * (p.uy - p.vy)).epsilon(1e-14));
      CHECK(m == doctest::Approx(cw * (p.fluid_rotation - p.omega)).epsilon(1e-14));
    }
  }
  CHECK(checked >= 2);  // stokes_drag, fluid_torque
}

TEST_CASE("the fused drag loop gives the forces of the terms' own add()") {
  // A shear cell reports its flow as linear, so compute fuses the drag; the
  // same particles through add() must get the same forces.
  const Scenario sc = cell_scenario("{kind: verlet}", drag_only);
  auto scene = Scene::build(compose(sc), true);
  Forces f;
  scene->compute(scene->state, nullptr, f, nullptr);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  State& s = scene->state;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] += u(rng);
    s.vy[i] += u(rng);
    s.omega[i] += 1e6 * u(rng);
  }
  scene->compute(s, nullptr, f, nullptr);
  const Domain& d = scene->domain();
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ParticleSample p{s.vx[i], s.vy[i], s.omega[i], 0, 0, d.fluid_rotation()};
    d.fluid_velocity(s.x[i], s.y[i], p.ux, p.uy);
    double fx = 0, fy = 0, m = 0;
    for (const auto& t : scene->particle_terms()) t->add(p, fx, fy, m);
    worst = std::max({worst, std::fabs(f.fx[i] - fx) / std::fabs(fx),
                      std::fabs(f.fy[i] - fy) / std::fabs(fy),
                      std::fabs(f.torque[i] - m) / std::fabs(m)});
  }
  CHECK(worst < 1e-12);
}
