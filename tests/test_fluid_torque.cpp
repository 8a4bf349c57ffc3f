// fluid_torque (eq 6, MODEL.md §2, §3.1): M = pi eta_F (2 R_p)^3 (omega/2 - Omega)
// = 8 pi eta_F R_p^3 (-G/2 - Omega) in the shear cell; relaxation time
// tau_rot = I / (8 pi eta_F R_p^3) = R_p^2 rho_p / (15 eta_F) = 1.75e-10 s.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/integrate/flat_state.hpp"
#include "tests/reference/contact_closed_forms.hpp"

using namespace coagulum;
namespace ref = coagulum::test::ref;

namespace {

std::unique_ptr<Scene> cell(const std::string& interactions, double G) {
  return test::scene_from(
      "scenario: t\nmaterial: {}\nfluid: {}\ndomain: { kind: shear_cell_2d, L: 12.5e-6, phi: 0.1, "
      "G: " +
      fmt::format("{:.17g}", G) + " }\ninteractions:\n" + interactions);
}

State one(double x, double y, double vx, double vy, double w) {
  State s;
  s.resize(1);
  s.x[0] = x;
  s.y[0] = y;
  s.vx[0] = vx;
  s.vy[0] = vy;
  s.omega[0] = w;
  return s;
}

Forces forces(const Scene& scene, const State& s) {
  Forces f;
  scene.compute(s, nullptr, f, nullptr);
  return f;
}

}  // namespace

TEST_CASE("fluid_torque: M = 8 pi eta_F R_p^3 (-G/2 - Omega) in the shear cell") {
  const ref::Material mat;
  const double c = ref::PI * mat.eta * std::pow(2 * mat.R, 3);  // pi eta (2R)^3 = 3.14e-24 N m s
  CHECK(c == doctest::Approx(8 * ref::PI * mat.eta * std::pow(mat.R, 3)).epsilon(1e-15));
  for (double G : {0.0, 6.4e4, 9.0e5}) {
    auto scene = cell("  fluid_torque: {}\n", G);
    REQUIRE(scene->particle_terms().size() == 1);
    CHECK(scene->particle_terms()[0]->rotational_coefficient() ==
          doctest::Approx(c).epsilon(1e-15));
    CHECK(scene->particle_terms()[0]->translational_coefficient() == 0.0);
    for (double w : {-1e7, -0.5 * G, 0.0, 3e4, 2e6})
      for (double y : {mat.R, 2e-6, 5e-6}) {
        CAPTURE(G);
        CAPTURE(w);
        const Forces f = forces(*scene, one(1e-6, y, 0.1, -0.05, w));
        // Two roundings of terms of size c (G/2 + |w|).
        CHECK(std::fabs(f.torque[0] - c * (-0.5 * G - w)) <=
              4 * ref::eps * c * (0.5 * G + std::fabs(w)));
        CHECK(f.fx[0] == 0.0);  // the torque term exerts no force
        CHECK(f.fy[0] == 0.0);
      }
  }
}

TEST_CASE("fluid_torque: the torque-free spin is half the flow's vorticity as read off the drag") {
  // The flow seen through stokes_drag: u(y) = F_x / c_v for a particle at rest.
  // Its vorticity is -du/dy; fluid_torque must vanish at half of it.
  const ref::Material mat;
  const double G = 9.0e5;
  auto scene = cell("  stokes_drag: {}\n  fluid_torque: {}\n", G);
  const double c_v = 6 * ref::PI * mat.eta * mat.R;
  const double y1 = 1e-6, y2 = 5e-6;
  const double u1 = forces(*scene, one(0, y1, 0, 0, 0)).fx[0] / c_v;
  const double u2 = forces(*scene, one(0, y2, 0, 0, 0)).fx[0] / c_v;
  const double vorticity = -(u2 - u1) / (y2 - y1);
  CHECK(vorticity == doctest::Approx(-G).epsilon(1e-12));
  const double c = 8 * ref::PI * mat.eta * std::pow(mat.R, 3);
  const Forces f = forces(*scene, one(0, y1, u1, 0, 0.5 * vorticity));
  // vorticity carries ~1e-13 relative error from the difference quotient.
  CHECK(std::fabs(f.torque[0]) <= 1e-12 * c * G);
  // And it is zero, by the same token, for every y: the local rotation is uniform.
  CHECK(std::fabs(forces(*scene, one(0, y2, u2, 0, -0.5 * G)).torque[0]) <= 4 * ref::eps * c * G);
}

TEST_CASE("fluid_torque: quiescent free domain gives M = -8 pi eta_F R_p^3 Omega") {
  const ref::Material mat;
  auto scene = ref::free_scene("  fluid_torque: {}\n");
  const Forces f = forces(*scene, one(0, 0, 0.3, 0, 4e5));
  CHECK(f.torque[0] ==
        doctest::Approx(-8 * ref::PI * mat.eta * std::pow(mat.R, 3) * 4e5).epsilon(1e-14));
}

TEST_CASE(
    "fluid_torque: tau_rot = I / (8 pi eta_F R_p^3) = 1.75e-10 s at the defaults (MODEL.md §3.1)") {
  const ref::Material mat;
  // I / (8 pi eta R^3) with I = 2/5 m R^2, m = 4/3 pi R^3 rho reduces to R^2 rho / (15 eta).
  const double tau_rot = mat.R * mat.R * mat.rho / (15 * mat.eta);
  CHECK(
      tau_rot ==
      doctest::Approx(mat.inertia() / (8 * ref::PI * mat.eta * std::pow(mat.R, 3))).epsilon(1e-14));
  CHECK(std::fabs(tau_rot - 1.75e-10) < 0.005e-10);  // MODEL.md's three digits
  // The code's, from its equations of motion: dOmega/dt = (-G/2 - Omega) / tau_rot.
  const double G = 6.4e4;
  auto scene = cell("  fluid_torque: {}\n", G);
  scene->state = one(2e-6, 1e-6, 0, 0, 3e6);
  std::vector<double> y(ode::flat_size(*scene)), ydot(ode::flat_size(*scene));
  ode::pack(*scene, y.data());
  ode::rhs(*scene, 0, y.data(), ydot.data());
  CHECK((-0.5 * G - 3e6) / ydot[4] == doctest::Approx(tau_rot).epsilon(1e-13));
  // The rotational relaxation is the faster one (MODEL.md §3.1): tau / tau_rot = 10/3.
  const double tau = 2 * mat.R * mat.R * mat.rho / (9 * mat.eta);
  CHECK(tau / tau_rot == doctest::Approx(10.0 / 3.0).epsilon(1e-14));
}
