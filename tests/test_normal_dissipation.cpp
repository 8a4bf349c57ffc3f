// normal_dissipation (MODEL.md §3.5, §5): F = alpha_f sqrt(m* k_N) v_n in
// contact, k_N = 4/3 E* a, m* = m/2; the `restitution` key through Tsuji's fit.
// Reference values from tests/reference/contact_closed_forms.hpp.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/integrate/flat_state.hpp"
#include "tests/reference/contact_closed_forms.hpp"

using namespace coagulum;
namespace ref = coagulum::test::ref;

namespace {

// A JKR-only scene (unshifted JKR, delta = -h) with dissipation keys `keys`.
std::unique_ptr<Scene> dissipative(const std::string& keys) {
  return ref::free_scene("  jkr_shifted: {}\n  normal_dissipation: {" + keys + "}\n");
}

// The normal force (> 0 repulsive) on the head-on pair at separation h, with
// normal relative velocity vn (> 0 approaching) and some tangential motion and
// spin that must not change it.
double normal_force(const Scene& scene, double h, double vn) {
  const double R = scene.medium().R_p;
  State s = ref::head_on(R, h);
  s.vx[0] = 0.5 * vn;
  s.vx[1] = -0.5 * vn;
  s.vy[0] = 0.3;
  s.vy[1] = -0.1;
  s.omega[0] = 2e6;
  s.omega[1] = -5e6;
  Forces f;
  scene.compute(s, scene.history.data(), f, nullptr);
  return -f.fx[0];  // n = +x: the force on i is -Fn n
}

const std::vector<double> separations = {0.9e-9, 0.5e-9, 0.0, -1e-9, -2.485e-9, -4e-9, -8e-9};

}  // namespace

TEST_CASE("the JKR-only scene is unshifted so that delta = -h (precondition of the references)") {
  const ref::Material mat;
  auto scene = dissipative("alpha_f: 0.34");
  // h_x = -delta(x_lim) = 3^(1/3)/3 delta_c; both sides are closed forms of the
  // same constants, so they agree to a few roundings.
  CHECK(scene->profile().h_x() == doctest::Approx(-mat.delta_lim()).epsilon(1e-13));
  CHECK(-mat.delta_lim() == doctest::Approx(std::cbrt(3.0) / 3 * mat.delta_c()).epsilon(1e-13));
}

TEST_CASE("normal_dissipation: F = F_ne + alpha_f sqrt(m* k_N) v_n at several overlaps") {
  const ref::Material mat;
  const double alpha = 0.34;
  auto scene = dissipative("alpha_f: 0.34");
  const double R = mat.R;
  for (double h0 : separations) {
    const double h = ref::head_on_h(R, h0);
    const double x = mat.x_of_delta(-h);
    const double eta =
        alpha * std::sqrt(mat.mass() / 2 * (4.0 / 3.0) * mat.E_star() * x * mat.a0());
    for (double vn : {-1.0, -0.3, 0.0, 0.2, 1.0}) {
      CAPTURE(h);
      CAPTURE(vn);
      const double expected = mat.F_ne(x) + eta * vn;
      // Round-off: the reference uses the same rounded h as the scene, and x is
      // fixed by delta to ~1e-15 relative in both solvers, so F agrees to
      // ~1e-15 F_C; 1e-12 F_C (7e-22 N) allows 1000 times that. A wrong m*, k_N
      // or alpha changes F by >= 1e-2 of the damping part (~1e-10 N at 1 m/s).
      CHECK(std::fabs(normal_force(*scene, h0, vn) - expected) <= 1e-12 * mat.F_C());
    }
    // The damping coefficient alone, from the velocity-odd part: F_ne cancels
    // exactly, leaving the roundings of the sums (~1e-25 N of ~1e-10 N).
    const double measured = (normal_force(*scene, h0, 1.0) - normal_force(*scene, h0, -1.0)) / 2;
    CHECK(measured / std::sqrt(mat.m_star() * mat.k_N(x)) == doctest::Approx(alpha).epsilon(1e-12));
  }
}

TEST_CASE("normal_dissipation acts only in contact: no velocity dependence for h >= h_x") {
  auto scene = ref::free_scene(
      "  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }\n  jkr_shifted: {}\n"
      "  normal_dissipation: { alpha_f: 0.34 }\n");
  const double h_x = scene->profile().h_x();
  for (double h : {h_x * (1 + 1e-9), 1.5 * h_x, 2e-9, 10e-9}) {
    CAPTURE(h);
    const double F0 = normal_force(*scene, h, 0.0);
    CHECK(F0 != 0.0);  // the pair is in range of vdw
    CHECK(normal_force(*scene, h, 1.0) == F0);
    CHECK(normal_force(*scene, h, -1.0) == F0);
  }
  // Just inside, the same velocity is damped.
  const double h_in = h_x * (1 - 1e-6);
  CHECK(normal_force(*scene, h_in, 1.0) > normal_force(*scene, h_in, 0.0));
}

TEST_CASE("restitution: alpha from Tsuji's fit with alpha(0.5) = 0.341") {
  const ref::Material mat;
  // MODEL.md gives alpha(0.5) to three digits.
  CHECK(std::fabs(ref::tsuji_alpha(0.5) - 0.341) < 5e-4);
  const double h = ref::head_on_h(mat.R, -1e-9);
  const double x = mat.x_of_delta(-h);
  for (double e : {0.1, 0.5, 0.9}) {
    CAPTURE(e);
    auto scene = dissipative("restitution: " + std::to_string(e));
    const double eta = (normal_force(*scene, -1e-9, 1.0) - normal_force(*scene, -1e-9, -1.0)) / 2;
    // The velocity-odd part isolates the damping to ~1e-15 relative (see
    // above); 1e-12 still rules out any other alpha (the fit changes by 0.009
    // between e = 0.5 and 0.51).
    CHECK(eta / std::sqrt(mat.m_star() * mat.k_N(x)) ==
          doctest::Approx(ref::tsuji_alpha(e)).epsilon(1e-12));
  }
  // Neither key: alpha_f = 0.34.
  auto plain = dissipative("");
  const double eta = (normal_force(*plain, -1e-9, 1.0) - normal_force(*plain, -1e-9, -1.0)) / 2;
  CHECK(eta / std::sqrt(mat.m_star() * mat.k_N(x)) == doctest::Approx(0.34).epsilon(1e-12));
}

TEST_CASE("normal_dissipation: giving both alpha_f and restitution is an error") {
  std::string message;
  try {
    dissipative("alpha_f: 0.34, restitution: 0.5");
  } catch (const Error& e) {
    message = e.what();
  }
  REQUIRE(!message.empty());
  CHECK(message.find("normal_dissipation") != std::string::npos);
  CHECK(message.find("alpha_f") != std::string::npos);
  CHECK(message.find("restitution") != std::string::npos);
}

namespace {

// A bonded head-on pair released from rest at overlap delta0, integrated with
// classical RK4 on ode::rhs. Returns {E(0) - E(T), dissipated work}, where the
// mechanical energy E = kinetic + the JKR potential and the work is the integral
// of eta(h) v_n^2, both evaluated from the reference closed forms.
struct Balance {
  double energy_lost, work, excess0;
  double h_min, h_max;
};

Balance oscillate(Scene& scene, double alpha, double delta0, double dt, int steps) {
  const ref::Material mat;
  const double m = mat.mass(), R = mat.R;
  scene.state.resize(2);
  const std::size_t n = ode::flat_size(scene);
  REQUIRE(n == 10);  // two particles, no history
  // y = [x0 x1 y0 y1 vx0 vx1 vy0 vy1 w0 w1] + the work W as an 11th entry.
  auto deriv = [&](const std::vector<double>& y, std::vector<double>& d) {
    d.assign(11, 0.0);
    ode::rhs(scene, 0, y.data(), d.data());
    const double h = (y[1] - y[0]) - 2 * R;
    const double vn = y[4] - y[5];
    d[10] = mat.eta_N(alpha, mat.x_of_delta(-h)) * vn * vn;
  };
  auto energy = [&](const std::vector<double>& y) {
    const double h = (y[1] - y[0]) - 2 * R;
    return 0.5 * m * (y[4] * y[4] + y[5] * y[5]) + mat.work(mat.x_of_delta(-h));
  };
  std::vector<double> y(11, 0.0), k1, k2, k3, k4, tmp(11);
  y[1] = 2 * R - delta0;
  const double E0 = energy(y);
  Balance b{0, 0, E0 - mat.work(1.0), 1, -1};
  for (int s = 0; s < steps; ++s) {
    deriv(y, k1);
    for (int q = 0; q < 11; ++q) tmp[q] = y[q] + 0.5 * dt * k1[q];
    deriv(tmp, k2);
    for (int q = 0; q < 11; ++q) tmp[q] = y[q] + 0.5 * dt * k2[q];
    deriv(tmp, k3);
    for (int q = 0; q < 11; ++q) tmp[q] = y[q] + dt * k3[q];
    deriv(tmp, k4);
    for (int q = 0; q < 11; ++q) y[q] += dt / 6 * (k1[q] + 2 * k2[q] + 2 * k3[q] + k4[q]);
    const double h = (y[1] - y[0]) - 2 * R;
    b.h_min = std::min(b.h_min, h);
    b.h_max = std::max(b.h_max, h);
  }
  b.energy_lost = E0 - energy(y);
  b.work = y[10];
  return b;
}

}  // namespace

TEST_CASE(
    "normal_dissipation removes energy from an oscillating bonded pair at the rate eta v_n^2") {
  const ref::Material mat;
  // Contact stiffness at the primary minimum ~ F_C/delta_c = 0.34 N/m with
  // m* = 2.7e-19 kg: omega = 1.1e9 s^-1, period 5.6e-9 s. dt = 1.4e-11 s gives
  // omega dt = 0.016; RK4's local error ~ (omega dt)^5 / 120 ~ 1e-11 per step,
  // ~1.5e-8 of the energy over the 1600 steps (4 periods).
  const double dt = 1.4e-11;
  const int steps = 1600;
  const double delta0 = mat.delta_of_x(1.0) - 0.5 * mat.delta_c();  // stretched by delta_c/2

  auto elastic = dissipative("alpha_f: 0.0");
  const Balance e = oscillate(*elastic, 0.0, delta0, dt, steps);
  auto damped = dissipative("alpha_f: 0.34");
  const Balance d = oscillate(*damped, 0.34, delta0, dt, steps);

  const double h_x = -mat.delta_lim();
  CHECK(e.h_max < h_x);  // stayed bonded throughout
  CHECK(d.h_max < h_x);
  CHECK(e.h_min < -mat.delta_of_x(1.0));  // and oscillated through the minimum
  // Without damping the integrator conserves the energy to ~1.5e-8 of the
  // excess over the minimum; 1e-6 leaves a margin of ~70.
  CHECK(std::fabs(e.energy_lost) < 1e-6 * e.excess0);
  // With damping most of the excess is gone after four periods (damping ratio
  // ~ alpha/2 = 0.17: amplitude factor exp(-0.17 * 2 pi * 4) ~ 0.01) ...
  CHECK(d.energy_lost > 0.9 * d.excess0);
  CHECK(d.energy_lost < d.excess0);
  // ... and the loss is exactly the work of eta_N v_n^2 with the reference
  // eta_N = alpha_f sqrt(m* 4/3 E* a), to the same RK4 bound (1e-6). Taking m
  // for m* would change the work by a factor ~sqrt(2).
  CHECK(d.energy_lost == doctest::Approx(d.work).epsilon(1e-6));
}
