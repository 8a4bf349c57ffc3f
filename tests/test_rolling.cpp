// rolling (MODEL.md §5, docs/model.md): spring xi_R with rate
// v_L = -R* (Omega_i - Omega_j), couple k_R xi_R on i and -k_R xi_R on j with
// k_R = 4 F_C (a/a0)^(3/2), saturating at xi_crit = theta_crit R*.
// Reference values from tests/reference/contact_closed_forms.hpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/reference/contact_closed_forms.hpp"

using namespace coagulum;
namespace ref = coagulum::test::ref;

namespace {

constexpr double theta_crit = 0.01;

std::unique_ptr<Scene> rolling_scene() {
  return ref::free_scene("  jkr_shifted: {}\n  rolling: { theta_crit: 0.01 }\n");
}

// The couple on i per unit rolling displacement: k_R (N) times the rolling
// displacement (m) is the couple (N m), as in M = 4 F_C (a/a0)^(3/2) xi.
double couple_per_xi(const ref::Material& mat, double x) { return mat.k_R(x); }

struct Probe {
  double M_i, M_j, fx_i, fy_i, fy_j, rate;
};

State rolling_state(double R, double h, double w_i, double w_j) {
  State s = ref::head_on(R, h);
  s.vx[0] = 0.02;  // normal and tangential motion, which rolling must ignore
  s.vy[0] = -0.3;
  s.omega[0] = w_i;
  s.omega[1] = w_j;
  return s;
}

std::size_t set_contact(Scene& scene, const State& s, double xi) {
  scene.state = s;
  scene.end_step();
  REQUIRE(scene.contacts().size() == 1);
  REQUIRE(scene.history_size() == 1);
  const std::size_t off = scene.contacts()[0].offset;
  scene.history[off] = xi;
  return off;
}

Probe evaluate(const Scene& scene, std::size_t off) {
  Forces f;
  std::vector<double> rate(scene.history.size(), -1.0);
  scene.compute(scene.state, scene.history.data(), f, rate.data());
  return {f.torque[0], f.torque[1], f.fx[0], f.fy[0], f.fy[1], rate[off]};
}

Probe probe(Scene& scene, double h, double xi, double w_i, double w_j) {
  const std::size_t off = set_contact(scene, rolling_state(scene.medium().R_p, h, w_i, w_j), xi);
  return evaluate(scene, off);
}

const std::vector<double> separations = {0.9e-9, 0.0, -2.485e-9, -6e-9};

}  // namespace

TEST_CASE(
    "rolling: a pure couple k_R xi_R on i and its negative on j with k_R = 4 F_C (a/a0)^(3/2)") {
  const ref::Material mat;
  auto scene = rolling_scene();
  const double xi_crit = theta_crit * mat.R_star();
  for (double h0 : separations) {
    const double h = ref::head_on_h(mat.R, h0);
    const double x = mat.x_of_delta(-h);
    CAPTURE(h);
    for (double f : {-0.9, -0.3, 0.0, 0.5, 0.99}) {
      const double xi = f * xi_crit;
      const Probe p = probe(*scene, h0, xi, 4e6, -1e6);
      CAPTURE(f);
      // x agrees between the two solvers to ~1e-15, so k_R to ~2e-15; 1e-12 of
      // the saturated couple bounds that, while a wrong power of x (x^1 or x^2
      // at x = 0.63 ... 2.3) or a missing factor changes the couple by >= 10 %.
      const double scale = couple_per_xi(mat, x) * xi_crit;
      CHECK(std::fabs(p.M_i - couple_per_xi(mat, x) * xi) <= 1e-12 * scale);
      CHECK(p.M_j == -p.M_i);  // no net torque: a pure couple
      // No tangential force, and the normal force is JKR's alone.
      CHECK(p.fy_i == 0.0);
      CHECK(p.fy_j == 0.0);
      CHECK(std::fabs(-p.fx_i - mat.F_ne(x)) <= 1e-12 * mat.F_C());
    }
    // k_R itself, from the displacement dependence.
    const double slope =
        (probe(*scene, h0, 0.5 * xi_crit, 0, 0).M_i - probe(*scene, h0, -0.5 * xi_crit, 0, 0).M_i) /
        xi_crit;
    CHECK(slope == doctest::Approx(4 * mat.F_C() * std::pow(x, 1.5)).epsilon(1e-12));
  }
}

TEST_CASE(
    "rolling: the rate is v_L = -R* (Omega_i - Omega_j) and the couple opposes relative rotation") {
  const ref::Material mat;
  auto scene = rolling_scene();
  for (double h0 : separations) {
    CAPTURE(h0);
    for (auto [w_i, w_j] :
         {std::pair{3e6, -1e6}, std::pair{-2e6, 5e5}, std::pair{1e6, 1e6}, std::pair{7e5, 2e6}}) {
      CAPTURE(w_i);
      CAPTURE(w_j);
      const double vL = -mat.R_star() * (w_i - w_j);
      const Probe p0 = probe(*scene, h0, 0.0, w_i, w_j);
      // One product of exact inputs: a couple of roundings.
      CHECK(std::fabs(p0.rate - vL) <= 4 * ref::eps * std::fabs(mat.R_star() * (w_i - w_j)));
      CHECK(p0.M_i == 0.0);  // an unstretched spring exerts nothing
      if (w_i == w_j) {
        CHECK(p0.rate == 0.0);  // equal spins: no rolling
        continue;
      }
      // Let the spring stretch at that rate for 1e-11 s (well inside the limit:
      // |v_L| dt <= 0.9e-10 m < xi_crit = 2.5e-10 m) and look at the couple.
      const double xi = p0.rate * 1e-11;
      const Probe p = probe(*scene, h0, xi, w_i, w_j);
      CHECK(p.M_i * (w_i - w_j) < 0);        // slows i relative to j
      CHECK(p.M_j * (w_j - w_i) < 0);        // and j relative to i
      CHECK(p.M_i * w_i + p.M_j * w_j < 0);  // its power drains the relative rotation
    }
  }
}

TEST_CASE("rolling: the couple saturates at xi_crit = theta_crit R*") {
  const ref::Material mat;
  auto scene = rolling_scene();
  const double xi_crit = theta_crit * mat.R_star();
  CHECK(xi_crit == doctest::Approx(2.5e-10).epsilon(1e-15));
  for (double h0 : separations) {
    const double h = ref::head_on_h(mat.R, h0);
    const double x = mat.x_of_delta(-h);
    const double M_crit = couple_per_xi(mat, x) * xi_crit;
    CAPTURE(h);
    for (double f : {1.000001, 1.5, 10.0, 1e3}) {
      CAPTURE(f);
      // Same round-off budget as above.
      CHECK(std::fabs(probe(*scene, h0, f * xi_crit, 0, 0).M_i - M_crit) <= 1e-12 * M_crit);
      CHECK(std::fabs(probe(*scene, h0, -f * xi_crit, 0, 0).M_i + M_crit) <= 1e-12 * M_crit);
    }
    // Just inside the limit the couple is still the spring's.
    CHECK(std::fabs(probe(*scene, h0, 0.999 * xi_crit, 0, 0).M_i - 0.999 * M_crit) <=
          1e-12 * M_crit);
  }
}

TEST_CASE("rolling: projection clamps the spring and at the limit the outward rate is zero") {
  const ref::Material mat;
  auto scene = rolling_scene();
  const double xi_crit = theta_crit * mat.R_star();
  const double R = mat.R;
  for (double h0 : separations) {
    CAPTURE(h0);
    // Inside: left alone, rate v_L either way.
    for (double f : {-0.7, 0.2, 0.95}) {
      const State s = rolling_state(R, h0, 2e6, -1e6);
      const std::size_t off = set_contact(*scene, s, f * xi_crit);
      CHECK(scene->end_step() == false);
      CHECK(scene->history[off] == f * xi_crit);
      CHECK(evaluate(*scene, off).rate == doctest::Approx(-mat.R_star() * 3e6).epsilon(1e-14));
    }
    // Outside: clamped to the limit with its sign.
    for (double f : {-40.0, -1.2, 1.01, 3.0}) {
      CAPTURE(f);
      // v_L = -R* (w_i - w_j) > 0 here.
      const State s = rolling_state(R, h0, -1e6, 1e6);
      const std::size_t off = set_contact(*scene, s, f * xi_crit);
      // Before projection a spring beyond the limit does not grow further out.
      const Probe before = evaluate(*scene, off);
      if (f > 0)
        CHECK(before.rate == 0.0);
      else
        CHECK(before.rate == doctest::Approx(2e6 * mat.R_star()).epsilon(1e-14));
      CHECK(scene->end_step() == true);
      const double xi = scene->history[off];
      // R* is formed differently here (R^2/(2R)): a few roundings.
      CHECK(std::fabs(xi - std::copysign(xi_crit, f)) <= 4 * ref::eps * xi_crit);
      // At the limit: outward (xi v_L > 0) zero, inward v_L.
      const Probe at = evaluate(*scene, off);
      if (f > 0)
        CHECK(at.rate == 0.0);
      else
        CHECK(at.rate == doctest::Approx(2e6 * mat.R_star()).epsilon(1e-14));
      // The same spring with the opposite rolling direction.
      scene->state.omega[0] = 1e6;
      scene->state.omega[1] = -1e6;
      const Probe back = evaluate(*scene, off);
      if (f > 0)
        CHECK(back.rate == doctest::Approx(-2e6 * mat.R_star()).epsilon(1e-14));
      else
        CHECK(back.rate == 0.0);
      // A clamped spring stays put under projection.
      CHECK(scene->end_step() == false);
      CHECK(scene->history[off] == xi);
    }
  }
}

TEST_CASE("rolling acts only in contact") {
  auto scene = ref::free_scene(
      "  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }\n  jkr_shifted: {}\n  rolling: { theta_crit: 0.01 "
      "}\n");
  const double h_x = scene->profile().h_x();
  for (double h : {h_x * (1 + 1e-9), 2 * h_x, 5e-9}) {
    const State s = rolling_state(scene->medium().R_p, h, 3e6, -4e6);
    scene->state = s;
    scene->end_step();
    CHECK(scene->contacts().empty());
    Forces f;
    scene->compute(s, scene->history.data(), f, nullptr);
    CHECK(f.fx[0] != 0.0);
    CHECK(f.torque[0] == 0.0);
    CHECK(f.torque[1] == 0.0);
  }
}
