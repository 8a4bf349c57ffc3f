// The sweep loader on arbitrary text. It reads the base scenario the sweep
// names from a directory of the target's own, the only files an input may
// name: base.yaml (the built-in scenario) and shear.yaml (a shear cell).
#include "framework/app/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "framework/api/error.hpp"
#include "framework/config/scenario.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace coagulum::fuzz {
namespace {

const std::string& sweep_dir() {
  static const std::string dir = [] {
    const std::string d = work_dir() + "/sweep";
    std::filesystem::create_directories(d);
    std::ofstream(d + "/base.yaml") << builtin_scenario_text();
    std::ofstream(d + "/shear.yaml") << R"(scenario: shear
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid: { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain: { kind: shear_cell_2d, L: 1.5e-6, phi: 0.40, G: 1.0e6, min_gap: 1e-9 }
interactions:
  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }
  edl: { psi0: -0.010, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted: {}
  normal_dissipation: { alpha_f: 0.34 }
integrator: { kind: verlet, dt: 1e-10 }
run: { t_end: 4e-8, sample_dt: 2e-9 }
)";
    return d;
  }();
  return dir;
}

// Whether the base scenario the sweep names lies outside sweep_dir().
bool names_other_file(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return false;
  }
  if (!root.IsMap()) return false;
  const YAML::Node s = root["scenario"];
  if (!s.IsScalar()) return false;
  const std::filesystem::path p = s.Scalar();
  if (p.is_absolute()) return true;
  for (const auto& part : p)
    if (part == "..") return true;
  return false;
}

}  // namespace

int sweep(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (names_plugins(text) || names_other_file(text)) return 0;
  try {
    (void)parse_sweep(text, sweep_dir() + "/fuzz.yaml");
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace coagulum::fuzz
