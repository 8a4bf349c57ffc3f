// stokes_drag (eq 5, MODEL.md §2, §3.1): F = 6 pi eta_F R_p (v_F(y) - v) with
// the shear cell's flow v_F = (G (y - R_p), 0); relaxation time
// tau = m / (6 pi eta_F R_p) = 2 R_p^2 rho_p / (9 eta_F) = 5.8e-10 s at the defaults.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "framework/integrate/flat_state.hpp"
#include "tests/reference/contact_closed_forms.hpp"

using namespace coagulum;
namespace ref = coagulum::test::ref;

namespace {

std::unique_ptr<Scene> cell(const std::string& interactions, double G,
                            const std::string& material = "{}", const std::string& fluid = "{}") {
  return test::scene_from("scenario: t\nmaterial: " + material + "\nfluid: " + fluid +
                          "\ndomain: { kind: shear_cell_2d, L: 12.5e-6, phi: 0.1, G: " +
                          fmt::format("{:.17g}", G) + " }\ninteractions:\n" + interactions);
}

// One particle at (x, y) with velocity (vx, vy) and spin w.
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

TEST_CASE("stokes_drag: F = 6 pi eta_F R_p (v_F(y) - v) in the shear cell") {
  const ref::Material mat;
  const double c = 6 * ref::PI * mat.eta * mat.R;  // 9.42e-10 N s/m
  for (double G : {6.4e4, 9.0e5}) {
    auto scene = cell("  stokes_drag: {}\n", G);
    REQUIRE(scene->particle_terms().size() == 1);
    CHECK(scene->particle_terms()[0]->translational_coefficient() ==
          doctest::Approx(c).epsilon(1e-15));
    CHECK(scene->particle_terms()[0]->rotational_coefficient() == 0.0);
    const double H = 6.25e-6;
    for (double y : {mat.R, 2 * mat.R, 0.3 * H, 0.5 * H, H - mat.R})
      for (double vx : {-0.05, 0.0, 0.2})
        for (double vy : {-0.1, 0.0, 0.03}) {
          CAPTURE(G);
          CAPTURE(y);
          const State s = one(1e-6, y, vx, vy, 1e6);
          const Forces f = forces(*scene, s);
          const double u = G * (y - mat.R);  // zero velocity at y0 = R_p
          // Three roundings of terms of size c (|u| + |v|).
          const double tol = 8 * ref::eps * c * (std::fabs(u) + std::fabs(vx) + std::fabs(vy));
          CHECK(std::fabs(f.fx[0] - c * (u - vx)) <= tol);
          CHECK(std::fabs(f.fy[0] - c * (0 - vy)) <= tol);
          CHECK(f.torque[0] == 0.0);  // drag exerts no torque
        }
  }
}

TEST_CASE("stokes_drag: quiescent free domain gives F = -6 pi eta_F R_p v") {
  const ref::Material mat;
  const double c = 6 * ref::PI * mat.eta * mat.R;
  auto scene = ref::free_scene("  stokes_drag: {}\n");
  const State s = one(3e-7, -2e-7, 0.4, -0.25, 0);
  const Forces f = forces(*scene, s);
  CHECK(f.fx[0] == doctest::Approx(-c * 0.4).epsilon(1e-14));
  CHECK(f.fy[0] == doctest::Approx(c * 0.25).epsilon(1e-14));
}

TEST_CASE(
    "shear cell: a particle moving with the flow and spinning at -G/2 feels no drag and no "
    "torque") {
  const ref::Material mat;
  for (double G : {6.4e4, 9.0e5}) {
    auto scene = cell("  stokes_drag: {}\n  fluid_torque: {}\n", G);
    for (double y : {mat.R, 1e-6, 3.1e-6, 6.25e-6 - mat.R}) {
      CAPTURE(y);
      const double u = G * (y - mat.R);
      const Forces f = forces(*scene, one(7e-6, y, u, 0, -0.5 * G));
      // Exact cancellation up to the rounding of u: a few eps of c |u|.
      CHECK(std::fabs(f.fx[0]) <= 4 * ref::eps * 6 * ref::PI * mat.eta * mat.R * std::fabs(u));
      CHECK(f.fy[0] == 0.0);
      CHECK(std::fabs(f.torque[0]) <=
            4 * ref::eps * 8 * ref::PI * mat.eta * std::pow(mat.R, 3) * 0.5 * G);
    }
    // The same particle lagging the flow by 1 % is dragged forward.
    const double y = 3.1e-6, u = G * (y - mat.R);
    CHECK(forces(*scene, one(7e-6, y, 0.99 * u, 0, -0.5 * G)).fx[0] > 0);
  }
}

TEST_CASE("stokes_drag: tau = m / (6 pi eta_F R_p) = 5.8e-10 s at the defaults (MODEL.md §3.1)") {
  const ref::Material mat;
  // m / (6 pi eta R) with m = 4/3 pi R^3 rho reduces to 2 R^2 rho / (9 eta).
  const double tau = 2 * mat.R * mat.R * mat.rho / (9 * mat.eta);
  CHECK(tau == doctest::Approx(mat.mass() / (6 * ref::PI * mat.eta * mat.R)).epsilon(1e-14));
  CHECK(std::fabs(tau - 5.8e-10) < 0.05e-10);  // MODEL.md's two digits
  // The code's relaxation time, from its equations of motion: dv/dt = -(v - u)/tau.
  auto scene = cell("  stokes_drag: {}\n", 6.4e4);
  scene->state = one(2e-6, 1e-6, 0.3, -0.2, 0);
  std::vector<double> y(ode::flat_size(*scene)), ydot(ode::flat_size(*scene));
  ode::pack(*scene, y.data());
  ode::rhs(*scene, 0, y.data(), ydot.data());
  const double u = 6.4e4 * (1e-6 - mat.R);
  // rhs divides the drag by the mass: two more roundings.
  CHECK(-(0.3 - u) / ydot[2] == doctest::Approx(tau).epsilon(1e-13));
  CHECK(-(-0.2) / ydot[3] == doctest::Approx(tau).epsilon(1e-13));
}

TEST_CASE("stokes_drag: tau scales as 2 R_p^2 rho_p / (9 eta_F) for other materials and fluids") {
  for (auto [R, rho, eta] : {std::tuple{100e-9, 1050.0, 1e-3}, std::tuple{20e-9, 2200.0, 2.5e-3}}) {
    const std::string mat = fmt::format("{{ R_p: {:.17g}, rho_p: {:.17g} }}", R, rho);
    const std::string fl = fmt::format("{{ eta_F: {:.17g} }}", eta);
    auto scene = cell("  stokes_drag: {}\n", 0.0, mat, fl);
    scene->state = one(2e-6, 1e-6, 0.0, 0.5, 0);
    std::vector<double> y(ode::flat_size(*scene)), ydot(ode::flat_size(*scene));
    ode::pack(*scene, y.data());
    ode::rhs(*scene, 0, y.data(), ydot.data());
    CAPTURE(R);
    CHECK(-0.5 / ydot[3] == doctest::Approx(2 * R * R * rho / (9 * eta)).epsilon(1e-13));
  }
}
