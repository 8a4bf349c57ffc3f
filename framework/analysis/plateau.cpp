// The plateau stop (framework/analysis/plateau.hpp).
#include "framework/analysis/plateau.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace coagulum {

PlateauCheck check_plateau(const std::vector<SeriesPoint>& series, std::size_t N,
                           const PlateauRule& rule, double time_tol) {
  PlateauCheck c;
  if (series.empty()) return c;
  const SeriesPoint& last = series.back();
  const double from = last.t - rule.window;
  if (series.front().t > from + time_tol) return c;  // the series is shorter than the window
  c.lo = c.hi = last.s.n_p;
  for (auto it = series.rbegin(); it != series.rend() && it->t >= from - time_tol; ++it) {
    c.lo = std::min(c.lo, it->s.n_p);
    c.hi = std::max(c.hi, it->s.n_p);
  }
  const std::size_t first = series.front().s.n_p;
  c.rise = last.s.n_p > first ? last.s.n_p - first : 0;
  const bool risen = static_cast<double>(c.rise) >= rule.min_rise * static_cast<double>(N);
  const bool flat = static_cast<double>(c.hi - c.lo) <= rule.tolerance * static_cast<double>(c.hi);
  c.reached = c.hi > 0 && risen && flat;
  return c;
}

std::string plateau_text(const PlateauCheck& c, const PlateauRule& rule, std::size_t N) {
  return fmt::format(
      "n_p stayed within {}..{} over the last {:.4g} s (tolerance {:g} of max n_p), after rising "
      "by {} of N = {} (at least {:g} N needed)",
      c.lo, c.hi, rule.window, rule.tolerance, c.rise, N, rule.min_rise);
}

}  // namespace coagulum
