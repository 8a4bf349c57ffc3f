#include "framework/engine/packing.hpp"

// Two methods. Dilute placements (phi below kRsaMax, counting min_gap) are
// random sequential addition: centres drawn uniformly one after another, each
// kept when it clears every sphere kept before it (a cell grid finds them).
// Its pairs are spread uniformly beyond the excluded diameter, up to
// corrections of order phi: the start that a dilute-limit measurement assumes
// (MODEL.md §8), whereas the relaxation below leaves the pairs it pushed
// apart on a shell just outside the diameter (a pair density twice the
// uniform one there at phi = 0.02 with min_gap 30 nm). Denser placements,
// which random addition would not reach or reach slowly, are relaxed:
//
// every centre drawn uniformly at once (overlapping), then the
// overlaps relaxed away at the full diameter, a quench of soft spheres below
// jamming. A sweep projects every overlapping pair apart along its line of
// centres, each sphere by half the overlap times an over-relaxation factor
// omega, taking the pairs one after another (Gauss-Seidel: a pair sees the
// moves of the pairs before it), then puts the centres that left their walls
// back on them. Below the jamming fraction (about 0.64 in a periodic box) the
// overlaps shrink geometrically; past it, or in a slit too thin for the
// spheres, they stall.
//
// The pairs of a sweep come from a Verlet list: the pairs closer than the
// diameter plus a skin, with their nearest-image shifts, rebuilt from the cell
// grid (which also puts the centres in cell order) once a centre has moved
// half the skin. The relaxation aims a little beyond the constraints (the
// diameter raised by 2 kInflate of it, the wall distance by kInflate), which
// it meets only asymptotically; once the overlaps of a sweep are below that
// margin, the centres are checked against the constraints themselves on a
// fresh cell grid at the box's nearest images, and the sweeps go on until
// they pass.
//
// omega starts at kOmegaStart; a window of sweeps that lowers the best
// overlap energy by less than a factor kProgress steps it down by 0.2 towards
// plain projection (1), and kIdleWindows such windows in a row at 1 mean the
// spheres have jammed. Everything is sequential and depends on the seed alone.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "framework/api/error.hpp"
#include "framework/engine/cell_grid.hpp"
#include "framework/engine/random.hpp"

namespace coagulum {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The counter's purpose tag for the initial centres: "PKG" in ASCII.
constexpr std::uint32_t kPurpose = 0x504B47u;
// The largest fraction accepted, counted with the constraints' sizes
// (diameter 2R + min_gap, walls min_gap / 2 inwards): the quench reaches it in
// a few hundred sweeps (random close packing, about 0.64, it never would),
// though a box only a few diameters across between walls, where the walls
// lower the jamming fraction, may jam near it (2 seeds in 30 with 300 spheres
// 6.4 diameters apart).
constexpr double kPhiMax = 0.6;
constexpr double kInflate = 2.5e-4;
constexpr double kSkin = 0.15;  // of the diameter
constexpr double kOmegaStart = 1.7;
constexpr int kWindow = 50;
constexpr double kProgress = 0.95;
constexpr int kIdleWindows = 4;
constexpr long kMaxSweeps = 5000;
// Random sequential addition below this fraction (counting min_gap; its
// jamming limit is about 0.38), with at most kRsaDraws draws per sphere
// before the relaxation takes over.
constexpr double kRsaMax = 0.2;
constexpr std::uint64_t kRsaDraws = 200;

using Vec3 = std::array<double, 3>;

// The centres, their pair list and the sweeps.
class Relaxation {
 public:
  struct Violation {
    double worst;   // the largest overlap or wall violation, over the diameter
    double energy;  // the sum of their squares, over the diameter squared
  };

  // The first `fixed` ids are held where they are put: a pair of two of them
  // is not a constraint, a pair of one with a free sphere moves the free one
  // by the whole overlap, and the walls do not move them.
  Relaxation(const Box3& box, std::size_t n, double diameter, std::size_t fixed)
      : box_(box),
        n_(n),
        fixed_(fixed),
        diameter_(diameter),
        skin_(kSkin * diameter),
        max_cells_(2.0 * static_cast<double>(n) + 16),
        x_(n),
        id_(n) {
    for (auto& a : soa_) a.resize(n);
    for (std::size_t i = 0; i < n; ++i) id_[i] = static_cast<std::uint32_t>(i);
  }
  // The centres, slot by slot; slot u holds sphere ids()[u].
  std::vector<Vec3>& positions() { return x_; }
  const std::vector<std::uint32_t>& ids() const { return id_; }

  // One sweep of the pair constraints at the diameter and of the walls at wall
  // distance wc.
  Violation sweep(double wc, double omega) {
    if (stale_) rebuild();
    double worst = 0, energy = 0;
    const double dc = diameter_, dc2 = dc * dc;
    Vec3* x = x_.data();
    for (const Pair& q : pairs_) {
      Vec3& a = x[q.i];
      Vec3& b = x[q.j];
      const double ha = q.fixed == 1 ? 0.0 : (q.fixed == 2 ? 1.0 : 0.5);
      const double s0 = b[0] - a[0] + q.shift[0], s1 = b[1] - a[1] + q.shift[1],
                   s2 = b[2] - a[2] + q.shift[2];
      const double r2 = s0 * s0 + s1 * s1 + s2 * s2;
      if (r2 >= dc2) continue;
      const double r = std::sqrt(r2);
      const double delta = dc - r;
      worst = std::max(worst, delta);
      energy += delta * delta;
      if (r > 0) {
        const double h = omega * delta / r, h_a = ha * h, h_b = h - h_a;
        a[0] -= h_a * s0;
        a[1] -= h_a * s1;
        a[2] -= h_a * s2;
        b[0] += h_b * s0;
        b[1] += h_b * s1;
        b[2] += h_b * s2;
      } else {  // coincident centres: apart along an axis fixed by the pair
        const auto k = static_cast<std::size_t>((id_[q.i] + id_[q.j]) % 3);
        a[k] -= ha * delta;
        b[k] += (1 - ha) * delta;
      }
    }
    for (int k = 0; k < 3; ++k) {
      if (!box_.walled(k)) continue;
      const double lo = box_.lo(k) + wc, hi = box_.hi(k) - wc;
      for (std::size_t u = 0; u < n_; ++u) {
        if (id_[u] < fixed_) continue;
        Vec3& p = x_[u];
        const double out = p[k] < lo ? lo - p[k] : (p[k] > hi ? p[k] - hi : 0.0);
        if (out == 0) continue;
        worst = std::max(worst, out);
        energy += out * out;
        p[k] = std::clamp(p[k], lo, hi);
      }
    }
    // The list holds every pair that can overlap while no centre has moved
    // more than half the skin since it was built.
    const double limit2 = 0.25 * skin_ * skin_;
    for (std::size_t i = 0; i < n_ && !stale_; ++i) {
      double m2 = 0;
      for (int k = 0; k < 3; ++k) m2 += (x_[i][k] - built_[i][k]) * (x_[i][k] - built_[i][k]);
      stale_ = m2 > limit2;
    }
    return {worst / dc, energy / dc2};
  }

  // The closest centre-centre distance at the nearest image (the diameter
  // when no pair is closer), found on a fresh cell grid, and the closest
  // centre-wall distance (infinite without walls). Wraps the centres into the
  // box.
  std::pair<double, double> closest() {
    wrap_and_bin(diameter_);
    stale_ = true;  // the shifts of the list belong to the centres before wrapping
    const std::vector<std::uint32_t>& order = grid_.order();
    double pair2 = diameter_ * diameter_;
    grid_.for_each_candidate([&](std::size_t u, std::size_t v) {
      if (id_[order[u]] < fixed_ && id_[order[v]] < fixed_) return;
      const Vec3 s = box_.separation(x_[order[u]], x_[order[v]]);
      pair2 = std::min(pair2, s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    });
    double wall = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
      if (box_.walled(k))
        for (std::size_t u = 0; u < n_; ++u)
          if (id_[u] >= fixed_)
            wall = std::min({wall, x_[u][k] - box_.lo(k), box_.hi(k) - x_[u][k]});
    return {std::sqrt(pair2), wall};
  }

 private:
  struct Pair {
    std::uint32_t i, j;  // slots
    Vec3 shift;          // the nearest image's separation less the plain difference
    int fixed;           // 0: both free; 1: i held; 2: j held
  };

  void wrap_and_bin(double width) {
    for (std::size_t i = 0; i < n_; ++i) {
      box_.wrap(x_[i]);
      for (int k = 0; k < 3; ++k) soa_[k][i] = x_[i][k];
    }
    grid_.bin(box_, {soa_[0].data(), soa_[1].data(), soa_[2].data()}, n_, width, max_cells_);
  }

  // The centres wrapped and put in cell order, and the pairs closer than the
  // diameter plus the skin listed in that order.
  void rebuild() {
    const double reach = diameter_ + skin_, reach2 = reach * reach;
    wrap_and_bin(reach);
    const std::vector<std::uint32_t>& order = grid_.order();
    built_.resize(n_);
    std::vector<std::uint32_t> id(n_);
    for (std::size_t u = 0; u < n_; ++u) {
      built_[u] = x_[order[u]];
      id[u] = id_[order[u]];
    }
    x_ = built_;
    id_ = std::move(id);
    pairs_.clear();
    grid_.for_each_candidate([&](std::size_t u, std::size_t v) {
      const Vec3 s = box_.separation(x_[u], x_[v]);
      if (s[0] * s[0] + s[1] * s[1] + s[2] * s[2] >= reach2) return;
      const bool hu = id_[u] < fixed_, hv = id_[v] < fixed_;
      if (hu && hv) return;
      Pair q{
          static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(v), {}, hu ? 1 : (hv ? 2 : 0)};
      for (int k = 0; k < 3; ++k) q.shift[k] = s[k] - (x_[v][k] - x_[u][k]);
      pairs_.push_back(q);
    });
    stale_ = false;
  }

  const Box3& box_;
  std::size_t n_, fixed_;
  double diameter_, skin_, max_cells_;
  std::vector<Vec3> x_, built_;
  std::vector<std::uint32_t> id_;
  std::array<std::vector<double>, 3> soa_;
  std::vector<Pair> pairs_;
  CellGrid<3> grid_;
  bool stale_ = true;
};

// Random sequential addition of n centres of diameter d (at the box's nearest
// images) with wall distance w, the first of them the `fixed` ones as they are,
// or an empty result when the draws run out.
std::vector<Vec3> sequential_addition(const Box3& box, std::size_t n, double d, double w,
                                      const std::vector<Vec3>& fixed, const random::Key& key) {
  std::array<long, 3> cells{};
  std::array<double, 3> origin{}, extent{};
  for (int k = 0; k < 3; ++k) {
    const auto u = static_cast<std::size_t>(k);
    origin[u] = box.periodic(k) ? 0.0 : box.lo(k);
    extent[u] = box.periodic(k) ? box.period(k) : box.hi(k) - box.lo(k);
    cells[u] = std::max(1L, static_cast<long>(std::floor(extent[u] / d)));
    // at most about 8 n cells in all (a very dilute box coarsened along its
    // last axis): the grid stays small, every cell at least d wide
    while (static_cast<double>(cells[0]) * static_cast<double>(cells[1]) *
               static_cast<double>(cells[2]) >
           8.0 * static_cast<double>(n) + 64)
      cells[u] = std::max(1L, cells[u] / 2);
  }
  const auto cell_of = [&](const Vec3& p, int k) {
    const auto u = static_cast<std::size_t>(k);
    const long c = static_cast<long>(std::floor((p[u] - origin[u]) / extent[u] * cells[u]));
    return std::clamp(c, 0L, cells[u] - 1);
  };
  const auto flat = [&](long a, long b, long c) {
    return static_cast<std::size_t>((a * cells[1] + b) * cells[2] + c);
  };
  std::vector<std::vector<std::uint32_t>> grid(
      static_cast<std::size_t>(cells[0] * cells[1] * cells[2]));
  std::vector<Vec3> kept;
  kept.reserve(n);
  for (const Vec3& p : fixed) {
    grid[flat(cell_of(p, 0), cell_of(p, 1), cell_of(p, 2))].push_back(
        static_cast<std::uint32_t>(kept.size()));
    kept.push_back(p);
  }
  const double d2 = d * d;
  std::vector<std::size_t> near;
  for (std::uint64_t draw = 0; kept.size() < n && draw < kRsaDraws * n; ++draw) {
    const random::Counter c{static_cast<std::uint32_t>(draw),
                            static_cast<std::uint32_t>(draw >> 32), 1, kPurpose << 8};
    const random::Counter r = random::philox4x32_10(c, key);
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const double x = random::open_uniform(r[u]);
      p[u] = box.periodic(k) ? x * box.period(k) : box.lo(k) + w + x * (extent[u] - 2 * w);
    }
    // the cells within one cell of p's (each once, also when an axis has
    // fewer than three cells); across a sheared face the images are offset
    // along the flow axis, so there every cell of the flow axis is taken
    near.clear();
    const int g = box.shear_gradient(), f = box.shear_flow();
    std::array<long, 3> c0{cell_of(p, 0), cell_of(p, 1), cell_of(p, 2)};
    for (long a = -1; a <= 1; ++a)
      for (long b = -1; b <= 1; ++b)
        for (long e = -1; e <= 1; ++e) {
          std::array<long, 3> q{c0[0] + a, c0[1] + b, c0[2] + e};
          bool inside = true, across = false;
          for (int k = 0; k < 3; ++k) {
            const auto u = static_cast<std::size_t>(k);
            if (q[u] >= 0 && q[u] < cells[u]) continue;
            if (!box.periodic(k)) {
              inside = false;
            } else {
              q[u] = (q[u] % cells[u] + cells[u]) % cells[u];
              across = across || k == g;
            }
          }
          if (!inside) continue;
          if (!across) {
            near.push_back(flat(q[0], q[1], q[2]));
            continue;
          }
          const auto uf = static_cast<std::size_t>(f);
          for (q[uf] = 0; q[uf] < cells[uf]; ++q[uf]) near.push_back(flat(q[0], q[1], q[2]));
        }
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    bool clear = true;
    for (std::size_t cell : near) {
      for (std::uint32_t j : grid[cell]) {
        const Vec3 s = box.separation(p, kept[j]);
        if (s[0] * s[0] + s[1] * s[1] + s[2] * s[2] < d2) {
          clear = false;
          break;
        }
      }
      if (!clear) break;
    }
    if (!clear) continue;
    grid[flat(c0[0], c0[1], c0[2])].push_back(static_cast<std::uint32_t>(kept.size()));
    kept.push_back(p);
  }
  if (kept.size() < n) kept.clear();
  return kept;
}

}  // namespace

std::vector<std::array<double, 3>> pack_spheres(const Box3& box, std::size_t n, double R,
                                                double min_gap, std::uint64_t seed,
                                                std::vector<std::array<double, 3>> fixed) {
  if (!(R > 0 && std::isfinite(R)))
    throw Error(fmt::format("placing spheres needs a finite radius > 0, not {}", R));
  if (!(min_gap >= 0 && std::isfinite(min_gap)))
    throw Error(fmt::format("placing spheres needs a finite min_gap >= 0, not {}", min_gap));
  const double d = 2 * R + min_gap, w = R + min_gap;
  // The targets of the relaxation, a little beyond the constraints.
  const double dt = d * (1 + 2 * kInflate), wt = w + kInflate * d;
  double volume = 1, free_volume = 1;
  for (int k = 0; k < 3; ++k) {
    if (box.periodic(k)) {
      volume *= box.period(k);
      free_volume *= box.period(k);
      if (n > 0 && box.period(k) < d)
        throw Error(fmt::format(
            "placing spheres of radius {:g} m with min_gap {:g} m: the period {:g} m of axis {} is "
            "shorter than the 2 R + min_gap = {:g} m a sphere needs to clear its own image",
            R, min_gap, box.period(k), k, d));
    } else if (box.walled(k)) {
      const double extent = box.hi(k) - box.lo(k);
      if (!std::isfinite(extent))
        throw Error(
            fmt::format("placing spheres needs walls at a finite lo and hi along axis {}", k));
      volume *= extent;
      free_volume *= extent - min_gap;
      if (n > 0 && extent < 2 * wt)
        throw Error(fmt::format(
            "placing spheres of radius {:g} m with min_gap {:g} m: the walls of axis {} lie {:g} m "
            "apart, closer than the 2 (R + min_gap) = {:g} m a sphere needs",
            R, min_gap, k, extent, 2 * w));
    } else {
      throw Error(fmt::format("placing spheres needs a bounded box: axis {} is open", k));
    }
  }
  if (fixed.size() > n)
    throw Error(fmt::format("placing {} spheres: {} of them given beforehand, more than that", n,
                            fixed.size()));
  for (Vec3& p : fixed) box.wrap(p);
  std::vector<std::array<double, 3>> out(n);
  if (n == 0) return out;
  const double nn = static_cast<double>(n);
  const double phi = nn * 4.0 / 3.0 * kPi * R * R * R / volume;
  const double phi_eff = nn * kPi / 6 * d * d * d / free_volume;
  const std::string given =
      fixed.empty() ? std::string() : fmt::format(" ({} of them given beforehand)", fixed.size());
  if (phi_eff > kPhiMax)
    throw Error(fmt::format(
        "placing {} spheres{} at phi = {:.3g}{}: above phi = {:.2g}, the densest random placement "
        "this box takes; lower domain.phi",
        n, given, phi,
        min_gap > 0 ? fmt::format(" ({:.3g} counting min_gap around every sphere)", phi_eff) : "",
        kPhiMax));

  const random::Key key{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
  if (phi_eff <= kRsaMax) {
    // the exact constraints, with the relaxation's check's margin on the pairs
    std::vector<Vec3> added =
        sequential_addition(box, n, d * (1 + 2e-9), w * (1 + 1e-9), fixed, key);
    if (!added.empty()) return added;
  }

  Relaxation relax(box, n, dt, fixed.size());
  std::vector<Vec3>& x = relax.positions();
  std::copy(fixed.begin(), fixed.end(), x.begin());
  for (std::size_t i = fixed.size(); i < n; ++i) {
    const random::Counter c{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i >> 32), 0,
                            kPurpose << 8};
    const random::Counter r = random::philox4x32_10(c, key);
    for (int k = 0; k < 3; ++k) {
      const double u = random::open_uniform(r[static_cast<std::size_t>(k)]);
      x[i][static_cast<std::size_t>(k)] =
          box.periodic(k) ? u * box.period(k)
                          : box.lo(k) + wt + u * (box.hi(k) - box.lo(k) - 2 * wt);
    }
  }

  double omega = kOmegaStart;
  double best_before = std::numeric_limits<double>::infinity(), best_window = best_before;
  int idle = 0;
  long sweeps = 0;
  bool done = false, jammed = false;
  while (!done && !jammed && sweeps < kMaxSweeps) {
    const Relaxation::Violation v = relax.sweep(wt, omega);
    ++sweeps;
    // The constraints hold once the overlaps are below the inflation (the
    // worst of a sweep is met before its last moves: check afresh).
    if (v.worst < 2 * kInflate / (1 + 2 * kInflate)) {
      const auto [pair, wall] = relax.closest();
      done = pair >= d * (1 + 1e-9) && wall >= w + 1e-9 * d;
      if (done) break;
    }
    best_window = std::min(best_window, v.energy);
    if (sweeps % kWindow == 0) {
      if (best_window > kProgress * best_before) {
        if (omega > 1)
          omega = std::max(1.0, omega - 0.2);
        else
          jammed = ++idle >= kIdleWindows;
      } else {
        idle = 0;
      }
      best_before = std::min(best_before, best_window);
      best_window = std::numeric_limits<double>::infinity();
    }
  }
  if (!done) {
    // The configuration holds smaller spheres: the radius R' with 2 R' +
    // min_gap the closest pair and R' + min_gap the closest wall distance.
    const auto [pair, wall] = relax.closest();
    const double R_ok = std::clamp(std::min((pair - min_gap) / 2, wall - min_gap), 0.0, R);
    throw Error(fmt::format(
        "placing {} spheres at phi = {:.4g}{}: {} after {} sweeps, the densest placement reached "
        "being phi = {:.4g} (the spheres shrunk until no two surfaces come closer than min_gap); "
        "lower domain.phi",
        n, phi, given, jammed ? "the spheres jammed" : "the relaxation did not converge", sweeps,
        phi * std::pow(R_ok / R, 3)));
  }
  // closest() has wrapped the centres into the box.
  for (std::size_t u = 0; u < n; ++u) out[relax.ids()[u]] = x[u];
  return out;
}

}  // namespace coagulum
