// The run loop (framework/app/run.hpp): the sample grid, and a run from a fresh
// start or a checkpoint to run.t_end, with its trajectory, checkpoints and summary.
#include "framework/app/run.hpp"

#include <fmt/format.h>
#include <pwd.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include "framework/config/compose.hpp"
#ifdef _OPENMP
#include <omp.h>
#endif

#include "framework/analysis/analysis.hpp"
#include "framework/analysis/plateau.hpp"
#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/app/analyze.hpp"
#include "framework/app/console.hpp"
#include "framework/app/initial.hpp"
#include "framework/app/resume.hpp"
#include "framework/app/run_directory.hpp"
#include "framework/app/state_check.hpp"
#include "framework/engine/scene.hpp"
#include "framework/io/h5md.hpp"

namespace coagulum {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- sample grid

std::size_t sample_count(double t_end, double dt) {
  const auto n = static_cast<std::size_t>(std::max(0.0, std::ceil(t_end / dt - 1e-9)));
  return t_end > 0 ? std::max<std::size_t>(n, 1) : n;
}

namespace {

std::size_t sample_count(const Scenario& sc) {
  return coagulum::sample_count(sc.run["t_end"], sc.run["sample_dt"]);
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

// ---------------------------------------------------------------- run

int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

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
    restored = resume_checkpoint(sc, ckpt_path, traj_path);
    run_id = restored->run_id;
  } else {
    refuse_to_replace(dir, opt.overwrite);
    run_id = new_run_id();
  }
  LogScope log((dir / "run.log").string(), opt.resume);
  SignalScope signals(opt.handle_signals);

  // The scenario's plug-ins, built once: the integrator, and the scene of the rest.
  Composition parts = compose(sc);
  std::unique_ptr<Integrator> integrator = std::move(parts.integrator);
  auto scene = build_scene(sc, std::move(parts), !opt.resume);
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
    h.Lz = 2 * sc.medium.R_p;  // the box's z edge: the slab the discs of a 2D run fill
    // A 3D run: the box's edges L, H, W (0 along an open axis; H across the
    // sliding images of a Lees-Edwards box, whose y boundary stays "none").
    if (scene->dimension() == 3) {
      const Box3& b = scene->box3();
      h.dimension = 3;
      h.periodic_x = b.periodic(0);
      h.periodic_z = b.periodic(2);
      h.Lx = b.period(0);
      h.Ly = b.walled(1) && std::isfinite(b.hi(1) - b.lo(1)) ? b.hi(1) - b.lo(1)
             : b.periodic(1)                                 ? b.period(1)
                                                             : 0;
      h.Lz = b.period(2);
      if (b.sheared()) {  // Lees-Edwards images: each frame stores its offset
        h.shear_gradient = b.shear_gradient();
        h.shear_flow = b.shear_flow();
        h.shear_period = b.period(b.shear_gradient());
      }
    }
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
  // Strain G t where the run's length is given in strain units (run.strain_end).
  const double G = scene->domain().shear_rate();
  const bool in_strain = sc.run.has("strain_end");
  auto strain_text = [&](double t) {
    return G > 0 ? fmt::format(" (strain G t = {:.6g})", G * t) : std::string();
  };
  std::optional<PlateauRule> plateau_rule;
  if (sc.run_stop)
    plateau_rule = PlateauRule{(*sc.run_stop)["plateau_window"],
                               (*sc.run_stop)["plateau_tolerance"], (*sc.run_stop)["min_rise"]};
  PlateauCheck plateau;  // at the last sample
  // The rule of run.stop, and the kinetic analysis agreeing that n_p has
  // levelled off after its growth (else the stop would leave t_c unreached
  // where a little more run reaches it); the analysis runs only once the
  // rule holds.
  auto levelled_off = [&] {
    if (!plateau_rule) return false;
    plateau = check_plateau(series, n, *plateau_rule, time_tolerance(sc));
    if (plateau.reached &&
        analyze_kinetics(series, analysis.inputs, analysis.params).t_c_awaits_plateau)
      plateau.reached = false;
    return plateau.reached;
  };
  if (in_strain)
    spdlog::info(
        "{}: {} particles, integrator {}, to strain {:g} (t = {:g} s at G = {:g} s^-1) "
        "in {} samples; output in {}",
        sc.name, n, sc.integrator_kind, static_cast<double>(sc.run["strain_end"]),
        static_cast<double>(sc.run["t_end"]), G, n_samples, dir.string());
  else
    spdlog::info("{}: {} particles, integrator {}, to t = {:g} s in {} samples; output in {}",
                 sc.name, n, sc.integrator_kind, static_cast<double>(sc.run["t_end"]), n_samples,
                 dir.string());
  // A checkpoint at a sample where n_p had levelled off is that of a run that
  // stopped there: resuming it does nothing more (unless run.stop changed).
  bool plateau_stop = false;
  const std::size_t first_sample = next;
  if (opt.resume && next > 0 && next <= n_samples && levelled_off()) {
    plateau_stop = true;
    spdlog::info("{}: the run had stopped at t = {:.6g} s{}: {}; nothing to do", sc.name,
                 series.back().t, strain_text(series.back().t),
                 plateau_text(plateau, *plateau_rule, n));
  } else if (opt.resume && next > n_samples) {
    spdlog::info("{}: the run had reached run.t_end = {:g} s; nothing to do", sc.name,
                 static_cast<double>(sc.run["t_end"]));
  }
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

  Progress progress(opt.progress, log, scene->state.t, sc.run["t_end"], steps(),
                    in_strain ? G : 0.0);
  std::vector<int> labels;
  bool stopped = false;
  double output_s = 0;  // this session's wall time in analysis and output
  for (std::size_t k = next; k <= n_samples && !plateau_stop; ++k) {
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
    BondGeometry bonds = analysis.bonds;
    if (scene->dimension() == 3) bonds.box3 = scene->box3_at(scene->state.t);
    const ClusterStats stats =
        find_aggregates(scene->state.x, scene->state.y, scene->state.z, bonds, &labels);
    series.push_back({t, stats});
    // The run ends at t_end, or at the first sample before it where n_p has
    // levelled off (with a last frame and checkpoint there, as at t_end).
    plateau_stop = k < n_samples && levelled_off();
    const bool last = k == n_samples || plateau_stop;
    const auto step = static_cast<std::int64_t>(steps());
    try {
      // With Lees-Edwards images the frame stores the offset its aggregates were found at.
      if (k % trajectory_every == 0 || last)
        writer->append_frame(
            step, t, scene->state, labels,
            bonds.box3.sheared() ? std::optional(bonds.box3.shear_offset()) : std::nullopt);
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
    const bool stop = signals.received() != 0;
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
    if (plateau_stop) {
      progress.interrupt();
      spdlog::info(
          "{}: n_p has levelled off, the run stops at t = {:.6g} s{} (sample {} of {}, "
          "before run.t_end = {:g} s): {}",
          sc.name, t, strain_text(t), k, n_samples, static_cast<double>(sc.run["t_end"]),
          plateau_text(plateau, *plateau_rule, n));
      break;
    }
    if (stop && !last) {
      progress.interrupt();
      spdlog::warn(
          "stopped by signal {} at t = {:.6g} s (sample {}); checkpoint written: continue "
          "with --resume",
          signals.received(), t, k);
      stopped = true;
      break;
    }
  }
  writer->close();

  const State& s = scene->state;
  const double t_end = sc.run["t_end"];
  if (!stopped && !plateau_stop && !(std::abs(s.t - t_end) <= time_tolerance(sc)))
    throw Error(fmt::format("the run ended at t = {:.9g} s, not at run.t_end = {:.9g} s; {}", s.t,
                            t_end, kept()));
  const double wall_s = wall();
  SummaryBuilder b;
  b.add("scenario", std::string(sc.name), "-");
  b.add("complete", !stopped, "-", stopped ? "stopped by a signal; continue with --resume" : "");
  const std::string stop_reason = stopped ? "signal" : plateau_stop ? "plateau" : "t_end";
  b.add("stop_reason", stop_reason, "-",
        stopped        ? "stopped by a signal; continue with --resume"
        : plateau_stop ? "run.stop: " + plateau_text(plateau, *plateau_rule, n)
                       : "reached run.t_end");
  b.count("N", n, "particles");
  b.add("t_end", static_cast<double>(sc.run["t_end"]), "s");
  if (in_strain) b.add("strain_end", static_cast<double>(sc.run["strain_end"]), "-", "G t_end");
  b.add("t_reached", s.t, "s", "simulated time reached");
  if (G > 0) b.add("strain_reached", G * s.t, "-", "G t_reached");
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
    const double r =
        scene->dimension() == 3 ? std::sqrt(scene->distance2(s, 0, 1)) : std::hypot(dx, dy);
    b.add("final_gap", r - 2 * sc.medium.R_p, "m", "surface gap of the pair");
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
  r.stop_reason = stop_reason;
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
  if (!stopped && !plateau_stop && first_sample <= n_samples)
    spdlog::info("{}: reached run.t_end = {:g} s{}", sc.name, t_end, strain_text(t_end));
  log.file().info("finished: {} samples, t = {:.6g} s, {} steps, {:.3f} s wall", series.size(), s.t,
                  steps(), wall_s);
  if (const std::string report = integrator->step_report(); !report.empty())
    spdlog::info("{}: {}", sc.name, report);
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

}  // namespace coagulum
