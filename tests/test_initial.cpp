// Initial configurations (MODEL.md §10): the default random placement
// unchanged, a start from a given configuration (H5MD frame, CSV) with its
// checks, and random placement around seed aggregates.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "framework/analysis/analysis.hpp"
#include "framework/api/error.hpp"
#include "framework/app/initial.hpp"
#include "framework/app/run.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/seeds.hpp"
#include "framework/io/h5md.hpp"
#include "tests/run_support.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

constexpr double kR = 50e-9;

// A 3 um x 1.5 um shear cell at phi = 0.3: N = llround(0.3 L (L/2) / (pi R^2)) = 172.
std::string cell(const std::string& initial, const std::string& domain_extra = "", int seed = 5) {
  return fmt::format(R"(scenario: initial_test
seed: {}
domain: {{ kind: shear_cell_2d, L: 3.0e-6, phi: 0.30, G: 1.0e5, min_gap: 1e-9{} }}
interactions:
  vdw:                {{ A_H: 1.3e-20, h_cut: 30e-9 }}
  edl:                {{ psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }}
  jkr_shifted:        {{}}
  normal_dissipation: {{ alpha_f: 0.34 }}
  sliding:            {{ mu_f: 0.3 }}
  rolling:            {{ theta_crit: 0.01 }}
  hydration_wall:     {{ F0: 2e8, delta0: 3e-10 }}
  stokes_drag:        {{}}
  fluid_torque:       {{}}
integrator: {{ kind: verlet, dt: 1e-10 }}
run: {{ t_end: 2e-9, sample_dt: 1e-9 }}
{}
)",
                     seed, domain_extra, initial);
}
constexpr std::size_t kCellN = 172;
constexpr double kL = 3.0e-6, kH = 1.5e-6;

std::unique_ptr<Scene> start(const std::string& text) {
  const Scenario sc = parse_scenario(text, "<start>");
  return build_scene(sc, compose(sc));
}

std::string start_error(const std::string& text) {
  try {
    start(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// text with its first `from` replaced by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Surface gap of i and j, nearest image along x (period kL), by hand.
double gap(const State& s, std::size_t i, std::size_t j) {
  double dx = s.x[i] - s.x[j];
  dx -= kL * std::round(dx / kL);
  return std::hypot(dx, s.y[i] - s.y[j]) - 2 * kR;
}

void write_csv(const std::string& path, const State& s, bool velocities) {
  std::ofstream out(path);
  out << "# a configuration\n" << (velocities ? "x, y, vx, vy, omega\n" : "x,y\n");
  for (std::size_t i = 0; i < s.size(); ++i) {
    out << fmt::format("{:.17g},{:.17g}", s.x[i], s.y[i]);
    if (velocities) out << fmt::format(",{:.17g},{:.17g},{:.17g}", s.vx[i], s.vy[i], s.omega[i]);
    out << "\n";
  }
}

// How many aggregates of each size the labels of find_aggregates make.
std::map<int, int> aggregates_by_size(const std::vector<int>& labels) {
  std::map<int, int> size_of, by_size;
  for (int l : labels) ++size_of[l];
  for (const auto& [l, n] : size_of) ++by_size[n];
  return by_size;
}

}  // namespace

TEST_CASE("initial: without the section - or with kind random - the placement is the domain's") {
  const Scenario sc = parse_scenario(cell(""), "<a>");
  const auto a = Scene::build(compose(sc), true);
  for (const std::string& text : {cell(""), cell("initial: { kind: random }")}) {
    const auto b = start(text);
    REQUIRE(b->state.size() == a->state.size());
    CHECK((b->state.x == a->state.x).all());
    CHECK((b->state.y == a->state.y).all());
    CHECK((b->state.vx == a->state.vx).all());
    CHECK((b->state.omega == a->state.omega).all());
  }
  // The resolved scenario of a scenario without the section has none.
  CHECK(!contains(sc.resolved_yaml, "\ninitial:"));
}

TEST_CASE("initial: seed shapes have their bonds at the bond distance and no pair closer") {
  const double d = 1.0;
  struct Case {
    std::size_t n;
    SeedShape shape;
    int bonds;  // the shape's own count (a triangle 3, hexagon with centre 12, row n - 1)
  };
  for (const Case c : {Case{2, SeedShape::compact, 1}, Case{3, SeedShape::compact, 3},
                       Case{4, SeedShape::compact, 5}, Case{7, SeedShape::compact, 12},
                       Case{5, SeedShape::chain, 4}}) {
    const auto p = seed_shape<2>(c.n, c.shape, d);
    REQUIRE(p.size() == c.n);
    int bonds = 0;
    for (std::size_t i = 0; i < c.n; ++i)
      for (std::size_t j = i + 1; j < c.n; ++j) {
        const double r = std::hypot(p[i][0] - p[j][0], p[i][1] - p[j][1]);
        if (std::abs(r - d) < 1e-12)
          ++bonds;
        else
          CHECK(r > std::sqrt(2.0) * d - 1e-12);
      }
    CHECK(bonds == c.bonds);
  }
  // 3D: four compact spheres make a tetrahedron (6 bonds).
  const auto q = seed_shape<3>(4, SeedShape::compact, d);
  int bonds = 0;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      bonds +=
          std::abs(std::hypot(q[i][0] - q[j][0], q[i][1] - q[j][1], q[i][2] - q[j][2]) - d) < 1e-12;
  CHECK(bonds == 6);
}

TEST_CASE("initial: seeded start - the aggregates asked for - bonded at the primary minimum") {
  const std::string text =
      cell("initial: { kind: seeded, doublets: 6, triplets: 4, clusters: 2, cluster_size: 5 }");
  const auto scene = start(text);
  const State& s = scene->state;
  REQUIRE(s.size() == kCellN);  // seeds are part of the domain's N
  const ContactConstants& cc = scene->profile().contact()->constants();
  const double h_x = scene->profile().h_x(), h_pm = cc.h_primary_min;
  REQUIRE(h_pm < h_x);
  // The analysis's aggregate finder at t = 0.
  BondGeometry g;
  g.R_p = kR;
  g.h_bond = h_x;
  g.periodic_x = true;
  g.Lx = kL;
  std::vector<int> labels;
  const ClusterStats st = find_aggregates(s.x, s.y, g, &labels);
  std::map<int, int> by_size = aggregates_by_size(labels);
  CHECK(by_size[2] == 6);
  CHECK(by_size[3] == 4);
  CHECK(by_size[5] == 2);
  CHECK(st.n_aggregates == 12);
  CHECK(st.n_p == 6 * 2 + 4 * 3 + 2 * 5);
  // Every bonded pair at h_primary_min to rounding (positions ~1e-6 m carry
  // ~1e-22 m of round-off; 1e-15 m is a millionth of a nanometre); every other
  // pair at least min_gap apart; every surface at least min_gap off a wall.
  std::size_t bonded = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(s.y[i] - kR >= 1e-9);
    CHECK(kH - s.y[i] - kR >= 1e-9);
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double h = gap(s, i, j);
      if (h < h_x) {
        ++bonded;
        CHECK(std::abs(h - h_pm) < 1e-15);
      } else {
        CHECK(h >= 1e-9);
      }
    }
  }
  // Compact triplets are triangles (3 bonds), compact five-clusters 7 bonds.
  CHECK(bonded == 6 * 1 + 4 * 3 + 2 * 7);
  // In contact at t = 0, with zero springs.
  CHECK(scene->contacts().size() == bonded);
  for (double v : scene->history) CHECK(v == 0);
  // The same seed gives the same scene, another seed another.
  const auto again = start(text);
  CHECK((again->state.x == s.x).all());
  CHECK((again->state.y == s.y).all());
  const auto other = start(cell(
      "initial: { kind: seeded, doublets: 6, triplets: 4, clusters: 2, cluster_size: 5 }", "", 6));
  CHECK(!(other->state.x == s.x).all());
}

TEST_CASE("initial: chains of seeds are rows - a seeded run continues from its bonds") {
  const auto scene = start(cell("initial: { kind: seeded, triplets: 3, shape: chain }"));
  CHECK(scene->contacts().size() == 3 * 2);
}

TEST_CASE("initial: seeds that cannot be placed are an error saying how many were") {
  const std::string msg =
      start_error(cell("initial: { kind: seeded, doublets: 100 }"));  // 200 > 172
  CHECK(contains(msg,
                 "<start>: initial: the seed aggregates hold 200 particles, more than the "
                 "172 of the domain"));
  // A box too small for all of them: placed one by one until one finds no place.
  const Box2 box = Box2{}.with_period(0, 1e-6).with_walls(1, 0.0, 0.5e-6);
  try {
    place_seeds<2>(box, kR, 1e-9, 2 * kR, {{2, SeedShape::compact, 60}}, 1, 2000);
    FAIL("placed 60 doublets in room for fewer");
  } catch (const Error& e) {
    const std::string m = e.what();
    CHECK(contains(m, "placed "));
    CHECK(contains(m, " of 60 seed aggregates"));
    CHECK(contains(m, "found no place"));
  }
  // Seeds that fit, but leave too little room for the rest: the domain's message.
  const std::string crowded =
      start_error(with(cell("initial: { kind: seeded, doublets: 30 }"), "phi: 0.30", "phi: 0.55"));
  CHECK(contains(crowded, "<start>: initial: placing the particles around 30 seed aggregates"));
  CHECK(contains(crowded, "60 of them given beforehand"));
}

// A 3D cell of spheres (the box 0.8 x 0.6 x 0.6 um) at volume fraction phi:
// N = llround(phi L H W / (4/3 pi R^3)).
std::string cell_3d(const std::string& kind, double phi, const std::string& initial) {
  return fmt::format(
      R"(scenario: initial_test_3d
seed: 5
domain: {{ kind: {}, L: 0.8e-6, H: 0.6e-6, W: 0.6e-6, phi: {}, G: 1.0e5, min_gap: 1e-9 }}
interactions:
  vdw:                {{ A_H: 1.3e-20, h_cut: 30e-9 }}
  edl:                {{ psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }}
  jkr_shifted:        {{}}
  normal_dissipation: {{ alpha_f: 0.34 }}
  sliding:            {{ mu_f: 0.3 }}
  rolling:            {{ theta_crit: 0.01 }}
  stokes_drag:        {{}}
  fluid_torque:       {{}}
{}integrator: {{ kind: verlet, dt: 1e-10 }}
run: {{ t_end: 2e-9, sample_dt: 1e-9 }}
{}
)",
      kind, phi, kind == "shear_cell_3d" ? "  hydration_wall: { F0: 2e8, delta0: 3e-10 }\n" : "",
      initial);
}

TEST_CASE("initial: seeded 3D starts - the aggregates asked for - walls or Lees-Edwards images") {
  constexpr double L = 0.8e-6, H = 0.6e-6, W = 0.6e-6;
  struct Case {
    const char* kind;
    double phi;  // 0.10: random sequential addition around the seeds; 0.40: the relaxation
  };
  for (const Case c :
       {Case{"shear_cell_3d", 0.10}, Case{"shear_cell_3d", 0.40}, Case{"lees_edwards_3d", 0.40}}) {
    CAPTURE(c.kind);
    CAPTURE(c.phi);
    const bool walls = std::string(c.kind) == "shear_cell_3d";
    const std::string text = cell_3d(
        c.kind, c.phi,
        "initial: { kind: seeded, doublets: 3, triplets: 2, clusters: 1, cluster_size: 4 }");
    const auto scene = start(text);
    const State& s = scene->state;
    REQUIRE(s.three_d());
    const auto n = static_cast<std::size_t>(
        std::llround(c.phi * L * H * W / (4.0 / 3.0 * M_PI * kR * kR * kR)));
    REQUIRE(s.size() == n);
    const double h_x = scene->profile().h_x();
    const double h_pm = scene->profile().contact()->constants().h_primary_min;
    // Every pair by hand at the nearest image of each periodic axis (the
    // Lees-Edwards offset is zero at t = 0).
    const auto near = [](double d, double period) { return d - period * std::round(d / period); };
    std::size_t bonded = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (walls) {
        CHECK(s.y[i] - kR >= 1e-9 * (1 - 1e-9));
        CHECK(H - s.y[i] - kR >= 1e-9 * (1 - 1e-9));
      }
      for (std::size_t j = i + 1; j < n; ++j) {
        const double dx = near(s.x[i] - s.x[j], L), dz = near(s.z[i] - s.z[j], W);
        const double dy = walls ? s.y[i] - s.y[j] : near(s.y[i] - s.y[j], H);
        const double h = std::sqrt(dx * dx + dy * dy + dz * dz) - 2 * kR;
        if (h < h_x) {
          ++bonded;
          CHECK(std::abs(h - h_pm) < 1e-15);
        } else {
          CHECK(h >= 1e-9 * (1 - 1e-9));
        }
      }
    }
    // A compact triplet is a triangle (3 bonds), four a tetrahedron (6).
    CHECK(bonded == 3 * 1 + 2 * 3 + 1 * 6);
    CHECK(scene->contacts().size() == bonded);
    // The aggregate finder at t = 0: the seeds and nothing else.
    BondGeometry g;
    g.R_p = kR;
    g.h_bond = h_x;
    g.dim = 3;
    g.box3 = scene->domain().box3();
    std::vector<int> labels;
    const ClusterStats st = find_aggregates(s.x, s.y, s.z, g, &labels);
    std::map<int, int> by_size = aggregates_by_size(labels);
    CHECK(by_size[2] == 3);
    CHECK(by_size[3] == 2);
    CHECK(by_size[4] == 1);
    CHECK(st.n_aggregates == 6);
    CHECK(st.n_p == 3 * 2 + 2 * 3 + 4);
    // The rest move with the fluid, seeds too (u = G (y - y0), spin -G/2 about z).
    const double G = 1.0e5, y0 = walls ? kR : 0.5 * H;
    for (std::size_t i = 0; i < n; ++i) {
      CHECK(s.vx[i] == doctest::Approx(G * (s.y[i] - y0)).epsilon(1e-12));
      CHECK(s.vy[i] == 0);
      CHECK(s.vz[i] == 0);
      CHECK(s.omega[i] == -0.5 * G);
    }
    // Reproducible from the seed.
    const auto again = start(text);
    CHECK((again->state.x == s.x).all());
    CHECK((again->state.z == s.z).all());
  }
  // More seeds than room: the count named; too dense around them: the packing's reason.
  const std::string over =
      start_error(cell_3d("shear_cell_3d", 0.10, "initial: { kind: seeded, doublets: 30 }"));
  CHECK(contains(over, "the seed aggregates hold 60 particles, more than the"));
  const std::string dense =
      start_error(cell_3d("lees_edwards_3d", 0.59, "initial: { kind: seeded, doublets: 20 }"));
  CHECK(contains(dense, "initial: placing the particles around 20 seed aggregates (40 particles)"));
  CHECK(contains(dense, "(40 of them given beforehand)"));
}

TEST_CASE("initial: a CSV start - with and without velocities") {
  test::TempDir dir;
  const auto placed = start(cell(""));
  State s = placed->state;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = 1e-3 * static_cast<double>(i);
    s.vy[i] = -2e-4;
    s.omega[i] = 3.0 * static_cast<double>(i);
  }
  const std::string plain = (dir.path / "plain.csv").string(),
                    full = (dir.path / "full.csv").string();
  write_csv(plain, s, false);
  write_csv(full, s, true);
  const auto a = start(cell(fmt::format("initial: {{ kind: file, file: '{}' }}", plain)));
  CHECK((a->state.x == s.x).all());
  CHECK((a->state.y == s.y).all());
  for (std::size_t i = 0; i < s.size(); ++i) {  // the fluid's u = G (y - R_p), omega = -G/2
    CHECK(a->state.vx[i] == doctest::Approx(1.0e5 * (s.y[i] - kR)).epsilon(1e-12));
    CHECK(a->state.vy[i] == 0);
    CHECK(a->state.omega[i] == -0.5e5);
  }
  const auto b =
      start(cell(fmt::format("initial: {{ kind: file, file: '{}', velocities: file }}", full)));
  CHECK((b->state.vx == s.vx).all());
  CHECK((b->state.vy == s.vy).all());
  CHECK((b->state.omega == s.omega).all());
  // Velocities asked for from a file without them.
  const std::string msg = start_error(
      cell(fmt::format("initial: {{ kind: file, file: '{}', velocities: file }}", plain)));
  CHECK(contains(msg, "<start>: initial.velocities: "));
  CHECK(contains(msg, "has no columns vx, vy"));
}

TEST_CASE("initial: a given configuration is checked - each problem named with its key") {
  test::TempDir dir;
  const State s = start(cell(""))->state;
  auto csv_start = [&](const std::string& name, const std::string& body) {
    const std::string p = (dir.path / name).string();
    std::ofstream(p) << body;
    return start_error(cell(fmt::format("initial: {{ kind: file, file: '{}' }}", p)));
  };
  // The rows of s (%.17g) with row k replaced.
  auto rows = [&](std::size_t k, const std::string& row, bool drop = false) {
    std::string t = "x,y\n";
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (i == k) {
        if (!drop) t += row + "\n";
        continue;
      }
      t += fmt::format("{:.17g},{:.17g}\n", s.x[i], s.y[i]);
    }
    return t;
  };
  std::string m = csv_start("count.csv", rows(0, "", true));
  CHECK(contains(m, "<start>: initial.file: "));
  CHECK(contains(m, "holds 171 particles, the scenario's domain 172"));
  m = csv_start("nan.csv", rows(3, "nan,1e-7"));
  CHECK(contains(m, "initial.file: "));
  CHECK(contains(m, "nan.csv:5: column x: 'nan' is not a finite number"));
  m = csv_start("word.csv", rows(3, "1e-7,abc"));
  CHECK(contains(m, "word.csv:5: column y: 'abc' is not a number"));
  m = csv_start("header.csv", "x,z\n1,2\n");
  CHECK(contains(m, "header.csv:1: the header names the column 'z'"));
  m = csv_start("outside.csv", rows(0, fmt::format("{:.17g},-1e-8", s.x[0])));
  CHECK(contains(m, "initial.file: "));
  CHECK(contains(m, "particle 0: y = -1e-08 m lies outside the box"));
  m = csv_start("wall.csv", rows(0, fmt::format("{:.17g},{:.17g}", s.x[0], kR + 0.5e-9)));
  CHECK(contains(m, "particle 0: its surface is"));
  CHECK(contains(m, "from the wall at y = 0 m, closer than the least gap 1e-09 m"));
  // Particle 1 moved onto particle 0, 20 nm deep: beyond the contact branch.
  m = csv_start("overlap.csv",
                rows(1, fmt::format("{:.17g},{:.17g}", s.x[0] + 2 * kR - 20e-9, s.y[0])));
  CHECK(contains(m,
                 "particles 0 and 1 are -2e-08 m apart (surface to surface), closer than the "
                 "least gap 1e-09 m and outside the contact branch"));
  // The same pair at the primary minimum is bonded deliberately: accepted,
  // and in contact at t = 0 (when the new place is clear of the others).
  {
    const auto probe = start(cell(""));
    const double h_pm = probe->profile().contact()->constants().h_primary_min;
    std::size_t k = 1;
    double x1 = 0, y1 = 0;
    for (; k < s.size(); ++k) {  // a partner for particle 0 that clears everyone
      x1 = s.x[0] + 2 * kR + h_pm;
      y1 = s.y[0];
      bool clear = x1 < kL;
      for (std::size_t j = 1; clear && j < s.size(); ++j) {
        if (j == k) continue;
        double dx = x1 - s.x[j];
        dx -= kL * std::round(dx / kL);
        clear = std::hypot(dx, y1 - s.y[j]) - 2 * kR >= 1e-9;
      }
      if (clear) break;
    }
    if (k < s.size()) {
      const std::string p = (dir.path / "bonded.csv").string();
      std::ofstream(p) << rows(k, fmt::format("{:.17g},{:.17g}", x1, y1));
      const auto b = start(cell(fmt::format("initial: {{ kind: file, file: '{}' }}", p)));
      CHECK(b->contacts().size() >= 1);
    }
  }
  // Not an HDF5 file though named so.
  const std::string fake = (dir.path / "fake.h5").string();
  std::ofstream(fake) << "not hdf5";
  m = start_error(cell(fmt::format("initial: {{ kind: file, file: '{}' }}", fake)));
  CHECK(contains(m, "<start>: initial.file: " + fake + ": "));
  // An unknown extension, at validation.
  const std::string txt = (dir.path / "start.txt").string();
  std::ofstream(txt) << "x,y\n";
  try {
    parse_scenario(cell(fmt::format("initial: {{ kind: file, file: '{}' }}", txt)), "<s>");
    FAIL("accepted a .txt configuration");
  } catch (const Error& e) {
    CHECK(contains(e.what(), "initial.file: '" + txt + "': expected an H5MD trajectory"));
  }
}

TEST_CASE("initial: a run's trajectory frame starts a new run in exactly that state") {
  test::TempDir dir;
  const Scenario first = parse_scenario(cell(""), "<first>");
  run_scenario(first, test::options((dir.path / "a").string()));
  const std::string traj = (dir.path / "a" / "trajectory.h5").string();
  State last, zero;
  {
    const TrajectoryReader r(traj);
    REQUIRE(r.frames() == 3);
    last.resize(r.particles());
    r.positions(2, last.x, last.y);
    r.velocities(2, last.vx, last.vy);
    zero.resize(r.particles());
    r.positions(0, zero.x, zero.y);
  }
  // The last frame by default, with the file's velocities: the new run's first frame is it.
  const Scenario next = parse_scenario(
      cell(fmt::format("initial: {{ kind: file, file: '{}', velocities: file }}", traj)), "<next>");
  run_scenario(next, test::options((dir.path / "b").string()));
  {
    const TrajectoryReader r((dir.path / "b" / "trajectory.h5").string());
    State f;
    f.resize(r.particles());
    r.positions(0, f.x, f.y);
    r.velocities(0, f.vx, f.vy);
    CHECK((f.x == last.x).all());
    CHECK((f.y == last.y).all());
    CHECK((f.vx == last.vx).all());
    CHECK((f.vy == last.vy).all());
  }
  // Frame 0, and -3 (counted from the end), are the first run's start.
  for (const char* frame : {"0", "-3"}) {
    const auto sc =
        start(cell(fmt::format("initial: {{ kind: file, file: '{}', frame: {} }}", traj, frame)));
    CHECK((sc->state.x == zero.x).all());
    CHECK((sc->state.y == zero.y).all());
  }
  // Frames out of range; a box other than the scenario's.
  std::string m =
      start_error(cell(fmt::format("initial: {{ kind: file, file: '{}', frame: 3 }}", traj)));
  CHECK(contains(m, "<start>: initial.frame: frame 3 of " + traj + ", which holds 3 frames"));
  m = start_error(cell(fmt::format("initial: {{ kind: file, file: '{}', frame: -4 }}", traj)));
  CHECK(contains(m, "initial.frame: frame -4 of"));
  m = start_error(with(cell(fmt::format("initial: {{ kind: file, file: '{}' }}", traj)),
                       "L: 3.0e-6", "L: 3.1e-6"));
  CHECK(contains(m, "<start>: initial.file: " + traj + ": its box (3e-06 x 1.5e-06 m"));
  CHECK(contains(m, "is not the scenario's (3.1e-06 x 1.55e-06 m"));
  // A CSV has no frames.
  try {
    parse_scenario(cell("initial: { kind: file, file: x.csv, frame: 2 }"), "<s>");
    FAIL("accepted a frame for a CSV");
  } catch (const Error& e) {
    CHECK(contains(e.what(), "initial.file"));  // x.csv does not exist either
  }
}

TEST_CASE("initial: a resumed run does not apply the initial configuration again") {
  test::TempDir dir;
  const std::string text = with(cell("initial: { kind: seeded, doublets: 4 }"), "t_end: 2e-9",
                                "t_end: 4e-9, checkpoint_every: 1");
  const Scenario sc = parse_scenario(text, "<seeded>");
  const auto opt = test::options((dir.path / "r").string());
  test::run_and_kill(sc, opt, 2);
  run_scenario(sc, test::options((dir.path / "r").string(), true));
  const Scenario whole = sc;
  run_scenario(whole, test::options((dir.path / "w").string()));
  const TrajectoryReader a((dir.path / "r" / "trajectory.h5").string()),
      b((dir.path / "w" / "trajectory.h5").string());
  REQUIRE(a.frames() == b.frames());
  State fa, fb;
  fa.resize(a.particles());
  fb.resize(b.particles());
  a.positions(a.frames() - 1, fa.x, fa.y);
  b.positions(b.frames() - 1, fb.x, fb.y);
  CHECK((fa.x == fb.x).all());
  CHECK((fa.y == fb.y).all());
}
