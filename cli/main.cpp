// coagulum: the command line.
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "cli/mpi/sweep_mpi.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/app/analyze.hpp"
#include "framework/app/inspect.hpp"
#include "framework/app/pec.hpp"
#include "framework/app/run.hpp"
#include "framework/app/sweep.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"
#include "framework/io/summary.hpp"

using namespace coagulum;

namespace {

// Exit status of a command line the program cannot parse (EX_USAGE).
constexpr int kUsageError = 64;

Scenario load(const std::string& file, const std::vector<std::string>& sets) {
  if (file.empty())
    return parse_scenario(builtin_scenario_text(), "<built-in two_particles>", sets);
  return load_scenario(file, sets);
}

// A key's default as the listing shows it: the value, or "required", or
// "optional" for a key that may be left out and then has none.
std::string fmt_default(const ParamSpec& p) {
  if (p.default_value) return fmt::format("{:g}", *p.default_value);
  return p.optional ? "optional" : "required";
}
std::string fmt_default(const StringSpec& s) {
  if (s.default_value) return *s.default_value;
  return s.optional ? "optional" : "required";
}

// A key's meaning, with the key that may be given in its place.
std::string meaning(const ParamSpec& p, bool markdown) {
  if (p.alternative.empty()) return p.doc;
  return markdown ? fmt::format("{}; or give `{}` instead, not both", p.doc, p.alternative)
                  : fmt::format("{}; or give {} instead, not both", p.doc, p.alternative);
}

// The names a string key takes.
std::string names(const StringSpec& s) {
  if (s.allowed.empty()) return "any name";
  std::string r;
  for (const auto& n : s.allowed) r += (r.empty() ? "" : ", ") + n;
  return r;
}

void print_plugins(bool markdown) {
  for (const PluginInfo* p : Registry::global().all()) {
    const Schema& schema = p->schema;
    if (markdown) {
      fmt::print("## `{}`\n\n{} — *{}*, {}\n\n", p->name, p->doc, kind_name(p->kind), p->origin);
      if (!p->requires_plugins.empty()) {
        std::string r;
        for (const auto& q : p->requires_plugins) r += (r.empty() ? "`" : ", `") + q + "`";
        fmt::print("Needs {} in the same scene.\n\n", r);
      }
      if (schema.params.empty() && schema.strings.empty()) {
        fmt::print("No parameters.\n\n");
        continue;
      }
      fmt::print("| key | unit | default | range | meaning |\n| --- | --- | --- | --- | --- |\n");
      for (const auto& s : schema.params)
        fmt::print("| `{}` | {} | {} | {} | {} |\n", s.name, s.unit, fmt_default(s), s.range_text(),
                   meaning(s, true));
      for (const auto& s : schema.strings)
        fmt::print("| `{}` | name | {} | {} | {} |\n", s.name, fmt_default(s), names(s), s.doc);
      fmt::print("\n");
    } else {
      fmt::print("{}  [{}; {}]\n  {}\n", p->name, kind_name(p->kind), p->origin, p->doc);
      if (!p->requires_plugins.empty()) {
        std::string r;
        for (const auto& q : p->requires_plugins) r += (r.empty() ? "" : ", ") + q;
        fmt::print("  needs: {}\n", r);
      }
      for (const auto& s : schema.params)
        fmt::print("    {:<12} {:<8} {:<10} {:<14} {}\n", s.name, s.unit, fmt_default(s),
                   s.range_text(), meaning(s, false));
      for (const auto& s : schema.strings)
        fmt::print("    {:<12} {:<8} {:<10} {:<14} {}\n", s.name, "name", fmt_default(s), names(s),
                   s.doc);
    }
  }
}

int run(const Scenario& sc, const RunOptions& opt) {
  const RunResult r = run_scenario(sc, opt);
  fmt::print("{}", summary_text(r.summary));
  spdlog::info("results in {}: trajectory.h5, summary.yaml, run.log", r.out_dir);
  return r.complete ? 0 : 130;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coagulum: DEM of shear-induced coagulation of colloidal dispersions"};
  app.set_version_flag("--version", COAGULUM_VERSION);
  bool verbose = false, quiet = false;
  app.add_flag("-v,--verbose", verbose, "log more");
  app.add_flag("-q,--quiet", quiet, "log errors only, no progress bar");
  app.require_subcommand(1);
  app.fallthrough();

  // A plug-in library runs code when it is loaded, so it is loaded only with consent.
  PluginTrust trust;
  auto add_trust = [&](CLI::App* c) {
    c->add_flag("--allow-plugins", trust.any,
                "load every plug-in library the scenario names (each runs its code)");
    c->add_option("--plugin-dir", trust.dirs,
                  "load the plug-in libraries that lie in or below DIR (repeatable; also "
                  "COAGULUM_PLUGIN_DIRS)")
        ->allow_extra_args(false)
        ->check(CLI::ExistingDirectory);
  };

  std::string file;
  std::vector<std::string> sets;
  auto add_common = [&](CLI::App* c, bool file_required) {
    auto* o = c->add_option("FILE", file, "scenario YAML (default: the built-in two_particles)");
    if (file_required) o->required();
    c->add_option("--set", sets, "override a key: --set interactions.edl.psi0=-0.03")->take_all();
    add_trust(c);
  };

  auto* c_validate = app.add_subcommand("validate", "check a scenario and report every problem");
  add_common(c_validate, true);
  auto* c_plugins =
      app.add_subcommand("plugins", "list every registered plug-in and its parameters");
  bool markdown = false;
  std::vector<std::string> libs;
  c_plugins->add_flag("--markdown", markdown, "print as a Markdown reference");
  c_plugins->add_option("--load", libs, "also load these plug-in libraries (consents to them)");
  auto* c_curve =
      app.add_subcommand("force-curve", "tabulate h U F of the pair normal interaction");
  add_common(c_curve, false);
  double h_min = -4e-9, h_max = 10e-9;
  long long n = 1000;
  c_curve->add_option("--h-min", h_min, "smallest separation (m)");
  c_curve->add_option("--h-max", h_max, "largest separation (m)");
  c_curve->add_option("--n", n, "number of points");
  auto* c_barrier = app.add_subcommand("barrier", "report the barrier, JKR join and Pe_c of eq 1");
  add_common(c_barrier, false);
  auto* c_run = app.add_subcommand("run", "integrate the scene to run.t_end");
  add_common(c_run, false);
  RunOptions run_opt;
  c_run->add_option("--out", run_opt.out_dir, "output directory (default: out/<scenario name>)");
  auto* o_resume = c_run->add_flag("--resume", run_opt.resume,
                                   "continue from the checkpoint in the output directory");
  c_run
      ->add_flag("--overwrite", run_opt.overwrite,
                 "replace the results of an earlier run in the output directory")
      ->excludes(o_resume);
  auto* c_analyze =
      app.add_subcommand("analyze", "recompute aggregates and kinetics from a saved trajectory");
  std::string traj;
  std::optional<double> bond_threshold;
  c_analyze->add_option("TRAJ", traj, "trajectory.h5 written by coagulum run")->required();
  c_analyze->add_option("--bond-threshold", bond_threshold,
                        "bonded below this surface gap (m; default: the scenario's h_bond)");
  add_trust(c_analyze);
  auto* c_pec = app.add_subcommand("pec", "find the critical Peclet number by bisection (Fig. 2)");
  add_common(c_pec, false);
  PecOptions pec_opt;
  c_pec->add_option("--tol", pec_opt.rel_tol, "relative width of the final bracket");
  c_pec->add_option("--bracket", pec_opt.bracket,
                    "first bracket: theory (1 - this, 1 + 0.618 this)");
  c_pec->add_option("--t-max", pec_opt.t_max, "longest simulated time of one trial (s)");

  auto* c_sweep = app.add_subcommand(
      "sweep", "run every point x seed of a sweep file (under mpirun: shared out across ranks)");
  std::string sweep_file;
  SweepOptions sweep_opt;
  bool dry_run = false;
  c_sweep->add_option("SWEEP", sweep_file, "sweep YAML (docs/sweeps.md)")->required();
  c_sweep->add_option("--set", sets, "override a scenario key in every run")->take_all();
  c_sweep->add_option("--out", sweep_opt.out_dir,
                      "output directory (default: out/sweeps/<sweep name>)");
  c_sweep->add_flag("--retry-failed", sweep_opt.retry_failed,
                    "run again the runs an earlier launch recorded as failed");
  c_sweep->add_flag("--dry-run", dry_run, "list the runs with their overrides; run nothing");
  add_trust(c_sweep);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here too, with 0.
    return app.exit(e) == 0 ? 0 : kUsageError;
  }
  spdlog::set_level(quiet     ? spdlog::level::err
                    : verbose ? spdlog::level::debug
                              : spdlog::level::info);
  // Logs and progress go to stderr, results to stdout.
  spdlog::set_default_logger(spdlog::stderr_color_mt("coagulum"));
  spdlog::set_pattern("%^[%l]%$ %v");

  try {
    for (const auto& e : Registry::global().take_deferred_errors()) throw Error(e);
    for (auto& d : plugin_dirs_from_environment()) trust.dirs.push_back(std::move(d));
    trust.libraries = libs;
    Registry::global().set_trust(trust);
    if (c_plugins->parsed()) {
      for (const auto& l : libs) Registry::global().load_library(l);
      print_plugins(markdown);
    } else if (c_validate->parsed()) {
      const Scenario sc = load(file, sets);
      Scene::build(compose(sc), false);
      fmt::print("{}: valid ({} interaction plug-ins, domain {}, integrator {})\n", file,
                 sc.interactions.size(), sc.domain_kind, sc.integrator_kind);
    } else if (c_curve->parsed()) {
      const Scenario sc = load(file, sets);
      fmt::print("{}", force_curve_table(*Scene::build(compose(sc), false), h_min, h_max, n));
    } else if (c_barrier->parsed()) {
      const Scenario sc = load(file, sets);
      for (const auto& [k, v] : barrier_report(*Scene::build(compose(sc), false)))
        fmt::print("{}: {}\n", k, v);
    } else if (c_pec->parsed()) {
      for (const auto& [k, v] : pec_report(find_pec(load(file, sets), pec_opt)))
        fmt::print("{}: {}\n", k, v);
    } else if (c_run->parsed()) {
      run_opt.progress = !quiet;
      return run(load(file, sets), run_opt);
    } else if (c_sweep->parsed()) {
      if (dry_run) {
        const SweepPlan plan = load_sweep(sweep_file, sets);
        for (std::size_t i = 0; i < plan.runs.size(); ++i) {
          std::string s;
          for (const auto& o : plan.sets(i)) s += " --set " + o;
          fmt::print("{} {}{}\n", i + 1, plan.runs[i].dir, s);
        }
        return 0;
      }
      // MPI only when mpirun started this process; a plain sweep never touches it.
      if (launched_by_mpirun()) return run_sweep_mpi(sweep_file, sets, sweep_opt, verbose, quiet);
      Sweep sweep(load_sweep(sweep_file, sets), sweep_opt, nullptr);
      return run_sweep_serial(sweep);
    } else if (c_analyze->parsed()) {
      fmt::print("{}", summary_text(analyze_trajectory(traj, bond_threshold)));
    }
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("unexpected failure: {}", e.what());
    return 2;
  }
  return 0;
}
