#include "framework/engine/neighbors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif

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

template <int D>
bool NeighborList<D>::stale(double t, const Points& p, std::size_t n,
                            const std::vector<std::size_t>* blocks) const {
  if (start_.empty() || n != p0_[0].size()) return true;
  const double dt = t - t0_;
  if (dt < 0) return true;  // a state from before the build
  // A pair outside the list at the build (centre distance > r_cut + skin) is
  // inside r_cut now only if its relative displacement exceeds the skin: at
  // most both non-affine displacements plus the shear of their height
  // difference, which is below r_cut + skin for any pair that close now.
  const double shear = G_ * dt, drift = u0_ * dt;
  // The arrays as locals: the loop then loads no pointer per particle.
  const Points now = p;
  Points then;
  for (int k = 0; k < D; ++k) then[k] = p0_[k].data();
  // The largest squared displacement from the affine motion over [lo, hi).
  auto largest = [&](std::size_t lo, std::size_t hi) {
    double m2 = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      const double dx = now[0][i] - then[0][i] - shear * then[1][i] - drift;
      double d2 = dx * dx;
      for (int k = 1; k < D; ++k) {
        const double d = now[k][i] - then[k][i];
        d2 += d * d;
      }
      m2 = std::max(m2, d2);
    }
    return m2;
  };
  double m2 = 0;
  const std::size_t team = blocks && blocks->size() > 2 ? blocks->size() - 1 : 1;
  if (team == 1) {
    m2 = largest(0, n);
  } else {
#ifdef _OPENMP
    const std::vector<std::size_t>& cut = *blocks;
#pragma omp parallel num_threads(static_cast <int>(team)) reduction(max : m2)
    {
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      const auto got = static_cast<std::size_t>(omp_get_num_threads());
      if (got == team)
        m2 = largest(cut[me], cut[me + 1]);
      else if (me == 0)
        m2 = largest(0, n);
    }
#else
    m2 = largest(0, n);
#endif
  }
  return 2 * std::sqrt(m2) + std::fabs(shear) * (r_cut_ + skin_) > skin_;
}

template <int D>
void NeighborList<D>::build(double t, const Points& p, std::size_t n) {
  ++builds_;
  t0_ = t;
  for (int k = 0; k < D; ++k) p0_[k].assign(p[k], p[k] + n);
  start_.assign(n + 1, 0);
  list_.clear();
  near_.clear();
  near_row_.clear();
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
        near_row_.push_back(static_cast<std::uint32_t>(i));
      }
      list_.push_back(j);
    }
    start_[i + 1] = list_.size();
  }
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace coagulum
