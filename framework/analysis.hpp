#pragma once
// Aggregates and coagulation kinetics (MODEL.md §4): the bond graph of one
// sample, its connected components, and the kinetic constants of a whole run.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace coagulum {

// When two particles are bonded: surface gap h < h_bond (default: the scene's
// h_x), with minimum image along a periodic x.
struct BondGeometry {
  double R_p = 0;
  double h_bond = 0;
  bool periodic_x = false;
  double Lx = 0;
};

// One sample's aggregate statistics.
struct ClusterStats {
  std::size_t n_p = 0;           // particles in aggregates of size >= 2
  std::size_t n_p2 = 0;          // particles in doublets
  std::size_t n_aggregates = 0;  // aggregates of size >= 2
  std::size_t largest = 0;       // size of the largest aggregate (1 if none)
};

// Connected components of the bond graph (Boost.Graph). When labels is given it
// receives one component id per particle (ids 0..components-1; isolated
// particles have components of their own).
ClusterStats find_aggregates(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                             const BondGeometry& g, std::vector<int>* labels = nullptr);

struct SeriesPoint {
  double t = 0;
  ClusterStats s;
};

// Parameters of the kinetic analysis (the `analysis` section of a scenario).
struct KineticsParams {
  double lag_fraction = 0.05;  // lag line: samples before n_p first reaches this x max(n_p)
  double growth_lo = 0.2;      // growth line: samples with growth_lo <= n_p/max <= growth_hi
  double growth_hi = 0.8;
  double smooth_window = 0;  // s; width of the smoother for d n_p2/dt (0: automatic)
};

// The run's physical constants the kinetics need.
struct KineticsInputs {
  std::size_t N = 0;  // particles
  double A_T = 0;     // domain area, m^2
  double R_p = 0, eta_F = 0, G = 0, kT = 0;
};

struct Kinetics {
  double r11_max = 0;    // 1/2 max d n_p2/dt, s^-1
  double t_r11_max = 0;  // where it occurs, s
  double k11 = 0;        // eq 21-22, m^3 s^-1
  double beta = 0;       // 2D constant 2 A_T r11_max / N^2, m^2 s^-1
  bool t_c_reached = false;
  double t_c = 0;               // Guery's two-line construction, s
  double t_c11 = 0;             // eq 25, s
  double Pe = 0;                // 3 pi R_p^3 eta_F G / kT
  double k11_smoluchowski = 0;  // eq 24, 32 R_p^3 G / 3
  double beta_2d = 0;           // 4 G R_p^2
  // The fitted lines n_p = a + b t (for plotting the construction).
  double lag_a = 0, lag_b = 0, growth_a = 0, growth_b = 0;
};

Kinetics analyze_kinetics(const std::vector<SeriesPoint>& series, const KineticsInputs& in,
                          const KineticsParams& p);

}  // namespace coagulum
