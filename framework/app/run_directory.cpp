// The output directory of a run (framework/app/run_directory.hpp): the check,
// the lock and the refusal to replace an earlier run.
#include "framework/app/run_directory.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <random>

#include "framework/api/error.hpp"
#include "framework/app/run.hpp"
#include "framework/io/h5md.hpp"

namespace coagulum {

namespace fs = std::filesystem;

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

DirLock::DirLock(const fs::path& dir) {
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

DirLock::~DirLock() { ::close(fd_); }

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

std::string new_run_id() {
  std::random_device rd;
  std::uint64_t w[2];
  for (auto& x : w) x = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return fmt::format("{:016x}{:016x}", w[0], w[1]);
}

YAML::Node load_yaml(const std::string& text, const std::string& where) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: the stored scenario cannot be read: {}", where, e.what()));
  }
}

}  // namespace coagulum
