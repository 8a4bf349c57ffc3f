// verlet: velocity Verlet at a fixed step. Velocity-dependent forces (drag,
// dissipation) are evaluated with the half-step velocity; spring histories
// advance with the rate of the previous force evaluation.
#include <algorithm>
#include <cmath>

#include "framework/error.hpp"
#include "framework/integrator.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"

namespace coagulum {
namespace {

class Verlet final : public Integrator {
 public:
  Verlet(const Params& p, const Medium& m) : dt_(p["dt"]), m_(m.mass()), I_(m.inertia()) {}

  void advance_to(Scene& scene, double t_target) override {
    State& s = scene.state;
    if (!primed_ || rate_.size() != scene.history.size()) prime(scene);
    if (t_target <= s.t) return;
    // Steps of exactly dt_ from the current time; the last one ends on t_target
    // (a remainder within 1e-6 dt_ of a full step is merged into it).
    const double t0 = s.t;
    const auto n =
        std::max<long long>(1, static_cast<long long>(std::ceil((t_target - t0) / dt_ - 1e-6)));
    for (long long k = 1; k <= n; ++k) {
      const bool last = k == n;
      const double t_new = last ? t_target : t0 + static_cast<double>(k) * dt_;
      const double dt = t_new - s.t;
      const double h = 0.5 * dt;
      s.vx += h * f_.fx / m_;
      s.vy += h * f_.fy / m_;
      s.omega += h * f_.torque / I_;
      s.x += dt * s.vx;
      s.y += dt * s.vy;
      for (std::size_t k = 0; k < rate_.size(); ++k) scene.history[k] += dt * rate_[k];
      s.t = t_new;
      scene.end_step();
      rate_.resize(scene.history.size());
      scene.compute(s, scene.history.data(), f_, rate_.data());
      s.vx += h * f_.fx / m_;
      s.vy += h * f_.fy / m_;
      s.omega += h * f_.torque / I_;
      if (!std::isfinite(s.x.sum() + s.y.sum() + s.vx.sum() + s.vy.sum() + s.omega.sum()))
        throw Error("verlet: the state became non-finite at t = " + std::to_string(s.t) +
                    " s; the step dt is beyond the stability limit of this scene");
      ++steps_;
    }
  }
  std::uint64_t steps() const override { return steps_; }

 private:
  void prime(Scene& scene) {
    rate_.assign(scene.history.size(), 0.0);
    scene.compute(scene.state, scene.history.data(), f_, rate_.data());
    primed_ = true;
  }
  double dt_, m_, I_;
  Forces f_;
  std::vector<double> rate_;
  bool primed_ = false;
  std::uint64_t steps_ = 0;
};

const Registrar<Integrator> registrar{
    {"verlet", "velocity Verlet, fixed step", {{positive("dt", "s", 1e-10, "time step")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<Verlet>(p, m); }};

}  // namespace
}  // namespace coagulum
