// sliding (MODEL.md §5): F_T = -k_T xi - eta_T v_s with k_T = 8 G* a,
// 1/G* = 2 (2 - nu)/G, G = E/(2 (1 + nu)), eta_T = alpha_t sqrt(m* k_N); Coulomb
// limit mu_f |F_ne + 2 F_C|; history rate v_s while sticking, 0 while slipping;
// project_history truncates the spring onto the limit. Reference values from
// tests/reference/contact_closed_forms.hpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/reference/contact_closed_forms.hpp"

using namespace coagulum;
namespace ref = coagulum::test::ref;

namespace {

constexpr double mu_f = 0.3, alpha_t = 0.34;

// Unshifted JKR (delta = -h) with sliding.
std::unique_ptr<Scene> sliding_scene() {
  return ref::free_scene("  jkr_shifted: {}\n  sliding: { mu_f: 0.3, alpha_t: 0.34 }\n");
}

// The head-on pair (n = +x, t = +y) at separation h with relative tangential
// velocity dv = vy_i - vy_j, both spins w, and spring stretch xi.
struct Probe {
  double Ft, M_i, M_j, rate, vs_ref, r;
};

State sliding_state(double R, double h, double dv, double w) {
  State s = ref::head_on(R, h);
  s.vx[0] = 0.01;  // a normal velocity, which sliding must ignore
  s.vy[0] = 0.25 + 0.5 * dv;
  s.vy[1] = 0.25 - 0.5 * dv;
  s.omega[0] = w;
  s.omega[1] = w;
  return s;
}

// Puts the state into the scene, creates the contact and writes xi into it.
std::size_t set_contact(Scene& scene, const State& s, double xi) {
  scene.state = s;
  scene.end_step();
  REQUIRE(scene.contacts().size() == 1);
  REQUIRE(scene.history_size() == 1);
  const std::size_t off = scene.contacts()[0].offset;
  scene.history[off] = xi;
  return off;
}

Probe probe(Scene& scene, double h, double xi, double dv, double w) {
  const double R = scene.medium().R_p;
  const State s = sliding_state(R, h, dv, w);
  const std::size_t off = set_contact(scene, s, xi);
  Forces f;
  std::vector<double> rate(scene.history.size(), -1.0);
  scene.compute(scene.state, scene.history.data(), f, rate.data());
  Probe p;
  p.r = s.x[1] - s.x[0];
  // v_s at the contact point, levers r/2 (docs/model.md).
  p.vs_ref = (s.vy[0] - s.vy[1]) + 0.5 * p.r * (s.omega[0] + s.omega[1]);
  p.Ft = f.fy[0];  // t = +y: the force on i along t
  CHECK(f.fy[1] == -f.fy[0]);
  p.M_i = f.torque[0];
  p.M_j = f.torque[1];
  p.rate = rate[off];
  return p;
}

const std::vector<double> separations = {0.9e-9, 0.0, -2.485e-9, -6e-9};

}  // namespace

TEST_CASE("sliding: k_T = 8 G* a and eta_T = alpha_t sqrt(m* k_N) below the Coulomb limit") {
  const ref::Material mat;
  auto scene = sliding_scene();
  // The shear modulus and G* written out: G = 40e6 / 2.4, G* = G / 3.6.
  CHECK(mat.G_star() == doctest::Approx(40e6 / 2.4 / 3.6).epsilon(1e-15));
  for (double h0 : separations) {
    const double h = ref::head_on_h(mat.R, h0);
    const double x = mat.x_of_delta(-h);
    const double k_T = 8 * mat.G_star() * mat.a_of_x(x);
    const double eta = mat.eta_N(alpha_t, x);
    const double F_crit = mat.F_crit(mu_f, x);
    CAPTURE(h);
    // Stretches and slip speeds that keep |F_T| below a quarter of F_crit.
    const double xi_s = 0.1 * F_crit / k_T, v_c = 0.1 * F_crit / eta;
    for (double xi : {-xi_s, 0.0, 0.7 * xi_s, xi_s})
      for (double dv : {-v_c, 0.0, 0.4 * v_c})
        for (double w : {0.0, 0.3 * v_c / mat.R}) {
          const Probe p = probe(*scene, h0, xi, dv, w);
          const double expected = -k_T * xi - eta * p.vs_ref;
          CAPTURE(xi);
          CAPTURE(p.vs_ref);
          // a from two independent solvers agrees to ~1e-15; v_s is formed in
          // a different order here (a few roundings of ~v_c). 1e-12 of the
          // force scale F_crit bounds both with room; a 1 % error in k_T or
          // eta would show as >= 1e-3 F_crit.
          CHECK(std::fabs(p.Ft - expected) <= 1e-12 * F_crit);
          // Each particle feels the torque (r/2) F_T about its centre.
          CHECK(std::fabs(p.M_i - 0.5 * p.r * p.Ft) <= 4 * ref::eps * std::fabs(p.M_i));
          CHECK(p.M_j == p.M_i);
          // Sticking: the spring grows at the slip velocity.
          CHECK(std::fabs(p.rate - p.vs_ref) <= 1e-14 * (std::fabs(dv) + 0.5 + v_c));
        }
    // The spring constant alone, from the stretch dependence at v_s = 0.
    const double kT_measured =
        (probe(*scene, h0, -xi_s, 0, 0).Ft - probe(*scene, h0, xi_s, 0, 0).Ft) / (2 * xi_s);
    CHECK(kT_measured == doctest::Approx(k_T).epsilon(1e-12));
    // The force opposes the slip.
    CHECK(probe(*scene, h0, 0, v_c, 0).Ft < 0);
    CHECK(probe(*scene, h0, 0, -v_c, 0).Ft > 0);
  }
}

TEST_CASE("sliding: |F_T| never exceeds mu_f |F_ne + 2 F_C| (sweep of xi and v_s)") {
  const ref::Material mat;
  auto scene = sliding_scene();
  int n_stick = 0, n_slip = 0;
  for (double h0 : {0.98e-9, 0.9e-9, 0.0, -2.485e-9, -6e-9, -15e-9}) {
    const double h = ref::head_on_h(mat.R, h0);
    const double x = mat.x_of_delta(-h);
    const double k_T = mat.k_T(x), eta = mat.eta_N(alpha_t, x);
    const double F_crit = mat.F_crit(mu_f, x);
    CAPTURE(h);
    for (int a = -20; a <= 20; ++a)
      for (int b = -20; b <= 20; ++b) {
        const double xi = 0.25 * a * F_crit / k_T;  // up to 5 F_crit from the spring
        const double dv = 0.25 * b * F_crit / eta;  // up to 5 F_crit from the dashpot
        const Probe p = probe(*scene, h0, xi, dv, 0.0);
        const double trial = -k_T * xi - eta * p.vs_ref;
        CAPTURE(xi);
        CAPTURE(dv);
        // The limit, with 4 roundings of slack for the code's own F_crit.
        CHECK(std::fabs(p.Ft) <= F_crit * (1 + 4 * ref::eps) + 1e-12 * F_crit);
        // Away from the limit (relative 1e-9, far beyond round-off) the state
        // is unambiguous: the trial force below it, the capped force above it.
        if (std::fabs(trial) < F_crit * (1 - 1e-9)) {
          ++n_stick;
          CHECK(std::fabs(p.Ft - trial) <= 1e-12 * F_crit);
          CHECK(std::fabs(p.rate - p.vs_ref) <= 1e-14 * (std::fabs(dv) + 0.5));
        } else if (std::fabs(trial) > F_crit * (1 + 1e-9)) {
          ++n_slip;
          CHECK(std::fabs(p.Ft - std::copysign(F_crit, trial)) <= 1e-12 * F_crit);
          CHECK(p.rate == 0.0);  // slipping: the spring does not grow
        }
      }
  }
  // Both regimes were visited.
  CHECK(n_stick > 500);
  CHECK(n_slip > 5000);
}

TEST_CASE(
    "sliding: project_history truncates the spring so that the trial force sits on the limit") {
  const ref::Material mat;
  auto scene = sliding_scene();
  for (double h0 : {0.9e-9, -2.485e-9, -6e-9}) {
    const double h = ref::head_on_h(mat.R, h0);
    const double x = mat.x_of_delta(-h);
    const double k_T = mat.k_T(x), eta = mat.eta_N(alpha_t, x);
    const double F_crit = mat.F_crit(mu_f, x);
    CAPTURE(h);
    for (double xi_f : {-3.0, -1.7, 0.3, 1.2, 4.0})
      for (double dv_f : {-0.6, 0.0, 0.5}) {
        const double xi = xi_f * F_crit / k_T, dv = dv_f * F_crit / eta;
        const State s = sliding_state(mat.R, h0, dv, 0.0);
        const std::size_t off = set_contact(*scene, s, xi);
        const double vs = s.vy[0] - s.vy[1];
        const double trial = -k_T * xi - eta * vs;
        CAPTURE(xi_f);
        CAPTURE(dv_f);
        const bool slipping = std::fabs(trial) > F_crit;
        const bool changed = scene->end_step();
        CHECK(changed == slipping);
        const double xi_new = scene->history[off];
        if (!slipping) {
          CHECK(xi_new == xi);  // a sticking spring is left alone
          continue;
        }
        // xi' = -(sign(trial) F_crit + eta v_s) / k_T.
        const double xi_ref = -(std::copysign(F_crit, trial) + eta * vs) / k_T;
        // xi' is a difference of terms up to ~5 F_crit / k_T: 1e-12 of that
        // scale bounds the round-off of both sides.
        CHECK(std::fabs(xi_new - xi_ref) <= 1e-12 * (std::fabs(xi) + F_crit / k_T));
        // The trial force from the truncated spring is on the limit, with the
        // sign of the old trial force ...
        const double trial_new = -k_T * xi_new - eta * vs;
        CHECK(std::fabs(trial_new - std::copysign(F_crit, trial)) <= 1e-11 * F_crit);
        // ... and the code's force from it is the same force.
        Forces f;
        scene->compute(scene->state, scene->history.data(), f, nullptr);
        CHECK(std::fabs(f.fy[0] - std::copysign(F_crit, trial)) <= 1e-11 * F_crit);
        // Projecting again changes nothing beyond round-off.
        scene->end_step();
        CHECK(std::fabs(scene->history[off] - xi_new) <= 1e-11 * F_crit / k_T);
      }
  }
}

TEST_CASE("sliding acts only in contact") {
  auto scene = ref::free_scene(
      "  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }\n  jkr_shifted: {}\n"
      "  sliding: { mu_f: 0.3, alpha_t: 0.34 }\n");
  const double h_x = scene->profile().h_x();
  for (double h : {h_x * (1 + 1e-9), 2 * h_x, 5e-9}) {
    const State s = sliding_state(scene->medium().R_p, h, 0.5, 3e6);
    scene->state = s;
    scene->end_step();
    CHECK(scene->contacts().empty());
    Forces f;
    scene->compute(s, scene->history.data(), f, nullptr);
    CHECK(f.fx[0] != 0.0);  // in range of vdw
    CHECK(f.fy[0] == 0.0);
    CHECK(f.torque[0] == 0.0);
    CHECK(f.torque[1] == 0.0);
  }
}

TEST_CASE("sliding: at the defaults eta_T equals normal_dissipation's eta_N (MODEL.md §5)") {
  // MODEL.md sets eta_T = eta_N; the code makes alpha_t its own key with the
  // same default as alpha_f, so the two agree when both are left at defaults.
  const ref::Material mat;
  auto scene = ref::free_scene("  jkr_shifted: {}\n  normal_dissipation: {}\n  sliding: {}\n");
  const double h0 = -1e-9, h = ref::head_on_h(mat.R, h0);
  const double x = mat.x_of_delta(-h);
  const double v = 1e-3 * mat.F_crit(0.3, x) / mat.eta_N(0.34, x);  // well inside the limit
  // eta_T from the tangential response to a slip v (zero spring stretch).
  const Probe p = probe(*scene, h0, 0.0, v, 0.0);
  const double eta_T = -p.Ft / p.vs_ref;
  // eta_N from the normal response to an approach speed v.
  auto Fn = [&](double vn) {
    State s = ref::head_on(mat.R, h0);
    s.vx[0] = vn;
    scene->state = s;
    scene->end_step();
    std::fill(scene->history.begin(), scene->history.end(), 0.0);
    Forces f;
    scene->compute(s, scene->history.data(), f, nullptr);
    return -f.fx[0];
  };
  const double eta_N = (Fn(v) - Fn(-v)) / (2 * v);
  CHECK(eta_T == doctest::Approx(mat.eta_N(0.34, x)).epsilon(1e-10));
  // The normal difference cancels F_ne (~1e-9 N, identical in both) down to
  // 2 eta v ~ 6e-13 N: the rounding of each sum, ~1e-25 N, is ~1e-12 of it.
  CHECK(eta_N == doctest::Approx(eta_T).epsilon(1e-10));
}
