#include "framework/app/runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <pwd.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "framework/analysis/analysis.hpp"
#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/scene.hpp"
#include "framework/io/h5md.hpp"

namespace coagulum {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- summary

const SummaryEntry* find_entry(const Summary& s, const std::string& key) {
  for (const auto& e : s)
    if (e.key == key) return &e;
  return nullptr;
}

namespace {

void emit_value(YAML::Emitter& out, const SummaryEntry::Value& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          out << YAML::Null;
        else
          out << x;
      },
      v);
}

std::string value_text(const SummaryEntry::Value& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          return "null";
        else if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, double>)
          return fmt::format("{:.6g}", x);
        else if constexpr (std::is_same_v<T, std::string>)
          return x;
        else
          return fmt::format("{}", x);
      },
      v);
}

}  // namespace

std::string summary_yaml(const Summary& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  for (const auto& e : s) {
    out << YAML::Key << e.key << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "value" << YAML::Value;
    emit_value(out, e.value);
    out << YAML::Key << "unit" << YAML::Value << e.unit;
    if (!e.note.empty()) out << YAML::Key << "note" << YAML::Value << e.note;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string summary_text(const Summary& s) {
  std::string t;
  for (const auto& e : s) {
    t += fmt::format("{}: {}", e.key, value_text(e.value));
    if (!e.unit.empty() && e.unit != "-") t += " " + e.unit;
    if (!e.note.empty()) t += fmt::format("  ({})", e.note);
    t += "\n";
  }
  return t;
}

namespace {

class SummaryBuilder {
 public:
  void add(std::string key, SummaryEntry::Value v, std::string unit, std::string note = {}) {
    if (const double* d = std::get_if<double>(&v); d && !std::isfinite(*d)) {
      note = std::string(std::isnan(*d) ? "undefined" : "infinite") +
             (note.empty() ? "" : "; " + note);
      v = std::monostate{};
    }
    s_.push_back({std::move(key), std::move(v), std::move(unit), std::move(note)});
  }
  void count(std::string key, std::uint64_t n, std::string note = {}) {
    add(std::move(key), static_cast<std::int64_t>(n), "-", std::move(note));
  }
  Summary take() { return std::move(s_); }

 private:
  Summary s_;
};

// What the analysis of a run needs from its scenario and scene.
struct AnalysisSetup {
  BondGeometry bonds;
  KineticsParams params;
  KineticsInputs inputs;
  bool kinetics_applicable = false;
  std::string why_not;
};

AnalysisSetup analysis_setup(const Scenario& sc, const Scene& scene, std::size_t n,
                             std::optional<double> h_bond_override) {
  AnalysisSetup a;
  const Domain& d = scene.domain();
  const double h_x = scene.profile().h_x();
  double h_bond = std::isfinite(h_x) ? h_x : 0.0;
  if (sc.analysis.has("h_bond")) h_bond = sc.analysis["h_bond"];
  if (h_bond_override) h_bond = *h_bond_override;
  a.bonds = {sc.medium.R_p, h_bond, d.periodic_x(), d.Lx()};
  a.params = KineticsParams(sc.analysis);
  a.inputs = {n, d.area(), sc.medium.R_p, sc.medium.eta_F, d.shear_rate(), sc.medium.kT()};
  if (!(d.area() > 0))
    a.why_not = fmt::format(
        "domain '{}' is unbounded: without an area and a shear flow the coagulation kinetics of "
        "MODEL.md §4 (k11, beta, t_c, t_c11, Pe) do not apply",
        sc.domain_kind);
  else if (n < 2)
    a.why_not = "fewer than two particles";
  else
    a.kinetics_applicable = true;
  return a;
}

void add_kinetics(SummaryBuilder& b, const AnalysisSetup& a,
                  const std::vector<SeriesPoint>& series) {
  b.add("h_bond", a.bonds.h_bond, "m", "bond threshold on the surface gap");
  if (!series.empty()) {
    const ClusterStats& last = series.back().s;
    b.count("n_p", last.n_p, "final: particles in aggregates of two or more");
    b.count("n_p2", last.n_p2, "final: particles in doublets");
    b.count("n_aggregates", last.n_aggregates, "final");
    b.count("largest_aggregate", last.largest, "final");
  }
  if (!a.kinetics_applicable) {
    b.add("kinetics_applicable", false, "-", a.why_not);
    return;
  }
  Kinetics k;
  try {
    k = analyze_kinetics(series, a.inputs, a.params);
  } catch (const Error& e) {
    b.add("kinetics_applicable", false, "-", fmt::format("the analysis failed: {}", e.what()));
    return;
  }
  b.add("kinetics_applicable", true, "-");
  b.add("r11_max", k.r11_max, "s^-1", "half the largest smoothed d n_p2/dt");
  b.add("t_r11_max", k.t_r11_max, "s");
  b.add("smooth_window", k.smooth_window_used, "s", "width of the d n_p2/dt smoother used");
  b.add("k11", k.k11, "m^3 s^-1", "eq 21-22");
  b.add("beta", k.beta, "m^2 s^-1", "2 A_T r11_max / N^2");
  b.add("t_c_reached", k.t_c_reached, "-", k.t_c_reached ? "" : k.t_c_note);
  if (k.t_c_reached) {
    b.add("t_c", k.t_c, "s", "two-line construction");
  } else {
    b.add("t_c", std::monostate{}, "s", "not reached");
    b.add("t_c_provisional", k.t_c, "s",
          "intersection of the lines fitted so far; not the coagulation time");
  }
  b.add("t_c11", k.t_c11, "s", "eq 25");
  b.add("Pe", k.Pe, "-", "3 pi R_p^3 eta_F G / k_B T");
  b.add("k11_smoluchowski", k.k11_smoluchowski, "m^3 s^-1", "eq 24");
  b.add("beta_2d", k.beta_2d, "m^2 s^-1", "4 G R_p^2");
  b.add("lag_a", k.lag_a, "-", "lag line n_p = a + b t");
  b.add("lag_b", k.lag_b, "s^-1");
  b.add("growth_a", k.growth_a, "-", "growth line n_p = a + b t");
  b.add("growth_b", k.growth_b, "s^-1");
}

// ---------------------------------------------------------------- logging

// Adds DIR/run.log to the default logger for the lifetime of a run; the
// console keeps the level it had.
class LogScope {
 public:
  LogScope(const std::string& path, bool append) {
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
  ~LogScope() {
    for (auto& [s, l] : saved_) s->set_level(l);
    spdlog::set_default_logger(previous_);
  }
  LogScope(const LogScope&) = delete;
  LogScope& operator=(const LogScope&) = delete;
  spdlog::logger& file() { return *file_only_; }

 private:
  std::shared_ptr<spdlog::logger> previous_, both_, file_only_;
  std::shared_ptr<spdlog::sinks::basic_file_sink_mt> file_;
  std::vector<std::pair<spdlog::sink_ptr, spdlog::level::level_enum>> saved_;
};

}  // namespace

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto t = static_cast<long long>(std::llround(s));
  if (t < 60) return fmt::format("{}s", t);
  if (t < 3600) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
}

namespace {

// The progress bar on a terminal, a log line every ~10 % elsewhere (always in
// run.log).
class Progress {
 public:
  Progress(bool enabled, LogScope& log, double t0, double t_end, std::uint64_t steps0)
      : bar_(enabled && ::isatty(STDERR_FILENO)),
        lines_(enabled && !bar_),
        log_(log),
        t0_(t0),
        t_end_(t_end),
        steps0_(steps0),
        start_(std::chrono::steady_clock::now()),
        next_decile_(static_cast<int>(std::floor(10 * t0 / t_end)) + 1) {}

  void update(double t, std::uint64_t steps, bool last) {
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double frac = t_end_ > 0 ? std::min(1.0, t / t_end_) : 1.0;
    const double sim_rate = wall > 0 ? (t - t0_) / wall : 0;
    const double step_rate = wall > 0 ? static_cast<double>(steps - steps0_) / wall : 0;
    const double eta = sim_rate > 0 ? (t_end_ - t) / sim_rate : NAN;
    const std::string text =
        fmt::format("t = {:.3e} / {:.3e} s  {:.3g} s/s  {:.3g} steps/s  ETA {}", t, t_end_,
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
  // Ends the bar's line before something else is printed.
  void interrupt() {
    if (shown_) fmt::print(stderr, "\n");
    shown_ = false;
  }

 private:
  bool bar_, lines_;
  LogScope& log_;
  double t0_, t_end_;
  std::uint64_t steps0_;
  std::chrono::steady_clock::time_point start_, drawn_{};
  int next_decile_;
  bool shown_ = false;
};

// ---------------------------------------------------------------- signals

std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int sig) {
  g_stop_signal.store(sig);
  std::signal(sig, SIG_DFL);  // a second one ends the program at once
}

class SignalScope {
 public:
  explicit SignalScope(bool active) : active_(active) {
    g_stop_signal.store(0);
    if (!active_) return;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalScope() {
    if (!active_) return;
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  bool active_;
  struct sigaction old_int_ {
  }, old_term_{};
};

// ---------------------------------------------------------------- helpers

// Whether p exists; a path that cannot be looked at (a symlink loop, a
// directory we may not enter) is an Error naming it.
bool present(const fs::path& p) {
  std::error_code ec;
  const bool e = fs::exists(p, ec);
  if (ec) throw Error(fmt::format("{}: {}", p.string(), ec.message()));
  return e;
}

void prepare_directory(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(fmt::format("the output directory {} exists and is not a directory", dir.string()));
  fs::create_directories(dir, ec);
  if (ec)
    throw Error(
        fmt::format("cannot create the output directory {}: {}", dir.string(), ec.message()));
  // A probe, so that a directory we may not write to is reported as such and
  // before any work is done.
  const fs::path probe = dir / ".coagulum-write-test";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw Error(fmt::format("cannot write to the output directory {}: {}", dir.string(),
                            std::strerror(errno)));
  ::close(fd);
  fs::remove(probe, ec);
}

// DIR/.lock, locked (flock) for the whole run and holding the pid of the
// process that runs there: a second run into the same directory is refused
// before it reads or writes anything else there.
class DirLock {
 public:
  explicit DirLock(const fs::path& dir) {
    const fs::path path = dir / ".lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw Error(fmt::format("cannot write to the output directory {}: {}", dir.string(),
                              std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      if (err == EWOULDBLOCK) {
        char buf[32] = {};
        const ssize_t got = ::pread(fd_, buf, sizeof buf - 1, 0);
        ::close(fd_);
        const std::string pid = got > 0 ? std::string(buf, static_cast<std::size_t>(got)) : "";
        throw Error(fmt::format(
            "the output directory {} is in use by another run{} ({} is locked): wait for that "
            "run to end, or choose another --out",
            dir.string(), pid.empty() ? "" : fmt::format(" of process {}", pid), path.string()));
      }
      // A file system without locks: the run goes on unguarded.
      spdlog::warn("{}: cannot lock ({}); nothing stops a second run into {}", path.string(),
                   std::strerror(err), dir.string());
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd_, 0) != 0 ||
        ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
      spdlog::debug("{}: cannot record the pid: {}", path.string(), std::strerror(errno));
  }
  ~DirLock() { ::close(fd_); }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

// 128 random bits, made when a run is created and kept by its trajectory and
// every checkpoint, so that a resume can tell files of different runs apart.
std::string new_run_id() {
  std::random_device rd;
  std::uint64_t w[2];
  for (auto& x : w) x = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return fmt::format("{:016x}{:016x}", w[0], w[1]);
}

int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// The first place where two resolved scenarios differ, ignoring what a resumed
// run may change: the run's end and output cadence, and the analysis. a is
// the checkpoint's; b_absent says where a key only a has is missing.
std::string first_difference(const YAML::Node& a, const YAML::Node& b, const std::string& path,
                             const char* b_absent = "absent now") {
  auto here = [&](const std::string& what) {
    return fmt::format("{}{}", path.empty() ? "(top level)" : path, what);
  };
  if (a.Type() != b.Type()) return here(": differs");
  if (a.IsScalar()) {
    if (a.Scalar() == b.Scalar()) return {};
    try {
      if (a.as<double>() == b.as<double>()) return {};
    } catch (const YAML::Exception&) {
    }
    return here(fmt::format(" = {} (checkpoint: {})", b.Scalar(), a.Scalar()));
  }
  if (a.IsSequence()) {
    if (a.size() != b.size()) return here(": differs in length");
    for (std::size_t k = 0; k < a.size(); ++k) {
      auto d = first_difference(a[k], b[k], fmt::format("{}[{}]", path, k), b_absent);
      if (!d.empty()) return d;
    }
    return {};
  }
  if (a.IsMap()) {
    static const std::vector<std::string> ignored = {
        "analysis", "run.t_end", "run.checkpoint_every", "run.trajectory_every"};
    std::vector<std::string> keys;
    for (const auto& kv : a) keys.push_back(kv.first.Scalar());
    for (const auto& kv : b)
      if (std::find(keys.begin(), keys.end(), kv.first.Scalar()) == keys.end())
        keys.push_back(kv.first.Scalar());
    for (const auto& k : keys) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (std::find(ignored.begin(), ignored.end(), p) != ignored.end()) continue;
      const YAML::Node x = a[k], y = b[k];
      if (!x.IsDefined() || !y.IsDefined())
        return fmt::format("{}: {}", p, x.IsDefined() ? b_absent : "absent in the checkpoint");
      auto d = first_difference(x, y, p, b_absent);
      if (!d.empty()) return d;
    }
  }
  return {};
}

// The index of the last sample: the one at t_end (a run to t_end > 0 has one
// beyond t = 0, however short).
std::size_t sample_count(double t_end, double dt) {
  const auto n = static_cast<std::size_t>(std::max(0.0, std::ceil(t_end / dt - 1e-9)));
  return t_end > 0 ? std::max<std::size_t>(n, 1) : n;
}
std::size_t sample_count(const Scenario& sc) {
  return sample_count(sc.run["t_end"], sc.run["sample_dt"]);
}
// Samples lie on the grid k sample_dt, so that a run continued to a later
// t_end samples at the very times one longer run would; the last one is at
// t_end when t_end is off the grid.
double sample_time(const Scenario& sc, std::size_t k) {
  const double t_end = sc.run["t_end"], dt = sc.run["sample_dt"];
  const double t = static_cast<double>(k) * dt;
  if (k < sample_count(sc) || std::abs(t - t_end) <= 1e-9 * dt) return t;
  return t_end;
}

// Round-off in sample times: a state this close to run.t_end has reached it.
double time_tolerance(const Scenario& sc) {
  return 1e-9 * std::min<double>(sc.run["sample_dt"], sc.run["t_end"]);
}

YAML::Node load_yaml(const std::string& text, const std::string& where) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: the stored scenario cannot be read: {}", where, e.what()));
  }
}

// A fresh run replaces what an earlier one left in its directory only when
// told to (--overwrite); an unfinished run is continued with --resume.
void refuse_to_replace(const fs::path& dir, bool overwrite) {
  if (overwrite) return;
  const fs::path traj = dir / "trajectory.h5", ckpt = dir / "checkpoint.h5",
                 summary = dir / "summary.yaml";
  if (present(ckpt)) {
    std::size_t wanted = 0, have = 0;
    double t = 0;
    try {
      const Checkpoint c = read_checkpoint(ckpt.string());
      const YAML::Node run = load_yaml(c.scenario_yaml, ckpt.string())["run"];
      wanted = sample_count(run["t_end"].as<double>(), run["sample_dt"].as<double>()) + 1;
      have = c.samples;
      t = c.state.t;
    } catch (const std::exception& e) {
      if (present(traj))
        throw Error(fmt::format(
            "{} holds a run whose checkpoint cannot be read: {}; --overwrite to start afresh "
            "(its trajectory {} is then lost), or choose another --out",
            dir.string(), e.what(), traj.string()));
    }
    if (have < wanted)
      throw Error(fmt::format(
          "{} holds an unfinished run (checkpoint at t = {:.6g} s, sample {} of {}): continue it "
          "with --resume, or --overwrite to start afresh (or choose another --out)",
          dir.string(), t, have, wanted));
  }
  std::string found;
  for (const auto& f : {traj, ckpt, summary})
    if (present(f)) found += (found.empty() ? "" : ", ") + f.filename().string();
  if (!found.empty())
    throw Error(fmt::format(
        "{} holds the results of an earlier run ({}): --overwrite replaces them, or choose "
        "another --out",
        dir.string(), found));
}

// Why a particle state is not one a run can be in (empty when it is): a
// centre outside the domain, a value that is not finite, two centres closer
// than R_p (far deeper than any contact gets).
std::string state_problem(const Scene& scene, const State& s, double R_p) {
  const Domain& d = scene.domain();
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) ||
        !std::isfinite(s.vy[i]) || !std::isfinite(s.omega[i]))
      return fmt::format(
          "particle {} has a value that is not finite (x = {}, y = {}, vx = {}, "
          "vy = {}, omega = {})",
          i, s.x[i], s.y[i], s.vx[i], s.vy[i], s.omega[i]);
    if (!d.contains(s.x[i], s.y[i]))
      return fmt::format("particle {} at (x, y) = ({:.6g}, {:.6g}) m is outside the domain", i,
                         s.x[i], s.y[i]);
  }
  // Sorted by x (wrapped, with the images of the first R_p beyond the period),
  // each centre needs comparing only with those less than R_p further on.
  const double L = d.periodic_x() ? d.Lx() : 0;
  std::vector<std::pair<double, std::size_t>> by_x;
  by_x.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = L > 0 ? s.x[i] - L * std::floor(s.x[i] / L) : s.x[i];
    by_x.emplace_back(x, i);
    if (L > 0 && x < R_p) by_x.emplace_back(x + L, i);
  }
  std::sort(by_x.begin(), by_x.end());
  for (std::size_t a = 0; a < by_x.size(); ++a)
    for (std::size_t b = a + 1; b < by_x.size() && by_x[b].first - by_x[a].first < R_p; ++b) {
      const std::size_t i = by_x[a].second, j = by_x[b].second;
      if (i == j) continue;
      double dx, dy;
      scene.separation(s, i, j, dx, dy);
      if (const double r = std::hypot(dx, dy); r < R_p)
        return fmt::format(
            "particles {} and {} are {:.6g} m apart, centre to centre, less than R_p = {:.6g} m",
            std::min(i, j), std::max(i, j), r, R_p);
    }
  return {};
}

// A particle centre outside the domain (or not finite): what to report.
std::string escape_problem(const Scenario& sc, const Scene& scene, const State& s) {
  const Domain& d = scene.domain();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.x[i], y = s.y[i];
    if (std::isfinite(x) && std::isfinite(y) && d.contains(x, y)) continue;
    std::string where = "outside the domain";
    for (const Wall& w : d.walls())
      if (!(w.side * (y - w.y) >= 0)) where = fmt::format("beyond the wall at y = {:.6g} m", w.y);
    if (!std::isfinite(x) || !std::isfinite(y)) where = "not finite";
    return fmt::format(
        "particle {} left the domain by t = {:.6g} s: its centre (x, y) = ({:.6g}, {:.6g}) m is "
        "{} ({})",
        i, s.t, x, y, where,
        sc.has_interaction("hydration_wall") || d.walls().empty()
            ? "a smaller time step (integrator) may keep it in"
            : "nothing keeps particles off the walls without the `hydration_wall` interaction: "
              "add it to interactions, or take a smaller time step (integrator)");
  }
  return {};
}

}  // namespace

// ---------------------------------------------------------------- run

namespace {

RunResult run_in(const Scenario& sc, const RunOptions& opt) {
  if (opt.resume && opt.overwrite)
    throw Error("--resume and --overwrite exclude each other: continue the run, or replace it");
  const fs::path dir = opt.out_dir.empty() ? fs::path("out") / sc.name : fs::path(opt.out_dir);
  const fs::path traj_path = dir / "trajectory.h5", ckpt_path = dir / "checkpoint.h5",
                 summary_path = dir / "summary.yaml";
  if (opt.resume && !present(ckpt_path))
    throw Error(
        fmt::format("--resume: there is no checkpoint {} to continue from", ckpt_path.string()));
  prepare_directory(dir);
  const DirLock lock(dir);
  std::optional<Checkpoint> restored;
  std::string run_id;
  if (opt.resume) {
    try {
      restored = read_checkpoint(ckpt_path.string());
    } catch (const Error& e) {
      throw Error(fmt::format("--resume: the checkpoint cannot be read: {}", e.what()));
    }
    const Checkpoint& c = *restored;
    std::string traj_id, traj_yaml;
    std::size_t traj_n = 0;
    try {
      TrajectoryReader r(traj_path.string());
      traj_id = r.run_id();
      traj_yaml = r.scenario_yaml();
      traj_n = r.particles();
    } catch (const Error& e) {
      throw Error(fmt::format(
          "--resume: the trajectory the checkpoint continues cannot be read: {}", e.what()));
    }
    if (traj_id != c.run_id)
      throw Error(fmt::format(
          "--resume: {} and {} are not of the same run (run id {} and {}): one of them was "
          "replaced; --overwrite starts the run afresh",
          traj_path.string(), ckpt_path.string(), traj_id.empty() ? "none" : traj_id,
          c.run_id.empty() ? "none" : c.run_id));
    const YAML::Node saved = load_yaml(c.scenario_yaml, ckpt_path.string());
    if (const auto d = first_difference(saved, load_yaml(traj_yaml, traj_path.string()), "",
                                        "absent in the trajectory");
        !d.empty())
      throw Error(fmt::format(
          "--resume: the scenario stored in {} differs from the one in {}, at {}: they are not of "
          "the same run; --overwrite starts the run afresh",
          traj_path.string(), ckpt_path.string(), d));
    if (const auto d = first_difference(saved, YAML::Load(sc.resolved_yaml), ""); !d.empty())
      throw Error(fmt::format(
          "--resume: the scenario differs from the one {} was written with, at {}; only run.t_end, "
          "run.checkpoint_every, run.trajectory_every and the analysis section may change",
          ckpt_path.string(), d));
    if (traj_n != c.state.size())
      throw Error(fmt::format("--resume: {} holds {} particles, {} {}", traj_path.string(), traj_n,
                              ckpt_path.string(), c.state.size()));
    run_id = c.run_id;
  } else {
    refuse_to_replace(dir, opt.overwrite);
    run_id = new_run_id();
  }
  LogScope log((dir / "run.log").string(), opt.resume);
  SignalScope signals(opt.handle_signals);

  auto scene = Scene::build(compose(sc), !opt.resume);
  auto integrator =
      Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  const std::string scenario_yaml = sc.resolved_yaml;
  const std::size_t n_samples = sample_count(sc);
  const auto checkpoint_every = static_cast<std::size_t>(sc.run["checkpoint_every"]);
  const auto trajectory_every = static_cast<std::size_t>(sc.run["trajectory_every"]);
  const int threads = thread_count();

  std::vector<SeriesPoint> series;
  std::size_t next = 0;  // index of the next sample
  std::uint64_t steps_base = 0, rhs_base = 0;
  double wall_before = 0;
  std::unique_ptr<TrajectoryWriter> writer;

  if (opt.resume) {
    Checkpoint& c = *restored;
    if (c.threads != threads)
      spdlog::warn(
          "the checkpoint was written with {} threads, this run has {}: it continues exactly only "
          "at the same thread count (otherwise to round-off)",
          c.threads, threads);
    if (c.samples > n_samples + 1)
      throw Error(
          fmt::format("--resume: the checkpoint holds {} samples, beyond run.t_end = {:g} s "
                      "({} samples)",
                      c.samples, static_cast<double>(sc.run["t_end"]), n_samples + 1));
    if (const double t_end = sc.run["t_end"]; c.state.t > t_end + time_tolerance(sc))
      throw Error(
          fmt::format("--resume: the checkpoint is at t = {:.9g} s, beyond run.t_end = "
                      "{:.9g} s",
                      c.state.t, t_end));
    if (const auto why = state_problem(*scene, c.state, sc.medium.R_p); !why.empty())
      throw Error(fmt::format("--resume: the checkpoint {} holds a state no run can be in: {}",
                              ckpt_path.string(), why));
    scene->state = c.state;
    scene->restore_contacts(std::move(c.contacts), std::move(c.history));
    integrator->restore_state(c.integrator_state, c.steps);
    steps_base = c.steps - integrator->steps();
    rhs_base = c.rhs_evaluations - scene->rhs_evaluations();
    wall_before = c.wall_s;
    series = std::move(c.series);
    next = c.samples;
    writer = TrajectoryWriter::reopen(traj_path.string(), c.samples, c.frames, scenario_yaml);
    spdlog::info("{}: resuming at t = {:.6g} s (sample {} of {}) from {}", sc.name, c.state.t,
                 c.samples, n_samples + 1, ckpt_path.string());
  } else {
    // What an earlier run left here goes before the new trajectory is made:
    // never a new trajectory beside an old checkpoint.
    for (const auto& f : {ckpt_path, summary_path}) {
      std::error_code ec;
      fs::remove(f, ec);
      if (ec)
        throw Error(
            fmt::format("{}: cannot remove it to start afresh: {}", f.string(), ec.message()));
    }
    TrajectoryHeader h;
    h.particles = scene->state.size();
    h.periodic_x = scene->domain().periodic_x();
    h.Lx = scene->domain().Lx();
    h.Ly = h.periodic_x && h.Lx > 0 ? scene->domain().area() / h.Lx : 0;
    h.scenario_yaml = scenario_yaml;
    h.run_id = run_id;
    if (const char* u = std::getenv("USER"); u && *u)
      h.author = u;
    else if (const passwd* pw = ::getpwuid(::getuid()); pw && pw->pw_name)
      h.author = pw->pw_name;
    writer = std::make_unique<TrajectoryWriter>(traj_path.string(), h);
  }
  const std::size_t n = scene->state.size();
  const AnalysisSetup analysis = analysis_setup(sc, *scene, n, std::nullopt);
  spdlog::info("{}: {} particles, integrator {}, to t = {:g} s in {} samples; output in {}",
               sc.name, n, sc.integrator_kind, static_cast<double>(sc.run["t_end"]), n_samples,
               dir.string());
  log.file().info("run id {}", run_id.empty() ? "none (files of an earlier version)" : run_id);

  auto steps = [&] { return steps_base + integrator->steps(); };
  auto rhs = [&] { return rhs_base + scene->rhs_evaluations(); };
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] {
    return wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto checkpoint = [&](std::size_t samples) {
    Checkpoint c;
    c.run_id = run_id;
    c.scenario_yaml = scenario_yaml;
    c.integrator_kind = sc.integrator_kind;
    c.threads = threads;
    c.samples = samples;
    c.frames = writer->frames();
    c.steps = steps();
    c.rhs_evaluations = rhs();
    c.wall_s = wall();
    c.state = scene->state;
    c.contacts = scene->contacts();
    c.history = scene->history;
    c.integrator_state = integrator->save_state();
    c.series = series;
    write_checkpoint(ckpt_path.string(), c);
  };
  auto kept = [&] {
    return fmt::format("{} keeps samples 0..{} and stays readable", traj_path.string(),
                       static_cast<long long>(writer->samples()) - 1);
  };

  Progress progress(opt.progress, log, scene->state.t, sc.run["t_end"], steps());
  std::vector<int> labels;
  bool stopped = false;
  double output_s = 0;  // this session's wall time in analysis and output
  for (std::size_t k = next; k <= n_samples; ++k) {
    const double t = sample_time(sc, k);
    if (k > 0) {
      try {
        integrator->advance_to(*scene, t);
      } catch (const std::exception& e) {
        progress.interrupt();
        writer->close();
        throw Error(fmt::format("the integration stopped before t = {:.6g} s: {}; {}", t, e.what(),
                                kept()));
      }
    }
    if (const auto why = escape_problem(sc, *scene, scene->state); !why.empty()) {
      progress.interrupt();
      writer->close();
      throw Error(fmt::format("the run stops before sample {}: {}; {}", k, why, kept()));
    }
    const auto output_start = std::chrono::steady_clock::now();
    const ClusterStats stats =
        find_aggregates(scene->state.x, scene->state.y, analysis.bonds, &labels);
    series.push_back({t, stats});
    const auto step = static_cast<std::int64_t>(steps());
    try {
      if (k % trajectory_every == 0 || k == n_samples)
        writer->append_frame(step, t, scene->state, labels);
      writer->append_observables(step, t, stats);
      writer->commit();
    } catch (const Error& e) {
      progress.interrupt();
      std::error_code ec;
      const std::string msg = fmt::format(
          "writing sample {} (t = {:.6g} s) failed, the run stops: {}; {}{}", k, t, e.what(),
          kept(),
          fs::exists(ckpt_path, ec) ? "; --resume continues from the last checkpoint once the "
                                      "problem is fixed"
                                    : "");
      writer->close();
      throw Error(msg);
    }
    const bool last = k == n_samples;
    const bool stop = g_stop_signal.load() != 0;
    if (last || stop || (k + 1) % checkpoint_every == 0) {
      try {
        checkpoint(k + 1);
      } catch (const Error& e) {
        progress.interrupt();
        writer->close();
        throw Error(fmt::format("the run stops: {}; {}; the previous checkpoint, if any, is intact",
                                e.what(), kept()));
      }
    }
    output_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - output_start).count();
    if (opt.after_sample) opt.after_sample(k);
    progress.update(t, steps(), last);
    if (stop && !last) {
      progress.interrupt();
      spdlog::warn(
          "stopped by signal {} at t = {:.6g} s (sample {}); checkpoint written: continue "
          "with --resume",
          g_stop_signal.load(), t, k);
      stopped = true;
      break;
    }
  }
  writer->close();

  const State& s = scene->state;
  const double t_end = sc.run["t_end"];
  if (!stopped && !(std::abs(s.t - t_end) <= time_tolerance(sc)))
    throw Error(fmt::format("the run ended at t = {:.9g} s, not at run.t_end = {:.9g} s; {}", s.t,
                            t_end, kept()));
  const double wall_s = wall();
  SummaryBuilder b;
  b.add("scenario", std::string(sc.name), "-");
  b.add("complete", !stopped, "-", stopped ? "stopped by a signal; continue with --resume" : "");
  b.count("N", n, "particles");
  b.add("t_end", static_cast<double>(sc.run["t_end"]), "s");
  b.add("t_reached", s.t, "s", "simulated time reached");
  b.count("samples", series.size());
  b.count("steps", steps(), "accepted integrator steps");
  b.count("rhs_evaluations", rhs());
  b.add("wall_time", wall_s, "s");
  b.add("output_time", output_s, "s",
        "of it, in the per-sample analysis, trajectory and checkpoints (this session)");
  b.add("sim_rate", wall_s > 0 ? s.t / wall_s : NAN, "s s^-1", "simulated per wall second");
  b.add("steps_per_s", wall_s > 0 ? static_cast<double>(steps()) / wall_s : NAN, "s^-1");
  b.count("threads", static_cast<std::uint64_t>(threads));
  b.count("contacts", scene->contacts().size(), "final");
  if (n == 2) {
    double dx, dy;
    scene->separation(s, 0, 1, dx, dy);
    b.add("final_gap", std::hypot(dx, dy) - 2 * sc.medium.R_p, "m", "surface gap of the pair");
    b.add("bonded", !series.empty() && series.back().s.n_p == 2, "-",
          "the pair ends bonded (captured)");
    b.add("E_kin", scene->kinetic_energy(s) / sc.medium.kT(), "kT");
    b.add("E_pot", scene->potential_energy(s) / sc.medium.kT(), "kT");
  }
  add_kinetics(b, analysis, series);
  RunResult r;
  r.out_dir = dir.string();
  r.summary = b.take();
  r.complete = !stopped;
  {
    const std::string tmp = summary_path.string() + ".tmp";
    std::ofstream out(tmp);
    // The scenario's name is in the `scenario` entry, emitted as YAML.
    out << "# coagulum " << COAGULUM_VERSION << ": results of a run\n" << summary_yaml(r.summary);
    out.close();
    std::error_code ec;
    if (!out || (fs::rename(tmp, summary_path, ec), ec))
      throw Error(fmt::format("{}: cannot write the summary{}", summary_path.string(),
                              ec ? ": " + ec.message() : ""));
  }
  log.file().info("finished: {} samples, t = {:.6g} s, {} steps, {:.3f} s wall", series.size(), s.t,
                  steps(), wall_s);
  log.file().info("summary:\n{}", summary_text(r.summary));
  return r;
}

}  // namespace

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  try {
    return run_in(sc, opt);
  } catch (const fs::filesystem_error& e) {
    // The output directory's paths: the path and the reason, not a crash.
    throw Error(fmt::format("{}: {}", e.path1().string(), e.code().message()));
  }
}

// ---------------------------------------------------------------- analyze

Summary analyze_trajectory(const std::string& path, std::optional<double> h_bond) {
  TrajectoryReader in(path);
  const Scenario sc = parse_scenario(in.scenario_yaml(), path + ":/parameters/scenario_yaml");
  auto scene = Scene::build(compose(sc), false);
  const AnalysisSetup a = analysis_setup(sc, *scene, in.particles(), h_bond);
  const auto times = in.frame_times();
  std::vector<SeriesPoint> series;
  Eigen::ArrayXd x, y;
  for (std::size_t k = 0; k < in.frames(); ++k) {
    in.positions(k, x, y);
    series.push_back({times[k], find_aggregates(x, y, a.bonds)});
  }
  SummaryBuilder b;
  b.add("scenario", std::string(sc.name), "-");
  b.count("N", in.particles(), "particles");
  b.count("frames", in.frames(), "particle frames analysed");
  b.add("t_reached", times.empty() ? 0.0 : times.back(), "s", "time of the last frame");
  if (in.frames() < in.samples())
    b.add("sampling", std::string("coarser"), "-",
          fmt::format("{} frames of {} samples: the kinetics come from the frames only",
                      in.frames(), in.samples()));
  add_kinetics(b, a, series);
  return b.take();
}

}  // namespace coagulum
