#pragma once
// The analysis of a run: what it takes from the scenario and the scene, the
// aggregate and kinetics entries of the summary, and `coagulum analyze`.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "framework/analysis/analysis.hpp"
#include "framework/io/summary.hpp"

namespace coagulum {

class Scene;
struct Scenario;

// What the analysis of a run needs from its scenario and scene.
struct AnalysisSetup {
  BondGeometry bonds;
  KineticsParams params;
  KineticsInputs inputs;
  bool kinetics_applicable = false;
  std::string why_not;
};

// The bond threshold is analysis.h_bond, else the separation h_x below which a
// pair is in contact (0 without a contact model); h_bond_override wins over both.
AnalysisSetup analysis_setup(const Scenario& sc, const Scene& scene, std::size_t n,
                             std::optional<double> h_bond_override);

// The entries for the final aggregates and, where they apply, the kinetics
// of MODEL.md §4 computed from the series (why not, where they do not).
void add_kinetics(SummaryBuilder& b, const AnalysisSetup& a,
                  const std::vector<SeriesPoint>& series);

// Aggregates and kinetics recomputed from the frames of a saved trajectory,
// with the scenario stored in it (and h_bond when given).
Summary analyze_trajectory(const std::string& path, std::optional<double> h_bond = std::nullopt);

}  // namespace coagulum
