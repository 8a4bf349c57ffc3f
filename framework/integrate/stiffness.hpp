#pragma once
// The stiffness estimate of a scene: its fastest linear rates, which bound the
// stable step of a fixed-step explicit scheme, and the stiffness of its pair
// profile and wall terms where the state meets them. For set-up and
// monitoring only, never in the force loop.
#include <string>
#include <utility>
#include <vector>

#include "framework/engine/profile.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum::ode {

// The largest rate seen so far (s^-1) and what it comes from.
struct Rate {
  double value = 0;
  std::string what;
  void consider(double v, std::string w) {
    if (v > value) {
      value = v;
      what = std::move(w);
    }
  }
};
// The fastest linear rates of a scene's dynamics, s^-1, split by kind:
//   oscillation: the pair rate sqrt(2 k / m), k = max |dF/dh| of the joined
//     profile from one delta_c beyond the primary minimum out to the range
//     (relative coordinate, reduced mass m/2; contact damping adds alpha_f
//     times this rate), and the wall rate sqrt(k / m) of every wall term;
//   relaxation: the drag rates c_v / m and c_w / I.
struct Rates {
  Rate oscillation, relaxation;
};

// The tangent stiffness |dF/dh| of the joined profile at h, by central
// differences of step dh.
double profile_stiffness(const NormalProfile& p, double h, double dh);

// Where the static scan of the pair profile starts: one delta_c beyond the
// primary minimum (or 2 % of the range without a contact model).
double scan_start(const NormalProfile& p);

// The scene's fastest rates: the pair profile scanned from scan_start out to
// its range (finely near contact, where every stiff term lives, coarsely
// further out), and the drag of its particle terms. The wall terms are not in
// it: they stiffen towards the wall, so their rate depends on the state
// (wall_stiffness_now).
Rates fastest_rates(const Scene& scene);

// The largest tangent stiffness |dF/dh| of a joined profile over a range of
// gaps, tabulated once from scan_start to the range (finely near contact, as
// fastest_rates scans it): over(a, b) is the largest slope of the grid
// intervals from the one holding a up to b, taken as the range when b is at or
// beyond h_x (a pair that may leave contact meets the DLVO side there) and as
// h_x otherwise. Deeper than the table the profile is differentiated at a
// itself (the JKR branch stiffens monotonically with compression, so a is
// then the stiffest gap of the range). Conservative by construction: the
// interval holding a counts whole.
class StiffnessEnvelope {
 public:
  StiffnessEnvelope() = default;
  StiffnessEnvelope(const NormalProfile& p, double R_p);
  double over(double a, double b) const;

 private:
  const NormalProfile* p_ = nullptr;
  double h_x_ = 0, dh_ = 0;
  std::vector<double> h_;           // grid, ascending
  std::vector<double> to_contact_;  // largest slope from interval i up to h_x
  std::vector<double> to_range_;    // largest slope from interval i up to the range
};

// The stiffness of the wall terms at gap H (0 without walls).
double wall_stiffness_at(const Scene& scene, double H);

// The stiffness of the wall terms at the smallest particle-wall gap of the
// current state, and that gap, into H_min (wall terms stiffen towards the
// wall, so the particle closest to a wall meets the stiffest one). 0 without
// walls.
double wall_stiffness_now(const Scene& scene, double& H_min);

}  // namespace coagulum::ode
