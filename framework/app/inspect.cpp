#include "framework/app/inspect.hpp"

#include <fmt/format.h>

#include <cmath>

#include "framework/api/error.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum {

std::vector<std::pair<std::string, std::string>> barrier_report(const Scene& scene) {
  const Medium& m = scene.medium();
  const NormalProfile& p = scene.profile();
  const double kT = m.kT();
  auto num = [](double x) { return fmt::format("{:.10g}", x); };
  std::vector<std::pair<std::string, std::string>> r;
  const Barrier b = p.barrier(true);
  const Barrier raw = p.barrier(false);
  r.emplace_back("U_max_J", num(b.U));
  r.emplace_back("U_max_kT", num(b.U / kT));
  r.emplace_back("h_at_U_max", b.exists ? num(b.h) : "none");
  r.emplace_back("U_max_unshifted_kT", num(raw.U / kT));
  if (const ContactModel* cm = p.contact()) {
    const ContactConstants& c = cm->constants();
    r.emplace_back("h_x", num(c.h_x));
    r.emplace_back("F_C", num(c.F_C));
    r.emplace_back("a0", num(c.a0));
    r.emplace_back("delta_c", num(c.delta_c));
    r.emplace_back("h_primary_min", num(c.h_primary_min));
    r.emplace_back("U_primary_min_J", num(p.energy(c.h_primary_min)));
    r.emplace_back("U_primary_min_kT", num(p.energy(c.h_primary_min) / kT));
    if (p.tabulated()) {
      // numerics.pair_table against the analytic sum it replaces.
      const NormalProfile::TableError e = p.table_error();
      r.emplace_back("pair_table_max_error_N", num(e.max_abs));
      r.emplace_back("pair_table_max_error_over_F_C", num(e.max_abs / c.F_C));
      r.emplace_back("pair_table_max_error_at_h", num(e.at_h));
    }
  }
  // eq 1 with alpha = 1, against the energy far apart (zero beyond the cutoffs).
  r.emplace_back("Pe_c_theory", num(b.U / (2 * kT)));
  const double G = scene.domain().shear_rate();
  if (G > 0) r.emplace_back("Pe", num(3 * pi * m.R_p * m.R_p * m.R_p * m.eta_F * G / kT));
  r.emplace_back("kT_J", num(kT));
  return r;
}

std::string force_curve_table(const Scene& scene, double h_min, double h_max, long long n) {
  if (n < 2) throw Error(fmt::format("force-curve: --n {}: must be at least 2", n));
  if (n > kMaxForceCurvePoints)
    throw Error(fmt::format("force-curve: --n {}: more than the {} points a table may have", n,
                            kMaxForceCurvePoints));
  if (!std::isfinite(h_min))
    throw Error(fmt::format("force-curve: --h-min {}: must be finite", h_min));
  if (!std::isfinite(h_max))
    throw Error(fmt::format("force-curve: --h-max {}: must be finite", h_max));
  if (!(h_max > h_min))
    throw Error(fmt::format("force-curve: --h-max {:g} must exceed --h-min {:g}", h_max, h_min));
  if (!scene.has_pair_terms()) throw Error("force-curve: the scene lists no pair interaction");
  if (h_min <= -2 * scene.medium().R_p) throw Error("force-curve: --h-min must exceed -2 R_p");
  std::string out = "h\tU\tF\n";
  for (long long k = 0; k < n; ++k) {
    const double h = h_min + (h_max - h_min) * static_cast<double>(k) / static_cast<double>(n - 1);
    out += fmt::format("{:.17g}\t{:.17g}\t{:.17g}\n", h, scene.profile().energy(h),
                       scene.profile().force(h));
  }
  return out;
}

}  // namespace coagulum
