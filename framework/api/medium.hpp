#pragma once
#include <cmath>

#include "framework/api/constants.hpp"
#include "framework/api/params.hpp"

namespace coagulum {

// The scene-wide constants: the particles' material (`material`) and the liquid
// (`fluid`). Particles are monodisperse disks with the mass and moment of inertia
// of spheres (MODEL.md §2).
struct Medium {
  double R_p = 50e-9;     // m
  double rho_p = 1050;    // kg m^-3
  double E = 40e6;        // Pa
  double nu = 0.2;        // -
  double gamma = 3e-3;    // J m^-2
  double eta_F = 1.0e-3;  // Pa s
  double T = 298.15;      // K
  double eps_r = 78.5;    // -

  static Medium from(const Params& material, const Params& fluid);
  static Schema material_schema();
  static Schema fluid_schema();

  double kT() const { return k_B * T; }
  double mass() const { return 4.0 / 3.0 * pi * R_p * R_p * R_p * rho_p; }
  double inertia() const { return 0.4 * mass() * R_p * R_p; }
  // Pair effective quantities for two equal particles (MODEL.md §3.3, §5).
  double R_star() const { return 0.5 * R_p; }
  double E_star() const { return E / (2.0 * (1.0 - nu * nu)); }
  double G_star() const { return E / (2.0 * (1.0 + nu)) / (2.0 * (2.0 - nu)); }
  double m_star() const { return 0.5 * mass(); }
};

}  // namespace coagulum
