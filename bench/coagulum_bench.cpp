// coagulum-bench: times the stepping loop of a scenario and prints one JSON
// object (particle-steps per second, peak memory, contacts, threads), for
// bench/run. Optionally warms the scene up first (under other settings, until
// a fraction of the particles is in contact), exports the state and the
// normal profile for LAMMPS, and times the sub-phases of a step from outside
// the scene (force terms, end_step, neighbour build).
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "framework/analysis/analysis.hpp"
#include "framework/api/constants.hpp"
#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/numerics.hpp"
#include "framework/api/registry.hpp"
#include "framework/app/initial.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/neighbors.hpp"
#include "framework/engine/scene.hpp"

namespace {

using namespace coagulum;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// Particles that take part in at least one contact.
std::size_t particles_in_contact(const Scene& s) {
  std::vector<char> in(s.state.size(), 0);
  for (const Contact& c : s.contacts()) in[c.i] = in[c.j] = 1;
  return static_cast<std::size_t>(std::count(in.begin(), in.end(), 1));
}

// A plain JSON object writer: keys in insertion order, numbers at full precision.
class Json {
 public:
  void num(const std::string& k, double v) {
    add(k, std::isfinite(v) ? fmt::format("{:.17g}", v) : std::string("null"));
  }
  void integer(const std::string& k, long long v) { add(k, fmt::format("{}", v)); }
  void str(const std::string& k, const std::string& v) {
    std::string e;
    for (char c : v) {
      if (c == '"' || c == '\\') e += '\\';
      e += c;
    }
    add(k, "\"" + e + "\"");
  }
  void raw(const std::string& k, const std::string& v) { add(k, v); }
  std::string text() const { return "{" + body_ + "}"; }

 private:
  void add(const std::string& k, const std::string& v) {
    if (!body_.empty()) body_ += ", ";
    body_ += "\"" + k + "\": " + v;
  }
  std::string body_;
};

struct Window {
  long long steps = 0;
  double wall_s = 0;
  double rate = 0;  // particle-steps per second
  std::uint64_t builds = 0;
};

// The state and contacts of `from`, carried into `to` (same particle count).
void transfer(const Scene& from, Scene& to) {
  to.state = from.state;
  if (from.history_size() == to.history_size())
    to.restore_contacts(from.contacts(), from.history);
  else
    to.restore_contacts({}, {});
  to.end_step();  // the contact list under `to`'s own h_x
}

// LAMMPS data file, atom_style sphere: id type diameter density x y z, then
// Velocities: id vx vy vz wx wy wz. LAMMPS's read_data gives a sphere (2D or
// 3D) the mass 4/3 pi r^3 density, so density = rho_p reproduces
// Medium::mass(). A 2D state lies in z = 0 (box -R < z < R); a 3D one keeps its
// z, in the periodic 0 <= z < W.
void export_lammps_data(const std::string& path, const Scene& s, const Scenario& sc) {
  const Domain& d = s.domain();
  const State& st = s.state;
  const bool three = st.three_d();
  const Box3 b3 = three ? d.box3() : Box3{};
  const double L = three ? b3.period(0) : d.Lx();
  const double H = three ? b3.hi(1) - b3.lo(1) : d.area() / L, R = sc.medium.R_p;
  const double W = three ? b3.period(2) : 0.0;
  const double pad = 4 * R;  // the walls are fixes; the box only has to hold the atoms
  std::ofstream out(path);
  if (!out) throw Error(fmt::format("{}: cannot write", path));
  out << fmt::format("coagulum state of {} at t = {:.17g} s, {} particles\n\n", sc.name, st.t,
                     st.size());
  out << fmt::format("{} atoms\n1 atom types\n\n", st.size());
  out << fmt::format("0 {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n{:.17g} {:.17g} zlo zhi\n\n", L,
                     -pad, H + pad, three ? 0.0 : -R, three ? W : R);
  out << "Atoms # sphere\n\n";
  auto wrap = [](double x, double P) {
    x -= P * std::floor(x / P);
    return x >= P ? x - P : x;
  };
  for (std::size_t i = 0; i < st.size(); ++i)
    out << fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, 2 * R,
                       sc.medium.rho_p, wrap(st.x[i], L), st.y[i], three ? wrap(st.z[i], W) : 0.0);
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (three)
      out << fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, st.vx[i],
                         st.vy[i], st.vz[i], st.omega_x[i], st.omega_y[i], st.omega[i]);
    else
      out << fmt::format("{} {:.17g} {:.17g} 0 0 0 {:.17g}\n", i + 1, st.vx[i], st.vy[i],
                         st.omega[i]);
  }
  if (!out) throw Error(fmt::format("{}: write failed", path));
}

// The scene's constants as LAMMPS variables, for bench/lammps/*.in.
void export_lammps_params(const std::string& path, const Scene& s, const Scenario& sc,
                          const std::string& data, const std::string& table, int table_n) {
  const Domain& d = s.domain();
  const Medium& m = sc.medium;
  const bool three = s.state.three_d();
  const Box3 b3 = three ? d.box3() : Box3{};
  const double L = three ? b3.period(0) : d.Lx();
  const double H = three ? b3.hi(1) - b3.lo(1) : d.area() / L;
  const double range = s.profile().range(), h_x = s.profile().h_x();
  double V = 0;
  for (const Wall& w : d.walls()) V = std::max(V, w.vx);
  std::ofstream out(path);
  if (!out) throw Error(fmt::format("{}: cannot write", path));
  auto var = [&](const std::string& k, double v, const std::string& note) {
    out << fmt::format("variable {} equal {:.17g}  # {}\n", k, v, note);
  };
  out << fmt::format("# written by coagulum-bench for {} ({} particles)\n", sc.name,
                     s.state.size());
  out << fmt::format("variable data string {}\n", data);
  if (!table.empty()) {
    out << fmt::format("variable table string {}\n", table);
    out << fmt::format("variable tablen equal {}  # table points\n", table_n);
  }
  var("N", static_cast<double>(s.state.size()), "particles");
  var("R", m.R_p, "m");
  var("rho", m.rho_p, "kg m^-3");
  var("mass", m.mass(), "kg");
  var("E", m.E, "Pa");
  var("nu", m.nu, "-");
  var("gamma", m.gamma, "J m^-2");
  var("eta", m.eta_F, "Pa s");
  var("L", L, "m");
  var("H", H, "m, the upper wall");
  if (three) var("W", b3.period(2), "m, the period in z");
  var("dim", three ? 3 : 2, "-, dimension");
  var("G", d.shear_rate(), "s^-1");
  var("Vwall", V, "m s^-1, the upper wall");
  var("drag", 6 * pi * m.eta_F * m.R_p, "N s m^-1, Stokes");
  var("rotdrag", 8 * pi * m.eta_F * m.R_p * m.R_p * m.R_p, "N m s, fluid torque (not in LAMMPS)");
  // LAMMPS's skin: 0.1 R_p, where a scan of 0.05, 0.1 and 0.2 R_p found it
  // fastest within 1 % in every scene (docs/performance.md).
  var("skin", 0.1 * m.R_p, "m");
  var("range", range, "m, non-contact range");
  var("cutoff", 2 * m.R_p + std::max(range, std::isfinite(h_x) ? h_x : 0.0), "m, centre distance");
  var("dt", sc.integrator.has("dt") ? sc.integrator["dt"] : 1e-10, "s");
  if (const ContactModel* cm = s.profile().contact()) {
    const ContactConstants& c = cm->constants();
    var("FC", c.F_C, "N");
    var("a0", c.a0, "m");
    var("Rstar", c.R_star, "m");
  }
  double alpha_f = 0.34, mu_f = 0.3, alpha_t = 0.34, theta = 0.01, mu_twist = NAN;
  for (const auto& [name, p] : sc.interactions) {
    if (name == "normal_dissipation" && p.has("alpha_f")) alpha_f = p["alpha_f"];
    if (name == "sliding") {
      mu_f = p["mu_f"];
      alpha_t = p["alpha_t"];
    }
    if (name == "rolling") theta = p["theta_crit"];
    if (name == "twisting") mu_twist = p["mu_f"];
  }
  // LAMMPS's damping tsuji takes the restitution coefficient e and uses
  // alpha(e) from the same fit as normal_dissipation: invert it (alpha falls
  // monotonically with e on [0, 1]).
  double lo = 0, hi = 1;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_alpha(mid) > alpha_f ? lo : hi) = mid;
  }
  var("restitution", 0.5 * (lo + hi), "-, Tsuji's alpha(e) = alpha_f");
  var("alpha_f", alpha_f, "-");
  var("alpha_t", alpha_t, "-");
  var("mu_f", mu_f, "-");
  var("theta_crit", theta, "rad");
  if (std::isfinite(mu_twist)) var("mu_twist", mu_twist, "-, twisting's friction coefficient");
}

// The joined normal profile as a LAMMPS pair_style table file (keyword
// DLVO_JKR), uniform in r from 2 R_p + h_min to the cutoff.
void export_table(const std::string& path, const Scene& s, const Scenario& sc, double h_min,
                  int n) {
  const double R2 = 2 * sc.medium.R_p, range = s.profile().range();
  const double r_lo = R2 + h_min, r_hi = R2 + range;
  std::ofstream out(path);
  if (!out) throw Error(fmt::format("{}: cannot write", path));
  out << fmt::format("# coagulum {} joined normal profile (DLVO + shifted JKR), SI\n\n", sc.name);
  out << "DLVO_JKR\n";
  out << fmt::format("N {} R {:.17g} {:.17g}\n\n", n, r_lo, r_hi);
  for (int k = 0; k < n; ++k) {
    const double r = r_lo + (r_hi - r_lo) * k / (n - 1);
    const double h = r - R2;
    out << fmt::format("{} {:.17g} {:.17g} {:.17g}\n", k + 1, r, s.profile().energy(h),
                       s.profile().force(h));
  }
  if (!out) throw Error(fmt::format("{}: write failed", path));
}

// Seconds per call of f: the fastest of five batches of calls, each lasting
// about a fifth of `budget` seconds (the least disturbed by other load).
template <class F>
double time_per_call(F&& f, double budget) {
  f();  // warm
  double best = INFINITY;
  for (int batch = 0; batch < 5; ++batch) {
    int calls = 0;
    const auto t0 = Clock::now();
    do {
      f();
      ++calls;
    } while (seconds_since(t0) < 0.2 * budget);
    best = std::min(best, seconds_since(t0) / calls);
  }
  return best;
}

// The sub-phases of a step, timed from outside the scene: each force family
// alone (a scene composed of just those plug-ins, on the same state), the whole
// compute, end_step, and one neighbour-list build.
std::string profile_phases(Scene& scene, const Scenario& sc, const std::function<void()>& step,
                           double builds_per_step, double budget) {
  auto subset = [&](auto keep) {
    Scenario s = sc;
    s.interactions.clear();
    for (const auto& it : sc.interactions) {
      const PluginInfo* info = Registry::global().find(it.first);
      if (info && keep(info->kind)) s.interactions.push_back(it);
    }
    auto sub = Scene::build(compose(s), false);
    sub->state = scene.state;
    sub->end_step();
    return sub;
  };
  Forces f;
  std::vector<double> rate(scene.history.size());
  auto compute_of = [&](Scene& s) {
    std::vector<double> r(s.history.size());
    return time_per_call([&] { s.compute(s.state, s.history.data(), f, r.data()); }, budget);
  };
  auto empty = subset([](PluginKind) { return false; });
  auto particle = subset([](PluginKind k) { return k == PluginKind::particle; });
  auto wall = subset([](PluginKind k) { return k == PluginKind::wall; });
  auto normal =
      subset([](PluginKind k) { return k == PluginKind::normal || k == PluginKind::contact; });
  // Each family alone, less what a compute costs with no terms at all
  // (clearing the force arrays).
  const double t_empty = compute_of(*empty);
  const double t_particle = std::max(0.0, compute_of(*particle) - t_empty);
  const double t_wall = std::max(0.0, compute_of(*wall) - t_empty);
  const double t_normal =
      normal->has_pair_terms() ? std::max(0.0, compute_of(*normal) - t_empty) : 0.0;
  const double t_compute = time_per_call(
      [&] { scene.compute(scene.state, scene.history.data(), f, rate.data()); }, budget);
  const double t_end_step = time_per_call([&] { scene.end_step(); }, budget);
  double t_build = 0;
  if (scene.has_pair_terms()) {
    const double h_x = scene.profile().h_x();
    const double r_cut =
        2 * sc.medium.R_p + std::max(scene.profile().range(), std::isfinite(h_x) ? h_x : 0);
    const State& st = scene.state;
    if (st.three_d()) {
      NeighborList<3> nl;
      nl.configure(r_cut, 0.2 * sc.medium.R_p, scene.domain().box3());
      const NeighborList<3>::Points p{st.x.data(), st.y.data(), st.z.data()};
      t_build = time_per_call([&] { nl.build(st.t, p, st.size()); }, budget);
    } else {
      NeighborList<2> nl;
      nl.configure(r_cut, 0.2 * sc.medium.R_p, scene.domain().box());
      t_build = time_per_call([&] { nl.build(scene.state); }, budget);
    }
  }
  const double seconds_per_step = time_per_call(step, budget);
  const double t_contact = std::max(0.0, t_compute - t_empty - t_particle - t_wall - t_normal);
  const double t_rest = seconds_per_step - t_compute - t_end_step - builds_per_step * t_build;
  Json j;
  j.num("step_s", seconds_per_step);
  j.num("compute_s", t_compute);
  j.num("compute_empty_s", t_empty);
  j.num("particle_terms_s", t_particle);
  j.num("wall_terms_s", t_wall);
  j.num("pair_normal_s", t_normal);
  j.num("pair_contact_terms_s", t_contact);
  j.num("end_step_s", t_end_step);
  j.num("neighbor_build_s", t_build);
  j.num("neighbor_builds_per_step", builds_per_step);
  j.num("neighbor_per_step_s", builds_per_step * t_build);
  j.num("integrator_and_rest_s", t_rest);
  j.integer("neighbor_pairs", static_cast<long long>(scene.neighbor_pairs()));
  return j.text();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coagulum-bench: particle-steps per second of a scenario's stepping loop"};
  std::string file;
  std::vector<std::string> sets, warm_sets;
  long long steps = 0, warm_steps = 0, warm_max_steps = 200000, min_steps = 10;
  double particle_steps = 2e7, warm_contact_fraction = 0, profile_budget = 0;
  int repeat = 3, threads = 0, table_n = 4000;
  double table_h_min = -10e-9;
  std::string lammps_data, lammps_params, lammps_table;
  app.add_option("scenario", file, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--set", sets, "override a scenario key, section.key=value (repeatable)");
  app.add_option("--steps", steps, "steps per timed window (default: --particle-steps / N)");
  app.add_option("--particle-steps", particle_steps,
                 "target N x steps per timed window when --steps is not given");
  app.add_option("--min-steps", min_steps, "least steps per timed window");
  app.add_option("--repeat", repeat, "timed windows, one after the other")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS)");
  app.add_option("--warmup-set", warm_sets,
                 "override for the warm-up only (repeatable); the warm-up then runs its own "
                 "scene and hands state and contacts on");
  app.add_option("--warmup-steps", warm_steps, "warm-up steps (at least)");
  app.add_option("--warmup-contact-fraction", warm_contact_fraction,
                 "warm up until this fraction of the particles is in contact");
  app.add_option("--warmup-max-steps", warm_max_steps, "give up on the fraction after this");
  app.add_option("--lammps-data", lammps_data,
                 "write the measured start state as a LAMMPS data file");
  app.add_option("--lammps-params", lammps_params,
                 "write the scene's constants as LAMMPS variables (an include file)");
  app.add_option("--lammps-table", lammps_table,
                 "write the joined normal profile as a LAMMPS pair_style table file");
  app.add_option("--table-n", table_n, "points of the table")->check(CLI::Range(2, 1000000));
  app.add_option("--table-h-min", table_h_min, "smallest surface gap in the table, m");
  app.add_option("--profile", profile_budget,
                 "after timing, time each sub-phase for about this many seconds each");
  bool export_only = false;
  app.add_flag("--export-only", export_only, "warm up and export, time nothing");
  CLI11_PARSE(app, argc, argv);

  spdlog::set_level(spdlog::level::warn);
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
#endif
  try {
    for (const auto& e : Registry::global().take_deferred_errors()) throw Error(e);
    const Scenario sc = load_scenario(file, sets);
    const auto t_setup = Clock::now();
    std::unique_ptr<Scene> scene;
    double warm_s = 0;
    long long warm_done = 0;
    {
      // The warm-up: on the measured scene itself, or on a scene of its own
      // when --warmup-set changes the settings.
      const auto t0 = Clock::now();
      std::vector<std::string> all = sets;
      all.insert(all.end(), warm_sets.begin(), warm_sets.end());
      const Scenario wsc = warm_sets.empty() ? sc : load_scenario(file, all);
      auto wscene = build_scene(wsc, compose(wsc));
      auto integ =
          Registry::global().make<Integrator>(wsc.integrator_kind, wsc.integrator, wsc.medium);
      const double dt = wsc.integrator.has("dt") ? wsc.integrator["dt"] : 1e-10;
      const auto n = static_cast<double>(wscene->state.size());
      const long long chunk = std::max<long long>(10, warm_steps > 0 ? warm_steps / 20 : 100);
      auto reached = [&] {
        return warm_contact_fraction <= 0 ||
               static_cast<double>(particles_in_contact(*wscene)) >= warm_contact_fraction * n;
      };
      while (warm_done < warm_steps || (!reached() && warm_done < warm_max_steps)) {
        const long long k =
            warm_done < warm_steps ? std::min(chunk, warm_steps - warm_done) : chunk;
        integ->advance_to(*wscene, wscene->state.t + static_cast<double>(k) * dt);
        warm_done += k;
      }
      if (warm_sets.empty()) {
        scene = std::move(wscene);
      } else {
        scene = Scene::build(compose(sc), false);
        transfer(*wscene, *scene);
      }
      warm_s = seconds_since(t0);
    }
    const std::size_t n = scene->state.size();
    const std::size_t contacts0 = scene->contacts().size();
    const std::size_t touching0 = particles_in_contact(*scene);
    const double h_x = scene->profile().h_x();
    BondGeometry bg{sc.medium.R_p, std::isfinite(h_x) ? h_x : 0.0, scene->domain().periodic_x(),
                    scene->domain().Lx()};
    if (scene->state.three_d()) {
      bg.dim = 3;
      bg.box3 = scene->domain().box3();
      bg.periodic_x = bg.box3.periodic(0);
      bg.Lx = bg.box3.period(0);
    }
    const ClusterStats agg0 = find_aggregates(scene->state.x, scene->state.y, scene->state.z, bg);
    if (!lammps_data.empty()) export_lammps_data(lammps_data, *scene, sc);
    if (!lammps_params.empty())
      export_lammps_params(lammps_params, *scene, sc, lammps_data, lammps_table, table_n);
    if (!lammps_table.empty()) export_table(lammps_table, *scene, sc, table_h_min, table_n);

    Json j;
    j.str("scenario", sc.name);
    j.str("file", file);
    j.integer("N", static_cast<long long>(n));
    j.integer("threads", max_threads());
    j.str("integrator", sc.integrator_kind);
    j.num("dt", sc.integrator.has("dt") ? sc.integrator["dt"] : NAN);
    j.integer("warmup_steps", warm_done);
    j.num("warmup_s", warm_s);
    j.num("setup_s", seconds_since(t_setup));
    j.integer("contacts_start", static_cast<long long>(contacts0));
    j.integer("particles_in_contact_start", static_cast<long long>(touching0));
    j.integer("n_p_start", static_cast<long long>(agg0.n_p));
    j.integer("largest_aggregate_start", static_cast<long long>(agg0.largest));
    if (export_only) {
      j.integer("peak_rss_kib", peak_rss_kib());
      std::cout << j.text() << std::endl;
      return 0;
    }

    auto integ = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
    const double dt = sc.integrator.has("dt") ? sc.integrator["dt"] : 1e-10;
    const long long per = std::max<long long>(
        min_steps, steps > 0 ? steps : std::llround(particle_steps / static_cast<double>(n)));
    // The first call primes the integrator (one force evaluation): outside the timing.
    integ->advance_to(*scene, scene->state.t + dt);
    std::vector<Window> windows;
    for (int r = 0; r < repeat; ++r) {
      const std::uint64_t b0 = scene->neighbor_builds();
      const double t_end = scene->state.t + static_cast<double>(per) * dt;
      const auto t0 = Clock::now();
      integ->advance_to(*scene, t_end);
      Window w;
      w.wall_s = seconds_since(t0);
      w.steps = per;
      w.rate = static_cast<double>(n) * static_cast<double>(per) / w.wall_s;
      w.builds = scene->neighbor_builds() - b0;
      windows.push_back(w);
    }
    std::vector<double> rates;
    for (const Window& w : windows) rates.push_back(w.rate);
    std::sort(rates.begin(), rates.end());
    const double best = rates.back(), median = rates[rates.size() / 2];
    double wall_total = 0;
    std::uint64_t builds = 0;
    std::string list;
    for (const Window& w : windows) {
      wall_total += w.wall_s;
      builds += w.builds;
      list += fmt::format("{}{:.6g}", list.empty() ? "" : ", ", w.rate);
    }
    j.integer("steps", per);
    j.integer("repeat", repeat);
    j.num("wall_s", wall_total / static_cast<double>(windows.size()));
    j.num("particle_steps_per_s", best);
    j.num("particle_steps_per_s_median", median);
    j.raw("particle_steps_per_s_each", "[" + list + "]");
    j.num("ns_per_particle_step", 1e9 / best);
    j.num("neighbor_builds_per_step",
          static_cast<double>(builds) / static_cast<double>(per * repeat));
    j.integer("neighbor_pairs", static_cast<long long>(scene->neighbor_pairs()));
    j.integer("contacts", static_cast<long long>(scene->contacts().size()));
    j.integer("particles_in_contact", static_cast<long long>(particles_in_contact(*scene)));
    j.num("t_end", scene->state.t);
    j.integer("peak_rss_kib", peak_rss_kib());
    if (profile_budget > 0)
      j.raw("profile",
            profile_phases(
                *scene, sc, [&] { integ->advance_to(*scene, scene->state.t + dt); },
                static_cast<double>(builds) / static_cast<double>(per * repeat), profile_budget));
    std::cout << j.text() << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coagulum-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
