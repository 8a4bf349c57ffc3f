#pragma once
#include <cmath>

#include "framework/api/constants.hpp"
#include "framework/api/params.hpp"

namespace coagulum {

// The scene-wide constants: the particles' material (`material`) and the liquid
// (`fluid`). Particles are monodisperse disks with the mass and moment of inertia
// of spheres (MODEL.md §2).
// A default-constructed Medium holds the schemas' defaults.
struct Medium {
  double R_p;    // m
  double rho_p;  // kg m^-3
  double E;      // Pa
  double nu;     // -
  double gamma;  // J m^-2
  double eta_F;  // Pa s
  double T;      // K
  double eps_r;  // -

  Medium();
  // From the validated `material` and `fluid` sections.
  Medium(const Params& material, const Params& fluid);
  static Medium from(const Params& material, const Params& fluid) { return {material, fluid}; }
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
