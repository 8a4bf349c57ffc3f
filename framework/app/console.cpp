// The console of a run (framework/app/console.hpp): the run.log sink, the
// progress bar and the stop signals.
#include "framework/app/console.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "framework/api/error.hpp"

namespace coagulum {

// ---------------------------------------------------------------- logging

LogScope::LogScope(const std::string& path, bool append) {
  previous_ = spdlog::default_logger();
  try {
    file_ = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, !append);
  } catch (const spdlog::spdlog_ex& e) {
    throw Error(fmt::format("{}: cannot open the log file: {}", path, e.what()));
  }
  file_->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  const auto console_level = previous_->level();
  const auto file_level = std::min(console_level, spdlog::level::info);
  file_->set_level(file_level);
  std::vector<spdlog::sink_ptr> sinks = previous_->sinks();
  for (auto& s : sinks) {
    saved_.emplace_back(s, s->level());
    s->set_level(std::max(s->level(), console_level));
  }
  sinks.push_back(file_);
  both_ = std::make_shared<spdlog::logger>(previous_->name(), sinks.begin(), sinks.end());
  both_->set_level(file_level);
  both_->flush_on(spdlog::level::info);
  file_only_ = std::make_shared<spdlog::logger>("run.log", file_);
  file_only_->set_level(file_level);
  file_only_->flush_on(spdlog::level::info);
  spdlog::set_default_logger(both_);
}

LogScope::~LogScope() {
  for (auto& [s, l] : saved_) s->set_level(l);
  spdlog::set_default_logger(previous_);
}

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto t = static_cast<long long>(std::llround(s));
  if (t < 60) return fmt::format("{}s", t);
  if (t < 3600) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
}

// ---------------------------------------------------------------- progress

Progress::Progress(bool enabled, LogScope& log, double t0, double t_end, std::uint64_t steps0,
                   double G)
    : bar_(enabled && ::isatty(STDERR_FILENO)),
      lines_(enabled && !bar_),
      log_(log),
      t0_(t0),
      t_end_(t_end),
      steps0_(steps0),
      G_(G),
      start_(std::chrono::steady_clock::now()),
      next_decile_(static_cast<int>(std::floor(10 * t0 / t_end)) + 1) {}

void Progress::update(double t, std::uint64_t steps, bool last) {
  const auto now = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double frac = t_end_ > 0 ? std::min(1.0, t / t_end_) : 1.0;
  const double sim_rate = wall > 0 ? (t - t0_) / wall : 0;
  const double step_rate = wall > 0 ? static_cast<double>(steps - steps0_) / wall : 0;
  const double eta = sim_rate > 0 ? (t_end_ - t) / sim_rate : NAN;
  const std::string strain =
      G_ > 0 ? fmt::format("strain = {:.4g} / {:.4g}  ", G_ * t, G_ * t_end_) : std::string();
  const std::string text =
      fmt::format("{}t = {:.3e} / {:.3e} s  {:.3g} s/s  {:.3g} steps/s  ETA {}", strain, t, t_end_,
                  sim_rate, step_rate, duration_text(eta));
  const int decile = static_cast<int>(std::floor(10 * frac + 1e-9));
  const bool log_now = decile >= next_decile_ || last;
  if (log_now) {
    next_decile_ = decile + 1;
    const std::string line = fmt::format("{:3.0f}%  {}", 100 * frac, text);
    if (lines_ && wall >= 2.0)  // a run of a moment needs no progress report
      spdlog::info("{}", line);
    else
      log_.file().info("{}", line);
  }
  if (bar_ && (last || now - drawn_ > std::chrono::milliseconds(200))) {
    drawn_ = now;
    const int width = 30, fill = static_cast<int>(width * frac);
    fmt::print(stderr, "\r[{}{}] {:5.1f}%  {} \033[K", std::string(fill, '#'),
               std::string(width - fill, '.'), 100 * frac, text);
    if (last) fmt::print(stderr, "\n");
    std::fflush(stderr);
    shown_ = !last;
  }
}

void Progress::interrupt() {
  if (shown_) fmt::print(stderr, "\n");
  shown_ = false;
}

// ---------------------------------------------------------------- signals

namespace {

std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int sig) {
  g_stop_signal.store(sig);
  std::signal(sig, SIG_DFL);  // a second one ends the program at once
}

}  // namespace

SignalScope::SignalScope(bool active) : active_(active) {
  g_stop_signal.store(0);
  if (!active_) return;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

SignalScope::~SignalScope() {
  if (!active_) return;
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

int SignalScope::received() const { return g_stop_signal.load(); }

}  // namespace coagulum
