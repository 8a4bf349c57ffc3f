#pragma once
// The run loop behind `coagulum run`: builds the scene, samples it every
// run.sample_dt up to run.t_end into DIR/trajectory.h5 (H5MD, framework/io/h5md.hpp),
// keeps DIR/checkpoint.h5 to resume from, logs to DIR/run.log and ends with
// DIR/summary.yaml. And `coagulum analyze`, which redoes the analysis from a
// saved trajectory.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "framework/config/scenario.hpp"

namespace coagulum {

// One scalar result: `key: {value: ..., unit: ...}` in summary.yaml, with an
// optional note (why a value is missing, what it means).
struct SummaryEntry {
  using Value = std::variant<std::monostate, bool, std::int64_t, double, std::string>;
  std::string key;
  Value value;  // monostate: null
  std::string unit;
  std::string note;
};
using Summary = std::vector<SummaryEntry>;

const SummaryEntry* find_entry(const Summary& s, const std::string& key);
std::string summary_yaml(const Summary& s);
// One `key: value unit` line per entry, for the terminal.
std::string summary_text(const Summary& s);

struct RunOptions {
  std::string out_dir;     // empty: out/<scenario name>
  bool resume = false;     // continue from DIR/checkpoint.h5
  bool overwrite = false;  // replace what an earlier run left in DIR (else refused)
  bool progress = true;    // a progress bar when stderr is a terminal, else a log line every ~10 %
  bool handle_signals = true;  // SIGINT/SIGTERM: stop after the current sample with a checkpoint
  // Called after sample k is on disk (and its checkpoint, when one was due).
  std::function<void(std::size_t k)> after_sample;
};

struct RunResult {
  std::string out_dir;
  Summary summary;
  bool complete = false;  // reached run.t_end (false: stopped by a signal)
};

// A duration for progress lines: 42s, 3m07s, 2h05m ("?" when not finite).
std::string duration_text(double seconds);

// Throws Error with a message naming what failed and what was kept on disk.
// DIR is locked for the run: a second run into it is refused.
RunResult run_scenario(const Scenario& sc, const RunOptions& opt = {});

// Aggregates and kinetics recomputed from the frames of a saved trajectory,
// with the scenario stored in it (and h_bond when given).
Summary analyze_trajectory(const std::string& path, std::optional<double> h_bond = std::nullopt);

}  // namespace coagulum
