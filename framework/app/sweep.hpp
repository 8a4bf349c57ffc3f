#pragma once
// `coagulum sweep SWEEP.yaml`: parametric studies. A sweep file names a base
// scenario, overrides common to every run, blocks of points (a grid of values
// per key, or a list of override sets) and seeds per point; the plan is the
// ordered list of runs (points x seeds), each with its own directory under the
// sweep's output directory, written as `coagulum run` writes one. A finished
// run leaves DIR/runs/<point>/seed=<n>/sweep-run.yaml and is skipped when the
// sweep is launched again; a failed one is recorded with its error.
// DIR/results.csv holds one row per run and one aggregate row per point. The
// distribution over MPI ranks lives outside the core (cli/mpi/).
#include <spdlog/logger.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace coagulum {

struct SweepPoint {
  // The point's own overrides (block `set` and grid/list values), as
  // (key path, value text); every key is a column of results.csv.
  std::vector<std::pair<std::string, std::string>> overrides;
  std::string name;  // directory name, from the overrides
};

struct SweepRun {
  std::size_t point = 0;
  std::uint64_t seed = 0;
  std::string dir;  // relative to the sweep's output directory
};

struct SweepPlan {
  std::string source;               // the sweep file
  std::string name;                 // `sweep:`
  std::string scenario;             // the base scenario file (resolved against the sweep file)
  std::vector<std::string> common;  // "key=value" for every run (file `set`, then --set)
  std::vector<std::string> keys;    // every point key, in order of first appearance
  // The base scenario's value (with the common overrides) of each key; empty
  // where the base has none.
  std::vector<std::string> base_values;
  std::vector<SweepPoint> points;
  std::vector<SweepRun> runs;  // points x seeds, point-major, in file order

  // Every override of run i, for load_scenario: common, the point's, the seed.
  std::vector<std::string> sets(std::size_t i) const;
  // Run i's value of keys[k]: the point's override or else the base's.
  std::string value(std::size_t i, std::size_t k) const;
};

// Reads and validates a sweep file; `extra_sets` are applied to every run
// after the file's own `set`. All problems are thrown as one Error, each line
// naming file:line:column, key and reason.
SweepPlan load_sweep(const std::string& path, const std::vector<std::string>& extra_sets = {});
SweepPlan parse_sweep(const std::string& text, const std::string& source,
                      const std::vector<std::string>& extra_sets = {});

enum class SweepStatus {
  pending,      // not run yet (or stopped before its end)
  ok,           // complete, t_c reached
  not_reached,  // complete, n_p had not levelled off: no t_c (the run is fine)
  failed,       // the scenario did not validate or the run stopped with an error
  stopped,      // stopped by a signal; never recorded as finished
};
const char* status_name(SweepStatus s);

// The quantities results.csv reports per run, in column order.
inline constexpr std::array<const char*, 8> kSweepQuantities = {
    "N", "t_reached", "k11", "k11_smoluchowski", "beta", "t_c", "t_c11", "Pe"};

struct SweepRecord {
  SweepStatus status = SweepStatus::pending;
  std::string error;  // why it failed (failed), why t_c is missing (not_reached)
  // Why a finished run ended (its summary's stop_reason): "t_end" or
  // "plateau" (run.stop); empty when it did not finish.
  std::string stop;
  double wall_s = 0;  // wall time of the run (all its sessions)
  std::array<std::optional<double>, kSweepQuantities.size()> values{};
  std::vector<std::string> sets;  // what the run was made with (to tell a stale record)
};

// The record as YAML (DIR/sweep-run.yaml, and the message a rank reports);
// doubles round-trip exactly.
std::string record_yaml(const SweepRecord& r);
SweepRecord parse_record(const std::string& yaml);

struct SweepOptions {
  std::string out_dir;        // empty: out/sweeps/<sweep name>
  bool retry_failed = false;  // run failed runs again (default: keep their record)
  bool progress = false;      // each run's own progress log lines
};

// The state of one sweep: the plan, what is known of every run, results.csv.
// record() and the queue are safe to call from several threads.
class Sweep {
 public:
  Sweep(SweepPlan plan, SweepOptions opt, std::shared_ptr<spdlog::logger> log);

  const SweepPlan& plan() const { return plan_; }
  const std::string& out_dir() const { return out_; }
  std::size_t size() const { return plan_.runs.size(); }

  // Reads the records of runs finished by earlier launches and queues the
  // rest; writes results.csv. Only the process that writes results calls it.
  void scan();
  // The next queued run, or nothing when the queue is empty or stop() was called.
  std::optional<std::size_t> take();
  void stop();
  bool stopped() const;

  // Runs run i in its directory (continuing its checkpoint when it has one),
  // writes its record and returns it; never throws for the run's own failure.
  SweepRecord execute(std::size_t i) const;
  // Stores a finished run's record, rewrites results.csv, logs progress
  // (`who`: where it ran, for the log).
  void record(std::size_t i, const SweepRecord& r, const std::string& who = {});
  void write_results() const;

  std::size_t count(SweepStatus s) const;
  // 0: every run finished, none failed; 3: some failed; 130: stopped or
  // runs left.
  int exit_code() const;
  // One line: how many runs ended how, where results.csv is.
  void log_summary() const;
  spdlog::logger& log() const { return *log_; }

 private:
  SweepPlan plan_;
  SweepOptions opt_;
  std::string out_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<SweepRecord> records_;
  std::vector<std::size_t> queue_;
  std::size_t next_ = 0;
  std::size_t done_before_ = 0, done_now_ = 0;
  bool stop_ = false;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
};

// results.csv: the header and rows for the given records.
std::string results_csv(const SweepPlan& plan, const std::vector<SweepRecord>& records);

// The whole sweep on this process, one run after another.
int run_sweep_serial(Sweep& sweep);

}  // namespace coagulum
