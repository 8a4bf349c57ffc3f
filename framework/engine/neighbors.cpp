#include "framework/engine/neighbors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/api/error.hpp"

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
  if (!s.x.isFinite().all() || !s.y.isFinite().all() || !std::isfinite(width) ||
      !std::isfinite(height))
    throw Error(
        fmt::format("the neighbour search at t = {:.6e} s met particle positions that are "
                    "not finite or not finitely far apart: the integration has become "
                    "unstable (use a smaller dt or tighter tolerances)",
                    s.t));
  // Cells no smaller than r_list and, however sparse the particles, not many
  // more than the particles: widened, they hold no more on average than at the
  // densest packing.
  const double max_cells = 16.0 * static_cast<double>(n) + 4096;
  const double w = std::max({r_list, std::sqrt(width) * std::sqrt(height / max_cells),
                             width / max_cells, height / max_cells});
  auto nx = static_cast<std::size_t>(std::max(1.0, std::floor(width / w)));
  const auto ny = static_cast<std::size_t>(std::max(1.0, std::floor(height / w)));
  if (periodic_ && nx < 3) nx = 1;  // a stencil would see the same cell twice
  const double wx =
      periodic_ ? Lx_ / static_cast<double>(nx) : std::max(width / static_cast<double>(nx), w);
  const double wy = std::max(height / static_cast<double>(ny), w);

  std::vector<std::size_t> cell(n);
  std::vector<std::size_t> head(nx * ny + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ix = static_cast<std::size_t>(
        std::clamp(std::floor((cx[i] - x_lo) / wx), 0.0, static_cast<double>(nx - 1)));
    const auto iy = static_cast<std::size_t>(
        std::clamp(std::floor((s.y[i] - y_lo) / wy), 0.0, static_cast<double>(ny - 1)));
    cell[i] = iy * nx + ix;
    ++head[cell[i] + 1];
  }
  if (w > r_list) {
    // Widened cells are crowded only when a few particles lie far from the
    // rest: the pairs to compare then grow as N^2.
    double candidates = 0;
    for (std::size_t iy = 0; iy < ny; ++iy)
      for (std::size_t ix = 0; ix < nx; ++ix) {
        const double here = static_cast<double>(head[iy * nx + ix + 1]);
        if (here == 0) continue;
        double around = 0;
        for (std::size_t jy = iy > 0 ? iy - 1 : 0; jy <= std::min(ny - 1, iy + 1); ++jy)
          for (std::size_t jx = ix > 0 ? ix - 1 : 0; jx <= std::min(nx - 1, ix + 1); ++jx)
            around += static_cast<double>(head[jy * nx + jx + 1]);
        candidates += here * around;
      }
    if (candidates > 1024.0 * static_cast<double>(n) + 1048576)
      throw Error(fmt::format(
          "the neighbour search at t = {:.6e} s: the {} particles spread over {:.3g} m x {:.3g} m "
          "while most of them lie close together ({:.3g} pairs to compare); particles that fly "
          "off that far mean the integration has become unstable (use a smaller dt or tighter "
          "tolerances)",
          s.t, n, width, height, 0.5 * candidates));
  }
  for (std::size_t c = 1; c < head.size(); ++c) head[c] += head[c - 1];
  std::vector<std::uint32_t> sorted(n);
  {
    std::vector<std::size_t> fill(head.begin(), head.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
  }

  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    const std::size_t ix = cell[i] % nx, iy = cell[i] / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      if ((dy < 0 && iy == 0) || (dy > 0 && iy + 1 >= ny)) continue;
      const std::size_t jy = iy + dy;
      const int x_span = nx == 1 ? 0 : 1;
      for (int dx = -x_span; dx <= x_span; ++dx) {
        std::size_t jx = ix + dx;
        if (periodic_)
          jx = (ix + nx + dx) % nx;
        else if ((dx < 0 && ix == 0) || (dx > 0 && ix + 1 >= nx))
          continue;
        const std::size_t c = jy * nx + jx;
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
