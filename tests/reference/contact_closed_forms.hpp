#pragma once
// Reference values for the contact and fluid tests, written out from the closed
// forms of MODEL.md (§2, §3.1, §3.3, §5) without using the code under test: the
// material constants are the literal defaults of MODEL.md's table, the effective
// quantities are formed here, and the JKR relation delta(x) is inverted by plain
// bisection on x (the code uses Newton on x^(1/2)).
#include <cmath>
#include <memory>
#include <string>

#include "framework/engine/scene.hpp"
#include "tests/support.hpp"

namespace coagulum::test::ref {

inline constexpr double PI = 3.14159265358979323846;
inline constexpr double eps = 2.220446049250313e-16;  // double machine epsilon

// MODEL.md §1 defaults.
struct Material {
  double R = 50e-9, rho = 1050, E = 40e6, nu = 0.2, gamma = 3e-3, eta = 1.0e-3;

  double mass() const { return 4.0 / 3.0 * PI * R * R * R * rho; }
  double inertia() const { return 2.0 / 5.0 * mass() * R * R; }
  // Two equal particles (§3.3, §5).
  double R_star() const { return R * R / (R + R); }
  double E_star() const { return 1.0 / ((1 - nu * nu) / E + (1 - nu * nu) / E); }
  double shear_modulus() const { return E / (2 * (1 + nu)); }
  double G_star() const {
    const double G = shear_modulus();
    return 1.0 / ((2 - nu) / G + (2 - nu) / G);
  }
  double m_star() const { return mass() * mass() / (mass() + mass()); }
  // JKR (eqs 10, 13, 15).
  double a0() const { return std::cbrt(9 * PI * gamma * R_star() * R_star() / E_star()); }
  double delta_c() const { return a0() * a0() / (2 * std::cbrt(6.0) * R_star()); }
  double F_C() const { return 3 * PI * gamma * R_star(); }

  // eq 12: overlap as a function of x = a/a0.
  double delta_of_x(double x) const {
    return std::cbrt(6.0) * delta_c() * (2 * x * x - 4.0 / 3.0 * std::sqrt(x));
  }
  // eq 14.
  double F_ne(double x) const { return F_C() * (4 * x * x * x - 4 * std::pow(x, 1.5)); }
  // The integral of F_ne d(delta) from x_lim: with d(delta)/dx = 6^(1/3) delta_c
  // (4x - (2/3) x^(-1/2)), F_ne d(delta)/dx = 4 F_C 6^(1/3) delta_c
  // (4x^4 - (14/3) x^(5/2) + (2/3) x), whose antiderivative is
  // 4 F_C 6^(1/3) delta_c ((4/5) x^5 - (4/3) x^(7/2) + (1/3) x^2).
  double work(double x) const {
    auto prim = [](double y) {
      return 4.0 / 5.0 * std::pow(y, 5) - 4.0 / 3.0 * std::pow(y, 3.5) + 1.0 / 3.0 * y * y;
    };
    return 4 * F_C() * std::cbrt(6.0) * delta_c() * (prim(x) - prim(x_lim()));
  }
  static double x_lim() { return std::pow(2.0, -2.0 / 3.0); }
  double delta_lim() const { return delta_of_x(x_lim()); }

  // Stable-branch x for an overlap delta >= delta_lim. delta(x) increases for
  // x > 6^(-2/3), hence on [x_lim, inf): bisect until the bracket cannot shrink.
  double x_of_delta(double delta) const {
    double lo = x_lim(), hi = 2.0;
    while (delta_of_x(hi) < delta) hi *= 2;
    for (int it = 0; it < 400; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (delta_of_x(mid) < delta ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

  // §5: contact radius, normal stiffness, tangential stiffness, damping, rolling.
  double a_of_x(double x) const { return x * a0(); }
  double k_N(double x) const { return 4.0 / 3.0 * E_star() * a_of_x(x); }
  double k_T(double x) const { return 8 * G_star() * a_of_x(x); }
  double eta_N(double alpha, double x) const { return alpha * std::sqrt(m_star() * k_N(x)); }
  double k_R(double x) const { return 4 * F_C() * std::pow(x, 1.5); }
  double F_crit(double mu, double x) const { return mu * std::fabs(F_ne(x) + 2 * F_C()); }
};

// Tsuji's fit alpha(e) (§5), term by term.
inline double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * std::pow(e, 2) - 22.348 * std::pow(e, 3) +
         27.467 * std::pow(e, 4) - 18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

// A scene in the free domain with the given `interactions:` body (indented
// YAML lines), default material and fluid, not placed.
inline std::unique_ptr<Scene> free_scene(const std::string& interactions) {
  return scene_from(
      "scenario: t\nmaterial: {}\nfluid: {}\ndomain: { kind: free }\n"
      "interactions:\n" +
      interactions);
}

// Two particles: i at (xi, yi), j at distance r along angle theta.
inline State pair_state(double xi, double yi, double r, double theta) {
  State s;
  s.resize(2);
  s.x[0] = xi;
  s.y[0] = yi;
  s.x[1] = xi + r * std::cos(theta);
  s.y[1] = yi + r * std::sin(theta);
  return s;
}

// Two particles on the x axis: i at 0, j at 2R + h (n = +x, t = +y).
inline State head_on(double R, double h) {
  State s;
  s.resize(2);
  s.x[1] = 2 * R + h;
  return s;
}
// The separation the scene sees for head_on(R, h).
inline double head_on_h(double R, double h) { return (2 * R + h) - 2 * R; }

}  // namespace coagulum::test::ref
