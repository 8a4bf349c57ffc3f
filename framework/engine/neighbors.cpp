#include "framework/engine/neighbors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace coagulum {

template <int D>
void NeighborList<D>::configure(double r_cut, double skin, const Box<D>& box, double G,
                                double r_near, double u0) {
  G_ = G;
  u0_ = u0;
  r_near_ = r_near;
  r_cut_ = r_cut;
  skin_ = skin;
  box_ = box;
  start_.clear();
}

namespace {

using V2 = double __attribute__((vector_size(16)));

// The largest f(at) over the points [lo, hi), at(a) giving array a's value
// at the point: two points at a time as a vector in each of two running
// maxima (a maximum is the same in any order), then the rest one by one.
template <class F>
double largest(std::size_t lo, std::size_t hi, F&& f) {
  auto two = [&](std::size_t i) {
    return f([i](const double* a) {
      V2 v;
      std::memcpy(&v, a + i, sizeof v);
      return v;
    });
  };
  auto one = [&](std::size_t i) { return f([i](const double* a) { return a[i]; }); };
  V2 m0 = {0, 0}, m1 = {0, 0};
  std::size_t i = lo;
  for (; i + 4 <= hi; i += 4) {
    const V2 a = two(i), b = two(i + 2);
    m0 = a > m0 ? a : m0;
    m1 = b > m1 ? b : m1;
  }
  double m = std::max(std::max(m0[0], m0[1]), std::max(m1[0], m1[1]));
  for (; i < hi; ++i) m = std::max(m, one(i));
  return m;
}

}  // namespace

template <int D>
double NeighborList<D>::displacement2(double t, const Points& p, std::size_t lo,
                                      std::size_t hi) const {
  const double dt = t - t0_;
  const double shear = G_ * dt, drift = u0_ * dt;
  // The arrays as locals: the loop then loads no pointer per particle.
  const Points now = p;
  Points then;
  for (int k = 0; k < D; ++k) then[k] = p0_[k].data();
  return largest(lo, hi, [&](auto at) {
    const auto dx = at(now[0]) - at(then[0]) - shear * at(then[1]) - drift;
    auto s = dx * dx;
    for (int k = 1; k < D; ++k) {
      const auto d = at(now[k]) - at(then[k]);
      s += d * d;
    }
    return s;
  });
}

template <int D>
double NeighborList<D>::velocity2(double dt, const Points& v, const Points& p, std::size_t lo,
                                  std::size_t hi) const {
  const Points vel = v, now = p;
  const double G = G_, u0 = u0_;
  return largest(lo, hi, [&](auto at) {
    const auto dx = dt * (at(vel[0]) - G * at(now[1]) - u0);
    auto s = dx * dx;
    for (int k = 1; k < D; ++k) {
      const auto d = dt * at(vel[k]);
      s += d * d;
    }
    return s;
  });
}

template <int D>
bool NeighborList<D>::beyond_skin(double t, double m2) const {
  // A pair outside the list at the build (centre distance > r_cut + skin) is
  // inside r_cut now only if its relative displacement exceeds the skin: at
  // most both non-affine displacements plus the shear of their height
  // difference, which is below r_cut + skin for any pair that close now.
  const double shear = G_ * (t - t0_);
  return 2 * std::sqrt(m2) + std::fabs(shear) * (r_cut_ + skin_) > skin_;
}

template <int D>
void NeighborList<D>::build(double t, const Points& p, std::size_t n) {
  ++builds_;
  t0_ = t;
  for (int k = 0; k < D; ++k) p0_[k].assign(p[k], p[k] + n);
  start_.assign(n + 1, 0);
  list_.clear();
  row_.clear();
  near_.clear();
  near_pairs_.clear();
  if (n == 0) return;
  const double r_list = r_cut_ + skin_, r2 = r_list * r_list;

  // Cells no smaller than r_list and, however sparse the particles, not many
  // more than the particles; refused when particles flew off so far that the
  // widened cells would compare N^2 pairs.
  typename CellGrid<D>::Guard guard;
  guard.where = fmt::format("the neighbour search at t = {:.6e} s", t);
  guard.max_candidates = 1024.0 * static_cast<double>(n) + 1048576;
  CellGrid<D> grid;
  grid.bin(box_, p, n, r_list, 16.0 * static_cast<double>(n) + 4096, guard);

  auto dist2 = [&](std::size_t i, std::size_t j) {
    typename Box<D>::Vec a, b;
    for (int k = 0; k < D; ++k) {
      a[k] = p[k][i];
      b[k] = p[k][j];
    }
    const typename Box<D>::Vec d = box_.separation(a, b);
    double s = 0;
    for (int k = 0; k < D; ++k) s += d[k] * d[k];
    return s;
  };
  const std::vector<std::uint32_t>& sorted = grid.order();
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    grid.for_each_neighbor_cell(grid.cell(i), [&](std::size_t c) {
      for (std::size_t q = grid.begin(c); q < grid.end(c); ++q) {
        const std::uint32_t j = sorted[q];
        if (j > i && dist2(i, j) < r2) row.push_back(j);
      }
    });
    std::sort(row.begin(), row.end());
    for (const std::uint32_t j : row) {
      if (dist2(i, j) < r_near_ * r_near_) {
        near_.push_back(static_cast<std::uint32_t>(list_.size()));
        near_pairs_.push_back({static_cast<std::uint32_t>(i), j});
      }
      list_.push_back(j);
      row_.push_back(static_cast<std::uint32_t>(i));
    }
    start_[i + 1] = list_.size();
  }
  list_.insert(list_.end(), kTail, 0);
  row_.insert(row_.end(), kTail, 0);
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace coagulum
