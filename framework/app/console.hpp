#pragma once
// What a run shows and hears on the console: DIR/run.log beside the terminal's
// log, the progress bar, and SIGINT/SIGTERM as a request to stop.
#include <signal.h>
#include <spdlog/common.h>
#include <spdlog/fwd.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace coagulum {

// A duration for progress lines: 42s, 3m07s, 2h05m ("?" when not finite).
std::string duration_text(double seconds);

// Adds DIR/run.log to the default logger for the lifetime of a run; the
// console keeps the level it had.
class LogScope {
 public:
  LogScope(const std::string& path, bool append);
  ~LogScope();
  LogScope(const LogScope&) = delete;
  LogScope& operator=(const LogScope&) = delete;
  // Writes to run.log only.
  spdlog::logger& file() { return *file_only_; }

 private:
  std::shared_ptr<spdlog::logger> previous_, both_, file_only_;
  spdlog::sink_ptr file_;
  std::vector<std::pair<spdlog::sink_ptr, spdlog::level::level_enum>> saved_;
};

// The progress bar on a terminal, a log line every ~10 % elsewhere (always in
// run.log). With a shear rate G > 0 (a run whose length is given in strain
// units) it shows the strain G t as well as the time.
class Progress {
 public:
  Progress(bool enabled, LogScope& log, double t0, double t_end, std::uint64_t steps0,
           double G = 0);
  void update(double t, std::uint64_t steps, bool last);
  // Ends the bar's line before something else is printed.
  void interrupt();

 private:
  bool bar_, lines_;
  LogScope& log_;
  double t0_, t_end_;
  std::uint64_t steps0_;
  double G_;
  std::chrono::steady_clock::time_point start_, drawn_{};
  int next_decile_;
  bool shown_ = false;
};

// While active, SIGINT and SIGTERM are recorded instead of ending the program
// (a second one ends it at once), so that a run can stop after the current
// sample with a checkpoint.
class SignalScope {
 public:
  explicit SignalScope(bool active);
  ~SignalScope();
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;
  // The signal received since the scope began, 0 if none.
  int received() const;

 private:
  bool active_;
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace coagulum
