// The output of a 3D run (tests/scenarios/tiny_3d.yaml, spheres in the 3D shear
// cell): its trajectory holds real z, the three components of velocities and
// spins and the box diag(L, H, W), periodic in x and z; its checkpoint (format
// 3) holds the 3D arrays, so that a killed run resumed from it ends bit for bit
// where the uninterrupted one does; `coagulum analyze`, `initial: kind file`
// and the checks of a state (state_check) take z into account.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "framework/analysis/analysis.hpp"
#include "framework/api/error.hpp"
#include "framework/app/analyze.hpp"
#include "framework/app/initial.hpp"
#include "framework/app/run.hpp"
#include "framework/app/state_check.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/h5md.hpp"
#include "framework/io/summary.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;
namespace fs = std::filesystem;

namespace {

using test::options;
using test::run_and_kill;
using test::TempDir;

// The box of tiny_3d.yaml.
constexpr double kL = 0.8e-6, kH = 0.6e-6, kW = 0.6e-6, kR = 50e-9;

std::string tiny_3d_text() {
  std::ifstream in(test::source_path("tests/scenarios/tiny_3d.yaml"));
  REQUIRE(in);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
Scenario tiny_3d(const std::string& extra = "", const std::vector<std::string>& sets = {}) {
  return parse_scenario(tiny_3d_text() + extra, "<tiny_3d>", sets);
}

// A coordinate taken into [0, L), as the trajectory stores a periodic one.
double wrapped(double x, double L) {
  x -= L * std::floor(x / L);
  return x >= L ? x - L : x;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Every series of two 3D trajectories, bit for bit (z, v_z and the spins too).
void check_same_trajectory(const std::string& a_path, const std::string& b_path) {
  TrajectoryReader a(a_path), b(b_path);
  REQUIRE(a.model_dimension() == 3);
  REQUIRE(b.model_dimension() == 3);
  REQUIRE(a.frames() == b.frames());
  REQUIRE(a.samples() == b.samples());
  CHECK(a.frame_steps() == b.frame_steps());
  CHECK(a.frame_times() == b.frame_times());
  for (const char* o : {"n_p", "n_p2", "n_aggregates", "largest_aggregate"})
    CHECK(a.observable(o) == b.observable(o));
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.frames(); ++k) {
    const State sa = a.state(k), sb = b.state(k);
    for (const auto m : {&State::x, &State::y, &State::z, &State::vx, &State::vy, &State::vz,
                         &State::omega_x, &State::omega_y, &State::omega})
      differing += ((sa.*m) != (sb.*m)).count();
    differing += a.aggregates(k) != b.aggregates(k);
  }
  CHECK(differing == 0);
}

void check_same_final_state(const std::string& a_dir, const std::string& b_dir) {
  const Checkpoint a = read_checkpoint(a_dir + "/checkpoint.h5");
  const Checkpoint b = read_checkpoint(b_dir + "/checkpoint.h5");
  REQUIRE(a.state.three_d());
  REQUIRE(b.state.three_d());
  CHECK(a.samples == b.samples);
  CHECK(a.steps == b.steps);
  CHECK(a.rhs_evaluations == b.rhs_evaluations);
  CHECK(a.state.t == b.state.t);
  for (const auto m : {&State::x, &State::y, &State::z, &State::vx, &State::vy, &State::vz,
                       &State::omega_x, &State::omega_y, &State::omega}) {
    REQUIRE((a.state.*m).size() == static_cast<Eigen::Index>(a.state.size()));
    CHECK(((a.state.*m) == (b.state.*m)).all());
  }
  CHECK(a.history == b.history);
  CHECK(a.integrator_state == b.integrator_state);
}

void check_same_summary(const Summary& a, const Summary& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO(a[k].key);
    CHECK(a[k].key == b[k].key);
    if (a[k].key == "wall_time" || a[k].key == "output_time" || a[k].key == "sim_rate" ||
        a[k].key == "steps_per_s")
      continue;
    CHECK(a[k].value == b[k].value);
  }
}

std::int64_t count_entry(const Summary& s, const char* key) {
  const SummaryEntry* e = find_entry(s, key);
  REQUIRE(e);
  return std::get<std::int64_t>(e->value);
}

std::string start_error(const Scenario& sc) {
  try {
    build_scene(sc, compose(sc));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a 3D run's trajectory holds z - v_z and 3D spins - its last frame is the final state") {
  TempDir dir;
  const RunResult run = run_scenario(tiny_3d(), options(dir.sub("run")));
  CHECK(run.complete);
  const TrajectoryReader r(dir.sub("run/trajectory.h5"));
  CHECK(r.format_version() == 2);
  CHECK(r.model_dimension() == 3);
  CHECK(r.three_d());
  REQUIRE(r.has_spins());
  CHECK(r.periodic_x());
  CHECK(r.periodic_z());
  CHECK(r.Lx() == kL);
  CHECK(r.Ly() == kH);
  CHECK(r.Lz() == kW);
  REQUIRE(r.frames() == 16);
  const std::size_t n = r.particles();
  // phi L H W / (4/3 pi R^3) = 0.25 * 2.88e-19 / 5.236e-22 = 137.5, rounded.
  CHECK(n == 138);

  // The final checkpoint holds the state at t_end unwrapped: the last frame
  // is it, with x and z wrapped into [0, L) and [0, W).
  const Checkpoint c = read_checkpoint(dir.sub("run/checkpoint.h5"));
  REQUIRE(c.state.three_d());
  REQUIRE(c.state.size() == n);
  Eigen::ArrayXd x, y, z, vx, vy, vz, wx, wy, w;
  r.positions(15, x, y, z);
  r.velocities(15, vx, vy, vz);
  r.spins(15, wx, wy, w);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    differing += x[j] != wrapped(c.state.x[j], kL);
    differing += y[j] != c.state.y[j];
    differing += z[j] != wrapped(c.state.z[j], kW);
  }
  CHECK(differing == 0);
  CHECK((vx == c.state.vx).all());
  CHECK((vy == c.state.vy).all());
  CHECK((vz == c.state.vz).all());
  CHECK((wx == c.state.omega_x).all());
  CHECK((wy == c.state.omega_y).all());
  CHECK((w == c.state.omega).all());
  // The third dimension is there: z spread over the cell, the bonded
  // spheres spinning about x and y (rolling, twisting) and moving along z.
  CHECK(z.minCoeff() >= 0);
  CHECK(z.maxCoeff() < kW);
  CHECK(z.maxCoeff() - z.minCoeff() > 0.5 * kW);
  CHECK((wx != 0).any());
  CHECK((wy != 0).any());
  CHECK((vz != 0).any());
  // The frame as a state: the same arrays, and the frame's time.
  const State s = r.state(15);
  CHECK(s.three_d());
  CHECK((s.z == z).all());
  CHECK((s.omega_x == wx).all());
  CHECK(s.t == r.frame_times()[15]);
  // The 2D reading of the same frame gives x, y alone.
  Eigen::ArrayXd x2, y2;
  r.positions(15, x2, y2);
  CHECK((x2 == x).all());
  CHECK((y2 == y).all());

  // The stored aggregates are the components of the 3D bond graph of the
  // stored positions (with the images across x and z).
  const double h_bond = std::get<double>(find_entry(run.summary, "h_bond")->value);
  const BondGeometry g{kR, h_bond, true, kL, 3, Box3{}.with_period(0, kL).with_period(2, kW)};
  std::size_t other_labels = 0;
  for (std::size_t k = 0; k < r.frames(); ++k) {
    std::vector<int> labels;
    r.positions(k, x, y, z);
    find_aggregates(x, y, z, g, &labels);
    other_labels += labels != r.aggregates(k);
  }
  CHECK(other_labels == 0);
  CHECK(r.observable("n_p").back() > 0);  // doublets formed: the check above can fail

  // `coagulum analyze` of the trajectory finds what the run found.
  const Summary a = analyze_trajectory(dir.sub("run/trajectory.h5"));
  for (const char* key : {"n_p", "n_p2", "n_aggregates", "largest_aggregate"})
    CHECK(count_entry(a, key) == count_entry(run.summary, key));
  CHECK(find_entry(a, "k11")->value == find_entry(run.summary, "k11")->value);
}

TEST_CASE("a killed 3D run resumed from its checkpoint ends bit for bit where the whole run does") {
  TempDir dir;
  const Scenario sc = tiny_3d();
  const RunResult whole = run_scenario(sc, options(dir.sub("whole")));

  // Killed after sample 9: the last checkpoint holds samples 0..7, the
  // trajectory two samples more, which the resumed run cuts off and redoes.
  run_and_kill(sc, options(dir.sub("cut")), 9);
  {
    const Checkpoint c = read_checkpoint(dir.sub("cut/checkpoint.h5"));
    CHECK(c.samples == 8);
    CHECK(c.state.three_d());
    CHECK_FALSE(c.contacts.empty());  // contact history is part of what is restored
    CHECK_FALSE(c.history.empty());
    TrajectoryReader r(dir.sub("cut/trajectory.h5"));
    CHECK(r.samples() == 10);
  }
  const RunResult resumed = run_scenario(sc, options(dir.sub("cut"), true));
  CHECK(resumed.complete);
  check_same_trajectory(dir.sub("whole/trajectory.h5"), dir.sub("cut/trajectory.h5"));
  check_same_summary(whole.summary, resumed.summary);
  check_same_final_state(dir.sub("whole"), dir.sub("cut"));

  // Killed twice, once before the first checkpoint is replaced.
  run_and_kill(sc, options(dir.sub("twice")), 5);
  run_and_kill(sc, options(dir.sub("twice"), true), 13);
  run_scenario(sc, options(dir.sub("twice"), true));
  check_same_trajectory(dir.sub("whole/trajectory.h5"), dir.sub("twice/trajectory.h5"));
  check_same_final_state(dir.sub("whole"), dir.sub("twice"));

  // A finished run extended to a later t_end continues as one longer run.
  const std::vector<std::string> longer = {"run.t_end=4e-8"};
  run_scenario(tiny_3d("", longer), options(dir.sub("long")));
  const RunResult ext = run_scenario(tiny_3d("", longer), options(dir.sub("whole"), true));
  CHECK(count_entry(ext.summary, "samples") == 21);
  check_same_trajectory(dir.sub("long/trajectory.h5"), dir.sub("whole/trajectory.h5"));
  check_same_final_state(dir.sub("long"), dir.sub("whole"));
}

TEST_CASE("a 3D checkpoint reads back bit for bit - format 3 - a 2D one stays format 2") {
  TempDir dir;
  const std::string path = dir.sub("checkpoint.h5");
  Checkpoint c;
  c.scenario_yaml = "scenario: x3\n";
  c.integrator_kind = "verlet";
  c.samples = 2;
  c.state.resize(5, 3);
  for (Eigen::Index i = 0; i < 5; ++i) {
    const auto d = static_cast<double>(i);
    c.state.x[i] = 1e-7 * d;
    c.state.y[i] = 2e-7 + 1e-9 * d;
    c.state.z[i] = -3e-7 * d;  // unwrapped
    c.state.vx[i] = 1e-3 * d;
    c.state.vy[i] = -2e-3;
    c.state.vz[i] = std::nextafter(4e-3 * d, 1.0);
    c.state.omega_x[i] = 10 + d;
    c.state.omega_y[i] = -20 * d;
    c.state.omega[i] = 1e-300 * d;
  }
  c.state.t = 3.25e-9;
  c.contacts = {{0, 1, 0}};
  c.history = {0.5, -0.25, 1e-12};
  c.integrator_state = {1, 2, 3};
  write_checkpoint(path, c);
  const Checkpoint d = read_checkpoint(path);
  REQUIRE(d.state.three_d());
  for (const auto m : {&State::x, &State::y, &State::z, &State::vx, &State::vy, &State::vz,
                       &State::omega_x, &State::omega_y, &State::omega})
    CHECK(((d.state.*m) == (c.state.*m)).all());
  CHECK(d.state.t == c.state.t);
  CHECK(d.history == c.history);

  // A damaged z is refused: the digest covers the 3D arrays.
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    in.close();
    const double v = c.state.vz[3];
    const std::string pattern(reinterpret_cast<const char*>(&v), sizeof v);
    const auto p = bytes.find(pattern);
    REQUIRE(p != std::string::npos);
    bytes[p + 1] = static_cast<char>(bytes[p + 1] ^ 0x21);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    CHECK_THROWS_WITH_AS(read_checkpoint(path), doctest::Contains("damaged"), Error);
  }

  // A 2D checkpoint has neither the dimension nor the 3D arrays (format 2,
  // as before the 3D engine); the 3D one has both.
  auto file_text = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  };
  write_checkpoint(path, c);
  const std::string three = file_text(path);
  CHECK(contains(three, "omega_x"));
  CHECK(contains(three, "dimension"));
  Checkpoint flat = c;
  flat.state.resize(5, 2);
  write_checkpoint(path, flat);
  const std::string two = file_text(path);
  CHECK_FALSE(contains(two, "omega_x"));
  CHECK_FALSE(contains(two, "dimension"));
  CHECK_FALSE(read_checkpoint(path).state.three_d());
  CHECK(read_checkpoint(path).state.z.size() == 0);
}

TEST_CASE("a trajectory takes only states of its model's dimension") {
  TempDir dir;
  TrajectoryHeader h;
  h.particles = 3;
  h.dimension = 3;
  h.periodic_x = h.periodic_z = true;
  h.Lx = kL;
  h.Ly = kH;
  h.Lz = kW;
  State s3, s2;
  s3.resize(3, 3);
  s3.z << -1e-7, 0.7e-6, 2e-7;  // wrapped into [0, W) when written
  s2.resize(3);
  {
    TrajectoryWriter w(dir.sub("a.h5"), h);
    CHECK_THROWS_WITH_AS(w.append_frame(0, 0.0, s2, {0, 1, 2}),
                         doctest::Contains("a 2D state in a trajectory of a 3D model"), Error);
  }
  {
    TrajectoryWriter w(dir.sub("b.h5"), h);
    w.append_frame(0, 0.0, s3, {0, 1, 2});
    w.append_observables(0, 0.0, ClusterStats{});
    w.commit();
  }
  const TrajectoryReader r(dir.sub("b.h5"));
  Eigen::ArrayXd x, y, z;
  r.positions(0, x, y, z);
  CHECK(z[0] == wrapped(-1e-7, kW));
  CHECK(z[1] == wrapped(0.7e-6, kW));
  CHECK(z[2] == 2e-7);
  h.dimension = 2;
  TrajectoryWriter w(dir.sub("c.h5"), h);
  CHECK_THROWS_WITH_AS(w.append_frame(0, 0.0, s3, {0, 1, 2}),
                       doctest::Contains("a 3D state in a trajectory of a 2D model"), Error);
}

TEST_CASE("initial: kind file starts a 3D run from a 3D frame or a CSV with z") {
  TempDir dir;
  run_scenario(tiny_3d(), options(dir.sub("run")));
  const std::string traj = dir.sub("run/trajectory.h5");
  const State last = TrajectoryReader(traj).state(15);

  // The frame with its velocities and spins: exactly that state.
  const Scenario sc = tiny_3d(
      fmt::format("initial: {{ kind: file, file: '{}', velocities: file, min_gap: 0 }}\n", traj));
  const auto scene = build_scene(sc, compose(sc));
  REQUIRE(scene->state.three_d());
  for (const auto m : {&State::x, &State::y, &State::z, &State::vx, &State::vy, &State::vz,
                       &State::omega_x, &State::omega_y, &State::omega})
    CHECK(((scene->state.*m) == (last.*m)).all());
  CHECK(scene->state.t == 0);
  CHECK_FALSE(scene->contacts().empty());  // the frame's bonded pairs are in contact at t = 0

  // Without its velocities: the fluid's, u = G (y - R_p) along x, rotation -G/2 about z.
  const Scenario still =
      tiny_3d(fmt::format("initial: {{ kind: file, file: '{}', min_gap: 0 }}\n", traj));
  const auto s2 = build_scene(still, compose(still));
  CHECK((s2->state.z == last.z).all());
  for (std::size_t i = 0; i < s2->state.size(); ++i) {
    CHECK(s2->state.vx[i] == doctest::Approx(1e6 * (last.y[i] - kR)).epsilon(1e-12));
    CHECK(s2->state.vz[i] == 0);
    CHECK(s2->state.omega_x[i] == 0);
    CHECK(s2->state.omega[i] == -0.5e6);
  }

  // A CSV with the columns of 3D, in an order of its own.
  const std::string csv = dir.sub("start.csv");
  {
    std::ofstream out(csv);
    out << "# a 3D configuration\nz, x, y, omega, vz, vx, vy, omega_y, omega_x\n";
    for (std::size_t i = 0; i < last.size(); ++i)
      out << fmt::format(
          "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", last.z[i],
          last.x[i], last.y[i], last.omega[i], last.vz[i], last.vx[i], last.vy[i], last.omega_y[i],
          last.omega_x[i]);
  }
  const Scenario from_csv = tiny_3d(
      fmt::format("initial: {{ kind: file, file: '{}', velocities: file, min_gap: 0 }}\n", csv));
  const auto s3 = build_scene(from_csv, compose(from_csv));
  for (const auto m : {&State::x, &State::y, &State::z, &State::vx, &State::vy, &State::vz,
                       &State::omega_x, &State::omega_y, &State::omega})
    CHECK(((s3->state.*m) == (last.*m)).all());

  // What does not fit a 3D domain, each named.
  auto csv_error = [&](const std::string& name, const std::string& body) {
    const std::string p = dir.sub(name);
    std::ofstream(p) << body;
    return start_error(tiny_3d(fmt::format("initial: {{ kind: file, file: '{}' }}\n", p)));
  };
  std::string m = csv_error("flat.csv", "x,y\n1e-7,2e-7\n");
  CHECK(contains(m, "flat.csv:1: the header needs the columns x, y and z"));
  m = csv_error("part.csv", "x,y,z,vx,vy\n1e-7,2e-7,1e-7,0,0\n");
  CHECK(contains(m, "part.csv:1: the header names some of vx, vy and vz"));
  m = csv_error("spin.csv", "x,y,z,omega\n1e-7,2e-7,1e-7,0\n");
  CHECK(contains(m, "spin.csv:1: the header names some of omega_x, omega_y and omega"));
  // A 2D trajectory for the 3D domain, a 3D one for a 2D domain, another box.
  const std::string flat_traj = dir.sub("flat");
  run_scenario(test::tiny(), options(flat_traj));
  m = start_error(
      tiny_3d(fmt::format("initial: {{ kind: file, file: '{}/trajectory.h5' }}\n", flat_traj)));
  CHECK(contains(m, "<tiny_3d>: initial.file: "));
  CHECK(contains(m, "it holds a 2D run, and the scenario's domain shear_cell_3d is 3D"));
  m = start_error(parse_scenario(
      std::string(test::kTiny) + fmt::format("initial: {{ kind: file, file: '{}' }}\n", traj),
      "<flat>"));
  CHECK(contains(m, "it holds a 3D run, and the scenario's domain shear_cell_2d is 2D"));
  m = start_error(
      tiny_3d(fmt::format("initial: {{ kind: file, file: '{}' }}\n", traj), {"domain.W=0.7e-6"}));
  CHECK(contains(m,
                 "its box (8e-07 x 6e-07 x 6e-07 m, periodic in x and z) is not the "
                 "scenario's (8e-07 x 6e-07 x 7e-07 m"));
  // A 2D domain's CSV names no z.
  const std::string z2 = dir.sub("z2.csv");
  std::ofstream(z2) << "x,y,z\n1e-7,2e-7,0\n";
  m = start_error(parse_scenario(
      std::string(test::kTiny) + fmt::format("initial: {{ kind: file, file: '{}' }}\n", z2),
      "<flat>"));
  CHECK(contains(m, "the header names the column 'z' of a 3D configuration"));
}

TEST_CASE("the checks of a 3D state take z into account - overlaps and escapes") {
  const Scenario sc = tiny_3d();
  const auto scene = build_scene(sc, compose(sc));
  const State placed = scene->state;
  REQUIRE(placed.three_d());
  CHECK(state_problem(*scene, placed, kR).empty());
  CHECK(escape_problem(sc, *scene, placed).empty());

  // Two spheres above one another in x and y: apart when their centres are
  // 1.5 R_p apart in z, overlapping far beyond any contact at 0.5 R_p (the
  // check in the plane alone would find them 0 m apart either way); the same
  // across the periodic z faces.
  auto pair_at = [](double z0, double z1) {
    State p;
    p.resize(2, 3);
    p.x << 0.4e-6, 0.4e-6;
    p.y << 0.3e-6, 0.3e-6;
    p.z << z0, z1;
    return p;
  };
  CHECK(state_problem(*scene, pair_at(0.2e-6, 0.2e-6 + 1.5 * kR), kR).empty());
  CHECK(contains(state_problem(*scene, pair_at(0.2e-6, 0.2e-6 + 0.5 * kR), kR),
                 "particles 0 and 1 are 2.5e-08 m apart, centre to centre, less than R_p"));
  CHECK(state_problem(*scene, pair_at(0.1 * kR, kW - 1.4 * kR), kR).empty());
  CHECK(contains(state_problem(*scene, pair_at(0.1 * kR, kW - 0.4 * kR), kR),
                 "particles 0 and 1 are"));

  // A z that is not finite; a centre beyond the wall at y = H.
  State s = placed;
  s.z[4] = NAN;
  CHECK(contains(state_problem(*scene, s, kR), "particle 4 has a value that is not finite"));
  const std::string esc = escape_problem(sc, *scene, s);
  CHECK(contains(esc, "particle 4 left the domain"));
  CHECK(contains(esc, "not finite"));
  s = placed;
  s.y[2] = kH + 1e-9;
  CHECK(contains(state_problem(*scene, s, kR), "particle 2 at (x, y, z) = ("));
  CHECK(contains(escape_problem(sc, *scene, s), "beyond the wall at y = 6e-07 m"));
  // A 2D state for the 3D scene.
  State flat;
  flat.resize(placed.size());
  CHECK(contains(state_problem(*scene, flat, kR), "a 2D state, and the scenario's domain is 3D"));
}

TEST_CASE("the scripts draw a 3D run - a projection onto x-y - a slab in z") {
  if (std::system("/usr/bin/python3 -c 'import h5py, matplotlib' >/dev/null 2>&1") != 0) {
    MESSAGE("no /usr/bin/python3 with h5py and matplotlib: skipped");
    return;
  }
  TempDir dir;
  run_scenario(tiny_3d(), options(dir.sub("run")));
  const std::string script = dir.sub("check.py");
  std::ofstream(script) << R"(import sys, importlib.machinery, importlib.util, h5py, numpy as np
loader = importlib.machinery.SourceFileLoader("snap", sys.argv[1] + "/scripts/snapshots")
spec = importlib.util.spec_from_loader("snap", loader)
snap = importlib.util.module_from_spec(spec)
loader.exec_module(snap)
t = snap.Trajectory(sys.argv[2])
assert t.dimension == 3 and t.periodic and t.periodic_z, (t.dimension, t.periodic_z)
assert (t.L, t.H, t.W) == (0.8e-6, 0.6e-6, 0.6e-6), (t.L, t.H, t.W)
xy, labels = t.frame(15)
xyz = t.positions(15)
with h5py.File(sys.argv[2], "r") as f:
    v = f["particles/all/position/value"][15]
assert (xyz == v).all() and (xy == v[:, :2]).all()
# A slab: the particles whose centres lie in it, or whose spheres cut it.
keep = t.in_slab(xyz[:, 2], 0.1e-6, 0.3e-6)
z = v[:, 2]
assert (keep == ((z > 0.1e-6 - t.R_p) & (z < 0.3e-6 + t.R_p))).all()
assert 0 < keep.sum() < len(z)
print("ok")
)";
  const std::string traj = dir.sub("run/trajectory.h5");
  CHECK(std::system(
            fmt::format("/usr/bin/python3 {} {} {}", script, COAGULUM_SOURCE_DIR, traj).c_str()) ==
        0);
  for (const char* extra : {"", "--slab 0.1e-6,0.3e-6"}) {
    const std::string png = dir.sub(fmt::format("panel{}.png", extra[0] ? "_slab" : ""));
    CHECK(std::system(fmt::format("/usr/bin/python3 {}/scripts/snapshots {} --count 2 --panel {} "
                                  "--dpi 40 {} >/dev/null",
                                  COAGULUM_SOURCE_DIR, traj, png, extra)
                          .c_str()) == 0);
    CHECK(fs::exists(png));
    CHECK(fs::file_size(png) > 1000);
  }
  // A slab outside the cell is an error, not an empty picture.
  CHECK(std::system(fmt::format("/usr/bin/python3 {}/scripts/snapshots {} --count 1 --panel {} "
                                "--slab 1e-6,2e-6 2>/dev/null",
                                COAGULUM_SOURCE_DIR, traj, dir.sub("none.png"))
                        .c_str()) != 0);
}

// ---------------------------------------------------------------- Lees-Edwards

namespace {

// A lees_edwards_3d run (bulk shear, images across the y faces): L = H = W =
// 0.6 um, G = 1e7 s^-1, so that the image offset G H t passes L twice by
// t_end = 2e-7 s and doublets form across the moving faces.
constexpr double kLe = 0.6e-6, kGe = 1e7;

Scenario lees_edwards(const std::vector<std::string>& sets = {}) {
  return parse_scenario(
      "scenario: le_out\nseed: 3\n"
      "material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }\n"
      "fluid: { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }\n"
      "domain: { kind: lees_edwards_3d, L: 0.6e-6, H: 0.6e-6, W: 0.6e-6, phi: 0.2, G: 1e7, "
      "min_gap: 1e-9 }\n"
      "interactions:\n"
      "  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }\n"
      "  edl: { psi0: -0.010, kappa_inv: 1e-9, h_cut: 30e-9 }\n"
      "  jkr_shifted: {}\n  normal_dissipation: {}\n  sliding: {}\n  rolling: {}\n"
      "  twisting: {}\n  stokes_drag: {}\n  fluid_torque: {}\n"
      "integrator: { kind: verlet, dt: 1e-10 }\n"
      "run: { t_end: 2e-7, sample_dt: 1e-8, checkpoint_every: 4 }\n",
      "<le_out>", sets);
}

// Union-find of the bond graph computed here, by hand: the images of j are at
// (x_j + k Delta + a L, y_j + k H, z_j + c W) (the image one period up y
// displaced by +Delta along x), a bond a centre distance below 2 R_p + h_bond
// at the nearest image. Returns each particle's root; `across` counts the
// bonds whose nearest image lies across a y face.
std::vector<std::size_t> components_by_hand(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                                            const Eigen::ArrayXd& z, double delta, double h_bond,
                                            std::size_t& across) {
  const std::size_t n = static_cast<std::size_t>(x.size());
  std::vector<std::size_t> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = i;
  auto find = [&](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  const double r_c = 2 * kR + h_bond;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
      double best = INFINITY;
      long best_k = 0;
      for (long k = -2; k <= 2; ++k) {  // j's image k periods up y
        const double dy = y[b] + static_cast<double>(k) * kLe - y[a];
        double dx = x[b] + static_cast<double>(k) * delta - x[a];
        dx -= kLe * std::round(dx / kLe);
        double dz = z[b] - z[a];
        dz -= kLe * std::round(dz / kLe);
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (d < best) {
          best = d;
          best_k = k;
        }
      }
      if (best < r_c) {
        across += best_k != 0;
        root[find(i)] = find(j);
      }
    }
  for (std::size_t i = 0; i < n; ++i) root[i] = find(i);
  return root;
}

// Whether two labellings group the particles alike.
bool same_partition(const std::vector<std::size_t>& a, const std::vector<int>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      if ((a[i] == a[j]) != (b[i] == b[j])) return false;
  return true;
}

}  // namespace

TEST_CASE(
    "lees_edwards_3d: the trajectory stores each frame's image offset G H t mod L - analyze finds "
    "the run's aggregates across the moving face") {
  TempDir dir;
  const RunResult run = run_scenario(lees_edwards(), options(dir.sub("run")));
  REQUIRE(run.complete);
  const std::string path = dir.sub("run/trajectory.h5");
  const TrajectoryReader r(path);
  REQUIRE(r.lees_edwards());
  CHECK(r.shear_gradient() == 1);  // the images across the y faces ...
  CHECK(r.shear_flow() == 0);      // ... offset along x
  CHECK(r.shear_period() == kLe);
  REQUIRE(r.frames() == 21);
  const auto times = r.frame_times();
  const auto offsets = r.lees_edwards_offsets();
  REQUIRE(offsets.size() == 21);
  // By hand: G H t reduced into [0, L) (G > 0), at each frame's time.
  double worst = 0;
  int wraps = 0;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const double raw = kGe * kLe * times[k];
    const double expected = raw - kLe * std::floor(raw / kLe);
    worst = std::max(worst, std::fabs(offsets[k] - expected));
    CHECK(offsets[k] >= 0);
    CHECK(offsets[k] < kLe);
    if (k > 0) wraps += offsets[k] < offsets[k - 1];
  }
  MESSAGE("worst |offset - G H t mod L| = " << worst << " m over " << offsets.size()
                                            << " frames; the offset wrapped " << wraps << " times");
  CHECK(worst <= 1e-12 * kLe);
  CHECK(wraps == 2);  // G H t_end / L = 2: both wraps are in the file

  // The stored aggregates are the components of the bond graph built here
  // from the file alone (positions, offsets, h_bond), with the documented
  // sign: the image at y + H displaced by +Delta. The opposite sign groups
  // the particles otherwise (the offset and its sign matter here).
  const double h_bond = std::get<double>(find_entry(run.summary, "h_bond")->value);
  Eigen::ArrayXd x, y, z;
  std::size_t across = 0, mismatched = 0, mismatched_flipped = 0;
  for (std::size_t k = 0; k < r.frames(); ++k) {
    r.positions(k, x, y, z);
    const auto labels = r.aggregates(k);
    mismatched += !same_partition(components_by_hand(x, y, z, offsets[k], h_bond, across), labels);
    std::size_t ignored = 0;
    mismatched_flipped +=
        !same_partition(components_by_hand(x, y, z, -offsets[k], h_bond, ignored), labels);
  }
  MESSAGE(across << " bonds across a y face over the frames; frames grouped otherwise with -Delta: "
                 << mismatched_flipped);
  CHECK(across > 0);
  CHECK(mismatched == 0);
  CHECK(mismatched_flipped > 0);

  // `coagulum analyze` finds the run's aggregates at every frame: the same
  // final counts and the same kinetics (which every frame enters).
  const Summary a = analyze_trajectory(path);
  for (const char* key : {"n_p", "n_p2", "n_aggregates", "largest_aggregate"})
    CHECK(count_entry(a, key) == count_entry(run.summary, key));
  CHECK(count_entry(a, "n_p") > 0);
  CHECK(find_entry(a, "k11")->value == find_entry(run.summary, "k11")->value);
  CHECK(find_entry(a, "t_c11")->value == find_entry(run.summary, "t_c11")->value);
}

TEST_CASE("lees_edwards_3d: analyze refuses a trajectory without image offsets - naming the file") {
  TempDir dir;
  const Scenario sc = lees_edwards();
  // A file as one written before the offsets were stored: the run's box,
  // its scenario, no Lees-Edwards images named.
  TrajectoryHeader h;
  h.particles = 3;
  h.dimension = 3;
  h.periodic_x = h.periodic_z = true;
  h.Lx = h.Lz = kLe;
  h.scenario_yaml = sc.resolved_yaml;
  State s;
  s.resize(3, 3);
  s.x << 1e-7, 2e-7, 3e-7;
  s.y << 1e-7, 3e-7, 5e-7;
  const std::string old = dir.sub("old.h5");
  {
    TrajectoryWriter w(old, h);
    w.append_frame(0, 0.0, s, {0, 1, 2});
    w.append_observables(0, 0.0, ClusterStats{});
    w.commit();
  }
  CHECK_FALSE(TrajectoryReader(old).lees_edwards());
  auto error_of = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  CHECK(contains(error_of([&] { TrajectoryReader(old).lees_edwards_offsets(); }),
                 old + ": /observables/lees_edwards_offset: no such dataset"));
  const std::string m = error_of([&] { analyze_trajectory(old); });
  MESSAGE(m);
  CHECK(contains(m, old + ": the scenario's domain 'lees_edwards_3d' has Lees-Edwards images, "
                          "and the file names none"));
  CHECK(contains(m, "/observables/lees_edwards_offset"));

  // The writer takes an offset with each frame of a sheared file, and only there.
  h.shear_gradient = 1;
  h.shear_flow = 0;
  h.shear_period = kLe;
  {
    TrajectoryWriter w(dir.sub("a.h5"), h);
    CHECK_THROWS_WITH_AS(w.append_frame(0, 0.0, s, {0, 1, 2}),
                         doctest::Contains("needs its image offset"), Error);
  }
  {
    TrajectoryWriter w(dir.sub("b.h5"), h);
    CHECK_THROWS_WITH_AS(w.append_frame(0, 0.0, s, {0, 1, 2}, NAN),
                         doctest::Contains("an image offset that is not finite"), Error);
  }
  h.shear_gradient = -1;
  {
    TrajectoryWriter w(dir.sub("c.h5"), h);
    CHECK_THROWS_WITH_AS(w.append_frame(0, 0.0, s, {0, 1, 2}, 1e-7),
                         doctest::Contains("an image offset for a trajectory without"), Error);
  }
  h.shear_gradient = h.shear_flow = 0;
  CHECK_THROWS_WITH_AS(TrajectoryWriter(dir.sub("d.h5"), h),
                       doctest::Contains("Lees-Edwards images need a 3D model, distinct gradient "
                                         "and flow axes"),
                       Error);
}

TEST_CASE("lees_edwards_3d: a killed run resumed ends bit for bit where the whole run does") {
  // The offset is a function of t alone (Scene::box3_at): the checkpoint's
  // time rebuilds it, and the resumed trajectory's offsets, aggregates and
  // states are those of the uninterrupted run. Frames every other sample.
  TempDir dir;
  const Scenario sc = lees_edwards({"run.t_end=1.2e-7", "run.trajectory_every=2"});
  run_scenario(sc, options(dir.sub("whole")));
  run_and_kill(sc, options(dir.sub("cut")), 9);
  {
    const Checkpoint c = read_checkpoint(dir.sub("cut/checkpoint.h5"));
    CHECK(c.samples == 8);
    CHECK_FALSE(c.contacts.empty());
    CHECK(TrajectoryReader(dir.sub("cut/trajectory.h5")).frames() == 5);  // samples 0, 2, .., 8
  }
  run_scenario(sc, options(dir.sub("cut"), true));
  check_same_trajectory(dir.sub("whole/trajectory.h5"), dir.sub("cut/trajectory.h5"));
  check_same_final_state(dir.sub("whole"), dir.sub("cut"));
  const TrajectoryReader a(dir.sub("whole/trajectory.h5")), b(dir.sub("cut/trajectory.h5"));
  REQUIRE(a.frames() == 7);  // samples 0, 2, .., 12
  CHECK(a.lees_edwards_offsets() == b.lees_edwards_offsets());
  const auto t = b.frame_times();
  const auto o = b.lees_edwards_offsets();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double raw = kGe * kLe * t[k];
    CHECK(o[k] == doctest::Approx(raw - kLe * std::floor(raw / kLe)).epsilon(1e-12));
  }
}

TEST_CASE("MDAnalysis opens a lees_edwards_3d trajectory - with each frame's image offset") {
  if (std::system("/usr/bin/python3 -c 'import MDAnalysis' >/dev/null 2>&1") != 0)
    FAIL(
        "MDAnalysis is not installed for /usr/bin/python3: run scripts/setup "
        "(it installs Debian's python3-mdanalysis)");
  TempDir dir;
  run_scenario(lees_edwards({"run.t_end=1e-7"}), options(dir.sub("run")));
  const std::size_t n = TrajectoryReader(dir.sub("run/trajectory.h5")).particles();
  const std::string cmd = fmt::format(
      "PYTHONWARNINGS=ignore /usr/bin/python3 {}/tests/mdanalysis/open_lees_edwards.py {} {} 11",
      COAGULUM_SOURCE_DIR, dir.sub("run/trajectory.h5"), n);
  CHECK(std::system(cmd.c_str()) == 0);
}
