// Measurement-only plug-in for scripts/stability_limits: velocity Verlet and
// rk4 exactly as plugins/integrator_verlet.cpp and the rk4 branch of
// plugins/integrator_rk.cpp, without the step guard, so that the step at which
// each scheme actually loses stability can be measured. A step stops with an
// Error when the state is non-finite or when a speed (|v| or R_p |omega|)
// exceeds 100 m/s (the fastest physical speeds in the shear cells are below
// 1 m/s): a blow-up. Not for production runs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/scene.hpp"
#include "framework/integrate/flat_state.hpp"

namespace {
using namespace coagulum;

void check_blowup(const Scene& scene, const char* who) {
  const State& s = scene.state;
  const double R = scene.medium().R_p;
  double vmax = 0;
  bool finite = true;
  for (Eigen::Index i = 0; i < s.x.size(); ++i) {
    const double v = std::max({std::hypot(s.vx[i], s.vy[i]), R * std::abs(s.omega[i])});
    if (!std::isfinite(v) || !std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) finite = false;
    vmax = std::max(vmax, v);
  }
  if (!finite || vmax > 100.0) {
    char t[32];
    std::snprintf(t, sizeof t, "%.4e", s.t);
    throw Error(std::string(who) + ": blow-up at t = " + t +
                " s (non-finite state or a speed above 100 m/s)");
  }
}

class VerletUnguarded final : public Integrator {
 public:
  VerletUnguarded(const Params& p, const Medium& m) : dt_(p["dt"]), m_(m.mass()), I_(m.inertia()) {}
  void advance_to(Scene& scene, double t_target) override {
    State& s = scene.state;
    if (t_target <= s.t) return;
    if (!primed_ || rate_.size() != scene.history.size()) {
      rate_.assign(scene.history.size(), 0.0);
      scene.compute(s, scene.history.data(), f_, rate_.data());
      primed_ = true;
    }
    const double t0 = s.t;
    const auto n =
        std::max<long long>(1, static_cast<long long>(std::ceil((t_target - t0) / dt_ - 1e-6)));
    for (long long k = 1; k <= n; ++k) {
      const double t_new = k == n ? t_target : t0 + static_cast<double>(k) * dt_;
      const double dt = t_new - s.t, h = 0.5 * dt;
      s.vx += h * f_.fx / m_;
      s.vy += h * f_.fy / m_;
      s.omega += h * f_.torque / I_;
      s.x += dt * s.vx;
      s.y += dt * s.vy;
      for (std::size_t j = 0; j < rate_.size(); ++j) scene.history[j] += dt * rate_[j];
      s.t = t_new;
      scene.end_step();
      rate_.resize(scene.history.size());
      scene.compute(s, scene.history.data(), f_, rate_.data());
      s.vx += h * f_.fx / m_;
      s.vy += h * f_.fy / m_;
      s.omega += h * f_.torque / I_;
      check_blowup(scene, "verlet_unguarded");
      ++steps_;
    }
  }
  std::uint64_t steps() const override { return steps_; }

 private:
  double dt_, m_, I_;
  Forces f_;
  std::vector<double> rate_;
  bool primed_ = false;
  std::uint64_t steps_ = 0;
};

class Rk4Unguarded final : public Integrator {
 public:
  explicit Rk4Unguarded(const Params& p) : dt_(p["dt"]) {}
  void advance_to(Scene& scene, double t_target) override {
    State& s = scene.state;
    if (!(t_target > s.t)) return;
    const double t0 = s.t;
    const auto n =
        std::max<long long>(1, static_cast<long long>(std::ceil((t_target - t0) / dt_ - 1e-6)));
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
      check_blowup(scene, "rk4_unguarded");
      scene.end_step();
      ++steps_;
    }
  }
  std::uint64_t steps() const override { return steps_; }

 private:
  void stage(double h, int j) {
    for (std::size_t i = 0; i < y_.size(); ++i) tmp_[i] = y_[i] + h * k_[j][i];
  }
  double dt_;
  std::vector<double> y_, tmp_;
  std::vector<double> k_[4];
  std::uint64_t steps_ = 0;
};

const Registrar<Integrator> verlet_registrar{
    {"verlet_unguarded",
     "velocity Verlet without the step guard (stability measurements only)",
     {{positive("dt", "s", 1e-10, "time step")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<VerletUnguarded>(p, m); }};

const Registrar<Integrator> rk4_registrar{
    {"rk4_unguarded",
     "classical rk4 without the step guard (stability measurements only)",
     {{positive("dt", "s", 1e-11, "time step")}}},
    [](const Params& p, const Medium&) { return std::make_unique<Rk4Unguarded>(p); }};

}  // namespace
