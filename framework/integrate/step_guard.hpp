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
#include <string>

#include "framework/engine/scene.hpp"

namespace coagulum::ode {

class StepGuard {
 public:
  // who names the scheme in errors; dt is its step. check_drag false: the
  // scheme integrates the linear drag exactly, so its rate sets no limit.
  // Throws Error when max_dt_omega exceeds the stability bound.
  StepGuard(std::string who, double dt, double max_dt_omega, double stability,
            bool check_drag = true);
  // Before stepping a scene; the checks run once per scene.
  void start(const Scene& scene);
  // After every step: the wall terms at the current state, and the most
  // compressed pair in contact when it lies deeper than the static scan
  // reached.
  void check(const Scene& scene);

 private:
  void check_walls(const Scene& scene) const;
  void check_contacts_at(const Scene& scene, double h) const;
  void refuse(double w, const std::string& what, double t) const;
  std::string who_;
  double dt_, max_, stability_, dh_ = 0, h_scanned_ = 0;
  bool check_drag_;
  const Scene* scene_ = nullptr;
};

}  // namespace coagulum::ode
