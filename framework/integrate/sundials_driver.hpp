#pragma once
// The SUNDIALS driver: adaptive integrators on the flat state of a scene
// (flat_state.hpp), run by a SUNDIALS solver (CVODE's Adams-Moulton or an
// ARKODE explicit Runge-Kutta pair). The solver takes one internal step at a
// time (ONE_STEP mode) toward a stop time equal to the requested time, so the
// last step lands on it exactly; after every accepted step the scene's state is
// updated and Scene::end_step runs, and when that reports a discontinuous change
// the solver restarts from the new state (re-created when the size of the state
// changed). Absolute tolerances are atol times the component scales of the
// flat state.
//
// The solver lives in sundials_driver.cpp: this header needs no SUNDIALS
// headers, and a plug-in that uses it needs none either.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/api/integrator.hpp"
#include "framework/api/params.hpp"

namespace coagulum::ode {

// The SUNDIALS method an AdaptiveIntegrator runs.
struct AdaptiveMethod {
  enum class Solver {
    cvode_adams,  // CVODE CV_ADAMS: variable-order, variable-step Adams-Moulton
                  // with fixed-point iteration; restarts at order 1
    arkode_erk,   // ARKODE ERKStep: an explicit Runge-Kutta pair with an
                  // embedded error estimate; a restart keeps the last step size
                  // as the first guess
  };
  Solver solver = Solver::arkode_erk;
  int max_order = 12;  // cvode_adams: the largest order, 1 to 12
  // arkode_erk: the name of one of ARKODE's ERK Butcher tables, e.g.
  // "ARKODE_DORMAND_PRINCE_7_4_5".
  std::string erk_table;

  static AdaptiveMethod cvode_adams(int max_order) { return {Solver::cvode_adams, max_order, {}}; }
  static AdaptiveMethod arkode_erk(std::string table) {
    return {Solver::arkode_erk, 0, std::move(table)};
  }
};

// The schema entries every adaptive integrator shares (rtol, atol, dt_max,
// dt_min), with the given default tolerances.
std::vector<ParamSpec> adaptive_params(double rtol, double atol);

class SundialsDriver;  // the solver and its state (sundials_driver.cpp)

// An adaptive integrator. Nothing beyond the scene is saved in a checkpoint: a
// restored run restarts the solver from the scene's state (at order 1 for
// Adams), which agrees with the uninterrupted run to within the tolerances,
// not bit for bit.
class AdaptiveIntegrator final : public Integrator {
 public:
  // name: the integrator in errors ("adams", "rk (dopri5)"); p: validated
  // parameters holding the entries of adaptive_params. Throws Error when
  // dt_min is not below dt_max, when the ERK table is unknown, or when SUNDIALS
  // cannot create its context.
  AdaptiveIntegrator(std::string name, const Params& p, const AdaptiveMethod& method);
  ~AdaptiveIntegrator() override;
  AdaptiveIntegrator(const AdaptiveIntegrator&) = delete;
  AdaptiveIntegrator& operator=(const AdaptiveIntegrator&) = delete;

  void advance_to(Scene& scene, double t_target) override;
  std::uint64_t steps() const override;
  void restore_state(const std::vector<double>& data, std::uint64_t steps) override;
  std::string noise_refusal() const override {
    return "an adaptive ODE solver needs a smooth right-hand side, which thermal noise is not; "
           "use integrator verlet with drag: exact";
  }

 private:
  std::unique_ptr<SundialsDriver> driver_;
  std::string name_;
};

}  // namespace coagulum::ode
