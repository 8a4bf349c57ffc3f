#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace coagulum {

class Scene;

// An integrator advances a scene to a requested time, exactly: the state it
// leaves has state.t == t_target. It sees the scene as a right-hand side
// (Scene::compute or ode::rhs) and calls Scene::end_step after every accepted
// step, re-initialising itself when that reports a discontinuous change.
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void advance_to(Scene& scene, double t_target) = 0;
  virtual std::uint64_t steps() const = 0;  // accepted steps so far
  // One line on how the steps were taken (an adaptive fixed-step scheme's
  // levels, say), for the run's log; empty when there is nothing to add.
  virtual std::string step_report() const { return {}; }

  // Whether the integrator takes a scene's thermal noise (a `brownian`
  // plug-in): empty when it does, otherwise why not, with what to use
  // instead. The composition refuses a scene with noise and an integrator
  // that cannot take it.
  virtual std::string noise_refusal() const {
    return "it has no stochastic step; use integrator verlet with drag: exact";
  }

  // Checkpoints: what the integrator carries from one call to the next beyond
  // the scene (cached forces, say), so that a restored run continues exactly as
  // the uninterrupted one would. The default saves nothing and restores
  // nothing: the restored integrator starts afresh from the scene, which is
  // exact wherever the scene alone determines the next step. restore_state
  // receives the accepted steps of the saved run as well.
  virtual std::vector<double> save_state() const { return {}; }
  virtual void restore_state(const std::vector<double>& /*data*/, std::uint64_t /*steps*/) {}
};

}  // namespace coagulum
