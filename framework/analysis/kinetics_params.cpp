#include "framework/analysis/analysis.hpp"
#include "framework/config/scenario.hpp"

namespace coagulum {

KineticsParams::KineticsParams() : KineticsParams(Params::defaults(analysis_schema())) {}

KineticsParams::KineticsParams(const Params& a)
    : lag_fraction(a["lag_fraction"]),
      growth_lo(a["growth_lo"]),
      growth_hi(a["growth_hi"]),
      smooth_window(a["smooth_window"]),
      plateau_slope_fraction(a["plateau_slope_fraction"]) {}

}  // namespace coagulum
