#include "framework/engine/seeds.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "framework/api/constants.hpp"
#include "framework/api/error.hpp"
#include "framework/engine/cell_grid.hpp"

namespace coagulum {

namespace {

template <int D>
using Vec = std::array<double, D>;
template <int D>
using Site = std::array<int, D>;

// The closest packing of the dimension: lattice vectors (unit length) and the
// lattice offsets of the nearest neighbours.
template <int D>
struct Lattice;

template <>
struct Lattice<2> {  // triangular
  static constexpr int neighbours = 6;
  static Vec<2> position(const Site<2>& s) {
    return {s[0] + 0.5 * s[1], 0.5 * std::sqrt(3.0) * s[1]};
  }
  static const std::array<Site<2>, 6>& offsets() {
    static const std::array<Site<2>, 6> o{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -1}, {-1, 1}}};
    return o;
  }
};

template <>
struct Lattice<3> {  // face-centred cubic, primitive vectors (0,1,1), (1,0,1), (1,1,0) / sqrt 2
  static constexpr int neighbours = 12;
  static Vec<3> position(const Site<3>& s) {
    const double k = 1 / std::sqrt(2.0);
    return {k * (s[1] + s[2]), k * (s[0] + s[2]), k * (s[0] + s[1])};
  }
  static const std::array<Site<3>, 12>& offsets() {
    static const std::array<Site<3>, 12> o{{{1, 0, 0},
                                            {-1, 0, 0},
                                            {0, 1, 0},
                                            {0, -1, 0},
                                            {0, 0, 1},
                                            {0, 0, -1},
                                            {1, -1, 0},
                                            {-1, 1, 0},
                                            {0, 1, -1},
                                            {0, -1, 1},
                                            {1, 0, -1},
                                            {-1, 0, 1}}};
    return o;
  }
};

template <int D>
Site<D> add(const Site<D>& a, const Site<D>& b) {
  Site<D> c;
  for (int k = 0; k < D; ++k) c[k] = a[k] + b[k];
  return c;
}

// A uniformly random rotation applied to v.
Vec<2> rotate(const Vec<2>& v, const std::array<double, 4>& q) {
  const double c = q[0], s = q[1];
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}
Vec<3> rotate(const Vec<3>& v, const std::array<double, 4>& q) {
  // Unit quaternion (w, x, y, z): v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z).
  const double w = q[0], ux = q[1], uy = q[2], uz = q[3];
  const double tx = 2 * (uy * v[2] - uz * v[1]), ty = 2 * (uz * v[0] - ux * v[2]),
               tz = 2 * (ux * v[1] - uy * v[0]);
  return {v[0] + w * tx + (uy * tz - uz * ty), v[1] + w * ty + (uz * tx - ux * tz),
          v[2] + w * tz + (ux * ty - uy * tx)};
}
template <int D>
std::array<double, 4> random_rotation(std::mt19937_64& rng) {
  if constexpr (D == 2) {
    const double a = std::uniform_real_distribution<double>(0, 2 * pi)(rng);
    return {std::cos(a), std::sin(a), 0, 0};
  } else {
    // Four normal deviates, normalised: uniform over the unit quaternions.
    std::normal_distribution<double> g;
    std::array<double, 4> q;
    double n2 = 0;
    do {
      n2 = 0;
      for (double& c : q) {
        c = g(rng);
        n2 += c * c;
      }
    } while (n2 < 1e-12);
    const double inv = 1 / std::sqrt(n2);
    for (double& c : q) c *= inv;
    return q;
  }
}

const char* shape_name(SeedShape s) { return s == SeedShape::chain ? "chain" : "compact"; }

}  // namespace

template <int D>
std::vector<std::array<double, D>> seed_shape(std::size_t n, SeedShape shape, double bond) {
  if (n < 2) throw Error(fmt::format("a seed aggregate has at least 2 particles, not {}", n));
  std::vector<Vec<D>> p(n, Vec<D>{});
  if (shape == SeedShape::chain) {
    for (std::size_t k = 0; k < n; ++k)
      p[k][0] = (static_cast<double>(k) - 0.5 * static_cast<double>(n - 1)) * bond;
    return p;
  }
  using L = Lattice<D>;
  std::vector<Site<D>> members{Site<D>{}};
  auto member = [&](const Site<D>& s) {
    return std::find(members.begin(), members.end(), s) != members.end();
  };
  Vec<D> sum{};
  while (members.size() < n) {
    Vec<D> centre;
    for (int k = 0; k < D; ++k) {
      sum[k] = 0;
      for (const auto& m : members) sum[k] += L::position(m)[k];
      centre[k] = sum[k] / static_cast<double>(members.size());
    }
    Site<D> best{};
    int best_bonds = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (const auto& m : members)
      for (const auto& o : L::offsets()) {
        const Site<D> s = add<D>(m, o);
        if (member(s)) continue;
        int bonds = 0;
        for (const auto& o2 : L::offsets()) bonds += member(add<D>(s, o2));
        const Vec<D> x = L::position(s);
        double d2 = 0;
        for (int k = 0; k < D; ++k) d2 += (x[k] - centre[k]) * (x[k] - centre[k]);
        // Most bonds, then nearest the centre (to rounding), then lowest coordinates.
        const bool better = bonds > best_bonds ||
                            (bonds == best_bonds &&
                             (d2 < best_d2 - 1e-9 || (std::abs(d2 - best_d2) <= 1e-9 && s < best)));
        if (better) {
          best = s;
          best_bonds = bonds;
          best_d2 = d2;
        }
      }
    members.push_back(best);
  }
  Vec<D> mean{};
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = L::position(members[k]);
    for (int a = 0; a < D; ++a) mean[a] += p[k][a] / static_cast<double>(n);
  }
  for (auto& x : p)
    for (int a = 0; a < D; ++a) x[a] = (x[a] - mean[a]) * bond;
  return p;
}

template <int D>
SeedPlacement<D> place_seeds(const Box<D>& box, double radius, double min_gap, double bond,
                             const std::vector<SeedGroup>& groups, std::uint64_t seed,
                             std::uint64_t attempts_per_cluster) {
  SeedPlacement<D> out;
  std::vector<SeedGroup> order;
  std::size_t clusters = 0, particles = 0;
  for (const SeedGroup& g : groups)
    if (g.count > 0) {
      order.push_back(g);
      clusters += g.count;
      particles += g.count * g.size;
    }
  out.cluster_begin.push_back(0);
  if (clusters == 0) return out;
  for (int a = 0; a < D; ++a)
    if (!box.periodic(a) &&
        !(box.walled(a) && std::isfinite(box.lo(a)) && std::isfinite(box.hi(a))))
      throw Error("seed aggregates need a box bounded along every axis (periodic or walls)");
  // Largest first: they are the hardest to fit.
  std::stable_sort(order.begin(), order.end(),
                   [](const SeedGroup& a, const SeedGroup& b) { return a.size > b.size; });
  const double d_min = 2 * radius + min_gap, wall_min = radius + min_gap;
  CellGrid<D> grid;
  grid.layout(box, d_min, 2.0 * static_cast<double>(particles) + 16);
  std::vector<std::vector<std::uint32_t>> cells(grid.cells());
  std::mt19937_64 rng(seed);
  std::array<std::uniform_real_distribution<double>, D> along;
  for (int a = 0; a < D; ++a)
    along[a] = box.periodic(a) ? std::uniform_real_distribution<double>(0, box.period(a))
                               : std::uniform_real_distribution<double>(box.lo(a), box.hi(a));
  std::size_t placed = 0;
  std::vector<Vec<D>> trial;
  for (const SeedGroup& g : order) {
    const std::vector<Vec<D>> shape = seed_shape<D>(g.size, g.shape, bond);
    // The bonds of the shape, the same for every cluster of it.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> shape_bonds;
    for (std::size_t i = 0; i < shape.size(); ++i)
      for (std::size_t j = i + 1; j < shape.size(); ++j) {
        double r2 = 0;
        for (int a = 0; a < D; ++a) r2 += (shape[j][a] - shape[i][a]) * (shape[j][a] - shape[i][a]);
        if (std::abs(std::sqrt(r2) - bond) <= 1e-9 * bond)
          shape_bonds.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
      }
    for (std::size_t c = 0; c < g.count; ++c) {
      bool done = false;
      for (std::uint64_t attempt = 0; attempt < attempts_per_cluster && !done; ++attempt) {
        const auto q = random_rotation<D>(rng);
        Vec<D> centre;
        for (int a = 0; a < D; ++a) centre[a] = along[a](rng);
        trial.clear();
        bool ok = true;
        for (const Vec<D>& o : shape) {
          const Vec<D> r = rotate(o, q);
          Vec<D> x;
          for (int a = 0; a < D; ++a) x[a] = centre[a] + r[a];
          box.wrap(x);
          for (int a = 0; a < D; ++a)
            if (box.walled(a) && !(x[a] - box.lo(a) >= wall_min && box.hi(a) - x[a] >= wall_min))
              ok = false;
          if (!ok) break;
          grid.for_each_neighbor_cell(grid.cell_of(x), [&](std::size_t c1) {
            for (std::size_t k = 0; ok && k < cells[c1].size(); ++k) {
              const Vec<D> d = box.separation(x, out.centres[cells[c1][k]]);
              double r2 = 0;
              for (int a = 0; a < D; ++a) r2 += d[a] * d[a];
              if (r2 < d_min * d_min) ok = false;
            }
          });
          if (!ok) break;
          trial.push_back(x);
        }
        if (!ok) continue;
        const auto first = static_cast<std::uint32_t>(out.centres.size());
        for (const Vec<D>& x : trial) {
          cells[grid.cell_of(x)].push_back(static_cast<std::uint32_t>(out.centres.size()));
          out.centres.push_back(x);
        }
        for (const auto& [i, j] : shape_bonds) out.bonds.emplace_back(first + i, first + j);
        out.cluster_begin.push_back(out.centres.size());
        done = true;
      }
      if (!done)
        throw Error(fmt::format(
            "placed {} of {} seed aggregates ({} particles of {}): a {} cluster of {} found no "
            "place clear of the others and the walls in {} attempts; ask for fewer seeds",
            placed, clusters, out.centres.size(), particles, shape_name(g.shape), g.size,
            attempts_per_cluster));
      ++placed;
    }
  }
  return out;
}

template <int D>
std::string start_problem(const Box<D>& box, const std::array<const double*, D>& p, std::size_t n,
                          const StartRule& rule) {
  static const char* axis = "xyz";
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a)
      if (!std::isfinite(p[a][i]))
        return fmt::format("particle {}: {} = {} is not finite", i, axis[a], p[a][i]);
    for (int a = 0; a < D; ++a) {
      if (!box.walled(a)) continue;
      const double x = p[a][i];
      if (!(x >= box.lo(a) && x <= box.hi(a)))
        return fmt::format("particle {}: {} = {:.9g} m lies outside the box ({} in [{:g}, {:g}] m)",
                           i, axis[a], x, axis[a], box.lo(a), box.hi(a));
      const double gap = std::min(x - box.lo(a), box.hi(a) - x) - rule.radius;
      if (gap < rule.min_gap)
        return fmt::format(
            "particle {}: its surface is {:.6g} m from the wall at {} = {:g} m, closer than "
            "the least gap {:.6g} m",
            i, gap, axis[a], x - box.lo(a) < box.hi(a) - x ? box.lo(a) : box.hi(a), rule.min_gap);
    }
  }
  if (n < 2) return {};
  const double d_min = 2 * rule.radius + rule.min_gap;
  CellGrid<D> grid;
  typename CellGrid<D>::Guard guard;
  guard.where = "checking the given configuration";
  grid.bin(box, p, n, d_min, 2.0 * static_cast<double>(n) + 16, guard);
  std::string why;
  const auto& order = grid.order();
  grid.for_each_candidate([&](std::size_t u, std::size_t v) {
    if (!why.empty()) return;
    const std::size_t i = std::min(order[u], order[v]), j = std::max(order[u], order[v]);
    Vec<D> a, b;
    for (int k = 0; k < D; ++k) {
      a[k] = p[k][i];
      b[k] = p[k][j];
    }
    const Vec<D> d = box.separation(a, b);
    double r2 = 0;
    for (int k = 0; k < D; ++k) r2 += d[k] * d[k];
    if (r2 >= d_min * d_min) return;
    const double h = std::sqrt(r2) - 2 * rule.radius;
    if (h >= rule.contact_lo && h < rule.contact_hi) return;
    why = fmt::format(
        "particles {} and {} are {:.6g} m apart (surface to surface), closer than the least gap "
        "{:.6g} m{}",
        i, j, h, rule.min_gap,
        rule.contact_hi > rule.contact_lo
            ? fmt::format(" and outside the contact branch [{:.6g}, {:.6g}) m", rule.contact_lo,
                          rule.contact_hi)
            : std::string());
  });
  return why;
}

template std::vector<std::array<double, 2>> seed_shape<2>(std::size_t, SeedShape, double);
template std::vector<std::array<double, 3>> seed_shape<3>(std::size_t, SeedShape, double);
template SeedPlacement<2> place_seeds<2>(const Box<2>&, double, double, double,
                                         const std::vector<SeedGroup>&, std::uint64_t,
                                         std::uint64_t);
template SeedPlacement<3> place_seeds<3>(const Box<3>&, double, double, double,
                                         const std::vector<SeedGroup>&, std::uint64_t,
                                         std::uint64_t);
template std::string start_problem<2>(const Box<2>&, const std::array<const double*, 2>&,
                                      std::size_t, const StartRule&);
template std::string start_problem<3>(const Box<3>&, const std::array<const double*, 3>&,
                                      std::size_t, const StartRule&);

}  // namespace coagulum
