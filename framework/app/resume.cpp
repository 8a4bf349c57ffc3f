// Resume compatibility (framework/app/resume.hpp): the checkpoint, the
// trajectory and the scenario of a run compared.
#include "framework/app/resume.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/app/run_directory.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/h5md.hpp"

namespace coagulum {

namespace {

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
    static const std::vector<std::string> ignored = {"analysis",
                                                     "run.t_end",
                                                     "run.strain_end",
                                                     "run.stop",
                                                     "run.checkpoint_every",
                                                     "run.trajectory_every"};
    std::vector<std::string> keys;
    for (const auto& kv : a) keys.push_back(kv.first.Scalar());
    for (const auto& kv : b)
      if (std::find(keys.begin(), keys.end(), kv.first.Scalar()) == keys.end())
        keys.push_back(kv.first.Scalar());
    for (const auto& k : keys) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (std::find(ignored.begin(), ignored.end(), p) != ignored.end()) continue;
      const YAML::Node x = a[k], y = b[k];
      // Keys added to a schema after a checkpoint was written: absent there,
      // they held the default, and a run that keeps the default continues.
      static const std::vector<std::pair<std::string, double>> added_later = {
          {"integrator.refine", 0.0}, {"numerics.neighbor_skin", 0.0}};
      if (!x.IsDefined() && y.IsDefined() && y.IsScalar()) {
        bool same_default = false;
        for (const auto& [key, def] : added_later)
          if (p == key) try {
              same_default = y.as<double>() == def;
            } catch (const YAML::Exception&) {
            }
        if (same_default) continue;
      }
      if (!x.IsDefined() || !y.IsDefined())
        return fmt::format("{}: {}", p, x.IsDefined() ? b_absent : "absent in the checkpoint");
      auto d = first_difference(x, y, p, b_absent);
      if (!d.empty()) return d;
    }
  }
  return {};
}

}  // namespace

Checkpoint resume_checkpoint(const Scenario& sc, const std::filesystem::path& ckpt_path,
                             const std::filesystem::path& traj_path) {
  Checkpoint c;
  try {
    c = read_checkpoint(ckpt_path.string());
  } catch (const Error& e) {
    throw Error(fmt::format("--resume: the checkpoint cannot be read: {}", e.what()));
  }
  std::string traj_id, traj_yaml;
  std::size_t traj_n = 0;
  int traj_dim = 2;
  try {
    TrajectoryReader r(traj_path.string());
    traj_id = r.run_id();
    traj_yaml = r.scenario_yaml();
    traj_n = r.particles();
    traj_dim = r.model_dimension();
  } catch (const Error& e) {
    throw Error(fmt::format("--resume: the trajectory the checkpoint continues cannot be read: {}",
                            e.what()));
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
        "--resume: the scenario differs from the one {} was written with, at {}; only run.t_end "
        "(or run.strain_end), run.stop, run.checkpoint_every, run.trajectory_every and the "
        "analysis section may change",
        ckpt_path.string(), d));
  if (traj_n != c.state.size())
    throw Error(fmt::format("--resume: {} holds {} particles, {} {}", traj_path.string(), traj_n,
                            ckpt_path.string(), c.state.size()));
  if (traj_dim != c.state.dim)
    throw Error(fmt::format("--resume: {} holds a {}D run, {} a {}D state", traj_path.string(),
                            traj_dim, ckpt_path.string(), c.state.dim));
  return c;
}

}  // namespace coagulum
