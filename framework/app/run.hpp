#pragma once
// The run loop behind `coagulum run`: builds the scene, samples it every
// run.sample_dt up to run.t_end (or until n_p has levelled off, run.stop) into DIR/trajectory.h5
// (H5MD, framework/io/h5md.hpp), keeps DIR/checkpoint.h5 to resume from, logs to DIR/run.log and
// ends with DIR/summary.yaml.
#include <cstddef>
#include <functional>
#include <string>

#include "framework/config/scenario.hpp"
#include "framework/io/summary.hpp"

namespace coagulum {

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
  bool complete = false;  // reached run.t_end or its run.stop (false: stopped by a signal)
  // Why the run ended: "t_end" (it reached run.t_end), "plateau" (n_p had
  // levelled off, run.stop) or "signal" (stopped by SIGINT or SIGTERM).
  std::string stop_reason;
};

// Throws Error with a message naming what failed and what was kept on disk.
// DIR is locked for the run: a second run into it is refused.
RunResult run_scenario(const Scenario& sc, const RunOptions& opt = {});

// The index of the last sample of a run to t_end sampled every dt: the one at
// t_end (a run to t_end > 0 has one beyond t = 0, however short).
std::size_t sample_count(double t_end, double dt);

}  // namespace coagulum
