// Long runs: the run's length and sampling in strain units (run.strain_end,
// run.sample_strain) and the stop when n_p has levelled off (run.stop), with
// its summary, its resume and its record in a sweep.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "framework/analysis/plateau.hpp"
#include "framework/api/error.hpp"
#include "framework/app/run.hpp"
#include "framework/app/sweep.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/h5md.hpp"
#include "framework/io/summary.hpp"
#include "tests/cli.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;

namespace {

using test::options;
using test::TempDir;
using test::tiny;

// The tiny shear cell (tests/run_support.hpp: 57 particles, G = 1e6 s^-1, a
// weak double layer) coagulates within a few microseconds; run to 2e-5 s.
const char* const kLongRun = "run={t_end: 2e-5, sample_dt: 1e-7, checkpoint_every: 10}";
const char* const kStop = "run.stop={plateau_window: 1e-6, plateau_tolerance: 0.02, min_rise: 0.5}";

std::string parse_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_scenario(text, "<text>", sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

template <class T>
T value(const Summary& s, const std::string& key) {
  const SummaryEntry* e = find_entry(s, key);
  REQUIRE_MESSAGE(e, key);
  return std::get<T>(e->value);
}

// The rule of run.stop, written out afresh (docs/scenarios.md): at sample k,
// the samples from t_k - window to t_k hold n_p within tolerance x max, the
// series covers the window, and n_p_k - n_p_0 >= min_rise N.
bool rule_holds(const std::vector<double>& t, const std::vector<std::int64_t>& np, std::size_t k,
                double window, double tol, double min_rise, double N) {
  const double eps = 1e-9 * (t[1] - t[0]);
  if (t[k] - t[0] < window - eps) return false;
  std::int64_t lo = np[k], hi = np[k];
  for (std::size_t j = 0; j <= k; ++j)
    if (t[j] >= t[k] - window - eps) {
      lo = std::min(lo, np[j]);
      hi = std::max(hi, np[j]);
    }
  return hi > 0 && static_cast<double>(np[k] - np[0]) >= min_rise * N &&
         static_cast<double>(hi - lo) <= tol * static_cast<double>(hi);
}

}  // namespace

TEST_CASE("strain_end and sample_strain give t_end and sample_dt as strain over G - exactly") {
  const double G = 1.0e6;  // the tiny cell's domain.G
  const Scenario sc = tiny({"run={strain_end: 0.03, sample_strain: 0.002, checkpoint_every: 4}"});
  CHECK(sc.run["t_end"] == 0.03 / G);
  CHECK(sc.run["sample_dt"] == 0.002 / G);
  CHECK(sc.run["strain_end"] == 0.03);
  // The resolved scenario states both, and loads to the same scenario.
  const YAML::Node r = YAML::Load(sc.resolved_yaml)["run"];
  CHECK(r["strain_end"].as<double>() == 0.03);
  CHECK(r["t_end"].as<double>() == 0.03 / G);
  CHECK(r["sample_strain"].as<double>() == 0.002);
  CHECK(r["sample_dt"].as<double>() == 0.002 / G);
  const Scenario again = parse_scenario(sc.resolved_yaml, "<resolved>");
  CHECK(again.resolved_yaml == sc.resolved_yaml);
  CHECK(again.run["t_end"] == sc.run["t_end"]);
  // A plateau window in strain units likewise.
  const Scenario st = tiny({"run={strain_end: 0.03, stop: {plateau_strain: 0.01}}"});
  REQUIRE(st.run_stop);
  CHECK((*st.run_stop)["plateau_window"] == 0.01 / G);
  CHECK(parse_scenario(st.resolved_yaml, "<resolved>").resolved_yaml == st.resolved_yaml);

  // The run ends at that t_end: 0.03 / 0.002 = 15 intervals, 16 samples.
  TempDir dir;
  const RunResult res = run_scenario(sc, options(dir.sub("a")));
  CHECK(res.complete);
  CHECK(res.stop_reason == "t_end");
  CHECK(value<std::string>(res.summary, "stop_reason") == "t_end");
  CHECK(value<double>(res.summary, "t_reached") == doctest::Approx(0.03 / G).epsilon(1e-12));
  CHECK(value<double>(res.summary, "strain_end") == 0.03);
  CHECK(value<double>(res.summary, "strain_reached") == doctest::Approx(0.03).epsilon(1e-12));
  CHECK(value<std::int64_t>(res.summary, "samples") == 16);
  CHECK(value<std::int64_t>(res.summary, "steps") == 300);  // 3e-8 s at dt = 1e-10 s

  // 0.03 / 1e6 and 0.002 / 1e6 are 3e-8 and 2e-9 to the last bit: the run
  // given in seconds is the same run, bit for bit.
  REQUIRE(0.03 / G == 3e-8);
  REQUIRE(0.002 / G == 2e-9);
  run_scenario(tiny({"run={t_end: 3e-8, sample_dt: 2e-9, checkpoint_every: 4}"}),
               options(dir.sub("b")));
  const Checkpoint a = read_checkpoint(dir.sub("a/checkpoint.h5"));
  const Checkpoint b = read_checkpoint(dir.sub("b/checkpoint.h5"));
  CHECK(a.steps == b.steps);
  CHECK(a.state.t == b.state.t);
  CHECK((a.state.x == b.state.x).all());
  CHECK((a.state.vy == b.state.vy).all());
}

TEST_CASE("strain units and run.stop are refused where they cannot apply - naming key and reason") {
  const std::string free_domain = "scenario: f\ndomain: { kind: free }\ninteractions: {}\n";
  const std::string e1 = parse_error(free_domain, {"run.sample_strain=0.1"});
  CHECK(contains(e1,
                 "--set run.sample_strain: run.sample_strain: strain units need a sheared "
                 "domain, but domain 'free' has shear rate G = 0 s^-1; give run.sample_dt"));
  const std::string e2 = parse_error(free_domain, {"run.stop={plateau_strain: 1}"});
  CHECK(contains(e2, "run.stop.plateau_strain: strain units need a sheared domain"));
  // A shear cell at rest has no strain either.
  CHECK(contains(parse_error(test::kTiny, {"domain.G=0", "run.strain_end=1"}),
                 "run.strain_end: strain units need a sheared domain, but domain "
                 "'shear_cell_2d' has shear rate G = 0 s^-1"));
  // Both, from an override: the override is named.
  const std::string both = parse_error(test::kTiny, {"run.strain_end=0.5"});
  CHECK(contains(both,
                 "--set run.strain_end: run.strain_end: give run.t_end or run.strain_end, "
                 "not both (run.t_end = 3e-08 s is not run.strain_end / G = 5e-07 s"));
  CHECK(contains(parse_error(test::kTiny, {"run.sample_strain=0.5"}),
                 "run.sample_strain: give run.sample_dt or run.sample_strain, not both"));
  // Neither: run.t_end takes its default, as it always has.
  const Scenario d = parse_scenario(free_domain, "<text>");
  CHECK(d.run["t_end"] == 1e-6);
  CHECK(!d.run.has("strain_end"));
  CHECK(!d.run_stop);
  // The limits apply to the derived times: 1e6 / 1e-3 = 1e9 samples.
  CHECK(contains(parse_error(test::kTiny, {"run={strain_end: 1e6, sample_strain: 1e-3}"}),
                 "run.sample_strain: run.t_end / run.sample_dt = 1 / 1e-09 = 1e+09 samples, more "
                 "than the 1e+08 a run may take"));
  CHECK(contains(parse_error(test::kTiny, {"run={strain_end: 2e8}"}),
                 "integrator.dt: run.t_end / integrator.dt = 200 / 1e-10 = 2e+12 steps"));
  // The window must hold two samples and fit in the run.
  CHECK(contains(parse_error(test::kTiny, {"run.stop={plateau_window: 1e-9}"}),
                 "run.stop.plateau_window: a window of 1e-09 s is shorter than run.sample_dt = "
                 "2e-09 s"));
  CHECK(contains(parse_error(test::kTiny, {"run.stop={plateau_strain: 1}"}),
                 "run.stop.plateau_strain: a window of 1e-06 s exceeds run.t_end = 3e-08 s: the "
                 "stop could never fire (from strain units at G = 1e+06 s^-1)"));
  CHECK(contains(parse_error(test::kTiny, {"run.stop={plateau_window: 1e-8, min_rise: 0}"}),
                 "run.stop.min_rise: 0 is out of range"));
  CHECK(
      contains(parse_error(test::kTiny, {"run.stop={plateau_window: 1e-8, plateau_tolerance: 1}"}),
               "run.stop.plateau_tolerance: 1 is out of range"));
  CHECK(contains(parse_error(test::kTiny, {"run.stop={plateau_window: 1e-8, window: 1}"}),
                 "run.stop.window: unknown key 'window'; expected one of: plateau_window, "
                 "plateau_strain, plateau_tolerance, min_rise"));
}

TEST_CASE("a coagulating scene stops when n_p has levelled off - before t_end") {
  TempDir dir;
  const Scenario sc = tiny({kLongRun, kStop});
  const RunResult res = run_scenario(sc, options(dir.sub("a")));
  CHECK(res.complete);
  CHECK(res.stop_reason == "plateau");
  CHECK(value<std::string>(res.summary, "stop_reason") == "plateau");
  CHECK(contains(find_entry(res.summary, "stop_reason")->note, "n_p stayed within"));
  const double t_stop = value<double>(res.summary, "t_reached");
  CHECK(t_stop < 2e-5 / 2);  // coagulates within a few microseconds
  CHECK(value<double>(res.summary, "strain_reached") == doctest::Approx(1e6 * t_stop));

  // From what the trajectory holds: the rule holds at the last sample, and
  // where it held earlier the kinetic analysis still waited for the plateau
  // after the growth (the run stops once both agree), so t_c is reached.
  std::vector<double> t, frame_times;
  std::vector<std::int64_t> np;
  {
    TrajectoryReader r(dir.sub("a/trajectory.h5"));
    t = r.observable_times();
    np = r.observable("n_p");
    frame_times = r.frame_times();
  }
  REQUIRE(t.size() >= 12);
  CHECK(static_cast<std::int64_t>(t.size()) == value<std::int64_t>(res.summary, "samples"));
  CHECK(t.back() == t_stop);
  CHECK(rule_holds(t, np, t.size() - 1, 1e-6, 0.02, 0.5, 57));
  // (t_c itself may be missing for another reason, such as no lag phase: not
  // because the run ended before n_p levelled off.)
  CHECK_MESSAGE(!contains(find_entry(res.summary, "t_c_reached")->note, "levels off"),
                find_entry(res.summary, "t_c_reached")->note);
  // The last sample is a frame, and the checkpoint is there.
  CHECK(frame_times.back() == t_stop);
  const Checkpoint c = read_checkpoint(dir.sub("a/checkpoint.h5"));
  CHECK(c.state.t == t_stop);
  CHECK(c.samples == t.size());
  // The summary file says so too.
  const YAML::Node s = YAML::LoadFile(dir.sub("a/summary.yaml"));
  CHECK(s["stop_reason"]["value"].as<std::string>() == "plateau");
  CHECK(s["complete"]["value"].as<bool>());
  CHECK(s["t_reached"]["value"].as<double>() == t_stop);

  SUBCASE("resumed, it does no more work and says why it stopped") {
    const RunResult again = run_scenario(sc, options(dir.sub("a"), true));
    CHECK(again.complete);
    CHECK(again.stop_reason == "plateau");
    CHECK(value<double>(again.summary, "t_reached") == t_stop);
    CHECK(value<std::int64_t>(again.summary, "steps") == value<std::int64_t>(res.summary, "steps"));
    CHECK(TrajectoryReader(dir.sub("a/trajectory.h5")).observable_times().size() == t.size());
  }
  SUBCASE("resumed with a stricter stop, it continues to where that one holds") {
    const RunResult more =
        run_scenario(tiny({kLongRun, "run.stop={plateau_window: 2e-6, plateau_tolerance: 0}"}),
                     options(dir.sub("a"), true));
    CHECK(more.complete);
    const double t2 = value<double>(more.summary, "t_reached");
    CHECK(t2 > t_stop);
    std::vector<double> t_all;
    std::vector<std::int64_t> np_all;
    {
      TrajectoryReader r2(dir.sub("a/trajectory.h5"));
      t_all = r2.observable_times();
      np_all = r2.observable("n_p");
    }
    CHECK(t_all.back() == t2);
    if (more.stop_reason == "plateau")
      CHECK(rule_holds(t_all, np_all, t_all.size() - 1, 2e-6, 0, 0.5, 57));
    else
      CHECK(more.stop_reason == "t_end");
    for (std::size_t k = t.size(); k + 1 < t_all.size(); ++k)
      CHECK_FALSE(rule_holds(t_all, np_all, k, 2e-6, 0, 0.5, 57));
  }
  SUBCASE("the program says so and exits with 0, fresh and resumed") {
    const std::string file = dir.sub("long.yaml");
    std::ofstream(file) << test::kTiny;
    const std::string sets = fmt::format("--set '{}' --set '{}'", kLongRun, kStop);
    const test::Cli fresh =
        test::cli(fmt::format("run {} {} --out {}", file, sets, dir.sub("cli")));
    const int rc = fresh.status;
    const std::string out = fresh.out;
    INFO(out);
    CHECK(rc == 0);
    CHECK(contains(out, "n_p has levelled off, the run stops at t = "));
    CHECK(contains(out, "stop_reason: plateau"));
    const test::Cli resumed =
        test::cli(fmt::format("run {} {} --out {} --resume", file, sets, dir.sub("cli")));
    const int rc2 = resumed.status;
    const std::string out2 = resumed.out;
    INFO(out2);
    CHECK(rc2 == 0);
    CHECK(contains(out2, "the run had stopped at t = "));
    CHECK(contains(out2, "nothing to do"));
  }
}

TEST_CASE("a stable scene runs to t_end under run.stop") {
  // A strong double layer at a tenth of the shear rate: nothing aggregates,
  // n_p stays flat at 0, which is no plateau (the rise rule).
  TempDir dir;
  const Scenario sc =
      tiny({"interactions.edl.psi0=-0.04", "domain.G=1e5", "run={t_end: 2e-6, sample_dt: 1e-7}",
            "run.stop={plateau_window: 5e-7}"});
  const RunResult res = run_scenario(sc, options(dir.sub("a")));
  CHECK(res.complete);
  CHECK(res.stop_reason == "t_end");
  CHECK(value<double>(res.summary, "t_reached") == doctest::Approx(2e-6).epsilon(1e-12));
  CHECK(value<std::int64_t>(res.summary, "samples") == 21);
  const auto np = TrajectoryReader(dir.sub("a/trajectory.h5")).observable("n_p");
  CHECK(*std::max_element(np.begin(), np.end()) < 57 / 2);
}

TEST_CASE(
    "the plateau rule needs the window covered - n_p flat within the tolerance - and the rise") {
  // n_p: 0 for 1 us, then 10 (of N = 57) from t = 1 us on, sampled every 0.1 us.
  std::vector<SeriesPoint> s;
  for (int k = 0; k <= 30; ++k) {
    SeriesPoint p;
    p.t = 1e-7 * k;
    p.s.n_p = k < 10 ? 0 : 10;
    s.push_back(p);
  }
  const double tol = 1e-9 * 1e-7;
  // Flat at 10 over the last 1 us, but 10 < 0.5 x 57 above the start: no plateau.
  CHECK_FALSE(check_plateau(s, 57, {1e-6, 0.02, 0.5}, tol).reached);
  // With a rise of 10 / 57 = 0.175 enough, it is one.
  const PlateauCheck c = check_plateau(s, 57, {1e-6, 0.02, 0.15}, tol);
  CHECK(c.reached);
  CHECK(c.lo == 10);
  CHECK(c.hi == 10);
  CHECK(c.rise == 10);
  // A window reaching back to the step (t = 0.9 us holds n_p = 0) is not flat.
  CHECK_FALSE(check_plateau(s, 57, {2.1e-6, 0.02, 0.15}, tol).reached);
  // A window longer than the series is never covered.
  CHECK_FALSE(check_plateau(s, 57, {3.1e-6, 1.0 - 1e-12, 0.15}, tol).reached);
  // One particle in 10 lost within the window: a change of 0.1 of max n_p.
  s.back().s.n_p = 9;
  CHECK_FALSE(check_plateau(s, 57, {1e-6, 0.05, 0.15}, tol).reached);
  CHECK(check_plateau(s, 57, {1e-6, 0.1, 0.15}, tol).reached);
  // Nothing ever aggregated: n_p = 0 throughout is no plateau, whatever the rise asked.
  for (auto& p : s) p.s.n_p = 0;
  CHECK_FALSE(check_plateau(s, 57, {1e-6, 0.5, 1e-9}, tol).reached);
}

TEST_CASE("a run.stop that does not fire leaves the run bit for bit as without it") {
  TempDir dir;
  const RunResult a = run_scenario(tiny(), options(dir.sub("a")));
  // The window is the whole run: it can only hold at t_end, where the run ends anyway.
  const RunResult b =
      run_scenario(tiny({"run.stop={plateau_window: 3e-8}"}), options(dir.sub("b")));
  CHECK(a.stop_reason == "t_end");
  CHECK(b.stop_reason == "t_end");
  TrajectoryReader ra(dir.sub("a/trajectory.h5")), rb(dir.sub("b/trajectory.h5"));
  REQUIRE(ra.frames() == rb.frames());
  CHECK(ra.observable("n_p") == rb.observable("n_p"));
  CHECK(ra.frame_times() == rb.frame_times());
  Eigen::ArrayXd ax, ay, bx, by;
  for (std::size_t k = 0; k < ra.frames(); ++k) {
    ra.positions(k, ax, ay);
    rb.positions(k, bx, by);
    CHECK((ax == bx).all());
    CHECK((ay == by).all());
  }
  const Checkpoint ca = read_checkpoint(dir.sub("a/checkpoint.h5"));
  const Checkpoint cb = read_checkpoint(dir.sub("b/checkpoint.h5"));
  CHECK(ca.steps == cb.steps);
  CHECK((ca.state.vx == cb.state.vx).all());
  CHECK((ca.state.omega == cb.state.omega).all());
}

TEST_CASE("a sweep records why each run stopped") {
  SweepRecord rec;
  rec.status = SweepStatus::ok;
  rec.stop = "plateau";
  CHECK(parse_record(record_yaml(rec)).stop == "plateau");
  CHECK(parse_record("status: ok\nerror: \"\"\nresults: {}\nsets: []\n").stop.empty());

  TempDir dir;
  const std::string sweep = dir.sub("s.yaml");
  std::ofstream(sweep) << fmt::format(
      "sweep: s\nscenario: {}\nset:\n  run.t_end: 2e-5\n  run.sample_dt: 1e-7\n"
      "  run.stop.plateau_window: 1e-6\npoints:\n  - list:\n      - {{ interactions.edl.psi0: "
      "-0.01 }}\n",
      test::source_path("tests/scenarios/sweep_tiny.yaml"));
  SweepOptions o;
  o.out_dir = dir.sub("out");
  spdlog::set_level(spdlog::level::warn);
  Sweep s(load_sweep(sweep), o, nullptr);
  CHECK(run_sweep_serial(s) == 0);
  std::ifstream in(dir.sub("out/results.csv"));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  INFO(header, "\n", row);
  CHECK(contains(header, ",status,stop,n_runs,"));
  // The fields before `error` hold no commas here.
  auto fields = [](const std::string& line) {
    std::vector<std::string> f(1);
    for (char ch : line)
      if (ch == ',')
        f.emplace_back();
      else
        f.back().push_back(ch);
    return f;
  };
  const auto h = fields(header), r = fields(row);
  const auto at = std::find(h.begin(), h.end(), "stop") - h.begin();
  REQUIRE(static_cast<std::size_t>(at) < r.size());
  CHECK(r[0] == "run");
  CHECK(r[static_cast<std::size_t>(at)] == "plateau");
  CHECK(r[static_cast<std::size_t>(at) + 1] == "1");  // n_runs: finished
}
