#include "framework/engine/cell_grid.hpp"

#include <fmt/format.h>

#include "framework/api/error.hpp"

namespace coagulum {

template <int D>
void CellGrid<D>::layout(const Box<D>& box, double min_width, double max_cells) {
  Vec lo, hi;
  for (int k = 0; k < D; ++k) {
    if (box.boundary(k) == Box<D>::Boundary::open)
      throw Error(fmt::format("the cell grid has no extent along the open axis {}", k));
    lo[k] = box.lo(k);
    hi[k] = box.hi(k);
  }
  layout(box, lo, hi, min_width, max_cells);
}

template <int D>
void CellGrid<D>::layout(const Box<D>& box, const Vec& lo, const Vec& hi, double min_width,
                         double max_cells) {
  if (!(min_width > 0 && std::isfinite(min_width)))
    throw Error(fmt::format("the cell grid needs cells of a finite width > 0, not {}", min_width));
  if (!(max_cells >= 1)) throw Error(fmt::format("the cell grid needs max_cells >= 1"));
  box_ = box;
  for (int k = 0; k < D; ++k) {
    lo_[k] = box.periodic(k) ? 0.0 : lo[k];
    extent_[k] = box.periodic(k) ? box.period(k) : hi[k] - lo[k];
    if (!(extent_[k] >= 0 && std::isfinite(extent_[k])))
      throw Error(
          fmt::format("the cell grid needs a finite extent along axis {}, not {}", k, extent_[k]));
  }
  // Cells no smaller than min_width and, however sparse the points, not many
  // more than max_cells: widened, they hold no more on average than at the
  // densest packing. The geometric mean of the extents, taken axis by axis,
  // cannot overflow; the loop then caters for the axes of a single cell.
  double mean = 1;
  for (int k = 0; k < D; ++k) mean *= D == 2 ? std::sqrt(extent_[k]) : std::cbrt(extent_[k]);
  double w = std::max(min_width, mean / (D == 2 ? std::sqrt(max_cells) : std::cbrt(max_cells)));
  for (int k = 0; k < D; ++k) w = std::max(w, extent_[k] / max_cells);
  auto total = [&](double cw) {
    double t = 1;
    for (int k = 0; k < D; ++k) t *= std::max(1.0, std::floor(extent_[k] / cw));
    return t;
  };
  while (total(w) > max_cells) w *= 1.5;
  cells_ = 1;
  for (int k = 0; k < D; ++k) {
    auto n = static_cast<std::size_t>(std::max(1.0, std::floor(extent_[k] / w)));
    if (box.periodic(k) && n < 3) n = 1;  // a stencil would see the same cell twice
    n_[k] = n;
    width_[k] = box.periodic(k) ? extent_[k] / static_cast<double>(n)
                                : std::max(extent_[k] / static_cast<double>(n), w);
    cells_ *= n;
  }
  widened_ = w > min_width;
}

template <int D>
void CellGrid<D>::bin(const Box<D>& box, const Points& p, std::size_t n, double min_width,
                      double max_cells, const Guard& guard) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw Error(
        fmt::format("{}: {} points are more than 32-bit indices can number", guard.where, n));
  Vec lo{}, hi{};
  bool finite = true;
  for (int k = 0; k < D; ++k) {
    const double* x = p[k];
    double a = n > 0 ? x[0] : 0.0, b = a;
    for (std::size_t i = 0; i < n; ++i) {
      finite = finite && std::isfinite(x[i]);
      a = std::min(a, x[i]);
      b = std::max(b, x[i]);
    }
    lo[k] = a;
    hi[k] = b;
    if (!box.periodic(k)) finite = finite && std::isfinite(b - a);
  }
  if (!finite)
    throw Error(
        fmt::format("{} met particle positions that are not finite or not finitely far apart: "
                    "the integration has become unstable (use a smaller dt or tighter tolerances)",
                    guard.where));
  layout(box, lo, hi, min_width, max_cells);

  cell_.resize(n);
  head_.assign(cells_ + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    Vec v;
    for (int k = 0; k < D; ++k) v[k] = p[k][i];
    cell_[i] = cell_of(v);
    ++head_[cell_[i] + 1];
  }
  for (std::size_t c = 1; c < head_.size(); ++c) head_[c] += head_[c - 1];
  if (widened_ && std::isfinite(guard.max_candidates)) {
    // Widened cells are crowded only when a few points lie far from the
    // rest: the pairs to compare then grow as N^2.
    const double cand = candidates();
    if (cand > guard.max_candidates) {
      std::string over;
      for (int k = 0; k < D; ++k) over += fmt::format("{}{:.3g} m", k > 0 ? " x " : "", extent_[k]);
      throw Error(fmt::format(
          "{}: the {} particles spread over {} while most of them lie close together ({:.3g} "
          "pairs to compare); particles that fly off that far mean the integration has become "
          "unstable (use a smaller dt or tighter tolerances)",
          guard.where, n, over, 0.5 * cand));
    }
  }
  order_.resize(n);
  std::vector<std::size_t> fill(head_.begin(), head_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill[cell_[i]]++] = static_cast<std::uint32_t>(i);
}

template <int D>
double CellGrid<D>::candidates() const {
  double total = 0;
  for (std::size_t c = 0; c < cells_; ++c) {
    const auto here = static_cast<double>(head_[c + 1] - head_[c]);
    if (here == 0) continue;
    double around = 0;
    for_each_neighbor_cell(
        c, [&](std::size_t c1) { around += static_cast<double>(head_[c1 + 1] - head_[c1]); });
    total += here * around;
  }
  return total;
}

template <int D>
int CellGrid<D>::shifted_neighbors(std::size_t i, int crossing, std::size_t* out) const {
  const int fl = box_.shear_flow();
  const auto n = static_cast<long long>(n_[fl]);
  if (n == 1) {
    out[0] = 0;
    return 1;
  }
  // Flow cell j of the row across the face holds images at
  // [j w + crossing offset, (j + 1) w + crossing offset); those within a cell
  // width of flow cell i have i - 2 < j + crossing s < i + 2 (s = offset / w,
  // the offset reduced by the period first). The margin eps covers rounding.
  constexpr double eps = 1e-9;
  const double s = std::fmod(box_.shear_offset(), box_.period(fl)) / width_[fl];
  const double t = static_cast<double>(i) - crossing * s;
  const auto first = static_cast<long long>(std::floor(t - 2 - eps)) + 1;
  const auto last = static_cast<long long>(std::ceil(t + 2 + eps)) - 1;
  int m = 0;
  for (long long j = first; j <= last; ++j) out[m++] = static_cast<std::size_t>(((j % n) + n) % n);
  return m;
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace coagulum
