// rk: explicit Runge-Kutta on the flat state (ode::rhs, flat_state.hpp).
//   method: rk4     the classical fourth-order scheme at a fixed step dt, on the
//                   same exact time grid as verlet;
//   method: dopri5  (default) Dormand-Prince 5(4), adaptive, SUNDIALS ARKODE
//                   ERKStep with ARKODE_DORMAND_PRINCE_7_4_5, rtol/atol/dt_max
//                   (the SUNDIALS driver, sundials_driver.hpp).
// Spring histories are part of the flat state in both, so every stage sees the
// history that belongs to it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/scene.hpp"
#include "framework/integrate/flat_state.hpp"
#include "framework/integrate/step_guard.hpp"
#include "framework/integrate/sundials_driver.hpp"

namespace coagulum {
namespace {

// rk4 on the real axis is stable up to dt |lambda| = 2.785, on the imaginary
// axis up to 2.828; the guard uses the smaller.
constexpr double rk4_stability = 2.785;

class Rk4 final : public Integrator {
 public:
  explicit Rk4(const Params& p)
      : dt_(p["dt"]), guard_("rk (rk4)", dt_, p["max_dt_omega"], rk4_stability) {}

  void advance_to(Scene& scene, double t_target) override {
    State& s = scene.state;
    if (!(t_target > s.t)) return;
    if (scene.thermal()) throw Error("rk (rk4): " + noise_refusal());
    guard_.start(scene);
    const double t0 = s.t;
    const double steps = std::ceil((t_target - t0) / dt_ - 1e-6);
    if (!(steps <= 1e15))
      throw Error(
          fmt::format("rk (rk4): reaching t = {:.6e} s from t = {:.6e} s takes {:.3g} steps of "
                      "dt = {:.3g} s, more than the 1e15 a run can take",
                      t_target, t0, steps, dt_));
    const auto n = std::max<long long>(1, static_cast<long long>(steps));
    for (long long k = 1; k <= n; ++k) {
      const double t_new = k == n ? t_target : t0 + static_cast<double>(k) * dt_;
      const double t = s.t, dt = t_new - t;
      const std::size_t m = ode::flat_size(scene);
      y_.resize(m);
      tmp_.resize(m);
      for (auto& v : k_) v.resize(m);
      ode::pack(scene, y_.data());
      ode::rhs(scene, t, y_.data(), k_[0].data());
      stage(0.5 * dt, 0);
      ode::rhs(scene, t + 0.5 * dt, tmp_.data(), k_[1].data());
      stage(0.5 * dt, 1);
      ode::rhs(scene, t + 0.5 * dt, tmp_.data(), k_[2].data());
      stage(dt, 2);
      ode::rhs(scene, t_new, tmp_.data(), k_[3].data());
      for (std::size_t i = 0; i < m; ++i)
        y_[i] += dt / 6 * (k_[0][i] + 2 * k_[1][i] + 2 * k_[2][i] + k_[3][i]);
      ode::unpack(scene, y_.data());
      s.t = t_new;
      ode::require_finite(scene, "rk (rk4)", "dt is beyond the stability limit of this scene");
      scene.end_step();
      guard_.check(scene);
      ++steps_;
    }
  }
  std::uint64_t steps() const override { return steps_; }
  // rk4 carries nothing from one step to the next: the scene is the whole state.
  void restore_state(const std::vector<double>&, std::uint64_t steps) override { steps_ = steps; }

 private:
  void stage(double h, int j) {
    for (std::size_t i = 0; i < y_.size(); ++i) tmp_[i] = y_[i] + h * k_[j][i];
  }
  double dt_;
  std::vector<double> y_, tmp_;
  std::vector<double> k_[4];
  ode::StepGuard guard_;
  std::uint64_t steps_ = 0;
};

Schema rk_schema() {
  Schema s;
  s.params = ode::adaptive_params(1e-9, 1e-9);
  s.params.insert(s.params.begin(),
                  {positive("dt", "s", 1e-11, "time step of rk4"),
                   ranged("max_dt_omega", "-", 1.0, 0.0, rk4_stability,
                          "rk4 refuses dt omega above this (omega: the fastest oscillation met; "
                          "2.785 is the stability bound)")});
  s.strings = {{"method",
                {"rk4", "dopri5"},
                "dopri5",
                "rk4: the classical scheme at the fixed step dt; dopri5: adaptive Dormand-Prince "
                "5(4) (ARKODE) with rtol, atol, dt_max, dt_min"}};
  return s;
}

const Registrar<Integrator> registrar{
    {"rk",
     "explicit Runge-Kutta: method rk4 (fixed step dt) or dopri5 (adaptive Dormand-Prince "
     "5(4), ARKODE)",
     rk_schema()},
    [](const Params& p, const Medium&) -> std::unique_ptr<Integrator> {
      const std::string& method = p.str("method");
      if (method == "rk4") return std::make_unique<Rk4>(p);
      if (method == "dopri5")
        return std::make_unique<ode::AdaptiveIntegrator>(
            "rk (dopri5)", p, ode::AdaptiveMethod::arkode_erk("ARKODE_DORMAND_PRINCE_7_4_5"));
      throw Error("rk: method '" + method + "' is not one of: rk4, dopri5");
    }};

}  // namespace
}  // namespace coagulum
