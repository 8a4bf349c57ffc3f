// How a scene starts (framework/app/initial.hpp).
#include "framework/app/initial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/seeds.hpp"
#include "framework/io/h5md.hpp"

namespace coagulum {

namespace {

std::string kind_of(const Scenario& sc) {
  return sc.initial.has_str("kind") ? sc.initial.str("kind") : std::string("random");
}

// A seed for the seed aggregates' placement, apart from the domain's stream
// (SplitMix64's finaliser of the scenario's seed).
std::uint64_t seeds_stream(std::uint64_t s) {
  s += 0x9e3779b97f4a7c15ull;
  s = (s ^ (s >> 30)) * 0xbf58476d1ce4e5b9ull;
  s = (s ^ (s >> 27)) * 0x94d049bb133111ebull;
  return s ^ (s >> 31);
}

// The fluid's motion at each particle: its velocity in the plane (the flow
// has no z component) and its rotation about z.
void fluid_motion(const Domain& d, State& s, std::size_t from) {
  for (std::size_t k = from; k < s.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    d.fluid_velocity(s.x[i], s.y[i], s.vx[i], s.vy[i]);
    s.omega[i] = d.fluid_rotation();
    if (s.three_d()) {
      s.vz[i] = 0;
      s.omega_x[i] = 0;
      s.omega_y[i] = 0;
    }
  }
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (;;) {
    const std::size_t e = line.find(',', b);
    out.push_back(trim(line.substr(b, e == std::string::npos ? e : e - b)));
    if (e == std::string::npos) return out;
    b = e + 1;
  }
}

// A CSV configuration (docs/scenarios.md): '#' lines and blank lines are
// skipped; the first other line names the columns, each further line one
// particle. For a 2D domain: x, y required; vx and vy together; omega. For a
// 3D domain: x, y, z required; vx, vy and vz together; omega_x, omega_y and
// omega (the z component) together.
struct Csv {
  State s;
  bool velocities = false, spins = false;
};

Csv read_csv(const std::string& path, int dim) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open the CSV file", path));
  // Indices 0-4 are the 2D columns, 5-8 those only a 3D configuration has.
  const std::vector<std::string> known = {"x", "y",  "vx",      "vy",     "omega",
                                          "z", "vz", "omega_x", "omega_y"};
  const bool three = dim == 3;
  const char* expected = three ? "expected x, y, z and optionally vx, vy, vz, omega_x, omega_y, "
                                 "omega"
                               : "expected x, y and optionally vx, vy, omega";
  std::vector<int> column;  // per field: its index in `known`
  std::vector<std::array<double, 9>> rows;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> fields = split(t);
    if (column.empty()) {
      std::set<int> seen;
      for (const std::string& f : fields) {
        const auto k = std::find(known.begin(), known.end(), f);
        if (k == known.end())
          throw Error(fmt::format("{}:{}: the header names the column '{}'; {}", path, line_no, f,
                                  expected));
        const int c = static_cast<int>(k - known.begin());
        if (c >= 5 && !three)
          throw Error(
              fmt::format("{}:{}: the header names the column '{}' of a 3D configuration, and the "
                          "scenario's domain is 2D; {}",
                          path, line_no, f, expected));
        if (!seen.insert(c).second)
          throw Error(
              fmt::format("{}:{}: the header names the column '{}' twice", path, line_no, f));
        column.push_back(c);
      }
      if (!seen.count(0) || !seen.count(1) || (three && !seen.count(5)))
        throw Error(fmt::format("{}:{}: the header needs the columns {}", path, line_no,
                                three ? "x, y and z (the scenario's domain is 3D)" : "x and y"));
      if (!three && seen.count(2) != seen.count(3))
        throw Error(fmt::format("{}:{}: the header names one of vx and vy: give both or neither",
                                path, line_no));
      if (three && !(seen.count(2) == seen.count(3) && seen.count(3) == seen.count(6)))
        throw Error(
            fmt::format("{}:{}: the header names some of vx, vy and vz: give all three or none",
                        path, line_no));
      if (three && !(seen.count(4) == seen.count(7) && seen.count(7) == seen.count(8)))
        throw Error(fmt::format(
            "{}:{}: the header names some of omega_x, omega_y and omega: give all three or none",
            path, line_no));
      continue;
    }
    if (fields.size() != column.size())
      throw Error(fmt::format("{}:{}: {} values, the header names {} columns", path, line_no,
                              fields.size(), column.size()));
    std::array<double, 9> r{};
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string& f = fields[k];
      const char* b = f.c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(b, &end);
      if (f.empty() || end != b + f.size())
        throw Error(fmt::format("{}:{}: column {}: '{}' is not a number", path, line_no,
                                known[static_cast<std::size_t>(column[k])], f));
      if (!std::isfinite(v) || errno == ERANGE)
        throw Error(fmt::format("{}:{}: column {}: '{}' is not a finite number", path, line_no,
                                known[static_cast<std::size_t>(column[k])], f));
      r[static_cast<std::size_t>(column[k])] = v;
    }
    rows.push_back(r);
  }
  if (in.bad()) throw Error(fmt::format("{}: cannot read the CSV file", path));
  if (column.empty())
    throw Error(fmt::format("{}: no header line ({}) and no particles", path,
                            three ? "x,y,z,..." : "x,y,..."));
  Csv c;
  c.velocities = std::find(column.begin(), column.end(), 2) != column.end();
  c.spins = std::find(column.begin(), column.end(), 4) != column.end();
  c.s.resize(rows.size(), dim);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    c.s.x[i] = rows[k][0];
    c.s.y[i] = rows[k][1];
    c.s.vx[i] = rows[k][2];
    c.s.vy[i] = rows[k][3];
    c.s.omega[i] = rows[k][4];
    if (three) {
      c.s.z[i] = rows[k][5];
      c.s.vz[i] = rows[k][6];
      c.s.omega_x[i] = rows[k][7];
      c.s.omega_y[i] = rows[k][8];
    }
  }
  return c;
}

bool close_to(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

State read_initial_configuration(const Scenario& sc, const Scene& scene) {
  const std::string& path = sc.initial.str("file");
  const Domain& d = scene.domain();
  const bool take_velocities = sc.initial.str("velocities") == "file";
  auto fail = [&](const std::string& key, const std::string& why) {
    return Error(fmt::format("{}: initial.{}: {}", sc.source, key, why));
  };
  const int dim = d.dimension();
  const bool three = dim == 3;
  State s;
  bool spins = false;
  const std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : path;
  try {
    if (ext == ".csv") {
      Csv c = read_csv(path, dim);
      if (take_velocities && !c.velocities)
        throw fail("velocities", fmt::format("'file' asks for the file's velocities, and {} has "
                                             "no columns {}",
                                             path, three ? "vx, vy, vz" : "vx, vy"));
      s = std::move(c.s);
      spins = c.spins;
    } else {
      const TrajectoryReader r(path);
      const auto frames = static_cast<long long>(r.frames());
      const auto asked = static_cast<long long>(sc.initial["frame"]);
      const long long f = asked < 0 ? frames + asked : asked;
      if (f < 0 || f >= frames)
        throw fail("frame",
                   fmt::format("frame {} of {}, which holds {} frame{} (0 to {}, or -1 "
                               "to -{} from the end)",
                               asked, path, frames, frames == 1 ? "" : "s", frames - 1, frames));
      // The model's dimension and the box: the trajectory's must be the scenario's.
      if (r.model_dimension() != dim)
        throw fail("file",
                   fmt::format("{}: it holds a {}D run, and the scenario's domain {} is {}D", path,
                               r.model_dimension(), sc.domain_kind, dim));
      if (three) {
        const Box3 b = d.box3();
        const double H = b.walled(1) ? b.hi(1) - b.lo(1) : b.periodic(1) ? b.period(1) : 0;
        auto text = [](bool px, bool pz, double L, double h, double W) {
          if (!px && !pz) return std::string("unbounded");
          return fmt::format("{:.9g} x {:.9g} x {:.9g} m, periodic in {}", L, h, W,
                             px && pz ? "x and z"
                             : px     ? "x"
                                      : "z");
        };
        if (r.periodic_x() != b.periodic(0) || r.periodic_z() != b.periodic(2) ||
            (b.periodic(0) && !close_to(r.Lx(), b.period(0))) ||
            (b.periodic(2) && !close_to(r.Lz(), b.period(2))) ||
            ((b.periodic(0) || b.periodic(2)) && !close_to(r.Ly(), H)))
          throw fail("file",
                     fmt::format("{}: its box ({}) is not the scenario's ({})", path,
                                 text(r.periodic_x(), r.periodic_z(), r.Lx(), r.Ly(), r.Lz()),
                                 text(b.periodic(0), b.periodic(2), b.period(0), H, b.period(2))));
      } else {
        const bool periodic = d.periodic_x();
        const double Lx = d.Lx(), Ly = periodic && Lx > 0 ? d.area() / Lx : 0;
        if (r.periodic_x() != periodic ||
            (periodic && (!close_to(r.Lx(), Lx) || !close_to(r.Ly(), Ly))))
          throw fail("file",
                     fmt::format("{}: its box ({}) is not the scenario's ({})", path,
                                 r.periodic_x() ? fmt::format("{:.9g} x {:.9g} m, periodic in x",
                                                              r.Lx(), r.Ly())
                                                : std::string("unbounded"),
                                 periodic ? fmt::format("{:.9g} x {:.9g} m, periodic in x", Lx, Ly)
                                          : std::string("unbounded")));
      }
      const auto frame = static_cast<std::size_t>(f);
      s.resize(r.particles(), dim);
      if (three)
        r.positions(frame, s.x, s.y, s.z);
      else
        r.positions(frame, s.x, s.y);
      if (take_velocities) {
        if (three)
          r.velocities(frame, s.vx, s.vy, s.vz);
        else
          r.velocities(frame, s.vx, s.vy);
        // Files of format 1 hold no spins: then the fluid's (below).
        spins = r.has_spins();
        if (spins && three) r.spins(frame, s.omega_x, s.omega_y, s.omega);
        if (spins && !three) r.spins(frame, s.omega);
        if (spins && (!s.omega.isFinite().all() || !s.omega_x.isFinite().all() ||
                      !s.omega_y.isFinite().all()))
          throw fail("file", fmt::format("{}: frame {} has an angular velocity that is not finite",
                                         path, f));
      }
    }
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(sc.source + ": initial.", 0) == 0) throw;
    throw fail("file", what);
  }
  s.t = 0;
  const std::size_t n = s.size();
  if (const std::size_t want = d.particle_count(); want != 0 && n != want)
    throw fail("file", fmt::format("{} holds {} particles, the scenario's domain {} (from "
                                   "domain.phi; the file does not set the count: choose domain.phi "
                                   "to match)",
                                   path, n, want));
  if (n == 0) throw fail("file", fmt::format("{} holds no particles", path));
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    if (!std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) || (three && !std::isfinite(s.vz[i])))
      throw fail("file", fmt::format("{}: particle {} has a velocity that is not finite", path, k));
  }
  StartRule rule;
  rule.radius = sc.medium.R_p;
  rule.min_gap = sc.initial.has("min_gap") ? sc.initial["min_gap"] : d.min_gap();
  if (const ContactModel* cm = scene.profile().contact()) {
    const ContactConstants& cc = cm->constants();
    rule.contact_lo = cc.h_primary_min - cc.delta_c;
    rule.contact_hi = scene.profile().h_x();
  }
  if (const std::string why =
          three ? start_problem<3>(d.box3(), {s.x.data(), s.y.data(), s.z.data()}, n, rule)
                : start_problem<2>(d.box(), {s.x.data(), s.y.data()}, n, rule);
      !why.empty())
    throw fail("file", fmt::format("{}: {}{}", path, why,
                                   sc.initial.has("min_gap") ? ""
                                                             : " (initial.min_gap sets the least "
                                                               "gap; the domain's by default)"));
  if (!take_velocities) {
    fluid_motion(d, s, 0);
  } else if (!spins) {  // the fluid's rotation, about z
    for (std::size_t k = 0; k < n; ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      s.omega[i] = d.fluid_rotation();
      if (three) s.omega_x[i] = s.omega_y[i] = 0;
    }
  }
  return s;
}

// The seed aggregates of `groups` placed in the box and put in s (resized to
// them, in D dimensions); returns how many clusters there are.
template <int D>
std::size_t put_seeds(const Box<D>& box, double R, double min_gap, double bond,
                      const std::vector<SeedGroup>& groups, std::uint64_t seed, State& s) {
  const SeedPlacement<D> p = place_seeds<D>(box, R, min_gap, bond, groups, seeds_stream(seed));
  s.resize(p.centres.size(), D);
  for (std::size_t k = 0; k < p.centres.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    s.x[i] = p.centres[k][0];
    s.y[i] = p.centres[k][1];
    if constexpr (D == 3) s.z[i] = p.centres[k][2];
  }
  return p.cluster_begin.size() - 1;
}

std::unique_ptr<Scene> build_scene(const Scenario& sc, Composition c, bool fresh) {
  const std::string kind = kind_of(sc);
  if (!fresh || kind == "random") return Scene::build(std::move(c), fresh);
  const std::uint64_t seed = c.seed;
  auto scene = Scene::build(std::move(c), false);
  const Domain& d = scene->domain();
  if (kind == "file") {
    scene->state = read_initial_configuration(sc, *scene);
    scene->end_step();
    return scene;
  }
  // Seeded: the aggregates first, then the rest of the domain's particles
  // around them; seeds are part of the count the domain's phi gives.
  const ContactModel* cm = scene->profile().contact();
  if (!cm)
    throw Error(fmt::format(
        "{}: initial.kind: seed aggregates are bonded at the contact model's primary minimum, "
        "and the scenario has no contact model (add jkr_shifted to interactions)",
        sc.source));
  const auto count = [&](const char* key) { return static_cast<std::size_t>(sc.initial[key]); };
  const SeedShape shape =
      sc.initial.str("shape") == "chain" ? SeedShape::chain : SeedShape::compact;
  const std::vector<SeedGroup> groups = {{2, SeedShape::compact, count("doublets")},
                                         {3, shape, count("triplets")},
                                         {count("cluster_size"), shape, count("clusters")}};
  std::size_t seeded = 0;
  for (const SeedGroup& g : groups) seeded += g.size * g.count;
  const std::size_t n = d.particle_count();
  if (n == 0)
    throw Error(
        fmt::format("{}: initial.kind: the domain {} sets no particle count to place "
                    "seed aggregates among",
                    sc.source, sc.domain_kind));
  if (seeded > n)
    throw Error(fmt::format(
        "{}: initial: the seed aggregates hold {} particles, more than the {} of the domain "
        "(domain.phi); ask for fewer seeds or raise domain.phi",
        sc.source, seeded, n));
  const double bond = 2 * sc.medium.R_p + cm->constants().h_primary_min;
  State& s = scene->state;
  std::size_t clusters = 0;
  try {
    const double R = sc.medium.R_p, gap = d.min_gap();
    clusters = d.dimension() == 3 ? put_seeds<3>(d.box3(), R, gap, bond, groups, seed, s)
                                  : put_seeds<2>(d.box(), R, gap, bond, groups, seed, s);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: initial: {}", sc.source, e.what()));
  }
  fluid_motion(d, s, 0);
  try {
    d.initialize_around(s, s.size(), seed);
  } catch (const Error& e) {
    throw Error(
        fmt::format("{}: initial: placing the particles around {} seed aggregates ({} "
                    "particles): {}",
                    sc.source, clusters, seeded, e.what()));
  }
  scene->sort_spatially();
  scene->end_step();
  return scene;
}

}  // namespace coagulum
