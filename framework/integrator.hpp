#pragma once
#include <cstdint>
#include <string>

namespace coagulum {

class Scene;

// An integrator advances a scene to a requested time, exactly: the state it
// leaves has state.t == t_target. It sees the scene as a right-hand side
// (Scene::compute or Scene::rhs) and calls Scene::end_step after every accepted
// step, re-initialising itself when that reports a discontinuous change.
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void advance_to(Scene& scene, double t_target) = 0;
  virtual std::uint64_t steps() const = 0;  // accepted steps so far
};

}  // namespace coagulum
