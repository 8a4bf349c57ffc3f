#pragma once
// The stop condition of a run (`run.stop`, docs/scenarios.md): whether n_p, the
// number of particles in aggregates, has levelled off.
#include <cstddef>
#include <string>
#include <vector>

#include "framework/analysis/analysis.hpp"

namespace coagulum {

// n_p has levelled off at the last sample of a series when
//   * the series covers at least `window` of simulated time,
//   * n_p at the last sample exceeds n_p at the first by at least min_rise N
//     (a dispersion that does not aggregate never levels off: it runs to its end),
//   * and over the samples of the last `window` (t >= t_last - window),
//     max n_p - min n_p <= tolerance max n_p.
struct PlateauRule {
  double window = 0;     // s
  double tolerance = 0;  // relative
  double min_rise = 0;   // fraction of N
};

struct PlateauCheck {
  bool reached = false;
  std::size_t lo = 0, hi = 0;  // least and largest n_p over the window
  std::size_t rise = 0;        // n_p(last) - n_p(first), 0 when it fell
};

// Looks at the samples of the last window only (its cost is their number).
// `time_tol` absorbs round-off in the sample times (a window of k sample
// intervals spans k + 1 samples).
PlateauCheck check_plateau(const std::vector<SeriesPoint>& series, std::size_t N,
                           const PlateauRule& rule, double time_tol);

// One line for the console and the summary: what was seen over the window.
std::string plateau_text(const PlateauCheck& c, const PlateauRule& rule, std::size_t N);

}  // namespace coagulum
