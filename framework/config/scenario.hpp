#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/api/medium.hpp"
#include "framework/api/params.hpp"

namespace coagulum {

// A validated scenario: every section checked against its schema, defaults
// filled in, plug-in names resolved in the registry.
struct Scenario {
  std::string source;  // the file it came from ("<built-in>" for the default)
  std::string name;
  std::uint64_t seed = 1;
  Params material, fluid;
  Medium medium;
  std::string domain_kind;
  Params domain;
  std::vector<std::pair<std::string, Params>> interactions;  // in file order
  std::string integrator_kind;
  Params integrator;
  // run.t_end and run.sample_dt in seconds; where the file gives them in strain
  // units (run.strain_end, run.sample_strain: G t), converted with the domain's
  // shear rate, and both are kept (and written into resolved_yaml).
  Params run;
  // run.stop: when a run ends before run.t_end because n_p has levelled off
  // (plateau_window in seconds, plateau_strain converted to it); empty when
  // the file has no run.stop.
  std::optional<Params> run_stop;
  Params analysis;  // the kinetic analysis (MODEL.md §4)
  Params numerics;  // how the forces are evaluated
  // How the scene starts (MODEL.md §10): initial.kind random (the domain's
  // placement), file (a given configuration; initial.file an absolute path)
  // or seeded (random placement around seed aggregates). Empty when the
  // scenario has no `initial` section: then random.
  Params initial;
  std::vector<std::string> plugin_libraries;  // as resolved paths
  // The whole scenario with defaults filled in, as YAML text (doubles to 17
  // digits): itself a valid scenario that loads to this one. YAML::Load gives
  // the tree.
  std::string resolved_yaml;

  bool has_interaction(const std::string& name) const;
  const Params& interaction(const std::string& name) const;
};

// Reads, overrides (`--set a.b=v`) and validates a scenario. All problems are
// collected and thrown as one Error, each line naming file:line, key path and
// what was expected.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides = {});

// The most bytes a scenario or sweep file may hold (4 MiB): such files are a
// few kilobytes, and the YAML tree of a larger one takes hundreds of times its
// size in memory.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{4} << 20;

// The text of a scenario or sweep file (`what` names it in messages), at most
// kMaxInputFileBytes; reads no further, so an endless stream (/dev/zero) ends.
std::string read_input_file(const std::string& path, const std::string& what);

// The default scenario built into the program (scenarios/two_particles.yaml).
const char* builtin_scenario_text();

// Schemas of the fixed sections, for `coagulum plugins` and the docs.
Schema run_schema();
// The keys of `run` in strain units (strain_end, sample_strain), each given in
// place of a key of run_schema(); and the keys of run.stop.
Schema run_strain_schema();
Schema run_stop_schema();
Schema analysis_schema();
Schema numerics_schema();
// The keys of the `initial` section for one initial.kind (random, file, seeded).
Schema initial_schema(const std::string& kind);
// The `integrator` section's own key, `kind` (the integrator plug-in's keys
// follow it), with the integrator a scenario that leaves the section out runs.
Schema integrator_section_schema();

}  // namespace coagulum
