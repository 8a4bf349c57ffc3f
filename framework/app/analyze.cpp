// The analysis of a run (framework/app/analyze.hpp): the scenario-to-analysis
// mapping, the kinetics entries of the summary, and the analysis of a saved trajectory.
#include "framework/app/analyze.hpp"

#include <fmt/format.h>

#include <cmath>

#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"
#include "framework/io/h5md.hpp"

namespace coagulum {

AnalysisSetup analysis_setup(const Scenario& sc, const Scene& scene, std::size_t n,
                             std::optional<double> h_bond_override) {
  AnalysisSetup a;
  const Domain& d = scene.domain();
  const double h_x = scene.profile().h_x();
  double h_bond = std::isfinite(h_x) ? h_x : 0.0;
  if (sc.analysis.has("h_bond")) h_bond = sc.analysis["h_bond"];
  if (h_bond_override) h_bond = *h_bond_override;
  a.bonds = {sc.medium.R_p, h_bond, d.periodic_x(), d.Lx()};
  if (scene.dimension() == 3) {
    const Box3& b = scene.box3();
    a.bonds = {sc.medium.R_p, h_bond, b.periodic(0), b.period(0), 3, b};
  }
  a.params = KineticsParams(sc.analysis);
  a.inputs = {
      n, d.area(), d.volume(), sc.medium.R_p, sc.medium.eta_F, d.shear_rate(), sc.medium.kT()};
  if (!(d.area() > 0) && !(d.volume() > 0))
    a.why_not = fmt::format(
        "domain '{}' is unbounded: without an area (a volume in 3D) and a shear flow the "
        "coagulation kinetics of "
        "MODEL.md §4 (k11, beta, t_c, t_c11, Pe) do not apply",
        sc.domain_kind);
  else if (n < 2)
    a.why_not = "fewer than two particles";
  else
    a.kinetics_applicable = true;
  return a;
}

void add_kinetics(SummaryBuilder& b, const AnalysisSetup& a,
                  const std::vector<SeriesPoint>& series) {
  b.add("h_bond", a.bonds.h_bond, "m", "bond threshold on the surface gap");
  if (!series.empty()) {
    const ClusterStats& last = series.back().s;
    b.count("n_p", last.n_p, "final: particles in aggregates of two or more");
    b.count("n_p2", last.n_p2, "final: particles in doublets");
    b.count("n_aggregates", last.n_aggregates, "final");
    b.count("largest_aggregate", last.largest, "final");
  }
  if (!a.kinetics_applicable) {
    b.add("kinetics_applicable", false, "-", a.why_not);
    return;
  }
  Kinetics k;
  try {
    k = analyze_kinetics(series, a.inputs, a.params);
  } catch (const Error& e) {
    b.add("kinetics_applicable", false, "-", fmt::format("the analysis failed: {}", e.what()));
    return;
  }
  b.add("kinetics_applicable", true, "-");
  b.add("r11_max", k.r11_max, "s^-1", "half the largest smoothed d n_p2/dt");
  b.add("t_r11_max", k.t_r11_max, "s");
  b.add("smooth_window", k.smooth_window_used, "s", "width of the d n_p2/dt smoother used");
  b.add("k11", k.k11, "m^3 s^-1", "eq 21-22");
  if (a.bonds.dim == 2) b.add("beta", k.beta, "m^2 s^-1", "2 A_T r11_max / N^2");
  b.add("t_c_reached", k.t_c_reached, "-", k.t_c_reached ? "" : k.t_c_note);
  if (k.t_c_reached) {
    b.add("t_c", k.t_c, "s", "two-line construction");
  } else {
    b.add("t_c", std::monostate{}, "s", "not reached");
    b.add("t_c_provisional", k.t_c, "s",
          "intersection of the lines fitted so far; not the coagulation time");
  }
  b.add("t_c11", k.t_c11, "s", "eq 25");
  b.add("Pe", k.Pe, "-", "3 pi R_p^3 eta_F G / k_B T");
  b.add("k11_smoluchowski", k.k11_smoluchowski, "m^3 s^-1", "eq 24");
  if (a.bonds.dim == 2) b.add("beta_2d", k.beta_2d, "m^2 s^-1", "4 G R_p^2");
  b.add("lag_a", k.lag_a, "-", "lag line n_p = a + b t");
  b.add("lag_b", k.lag_b, "s^-1");
  b.add("growth_a", k.growth_a, "-", "growth line n_p = a + b t");
  b.add("growth_b", k.growth_b, "s^-1");
}

Summary analyze_trajectory(const std::string& path, std::optional<double> h_bond) {
  TrajectoryReader in(path);
  const Scenario sc = parse_scenario(in.scenario_yaml(), path + ":/parameters/scenario_yaml");
  auto scene = Scene::build(compose(sc), false);
  if (in.model_dimension() != scene->dimension())
    throw Error(fmt::format("{}: the file holds a {}D run, its scenario's domain '{}' is {}D", path,
                            in.model_dimension(), sc.domain_kind, scene->dimension()));
  const AnalysisSetup a = analysis_setup(sc, *scene, in.particles(), h_bond);
  const auto times = in.frame_times();
  // Lees-Edwards images: each frame's offset as the file stores it (the
  // images are those of the run, whatever the scenario would give now).
  std::vector<double> offsets;
  const bool sheared = scene->dimension() == 3 && scene->box3().sheared();
  if (sheared) {
    const Box3& b = scene->box3();
    if (!in.lees_edwards())
      throw Error(fmt::format(
          "{}: the scenario's domain '{}' has Lees-Edwards images, and the file names none "
          "(/particles/all/box@lees_edwards_axes) nor stores their offsets "
          "(/observables/lees_edwards_offset): a file written before they were stored",
          path, sc.domain_kind));
    if (in.shear_gradient() != b.shear_gradient() || in.shear_flow() != b.shear_flow() ||
        in.shear_period() != b.period(b.shear_gradient()))
      throw Error(fmt::format(
          "{}: the file's Lees-Edwards images (gradient axis {}, flow axis {}, period {:g} m) "
          "are not those of its scenario's domain '{}' (axes {} and {}, period {:g} m)",
          path, in.shear_gradient(), in.shear_flow(), in.shear_period(), sc.domain_kind,
          b.shear_gradient(), b.shear_flow(), b.period(b.shear_gradient())));
    offsets = in.lees_edwards_offsets();  // names the file and the dataset when absent
  }
  std::vector<SeriesPoint> series;
  Eigen::ArrayXd x, y, z;
  for (std::size_t k = 0; k < in.frames(); ++k) {
    if (in.three_d()) {  // the aggregates of spheres, with z
      in.positions(k, x, y, z);
      BondGeometry bonds = a.bonds;  // Lees-Edwards images at the frame's offset
      if (sheared) bonds.box3 = scene->box3().with_shear_offset(offsets.at(k));
      series.push_back({times[k], find_aggregates(x, y, z, bonds)});
    } else {
      in.positions(k, x, y);
      series.push_back({times[k], find_aggregates(x, y, a.bonds)});
    }
  }
  SummaryBuilder b;
  b.add("scenario", std::string(sc.name), "-");
  b.count("N", in.particles(), "particles");
  b.count("frames", in.frames(), "particle frames analysed");
  b.add("t_reached", times.empty() ? 0.0 : times.back(), "s", "time of the last frame");
  if (in.frames() < in.samples())
    b.add("sampling", std::string("coarser"), "-",
          fmt::format("{} frames of {} samples: the kinetics come from the frames only",
                      in.frames(), in.samples()));
  add_kinetics(b, a, series);
  return b.take();
}

}  // namespace coagulum
