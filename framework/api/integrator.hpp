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
