// coagulum: the command line.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "framework/error.hpp"
#include "framework/inspect.hpp"
#include "framework/integrator.hpp"
#include "framework/registry.hpp"
#include "framework/scenario.hpp"
#include "framework/scene.hpp"

using namespace coagulum;

namespace {

Scenario load(const std::string& file, const std::vector<std::string>& sets) {
  if (file.empty())
    return parse_scenario(builtin_scenario_text(), "<built-in two_particles>", sets);
  return load_scenario(file, sets);
}

std::string fmt_default(const ParamSpec& p) {
  if (p.default_value) return fmt::format("{:g}", *p.default_value);
  return p.optional ? "optional" : "required";
}

void print_plugins(bool markdown) {
  const char* kinds[] = {"normal",   "contact", "contact_term", "wall",
                         "particle", "domain",  "integrator"};
  (void)kinds;
  for (const PluginInfo* p : Registry::global().all()) {
    if (markdown) {
      fmt::print("## `{}`\n\n{} — *{}*, {}\n\n", p->name, p->doc, kind_name(p->kind), p->origin);
      if (!p->requires_plugins.empty()) {
        std::string r;
        for (const auto& q : p->requires_plugins) r += (r.empty() ? "`" : ", `") + q + "`";
        fmt::print("Needs {} in the same scene.\n\n", r);
      }
      if (p->schema.params.empty()) {
        fmt::print("No parameters.\n\n");
        continue;
      }
      fmt::print("| key | unit | default | range | meaning |\n| --- | --- | --- | --- | --- |\n");
      for (const auto& s : p->schema.params)
        fmt::print("| `{}` | {} | {} | {} | {} |\n", s.name, s.unit, fmt_default(s), s.range_text(),
                   s.doc);
      fmt::print("\n");
    } else {
      fmt::print("{}  [{}; {}]\n  {}\n", p->name, kind_name(p->kind), p->origin, p->doc);
      if (!p->requires_plugins.empty()) {
        std::string r;
        for (const auto& q : p->requires_plugins) r += (r.empty() ? "" : ", ") + q;
        fmt::print("  needs: {}\n", r);
      }
      for (const auto& s : p->schema.params)
        fmt::print("    {:<12} {:<8} {:<10} {:<14} {}\n", s.name, s.unit, fmt_default(s),
                   s.range_text(), s.doc);
    }
  }
}

int run(const Scenario& sc, bool quiet) {
  auto scene = Scene::build(sc);
  auto integrator =
      Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  const double t_end = sc.run["t_end"], sample_dt = sc.run["sample_dt"];
  const auto n_samples = static_cast<long long>(std::ceil(t_end / sample_dt - 1e-9));
  spdlog::info("{}: {} particles, integrator {}, to t = {:g} s in {} samples", sc.name,
               scene->state.size(), sc.integrator_kind, t_end, n_samples);
  const auto t0 = std::chrono::steady_clock::now();
  for (long long k = 1; k <= n_samples; ++k) {
    const double t = std::min(t_end, static_cast<double>(k) * sample_dt);
    integrator->advance_to(*scene, t);
    if (!quiet && (k % std::max(1LL, n_samples / 100) == 0 || k == n_samples)) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double frac = t / t_end;
      fmt::print(stderr, "\r[{:<40}] {:5.1f}%  t = {:.3e} s  {:.3g} s wall  ETA {:.0f} s ",
                 std::string(static_cast<std::size_t>(40 * frac), '#'), 100 * frac, t, wall,
                 wall / frac * (1 - frac));
    }
  }
  if (!quiet) fmt::print(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const State& s = scene->state;
  fmt::print(
      "scenario: {}\nparticles: {}\nt_end_s: {:.6g}\nsteps: {}\nrhs_evaluations: {}\n"
      "wall_s: {:.3f}\ncontacts: {}\nE_kin_kT: {:.6g}\nE_pot_kT: {:.6g}\n",
      sc.name, s.size(), s.t, integrator->steps(), scene->rhs_evaluations(), wall,
      scene->contacts().size(), scene->kinetic_energy(s) / sc.medium.kT(),
      scene->potential_energy(s) / sc.medium.kT());
  if (s.size() == 2) {
    double dx, dy;
    scene->separation(s, 0, 1, dx, dy);
    fmt::print("final_gap_m: {:.6g}\n", std::hypot(dx, dy) - 2 * sc.medium.R_p);
  }
  return 0;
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

  std::string file;
  std::vector<std::string> sets;
  auto add_common = [&](CLI::App* c, bool file_required) {
    auto* o = c->add_option("FILE", file, "scenario YAML (default: the built-in two_particles)");
    if (file_required) o->required();
    c->add_option("--set", sets, "override a key: --set interactions.edl.psi0=-0.03")->take_all();
  };

  auto* c_validate = app.add_subcommand("validate", "check a scenario and report every problem");
  add_common(c_validate, true);
  auto* c_plugins =
      app.add_subcommand("plugins", "list every registered plug-in and its parameters");
  bool markdown = false;
  std::vector<std::string> libs;
  c_plugins->add_flag("--markdown", markdown, "print as a Markdown reference");
  c_plugins->add_option("--load", libs, "also load these plug-in libraries");
  auto* c_curve =
      app.add_subcommand("force-curve", "tabulate h U F of the pair normal interaction");
  add_common(c_curve, false);
  double h_min = -4e-9, h_max = 10e-9;
  int n = 1000;
  c_curve->add_option("--h-min", h_min, "smallest separation (m)");
  c_curve->add_option("--h-max", h_max, "largest separation (m)");
  c_curve->add_option("--n", n, "number of points");
  auto* c_barrier = app.add_subcommand("barrier", "report the barrier, JKR join and Pe_c of eq 1");
  add_common(c_barrier, false);
  auto* c_run = app.add_subcommand("run", "integrate the scene to run.t_end");
  add_common(c_run, false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  spdlog::set_level(quiet     ? spdlog::level::err
                    : verbose ? spdlog::level::debug
                              : spdlog::level::info);
  spdlog::set_pattern("%^[%l]%$ %v");

  try {
    for (const auto& e : Registry::global().take_deferred_errors()) throw Error(e);
    if (c_plugins->parsed()) {
      for (const auto& l : libs) Registry::global().load_library(l);
      print_plugins(markdown);
    } else if (c_validate->parsed()) {
      const Scenario sc = load(file, sets);
      Scene::build(sc, false);
      fmt::print("{}: valid ({} interaction plug-ins, domain {}, integrator {})\n", file,
                 sc.interactions.size(), sc.domain_kind, sc.integrator_kind);
    } else if (c_curve->parsed()) {
      const Scenario sc = load(file, sets);
      fmt::print("{}", force_curve_table(*Scene::build(sc, false), h_min, h_max, n));
    } else if (c_barrier->parsed()) {
      const Scenario sc = load(file, sets);
      for (const auto& [k, v] : barrier_report(*Scene::build(sc, false)))
        fmt::print("{}: {}\n", k, v);
    } else if (c_run->parsed()) {
      return run(load(file, sets), quiet);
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
