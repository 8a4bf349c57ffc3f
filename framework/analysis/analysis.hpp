#pragma once
// Aggregates and coagulation kinetics (MODEL.md §4): the bond graph of one
// sample, its connected components, and the kinetic constants of a whole run.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "framework/api/box.hpp"
#include "framework/api/params.hpp"

namespace coagulum {

// When two particles are bonded: surface gap h < h_bond (default: the scene's
// h_x), with minimum image along a periodic x; in 3D (dim 3) at the nearest
// image of box3, Lees-Edwards images at their offset of the sample's time
// included.
struct BondGeometry {
  double R_p = 0;
  double h_bond = 0;
  bool periodic_x = false;
  double Lx = 0;
  int dim = 2;
  Box3 box3;  // 3D
};

// One sample's aggregate statistics.
struct ClusterStats {
  std::size_t n_p = 0;           // particles in aggregates of size >= 2
  std::size_t n_p2 = 0;          // particles in doublets
  std::size_t n_aggregates = 0;  // aggregates of size >= 2
  std::size_t largest = 0;       // size of the largest aggregate (1 if none)
};

// Connected components of the bond graph (Boost.Graph's connected_components
// on a compressed_sparse_row_graph). When labels is given it
// receives one component id per particle (ids 0..components-1; isolated
// particles have components of their own). Ids are numbered in order of each
// component's lowest particle index, so particle 0 is always in component 0.
// The pairs are found on a cell grid (O(N)); throws Error on non-finite
// positions or geometry (R_p <= 0, 2 R_p + h_bond <= 0, periodic with Lx <= 0).
ClusterStats find_aggregates(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                             const BondGeometry& g, std::vector<int>* labels = nullptr);
// The same in 3D (g.dim = 3), with the z coordinates; in 2D z is not read.
ClusterStats find_aggregates(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                             const Eigen::ArrayXd& z, const BondGeometry& g,
                             std::vector<int>* labels = nullptr);

struct SeriesPoint {
  double t = 0;
  ClusterStats s;
};

// Parameters of the kinetic analysis: the `analysis` section of a scenario,
// whose schema (analysis_schema(), framework/config/scenario.hpp) is the only
// place that holds their defaults.
struct KineticsParams {
  // The schema's defaults.
  KineticsParams();
  // From a validated `analysis` section (its defaults filled in).
  explicit KineticsParams(const Params& analysis);

  double lag_fraction;  // lag line: samples before n_p first reaches this x max(n_p)
  double growth_lo;     // growth line: samples with growth_lo <= n_p/max <= growth_hi
  double growth_hi;
  double smooth_window;  // s; width of the smoother for d n_p2/dt (0: automatic)
  // t_c counts as reached only when n_p has levelled off: over a final stretch
  // of the run as long as the growth window, after it, the least-squares slope
  // of n_p is at most this fraction of the growth line's slope.
  double plateau_slope_fraction;
};

// The run's physical constants the kinetics need.
struct KineticsInputs {
  std::size_t N = 0;  // particles
  double A_T = 0;     // domain area, m^2 (2D)
  double V_T = 0;     // domain volume, m^3 (3D; then A_T is not used)
  double R_p = 0, eta_F = 0, G = 0, kT = 0;
};

struct Kinetics {
  double r11_max = 0;             // 1/2 max d n_p2/dt, s^-1
  double t_r11_max = 0;           // where it occurs, s
  double smooth_window_used = 0;  // s; the smoother's width actually used (0: too few samples)
  double r11_rel_noise = 0;       // sqrt(1.2 / (r11_max smooth_window_used)); 0 when r11_max = 0
  double k11 = 0;                 // eq 21-22, m^3 s^-1
  double beta = 0;                // 2D constant 2 A_T r11_max / N^2, m^2 s^-1 (0 in 3D)
  bool t_c_reached = false;
  // Guery's two-line construction, s. When the lines could be fitted but the
  // run did not reach the plateau it holds their (provisional) intersection;
  // NaN when no intersection exists. Trust it only when t_c_reached.
  double t_c = 0;
  std::string t_c_note;  // why t_c was not reached (empty when it was)
  // t_c not reached only because the run ends before n_p levels off after
  // its growth (a longer run may reach it); run.stop waits for this to clear.
  bool t_c_awaits_plateau = false;
  double t_c11 = 0;             // eq 25, s (+inf when k11 = 0)
  double Pe = 0;                // 3 pi R_p^3 eta_F G / kT
  double k11_smoluchowski = 0;  // eq 24, 32 R_p^3 G / 3
  double beta_2d = 0;           // 4 G R_p^2
  // The fitted lines n_p = a + b t (for plotting the construction; NaN when a
  // line could not be fitted).
  double lag_a = 0, lag_b = 0, growth_a = 0, growth_b = 0;
};

// The kinetics of a run from its sampled cluster statistics (MODEL.md §4).
//
// d n_p2/dt: at every sample t_i whose centred window [t_i - w/2, t_i + w/2]
// lies wholly inside the run, the slope of the least-squares line through the
// samples in the window (a first-order Savitzky-Golay filter that also works on
// uneven sampling); r11_max is half the largest slope. With smooth_window = 0
// the width is chosen from the data: the smallest w on a geometric ladder
// (ratio 1.25, from 4 median sample spacings up to a quarter of the run) for
// which the steepest window holds at least 50 net doublet formations
// (max slope x w >= 100 in n_p2), so that the counting noise of the slope,
// sqrt(1.2 / formations) for a Poisson stream of formations, is about 15% or
// less. When no width on the ladder gets there (a short-lived rise of n_p2, as
// in small or fast runs), the width whose steepest window holds the most net
// formations, roughly one spanning the whole rise (it may reach up to one
// ladder step past the peak, which flattens the fit a little). The
// formations behind the result are r11_max x smooth_window_used, and
// r11_rel_noise is the counting noise of that one window's slope. Being the
// largest of many noisy slopes, r11_max leans high: on simulated Poisson streams
// of formations (constant-rate bursts and Gaussian peaks of 200 to 2000
// formations) the automatic window gave 1.1 to 1.5 times the true peak rate,
// +-0.15; on a short peak of 50 formations, 0.8 +- 0.2. A
// wider smooth_window trades that for resolution of a short-lived peak.
//
// t_c (Guery): with M = max n_p, the lag line is the least-squares line through
// the samples before n_p first reaches lag_fraction M; the growth line the one
// through the samples from the first with n_p >= growth_lo M up to (excluding)
// the first with n_p > growth_hi M, keeping those with
// growth_lo <= n_p / M <= growth_hi. t_c is their intersection. It is reached
// when both lines have two or more samples, the growth line is the steeper, the
// intersection lies inside the run, and n_p has levelled off: the final stretch
// of the run, as long as the growth window (at least the last 3 samples), lies
// wholly after the growth window and its least-squares slope is at most
// plateau_slope_fraction times the growth slope. A run that ends while n_p is
// still rising (so that M is not the plateau) fails the last test.
//
// In 3D (V_T > 0) k11 takes the true volume V_T in eq 21 and k11_smoluchowski
// is its direct reference.
//
// Throws Error on unsorted times or non-physical inputs (N = 0, A_T and V_T,
// R_p or kT <= 0) and on parameters out of range.
Kinetics analyze_kinetics(const std::vector<SeriesPoint>& series, const KineticsInputs& in,
                          const KineticsParams& p);

}  // namespace coagulum
