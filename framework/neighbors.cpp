#include "framework/neighbors.hpp"

#include <algorithm>
#include <cmath>

namespace coagulum {

void NeighborList::configure(double r_cut, double skin, bool periodic_x, double Lx, double G,
                             double r_near) {
  G_ = G;
  r_near_ = r_near;
  r_cut_ = r_cut;
  skin_ = skin;
  periodic_ = periodic_x;
  Lx_ = Lx;
  start_.clear();
}

bool NeighborList::stale(const State& s) const {
  if (start_.empty() || static_cast<Eigen::Index>(s.size()) != x0_.size()) return true;
  const double dt = s.t - t0_;
  if (dt < 0) return true;  // a state from before the build
  // A pair outside the list at the build (centre distance > r_cut + skin) is
  // inside r_cut now only if its relative displacement exceeds the skin: at
  // most both non-affine displacements plus the shear of their height
  // difference, which is below r_cut + skin for any pair that close now.
  const double shear = G_ * dt;
  double m2 = 0;
#pragma omp parallel for reduction(max : m2) schedule(static) if (x0_.size() >= 512)
  for (Eigen::Index i = 0; i < x0_.size(); ++i) {
    const double dx = s.x[i] - x0_[i] - shear * y0_[i], dy = s.y[i] - y0_[i];
    m2 = std::max(m2, dx * dx + dy * dy);
  }
  return 2 * std::sqrt(m2) + std::fabs(shear) * (r_cut_ + skin_) > skin_;
}

void NeighborList::build(const State& s) {
  ++builds_;
  const std::size_t n = s.size();
  t0_ = s.t;
  x0_ = s.x;
  y0_ = s.y;
  start_.assign(n + 1, 0);
  list_.clear();
  near_.clear();
  near_row_.clear();
  if (n == 0) return;
  const double r_list = r_cut_ + skin_, r2 = r_list * r_list;

  // Cell coordinates: x wrapped into [0, L) when periodic, else shifted to the
  // bounding box; cells no smaller than r_list.
  Eigen::ArrayXd cx = s.x;
  double x_lo = cx.minCoeff(), width = cx.maxCoeff() - x_lo;
  if (periodic_) {
    cx = cx - Lx_ * (cx / Lx_).floor();
    x_lo = 0;
    width = Lx_;
  }
  const double y_lo = s.y.minCoeff(), height = s.y.maxCoeff() - y_lo;
  int nx = std::max(1, static_cast<int>(width / r_list));
  const int ny = std::max(1, static_cast<int>(height / r_list));
  if (periodic_ && nx < 3) nx = 1;  // a stencil would see the same cell twice
  const double wx = periodic_ ? Lx_ / nx : std::max(width / nx, r_list);
  const double wy = std::max(height / ny, r_list);

  std::vector<int> cell(n);
  std::vector<std::size_t> head(static_cast<std::size_t>(nx * ny) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = std::clamp(static_cast<int>((cx[i] - x_lo) / wx), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>((s.y[i] - y_lo) / wy), 0, ny - 1);
    cell[i] = iy * nx + ix;
    ++head[static_cast<std::size_t>(cell[i]) + 1];
  }
  for (std::size_t c = 1; c < head.size(); ++c) head[c] += head[c - 1];
  std::vector<std::uint32_t> sorted(n);
  {
    std::vector<std::size_t> fill(head.begin(), head.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted[fill[static_cast<std::size_t>(cell[i])]++] = static_cast<std::uint32_t>(i);
  }

  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    const int ix = cell[i] % nx, iy = cell[i] / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      const int jy = iy + dy;
      if (jy < 0 || jy >= ny) continue;
      const int x_span = nx == 1 ? 0 : 1;
      for (int dx = -x_span; dx <= x_span; ++dx) {
        int jx = ix + dx;
        if (periodic_)
          jx = (jx % nx + nx) % nx;
        else if (jx < 0 || jx >= nx)
          continue;
        const std::size_t c = static_cast<std::size_t>(jy * nx + jx);
        for (std::size_t q = head[c]; q < head[c + 1]; ++q) {
          const std::uint32_t j = sorted[q];
          if (j <= i) continue;
          double ddx = s.x[j] - s.x[i];
          if (periodic_) ddx -= Lx_ * std::nearbyint(ddx / Lx_);
          const double ddy = s.y[j] - s.y[i];
          if (ddx * ddx + ddy * ddy < r2) row.push_back(j);
        }
      }
    }
    std::sort(row.begin(), row.end());
    for (const std::uint32_t j : row) {
      double ddx = s.x[j] - s.x[i];
      if (periodic_) ddx -= Lx_ * std::nearbyint(ddx / Lx_);
      const double ddy = s.y[j] - s.y[i];
      if (ddx * ddx + ddy * ddy < r_near_ * r_near_) {
        near_.push_back(static_cast<std::uint32_t>(list_.size()));
        near_row_.push_back(static_cast<std::uint32_t>(i));
      }
      list_.push_back(j);
    }
    start_[i + 1] = list_.size();
  }
}

}  // namespace coagulum
