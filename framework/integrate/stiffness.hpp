#pragma once
// The stiffness estimate of a scene: its fastest linear rates, which bound the
// stable step of a fixed-step explicit scheme, and the stiffness of its pair
// profile and wall terms where the state meets them. For set-up and
// monitoring only, never in the force loop.
#include <string>
#include <utility>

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

// The stiffness of the wall terms at the smallest particle-wall gap of the
// current state, and that gap, into H_min (wall terms stiffen towards the
// wall, so the particle closest to a wall meets the stiffest one). 0 without
// walls.
double wall_stiffness_now(const Scene& scene, double& H_min);

}  // namespace coagulum::ode
