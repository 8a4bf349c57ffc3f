// brownian in 3D (MODEL.md §8, §9): spheres in bulk shear (lees_edwards_3d)
// with only the fluid terms and the noise. Every one of the six velocity and
// spin components relative to the flow holds kT (equipartition), there is no
// drift, and the mean-squared displacements along the gradient (y) and the
// vorticity (z), which the shear does not disperse, follow Ornstein-Fuerth
// with the Stokes-Einstein D. Expected values from the material constants.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/api/registry.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

constexpr double kR = 50e-9, kRho = 1050, kEta = 1e-3, kT_K = 298.15;
constexpr double kPi = 3.14159265358979323846, kBoltzmann = 1.380649e-23;
const double kT = kBoltzmann * kT_K;
const double kMass = 4.0 / 3.0 * kPi * kR * kR * kR * kRho, kInertia = 0.4 * kMass * kR * kR;
const double kZeta = 6 * kPi * kEta * kR, kZetaR = kPi * kEta * 8 * kR * kR * kR;
const double kTau = kMass / kZeta, kTauR = kInertia / kZetaR, kD = kT / kZeta;

using test::Mean;

void check_within(const std::string& what, const Mean& m, double expected, double inflate = 1) {
  MESSAGE(fmt::format("{}: {:.5f} (theory {:.5f}, standard error {:.5f})", what, m.mean(), expected,
                      inflate * m.se()));
  CHECK(std::abs(m.mean() - expected) <= 5 * inflate * m.se());
}

}  // namespace

namespace {

// Lees-Edwards spheres at G = 1e6 s^-1 stepped at dt with the given drag
// scheme: samples every `every` steps, displacements over windows of `win`
// steps (a whole number of samples), `windows` of them.
void check_thermal_3d(const std::string& drag, double dt, int every, int win, int windows) {
  const double G = 1e6;
  const std::string text = fmt::format(
      "scenario: thermal3d\nseed: 5\n"
      "material: {{ R_p: {:.17g}, rho_p: {:.17g} }}\nfluid: {{ eta_F: {:.17g}, T: {:.17g} }}\n"
      "domain: {{ kind: lees_edwards_3d, L: 3e-6, H: 3e-6, W: 3e-6, phi: 0.05, G: {:.17g} }}\n"
      "interactions:\n  stokes_drag: {{}}\n  fluid_torque: {{}}\n  brownian: {{}}\n"
      "integrator: {{ kind: verlet, dt: {:.17g}, drag: {} }}\nrun: {{ t_end: 1e-9 }}\n",
      kR, kRho, kEta, kT_K, G, dt, drag);
  auto c = compose(parse_scenario(text, "<thermal3d>"));
  auto in = std::move(c.integrator);
  auto scene = Scene::build(std::move(c), true);
  State& s = scene->state;
  REQUIRE(s.three_d());
  const std::size_t n = s.size();
  const Domain& dom = scene->domain();
  const double w_F = dom.fluid_rotation();
  long long step = 0;
  auto advance = [&](int k) {
    for (int q = 0; q < k; ++q) in->advance_to(*scene, static_cast<double>(++step) * dt);
  };
  advance(static_cast<int>(std::lround(20 * std::max(kTau, kTauR) / dt)));
  Mean ex, ey, ez, ewx, ewy, ewz, mz, dy2, dz2;
  const double sv = std::sqrt(kT / kMass);
  auto msd = [&](double t) { return 2 * kD * (t - kTau * (1 - std::exp(-t / kTau))); };
  const double msd_t = msd(win * dt);
  std::vector<double> y0(n), z0(n);
  for (int w = 0; w < windows; ++w) {
    for (std::size_t i = 0; i < n; ++i) {
      y0[i] = s.y[i];
      z0[i] = s.z[i];
    }
    for (int k = every; k <= win; k += every) {
      advance(every);
      for (std::size_t i = 0; i < n; ++i) {
        double ux, uy;
        dom.fluid_velocity(s.x[i], s.y[i], ux, uy);
        const double ax = s.vx[i] - ux;
        ex.add(kMass * ax * ax / kT);
        ey.add(kMass * s.vy[i] * s.vy[i] / kT);
        ez.add(kMass * s.vz[i] * s.vz[i] / kT);
        ewx.add(kInertia * s.omega_x[i] * s.omega_x[i] / kT);
        ewy.add(kInertia * s.omega_y[i] * s.omega_y[i] / kT);
        const double wr = s.omega[i] - w_F;
        ewz.add(kInertia * wr * wr / kT);
        mz.add(s.vz[i] / sv);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double dy = s.y[i] - y0[i], dz = s.z[i] - z0[i];
      dy2.add(dy * dy / msd_t);
      dz2.add(dz * dz / msd_t);
    }
  }
  MESSAGE(n << " spheres, " << step << " steps");
  // Samples 2 tau apart: the squares correlate by exp(-4), negligible.
  check_within("m (v_x - u_x)^2 / kT", ex, 1.0);
  check_within("m v_y^2 / kT", ey, 1.0);
  check_within("m v_z^2 / kT", ez, 1.0);
  check_within("I w_x^2 / kT", ewx, 1.0);
  check_within("I w_y^2 / kT", ewy, 1.0);
  check_within("I (w_z - w_F)^2 / kT", ewz, 1.0);
  // Velocities 2 tau apart correlate by exp(-2): the variance of the mean
  // grows by (1 + e^-2)/(1 - e^-2).
  check_within("<v_z> / sqrt(kT/m)", mz, 0.0,
               std::sqrt((1 + std::exp(-2.0)) / (1 - std::exp(-2.0))));
  check_within("<dy^2> / Ornstein-Fuerth", dy2, 1.0);
  check_within("<dz^2> / Ornstein-Fuerth", dz2, 1.0);
}

}  // namespace

TEST_CASE("brownian 3D: equipartition of all six components - no drift - D in y and z") {
  // dt/tau = 0.086, dt/tau_r = 0.29: the OU step samples the velocities
  // exactly at any dt; the long-time D carries the splitting's bias
  // (x/2) coth(x/2) - 1 = 6e-4 for x = dt/tau, far below the errors here.
  const double dt = 5e-11;
  const int every = static_cast<int>(std::lround(2 * kTau / dt));
  check_thermal_3d("exact", dt, every, 5 * every, 8);  // windows of about 10 tau
}

TEST_CASE("brownian 3D: drag: gjf at dt = 1.7 tau - all six components and D in y and z") {
  // dt = 1e-9 s = 1.7 tau = 5.7 tau_r: gjf gives a free particle the exact
  // velocity variance and diffusion at any dt. Samples 4 steps apart
  // (correlated by e^-6.9), windows of 100 steps (172 tau: the
  // Ornstein-Fuerth offset tau/t is 0.6 %, within the errors).
  check_thermal_3d("gjf", 1e-9, 4, 100, 6);
}
