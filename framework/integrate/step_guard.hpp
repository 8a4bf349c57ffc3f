#pragma once
// The step guard of a fixed-step explicit scheme. With omega the fastest
// oscillation rate and lambda the fastest drag rate (stiffness.hpp), the
// scheme is stable for dt omega and dt lambda below its stability bound (2 for
// velocity Verlet, 2.785 for rk4) and accurate only well below it: the energy
// of the stiffest mode is off by a fraction of order (dt omega)^2. The guard
// refuses dt omega > max_dt_omega (a parameter, at most the stability bound)
// and dt lambda > the stability bound, checked once per scene against the
// profile (from scan_start out), and after every step against the most
// compressed pair in contact when it lies deeper than the scan (the JKR branch
// stiffens monotonically with compression, so that pair is the stiffest, and a
// hard collision may reach further than any static scan assumes) and against
// the wall terms at the particle closest to a wall (a static scan of the wall
// would ask for the stiffness at zero gap, which no particle pushed by
// colloidal forces comes near). A refusal is an Error that names the rate met
// and the largest acceptable dt.
//
// With refine R > 0 the scheme steps at dt / 2^k, 0 <= k <= R, and level()
// picks k before every step from the state: the fastest rate the pairs and
// walls can meet within the step, from where they are (the approach of the
// forces at that state) and how far they can move in it. Every pair and wall
// gap may close by twice the bound w dt_k, w = 2 max|v - u| + |G| r_list (the
// particles' speeds relative to the flow, and the shear of a pair's height
// difference), so the stiffness sought is the envelope's (stiffness.hpp) over
// the gaps that reach; k is the coarsest level, no coarser than the time grid
// allows, at which dt_k omega <= max_dt_omega. The static scan of start() then
// bounds the finest step only, and the step just taken is checked against
// the stability bound at the state it reached.
#include <string>

#include "framework/engine/scene.hpp"
#include "framework/integrate/stiffness.hpp"

namespace coagulum::ode {

// How fast the particles move relative to the flow and where the extreme
// ones lie in y, at one state: a bound on the largest |v - u| (m/s: the
// largest in-plane part and the largest z part, added) and the least and
// greatest y (m), what level() needs besides the approach of the pairs.
struct Motion {
  double v = 0, y_lo = 0, y_hi = 0;
};
// The motion of the scene's state, in one pass over the particles (a scheme
// that passes over them anyway can reduce the same quantities itself).
Motion measure_motion(const Scene& scene);

class StepGuard {
 public:
  // who names the scheme in errors; dt is its step. check_drag false: the
  // scheme integrates the linear drag exactly, so its rate sets no limit.
  // Throws Error when max_dt_omega exceeds the stability bound.
  StepGuard(std::string who, double dt, double max_dt_omega, double stability,
            bool check_drag = true, int refine = 0);
  // Before stepping a scene; the checks run once per scene.
  void start(const Scene& scene);
  // After every step: the wall terms at the current state, and the most
  // compressed pair in contact when it lies deeper than the static scan
  // reached.
  void check(const Scene& scene);
  // The same from the approach of the forces at the current state (`a`, as
  // compute left it): its closest pair in contact and wall gap instead of
  // passes over the contacts and the particles; a not valid `a` falls back
  // to check(scene).
  void check(const Scene& scene, const Approach& a);
  // refine > 0, before every step: the level k (the step dt / 2^k) for the
  // scene's state, whose forces' approach is `a`, no coarser than k_min.
  // Throws Error when even the finest level is too coarse, or when the step
  // taken before (at the level this returned last) met dt omega beyond the
  // stability bound at the state it reached.
  int level(const Scene& scene, const Approach& a, const Motion& motion, int k_min);
  // The largest dt omega the adaptive steps met at the states they reached.
  double worst_dt_omega() const { return worst_; }

 private:
  // The fastest rate the pairs and walls can meet within dt: the pair gaps
  // may close by 2 w dt, the wall gaps by 2 v dt.
  double omega_at(const Scene& scene, const Approach& a, double v, double w, double y_lo,
                  double y_hi, double dt, std::string* what) const;
  void check_walls(const Scene& scene) const;
  // The wall stiffness k met at the smallest wall gap H.
  void check_wall_stiffness(const Scene& scene, double k, double H) const;
  void check_contacts_at(const Scene& scene, double h) const;
  void refuse(double w, const std::string& what, double t) const;
  std::string who_;
  double dt_, max_, stability_, dh_ = 0, h_scanned_ = 0;
  bool check_drag_;
  int refine_;
  double finest_, last_dt_ = 0, worst_ = 0;
  StiffnessEnvelope envelope_;
  const Scene* scene_ = nullptr;
};

}  // namespace coagulum::ode
