#pragma once
// The one cell grid: points binned into cells at least a given width wide over
// a Box, so that every pair closer than that width lies in the same or in
// neighbouring cells and is found in O(N). Used by the neighbour list, the
// aggregate search and placement.
//
// Periodic axes span their period [0, L) and wrap: the neighbours of the last
// cell include the first (an axis of fewer than three cells is one cell, so
// that no cell is its own neighbour twice). The other axes (walled or open)
// span an extent [lo, lo + extent] and clamp: points beyond it fall in the
// edge cells. However sparse the points, the cells are widened until there are
// at most about max_cells of them, so memory stays O(N).
//
// A sheared (Lees-Edwards) box: the cells across a face normal to the gradient
// axis lie shifted by the image offset along the flow axis, so a stencil that
// crosses that face covers the flow cells that the shifted images of its
// neighbours can fall in (four, or five when a cell edge lies within rounding
// of the reach); the visits stay symmetric and visit each cell once.
//
// The dimension D is a compile-time parameter; CellGrid<2> and CellGrid<3>
// are instantiated in cell_grid.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "framework/api/box.hpp"

namespace coagulum {

template <int D>
class CellGrid {
 public:
  using Vec = typename Box<D>::Vec;
  // Coordinate arrays, one per axis, of the points to bin.
  using Points = std::array<const double*, D>;
  using Coords = std::array<std::size_t, D>;

  // What bin() refuses, and how it says so.
  struct Guard {
    // Opens every message, e.g. "the neighbour search at t = 1e-06 s".
    std::string where = "the cell grid";
    // When the cells had to be widened (a few points far from the rest), the
    // largest number of candidate pairs (cell population times the population
    // of its neighbourhood, summed over the cells) accepted.
    double max_candidates = std::numeric_limits<double>::infinity();
  };

  // The cells over the box: periodic axes span their period, walled axes the
  // space between their walls (an open axis has no extent: use the overload
  // with one).
  void layout(const Box<D>& box, double min_width, double max_cells);
  // The cells over the box's periodic axes and [lo, hi] along the others.
  void layout(const Box<D>& box, const Vec& lo, const Vec& hi, double min_width, double max_cells);
  // Lays the cells over the points (periodic axes: their period; the others:
  // the points' bounding box) and bins them. Throws Error, opened by
  // guard.where, for positions that are not finite or not finitely far apart,
  // and for widened cells with more candidate pairs than guard.max_candidates.
  void bin(const Box<D>& box, const Points& p, std::size_t n, double min_width, double max_cells,
           const Guard& guard = {});

  std::size_t cells() const { return cells_; }
  std::size_t count(int axis) const { return n_[axis]; }
  double width(int axis) const { return width_[axis]; }
  double extent(int axis) const { return extent_[axis]; }
  // Whether the cells are wider than min_width (widened for sparse points).
  bool widened() const { return widened_; }
  const Box<D>& box() const { return box_; }

  // The cell of a point (wrapped into the box along its periodic axes first).
  std::size_t cell_of(Vec p) const {
    box_.wrap(p);
    std::size_t c = 0;
    for (int k = D - 1; k >= 0; --k)
      c = c * n_[k] + static_cast<std::size_t>(std::clamp(std::floor((p[k] - lo_[k]) / width_[k]),
                                                          0.0, static_cast<double>(n_[k] - 1)));
    return c;
  }
  Coords coords(std::size_t c) const {
    Coords i;
    for (int k = 0; k < D; ++k) {
      i[k] = c % n_[k];
      c /= n_[k];
    }
    return i;
  }
  std::size_t index(const Coords& i) const {
    std::size_t c = 0;
    for (int k = D - 1; k >= 0; --k) c = c * n_[k] + i[k];
    return c;
  }

  // After bin(): the cell of point i, the points in cell order, and where the
  // points of cell c lie in that order, [begin(c), end(c)).
  std::size_t cell(std::size_t i) const { return cell_[i]; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::size_t begin(std::size_t c) const { return head_[c]; }
  std::size_t end(std::size_t c) const { return head_[c + 1]; }

  // f(c1) for every cell c1 of the neighbourhood of cell c (c itself
  // included), each once. The relation is symmetric.
  template <class F>
  void for_each_neighbor_cell(std::size_t c, F&& f) const {
    const Coords i = coords(c);
    if (!box_.sheared()) {
      std::array<std::array<std::size_t, 3>, D> along;
      std::array<int, D> m;
      for (int k = 0; k < D; ++k) m[k] = plain_neighbors(k, i[k], along[k].data());
      product(along, m, f);
      return;
    }
    // Sheared: the rows across the gradient face shifted along the flow
    // axis; the neighbourhoods found through different rows may overlap (an
    // axis of one or two cells), so they are gathered and made unique.
    const int g = box_.shear_gradient(), fl = box_.shear_flow();
    std::array<std::size_t, kMaxSheared> list;
    std::size_t used = 0;
    const auto ng = static_cast<long long>(n_[g]);
    // A periodic axis has one cell or at least three: with one, the rows
    // below and above are that cell itself, seen across either face.
    for (int dg = -1; dg <= 1; ++dg) {
      const long long r = static_cast<long long>(i[g]) + dg;
      const int crossing = r < 0 ? -1 : (r >= ng ? 1 : 0);
      std::array<std::array<std::size_t, 3>, D> along;
      std::array<int, D> m;
      std::array<std::size_t, 6> flow;
      int mf = 0;
      for (int k = 0; k < D; ++k)
        if (k != g && k != fl) m[k] = plain_neighbors(k, i[k], along[k].data());
      along[g][0] = static_cast<std::size_t>(((r % ng) + ng) % ng);
      m[g] = 1;
      if (crossing == 0)
        mf = plain_neighbors(fl, i[fl], flow.data());
      else
        mf = shifted_neighbors(i[fl], crossing, flow.data());
      for (int a = 0; a < mf; ++a) {
        along[fl][0] = flow[static_cast<std::size_t>(a)];
        m[fl] = 1;
        product(along, m, [&](std::size_t c1) { list[used++] = c1; });
      }
    }
    std::sort(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(used));
    const auto last = std::unique(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(used));
    for (auto q = list.begin(); q != last; ++q) f(*q);
  }

  // f(c0, c1) for every unordered pair of neighbouring cells once (c0 <= c1,
  // a cell with itself included), skipping cells that hold no points.
  template <class F>
  void for_each_cell_pair(F&& f) const {
    for (std::size_t c0 = 0; c0 < cells_; ++c0) {
      if (head_[c0] == head_[c0 + 1]) continue;
      for_each_neighbor_cell(c0, [&](std::size_t c1) {
        if (c1 >= c0 && head_[c1] != head_[c1 + 1]) f(c0, c1);
      });
    }
  }

  // f(u, v) for every pair of binned points in the same or in neighbouring
  // cells, once: u < v are positions in order() (order()[u] is the point).
  // Every pair closer than min_width is among them.
  template <class F>
  void for_each_candidate(F&& f) const {
    for_each_cell_pair([&](std::size_t c0, std::size_t c1) {
      for (std::size_t u = head_[c0]; u < head_[c0 + 1]; ++u)
        for (std::size_t v = c0 == c1 ? u + 1 : head_[c1]; v < head_[c1 + 1]; ++v) f(u, v);
    });
  }

  // The pairs the neighbourhoods compare: the population of each cell times
  // that of its neighbourhood, summed over the cells (twice the candidate
  // pairs, plus the points).
  double candidates() const;

 private:
  static constexpr std::size_t kMaxSheared = 3 * 6 * (D == 3 ? 3 : 1);

  // The cells next to cell index i along axis k (i itself included), without
  // any shear: wrapped when periodic, clipped otherwise.
  int plain_neighbors(int k, std::size_t i, std::size_t* out) const {
    const std::size_t n = n_[k];
    if (n == 1) {
      out[0] = 0;
      return 1;
    }
    int m = 0;
    if (box_.periodic(k)) {  // n >= 3 here
      out[m++] = (i + n - 1) % n;
      out[m++] = i;
      out[m++] = (i + 1) % n;
      return m;
    }
    if (i > 0) out[m++] = i - 1;
    out[m++] = i;
    if (i + 1 < n) out[m++] = i + 1;
    return m;
  }
  // The flow cells of the row across a sheared face (crossing +1: the row
  // above, whose images lie shifted by +offset; -1: below, by -offset) that
  // hold an image within a cell width of flow cell i.
  int shifted_neighbors(std::size_t i, int crossing, std::size_t* out) const;

  template <class F>
  void product(const std::array<std::array<std::size_t, 3>, D>& along, const std::array<int, D>& m,
               F&& f) const {
    if constexpr (D == 2) {
      for (int b = 0; b < m[1]; ++b)
        for (int a = 0; a < m[0]; ++a) f(along[1][b] * n_[0] + along[0][a]);
    } else {
      for (int c = 0; c < m[2]; ++c)
        for (int b = 0; b < m[1]; ++b)
          for (int a = 0; a < m[0]; ++a)
            f((along[2][c] * n_[1] + along[1][b]) * n_[0] + along[0][a]);
    }
  }

  Box<D> box_;
  std::array<double, D> lo_{}, extent_{}, width_{};
  std::array<std::size_t, D> n_{};
  std::size_t cells_ = 0;
  bool widened_ = false;
  std::vector<std::size_t> cell_;
  std::vector<std::size_t> head_;
  std::vector<std::uint32_t> order_;
};

}  // namespace coagulum
