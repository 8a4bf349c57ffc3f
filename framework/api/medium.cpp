#include "framework/api/medium.hpp"

namespace coagulum {

Schema Medium::material_schema() {
  Schema s;
  s.params = {
      positive("R_p", "m", 50e-9, "particle radius"),
      positive("rho_p", "kg m^-3", 1050, "particle density"),
      positive("E", "Pa", 40e6, "Young's modulus of each particle"),
      ranged("nu", "-", 0.2, -1.0, 0.5, "Poisson's ratio"),
      positive("gamma", "J m^-2", 3e-3, "JKR surface energy"),
  };
  s.params[3].max_exclusive = true;
  s.params[3].min_exclusive = true;
  return s;
}

Schema Medium::fluid_schema() {
  Schema s;
  s.params = {
      positive("eta_F", "Pa s", 1.0e-3, "dynamic viscosity of the liquid"),
      positive("T", "K", 298.15, "temperature"),
      positive("eps_r", "-", 78.5, "relative permittivity of the liquid"),
  };
  return s;
}

Medium::Medium() : Medium(Params::defaults(material_schema()), Params::defaults(fluid_schema())) {}

Medium::Medium(const Params& material, const Params& fluid)
    : R_p(material["R_p"]),
      rho_p(material["rho_p"]),
      E(material["E"]),
      nu(material["nu"]),
      gamma(material["gamma"]),
      eta_F(fluid["eta_F"]),
      T(fluid["T"]),
      eps_r(fluid["eps_r"]) {}

}  // namespace coagulum
