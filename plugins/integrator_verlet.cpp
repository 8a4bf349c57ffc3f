// verlet: velocity Verlet at a fixed step. Velocity-dependent forces (drag,
// dissipation) are evaluated with the half-step velocity; spring histories
// advance with the rate of the previous force evaluation.
//
// drag: explicit (default) treats the linear fluid drag like any other force,
// so the step must stay below 2 tau (tau = m/c_v, I/c_w: the rotational one,
// 1.75e-10 s for R_p = 50 nm in water, is the limit). drag: exact splits it off
// and integrates it exactly (the symmetric splitting kick-drift-relax-drift-
// kick, second order): the velocity relaxes towards the flow at the particle,
// v <- u + (v - u) exp(-dt c_v/m), the rotation towards the fluid's,
// w <- w_F + (w - w_F) exp(-dt c_w/I); the step is then limited only by the
// stiffness of the forces.
//
// With thermal noise (brownian) the relax step is the exact Ornstein-Uhlenbeck
// step (kick-drift-OU-drift-kick, the BAOAB splitting):
// v <- u + (v - u) c + sqrt((1 - c^2) kT/m) xi, c = exp(-dt c_v/m), and the
// spin likewise with c_w and I, xi standard normals of the step (the
// integrator's step counter, restored from a checkpoint) and the particle.
// The noise belongs to the drag the scene has: without fluid_torque (c_w = 0)
// the spin receives none. drag: explicit cannot take noise.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/scene.hpp"
#include "framework/integrate/step_guard.hpp"

namespace coagulum {
namespace {

// From this many particles on, the per-particle updates run on the scene's
// OpenMP threads (as its force loop does), so that no thread idles between
// force evaluations.
[[maybe_unused]] constexpr std::size_t kParallel = 512;  // used by OpenMP pragmas only

class Verlet final : public Integrator {
 public:
  Verlet(const Params& p, const Medium& m)
      : dt_(p["dt"]),
        m_(m.mass()),
        I_(m.inertia()),
        exact_drag_(p.str("drag") == "exact"),
        guard_("verlet", dt_, p["max_dt_omega"], 2.0, !exact_drag_) {}

  void advance_to(Scene& scene, double t_target) override {
    State& s = scene.state;
    if (t_target <= s.t) return;
    if (scene.thermal() && !exact_drag_) throw Error("verlet: " + noise_refusal());
    // Before any evaluation: the forces this scheme kicks with leave out the
    // drag it integrates itself (a restored run's saved forces were made so).
    if (scene.exact_drag() != exact_drag_) scene.set_exact_drag(exact_drag_);
    guard_.start(scene);
    if (!primed_ || rate_.size() != scene.history.size()) prime(scene);
    // Steps of exactly dt_ from the current time; the last one ends on t_target
    // (a remainder within 1e-6 dt_ of a full step is merged into it).
    const double t0 = s.t;
    const double steps = std::ceil((t_target - t0) / dt_ - 1e-6);
    if (!(steps <= 1e15))
      throw Error(
          fmt::format("verlet: reaching t = {:.6e} s from t = {:.6e} s takes {:.3g} steps of "
                      "dt = {:.3g} s, more than the 1e15 a run can take",
                      t_target, t0, steps, dt_));
    const auto n = std::max<long long>(1, static_cast<long long>(steps));
    for (long long k = 1; k <= n; ++k) {
      const bool last = k == n;
      const double t_new = last ? t_target : t0 + static_cast<double>(k) * dt_;
      const double dt = t_new - s.t;
      const double h = 0.5 * dt;
      kick(s, h);
      if (exact_drag_) {
        drift(s, h);
        relax(scene, dt, steps_);
        drift(s, h);
      } else {
        drift(s, dt);
      }
      for (std::size_t k = 0; k < rate_.size(); ++k) scene.history[k] += dt * rate_[k];
      s.t = t_new;
      scene.end_step();
      rate_.resize(scene.history.size());
      scene.compute(s, scene.history.data(), f_, rate_.data());
      kick(s, h);
      // Non-finite values persist once they appear: checking every 64 steps
      // and at the end catches them as surely as every step, for less.
      if ((steps_ % 64 == 63 || last) && !std::isfinite(state_sum(s)))
        throw Error("verlet: the state became non-finite at t = " + std::to_string(s.t) +
                    " s; the step dt is beyond the stability limit of this scene");
      guard_.check(scene);
      ++steps_;
    }
  }
  std::uint64_t steps() const override { return steps_; }
  std::string noise_refusal() const override {
    return exact_drag_ ? std::string()
                       : "drag: explicit has no stochastic step; set integrator.drag: exact";
  }

  // [primed, N, H, fx(N), fy(N), torque(N), rate(H)] and in 3D
  // [..., rate(H), fz(N), torque_x(N), torque_y(N)]: the forces and history
  // rates of the last evaluation, which the next step's first half-kick uses.
  std::vector<double> save_state() const override {
    const auto n = static_cast<std::size_t>(f_.fx.size());
    std::vector<double> d{primed_ ? 1.0 : 0.0, static_cast<double>(n),
                          static_cast<double>(rate_.size())};
    d.insert(d.end(), f_.fx.data(), f_.fx.data() + n);
    d.insert(d.end(), f_.fy.data(), f_.fy.data() + n);
    d.insert(d.end(), f_.torque.data(), f_.torque.data() + n);
    d.insert(d.end(), rate_.begin(), rate_.end());
    if (f_.fz.size() > 0) {
      d.insert(d.end(), f_.fz.data(), f_.fz.data() + n);
      d.insert(d.end(), f_.torque_x.data(), f_.torque_x.data() + n);
      d.insert(d.end(), f_.torque_y.data(), f_.torque_y.data() + n);
    }
    return d;
  }
  void restore_state(const std::vector<double>& d, std::uint64_t steps) override {
    steps_ = steps;
    primed_ = false;
    if (d.size() < 3 || d[0] == 0.0) return;
    const auto n = static_cast<std::size_t>(d[1]), h = static_cast<std::size_t>(d[2]);
    const bool three_d = d.size() == 3 + 6 * n + h && n > 0;
    if (d.size() != 3 + 3 * n + h && !three_d)
      throw Error("verlet: the saved integrator state is malformed");
    f_.reset(n, three_d ? 3 : 2);
    const double* p = d.data() + 3;
    std::copy(p, p + n, f_.fx.data());
    std::copy(p + n, p + 2 * n, f_.fy.data());
    std::copy(p + 2 * n, p + 3 * n, f_.torque.data());
    rate_.assign(p + 3 * n, p + 3 * n + h);
    if (three_d) {
      const double* q = p + 3 * n + h;
      std::copy(q, q + n, f_.fz.data());
      std::copy(q + n, q + 2 * n, f_.torque_x.data());
      std::copy(q + 2 * n, q + 3 * n, f_.torque_y.data());
    }
    primed_ = true;
  }

 private:
  // The sum of every entry of the state: not finite when any is not.
  static double state_sum(const State& s) {
    return s.x.sum() + s.y.sum() + s.vx.sum() + s.vy.sum() + s.omega.sum() + s.z.sum() +
           s.vz.sum() + s.omega_x.sum() + s.omega_y.sum();
  }
  // v += h F/m, w += h M/I.
  void kick(State& s, double h) const {
    const std::size_t n = s.size();
    const double a = h / m_, b = h / I_;
    double* vx = s.vx.data();
    double* vy = s.vy.data();
    double* w = s.omega.data();
    const double* fx = f_.fx.data();
    const double* fy = f_.fy.data();
    const double* tq = f_.torque.data();
#pragma omp parallel for schedule(static) if (kParallel <= n)
    for (std::size_t i = 0; i < n; ++i) {
      vx[i] += a * fx[i];
      vy[i] += a * fy[i];
      w[i] += b * tq[i];
    }
    if (!s.three_d()) return;
    double* vz = s.vz.data();
    double* wx = s.omega_x.data();
    double* wy = s.omega_y.data();
    const double* fz = f_.fz.data();
    const double* tqx = f_.torque_x.data();
    const double* tqy = f_.torque_y.data();
#pragma omp parallel for schedule(static) if (kParallel <= n)
    for (std::size_t i = 0; i < n; ++i) {
      vz[i] += a * fz[i];
      wx[i] += b * tqx[i];
      wy[i] += b * tqy[i];
    }
  }
  static void drift(State& s, double dt) {
    const std::size_t n = s.size();
    double* x = s.x.data();
    double* y = s.y.data();
    const double* vx = s.vx.data();
    const double* vy = s.vy.data();
#pragma omp parallel for schedule(static) if (kParallel <= n)
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
    }
    if (!s.three_d()) return;
    double* z = s.z.data();
    const double* vz = s.vz.data();
#pragma omp parallel for schedule(static) if (kParallel <= n)
    for (std::size_t i = 0; i < n; ++i) z[i] += dt * vz[i];
  }
  // The drag alone over dt, exactly, at the particles' current positions;
  // with thermal noise, the Ornstein-Uhlenbeck step with the normals of `step`.
  void relax(Scene& scene, double dt, std::uint64_t step) const {
    if (scene.thermal())
      relax_with<true>(scene, dt, step);
    else
      relax_with<false>(scene, dt, step);
  }
  // The relaxation v <- u + (v - u) c, c = exp(-dt c_v/m) (the spin likewise),
  // and with Thermal the thermal kick whose variance (1 - c^2) kT/m keeps the
  // velocity relative to the flow at kT/m per component (the spin at kT/I).
  template <bool Thermal>
  void relax_with(Scene& scene, double dt, std::uint64_t step) const {
    const Scene::LinearDrag d = scene.linear_drag();
    const ThermalNoise* noise = scene.thermal();
    double sv = 0, sw = 0;
    if constexpr (Thermal) {
      if (!(d.c_v > 0))
        throw Error(
            "verlet: thermal noise needs the translational drag (stokes_drag) it belongs to");
      const double kT = noise->kT();
      sv = std::sqrt(-std::expm1(-2 * dt * d.c_v / m_) * kT / m_);
      sw = std::sqrt(-std::expm1(-2 * dt * d.c_w / I_) * kT / I_);
    }
    const double ev = std::exp(-dt * d.c_v / m_), ew = std::exp(-dt * d.c_w / I_);
    const Domain& dom = scene.domain();
    const double w_F = dom.fluid_rotation();
    State& s = scene.state;
    double u0 = 0;
    const bool linear = dom.linear_shear_flow(u0);
    const double G = dom.shear_rate();
    const std::size_t n = s.size();
    if (s.three_d()) {
      // The flow has no z component and rotates about z alone.
#pragma omp parallel for schedule(static) if (kParallel <= n)
      for (std::size_t i = 0; i < n; ++i) {
        if constexpr (Thermal) {
          // Six normals per particle: the first three are those the loop
          // below draws for vx, vy and omega (the stream's first block).
          double xi[6];
          noise->normals(step, static_cast<std::uint32_t>(i), xi, 6);
          s.vz[i] = s.vz[i] * ev + sv * xi[3];
          s.omega_x[i] = s.omega_x[i] * ew + sw * xi[4];
          s.omega_y[i] = s.omega_y[i] * ew + sw * xi[5];
        } else {
          s.vz[i] *= ev;
          s.omega_x[i] *= ew;
          s.omega_y[i] *= ew;
        }
      }
    }
#pragma omp parallel for schedule(static) if (kParallel <= n && linear)
    for (std::size_t i = 0; i < n; ++i) {
      double ux = G * s.y[i] + u0, uy = 0;
      if (!linear) dom.fluid_velocity(s.x[i], s.y[i], ux, uy);
      if constexpr (Thermal) {
        double xi[3];
        noise->normals(step, static_cast<std::uint32_t>(i), xi, 3);
        s.vx[i] = ux + (s.vx[i] - ux) * ev + sv * xi[0];
        s.vy[i] = uy + (s.vy[i] - uy) * ev + sv * xi[1];
        s.omega[i] = w_F + (s.omega[i] - w_F) * ew + sw * xi[2];
      } else {
        s.vx[i] = ux + (s.vx[i] - ux) * ev;
        s.vy[i] = uy + (s.vy[i] - uy) * ev;
        s.omega[i] = w_F + (s.omega[i] - w_F) * ew;
      }
    }
  }
  void prime(Scene& scene) {
    rate_.assign(scene.history.size(), 0.0);
    scene.compute(scene.state, scene.history.data(), f_, rate_.data());
    primed_ = true;
  }
  double dt_, m_, I_;
  bool exact_drag_;
  Forces f_;
  std::vector<double> rate_;
  bool primed_ = false;
  ode::StepGuard guard_;
  std::uint64_t steps_ = 0;
};

Schema verlet_schema() {
  Schema s;
  s.params = {positive("dt", "s", 1e-10, "time step"),
              ranged("max_dt_omega", "-", 1.0, 0.0, 2.0,
                     "refuse dt omega above this (omega: the fastest oscillation met; 2 is the "
                     "stability bound, and the energy error grows like (dt omega)^2)")};
  s.strings = {{"drag",
                {"explicit", "exact"},
                "explicit",
                "the linear fluid drag: a force like any other (explicit), or integrated exactly "
                "(exact), which lifts the 2 tau_rot limit on dt"}};
  return s;
}

const Registrar<Integrator> registrar{
    {"verlet", "velocity Verlet, fixed step; the linear fluid drag explicit or integrated exactly",
     verlet_schema()},
    [](const Params& p, const Medium& m) { return std::make_unique<Verlet>(p, m); }};

}  // namespace
}  // namespace coagulum
