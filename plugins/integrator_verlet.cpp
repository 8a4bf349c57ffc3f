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
//
// refine: R > 0 lets the step follow the state (StepGuard::level): each step
// of dt is taken as steps of dt / 2^k, k <= R, as fine as the stiffest pair
// or wall gap the state can reach within it asks for (dt omega <=
// max_dt_omega). The levels nest on the grid of dt, so every step of dt, and
// every sample, is landed on exactly; the choice depends on the state alone,
// so a restored run steps as the uninterrupted one.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/scene.hpp"
#include "framework/integrate/step_guard.hpp"

namespace coagulum {
namespace {

class Verlet final : public Integrator {
 public:
  Verlet(const Params& p, const Medium& m)
      : dt_(p["dt"]),
        m_(m.mass()),
        I_(m.inertia()),
        exact_drag_(p.str("drag") != "explicit"),
        gjf_(p.str("drag") == "gjf"),
        refine_(static_cast<int>(p["refine"])),
        guard_("verlet", dt_, p["max_dt_omega"], 2.0, !exact_drag_, refine_) {}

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
    if (refine_ == 0) {
      // The guard reads positions and the forces' approach alone.
      open_kick_ = 0;
      for (long long k = 1; k <= n; ++k) {
        const bool last = k == n;
        step(scene, last ? t_target : t0 + static_cast<double>(k) * dt_, last, true);
        guard_.check(scene, f_.approach);
      }
      return;
    }
    // A restored run's saved forces carry no approach: one evaluation at the
    // state gives it (the same the uninterrupted run's last one gave).
    if (!f_.approach.valid) {
      Forces probe;
      scene.compute(s, scene.history.data(), probe, nullptr);
      f_.approach = probe.approach;
    }
    motion_valid_ = false;  // the state may have been set from outside since
    // Each step of dt as 2^refine ticks; a step of level k takes 2^(refine-k)
    // of them and starts on a multiple of that.
    const std::int64_t ticks = std::int64_t{1} << refine_;
    for (long long k = 1; k <= n; ++k) {
      const bool last = k == n;
      const double t_begin = s.t, t_end = last ? t_target : t0 + static_cast<double>(k) * dt_;
      for (std::int64_t pos = 0; pos < ticks;) {
        const int coarsest =
            pos == 0 ? 0 : refine_ - std::countr_zero(static_cast<std::uint64_t>(pos));
        // drag: gjf measures the motion in its last pass; the others here.
        if (!gjf_ || !motion_valid_) motion_ = ode::measure_motion(scene);
        const int lv = guard_.level(scene, f_.approach, motion_, coarsest);
        pos += ticks >> lv;
        ++level_steps_[static_cast<std::size_t>(lv)];
        step(scene,
             pos == ticks ? t_end
                          : t_begin + (t_end - t_begin) * static_cast<double>(pos) /
                                          static_cast<double>(ticks),
             last && pos == ticks);
      }
    }
  }
  std::uint64_t steps() const override { return steps_; }
  std::string step_report() const override {
    if (refine_ == 0) return {};
    std::string r = "steps by level (dt / 2^k):";
    for (int k = 0; k <= refine_; ++k)
      r += fmt::format(" {}: {}", k, level_steps_[static_cast<std::size_t>(k)]);
    return r + fmt::format("; largest dt omega met {:.3g}", guard_.worst_dt_omega());
  }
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
  // One step from the state's time to t_new (last: the end of advance_to).
  // fuse: unless last, the closing half-kick is left to the next step's
  // first (open_kick_), which then makes both kicks in one pass, in the
  // order and with the numbers of two passes: the velocities between
  // the two are those of the half step, so only where nothing reads them.
  void step(Scene& scene, double t_new, bool last, bool fuse = false) {
    if (gjf_) {
      if (scene.thermal())
        step_gjf<true>(scene, t_new, last);
      else
        step_gjf<false>(scene, t_new, last);
      return;
    }
    State& s = scene.state;
    const double dt = t_new - s.t;
    const double h = 0.5 * dt;
    // The previous step's closing half-kick, when it was left to this one
    // (the same forces: one pass).
    const double open = open_kick_;
    open_kick_ = 0;
    if (exact_drag_) {
      kick<true>(scene, s, h, h, open);
      relax(scene, dt, steps_);
      drift(scene, s, h);
      s.t = t_new;
      scene.end_step_and_compute(f_, rate_, dt);
    } else {
      // The kicks and drift in the scene's pass over the particles that
      // also checks the neighbour list and starts the new forces.
      const auto update = [&](std::size_t lo, std::size_t hi) {
        kick_range<true>(s, lo, hi, h, dt, open);
      };
      s.t = t_new;
      // The drift moves each particle by dt times its new velocity.
      scene.end_step_and_compute(f_, rate_, dt, ParticleUpdate::of(update, true));
    }
    if (last || !fuse)
      kick(scene, s, h);
    else
      open_kick_ = h;
    finish(s, last);
  }
  void finish(const State& s, bool last) {
    // Non-finite values persist once they appear: checking every 64 steps
    // and at the end catches them as surely as every step, for less.
    if ((steps_ % 64 == 63 || last) && !std::isfinite(state_sum(s)))
      throw Error("verlet: the state became non-finite at t = " + std::to_string(s.t) +
                  " s; the step dt is beyond the stability limit of this scene");
    ++steps_;
  }
  // The coefficients of one degree of freedom of mass M under the linear drag
  // c towards the flow, for a step dt (drag: gjf): with g = c dt / 2M,
  // b = 1 / (1 + g), a = (1 - g) / (1 + g), and the noise's standard
  // deviation sqrt(2 c kT dt).
  struct Gjf {
    double a, b, sigma;
    // The products the loops use, so that they divide nothing.
    double q_v, q_F, q_b, v_F, v_b, inv_dt, h_F;
    Gjf(double c, double M, double dt, double kT) {
      const double g = c * dt / (2 * M);
      b = 1 / (1 + g);
      a = (1 - g) * b;
      sigma = std::sqrt(2 * c * kT * dt);
      q_v = b * dt;
      q_F = b * dt * dt / (2 * M);
      q_b = b * dt / (2 * M) * sigma;
      v_F = a * dt / (2 * M);
      v_b = b / M * sigma;
      inv_dt = 1 / dt;
      h_F = dt / (2 * M);
    }
    // The first half: from v and the force F (the flow's drag c u included)
    // at the start, and the step's standard normal xi, the displacement
    // (returned), the velocity over the step (into v, what the next
    // evaluation sees) and the part of the new velocity known now (vp).
    double first(double& v, double F, double xi, double& vp) const {
      const double dq = q_v * v + q_F * F + q_b * xi;
      vp = a * v + v_F * F + v_b * xi;
      v = dq * inv_dt;
      return dq;
    }
    // The second: the new velocity from vp and the force at the end.
    double second(double vp, double F) const { return vp + h_F * F; }
  };
  // One step of drag: gjf (Gronbech-Jensen and Farago, Mol. Phys. 111, 983
  // (2013)): velocity Verlet with the linear drag towards the flow inside
  // it, m dv = (F + c u(q) - c v) dt + beta, so that for any dt / tau a
  // constant force gives the exact drift F / c and a free particle the exact
  // diffusion and velocity variance kT / m (the BAOAB splitting of drag:
  // exact drifts (dt / 2 tau) coth(dt / 2 tau) times too fast: 23 % at
  // dt = 1e-9 s, tau = 5.8e-10 s). The flow's drag c u(q) is a force of the
  // position; the spin's is c_w w_F. Velocity-dependent forces see the
  // velocity over the step, (q_{n+1} - q_n) / dt.
  template <bool Thermal>
  void step_gjf(Scene& scene, double t_new, bool last) {
    State& s = scene.state;
    const double dt = t_new - s.t;
    const Scene::LinearDrag d = scene.linear_drag();
    const ThermalNoise* noise = scene.thermal();
    if constexpr (Thermal)
      if (!(d.c_v > 0))
        throw Error(
            "verlet: thermal noise needs the translational drag (stokes_drag) it belongs to");
    const double kT = Thermal ? noise->kT() : 0.0;
    const Gjf tr(d.c_v, m_, dt, kT), ro(d.c_w, I_, dt, kT);
    const Domain& dom = scene.domain();
    const double w_F = dom.fluid_rotation();
    double u0 = 0;
    const bool linear = dom.linear_shear_flow(u0);
    const double G = dom.shear_rate();
    const std::size_t n = s.size();
    const bool three = s.three_d();
    const int width = three ? 6 : 3;
    // The flow's drag at each particle (the non-linear flows only; a linear
    // one is computed in the loops).
    if (!linear) {
      ux_.resize(n);
      uy_.resize(n);
      for (std::size_t i = 0; i < n; ++i) dom.fluid_velocity(s.x[i], s.y[i], ux_[i], uy_[i]);
    }
    vp_.resize(static_cast<std::size_t>(width) * n);
    double* x = s.x.data();
    double* y = s.y.data();
    double* z = s.z.data();
    double* vx = s.vx.data();
    double* vy = s.vy.data();
    double* vz = s.vz.data();
    double* w = s.omega.data();
    double* wx = s.omega_x.data();
    double* wy = s.omega_y.data();
    double* vp = vp_.data();
    const double* fx = f_.fx.data();
    const double* fy = f_.fy.data();
    const double* tq = f_.torque.data();
    const double* fz = f_.fz.data();
    const double* tqx = f_.torque_x.data();
    const double* tqy = f_.torque_y.data();
    const double* ux = linear ? nullptr : ux_.data();
    const double* uy = linear ? nullptr : uy_.data();
    const double cv = d.c_v, w_drag = d.c_w * w_F;
    const std::uint64_t step = steps_;
    // The first half, every component of a particle in one pass (the flow
    // along x at the old y; in 3D it has no z component and rotates about z
    // alone), with the particle's normals of the step; vp component-major.
    // Made in the scene's pass that checks the neighbour list and starts
    // the new forces (end_step_and_compute).
    const auto first = [&](std::size_t lo, std::size_t hi) {
      if constexpr (!Thermal) {
        // Without noise one component per loop (x first: its flow is that
        // at the old y), the same numbers in loops the compiler vectorises.
        if (ux)
          first_half<true>(tr, x, vx, vp, lo, hi,
                           [&](std::size_t i) { return fx[i] + cv * ux[i]; });
        else
          first_half<true>(tr, x, vx, vp, lo, hi,
                           [&](std::size_t i) { return fx[i] + cv * (G * y[i] + u0); });
        if (uy)
          first_half<true>(tr, y, vy, vp + n, lo, hi,
                           [&](std::size_t i) { return fy[i] + cv * uy[i]; });
        else
          first_half<true>(tr, y, vy, vp + n, lo, hi,
                           [&](std::size_t i) { return fy[i] + cv * 0.0; });
        first_half<false>(ro, nullptr, w, vp + 2 * n, lo, hi,
                          [&](std::size_t i) { return tq[i] + w_drag; });
        if (three) {
          first_half<true>(tr, z, vz, vp + 3 * n, lo, hi, [&](std::size_t i) { return fz[i]; });
          first_half<false>(ro, nullptr, wx, vp + 4 * n, lo, hi,
                            [&](std::size_t i) { return tqx[i]; });
          first_half<false>(ro, nullptr, wy, vp + 5 * n, lo, hi,
                            [&](std::size_t i) { return tqy[i]; });
        }
        return;
      }
      double xi[6] = {};
      for (std::size_t i = lo; i < hi; ++i) {
        if constexpr (Thermal) noise->normals(step, static_cast<std::uint32_t>(i), xi, width);
        const double fu = ux ? ux[i] : G * y[i] + u0, fv = uy ? uy[i] : 0.0;
        x[i] += tr.first(vx[i], fx[i] + cv * fu, xi[0], vp[i]);
        y[i] += tr.first(vy[i], fy[i] + cv * fv, xi[1], vp[n + i]);
        ro.first(w[i], tq[i] + w_drag, xi[2], vp[2 * n + i]);
        if (three) {
          z[i] += tr.first(vz[i], fz[i], xi[3], vp[3 * n + i]);
          ro.first(wx[i], tqx[i], xi[4], vp[4 * n + i]);
          ro.first(wy[i], tqy[i], xi[5], vp[5 * n + i]);
        }
      }
    };
    s.t = t_new;
    // Each particle moves by dq, its velocity set to dq / dt.
    scene.end_step_and_compute(f_, rate_, dt, ParticleUpdate::of(first, true));
    fx = f_.fx.data();
    fy = f_.fy.data();
    tq = f_.torque.data();
    fz = f_.fz.data();
    tqx = f_.torque_x.data();
    tqy = f_.torque_y.data();
    if (!linear)
      for (std::size_t i = 0; i < n; ++i) dom.fluid_velocity(x[i], y[i], ux_[i], uy_[i]);
    // The second half, and the motion the next step's level reads.
    // Each block's largest |v - u|^2 in the plane and v_z^2, lowest and
    // highest y; then over the blocks.
    partials_.assign(static_cast<std::size_t>(scene.threads_for(n)), MotionPart{});
    const int blocks = scene.for_blocks(n, [&](std::size_t lo, std::size_t hi, int k) {
      MotionPart m;
      for (std::size_t i = lo; i < hi; ++i) {
        const double fu = ux ? ux[i] : G * y[i] + u0, fv = uy ? uy[i] : 0.0;
        vx[i] = tr.second(vp[i], fx[i] + cv * fu);
        vy[i] = tr.second(vp[n + i], fy[i] + cv * fv);
        w[i] = ro.second(vp[2 * n + i], tq[i] + w_drag);
        const double ax = vx[i] - fu, ay = vy[i] - fv;
        m.v2 = std::max(m.v2, ax * ax + ay * ay);
        m.y_lo = std::min(m.y_lo, y[i]);
        m.y_hi = std::max(m.y_hi, y[i]);
      }
      if (three)
        for (std::size_t i = lo; i < hi; ++i) {
          vz[i] = tr.second(vp[3 * n + i], fz[i]);
          wx[i] = ro.second(vp[4 * n + i], tqx[i]);
          wy[i] = ro.second(vp[5 * n + i], tqy[i]);
          m.vz2 = std::max(m.vz2, vz[i] * vz[i]);
        }
      partials_[static_cast<std::size_t>(k)] = m;
    });
    MotionPart all;
    for (int k = 0; k < blocks; ++k) {
      const MotionPart& m = partials_[static_cast<std::size_t>(k)];
      all.v2 = std::max(all.v2, m.v2);
      all.vz2 = std::max(all.vz2, m.vz2);
      all.y_lo = std::min(all.y_lo, m.y_lo);
      all.y_hi = std::max(all.y_hi, m.y_hi);
    }
    // A bound on |v - u| in 3D from the largest in-plane and z parts.
    motion_ = {std::sqrt(all.v2 + all.vz2), all.y_lo, all.y_hi};
    motion_valid_ = true;
    finish(s, last);
  }
  // drag: gjf's first half of one component over [lo, hi) without noise:
  // v and vp from the force force(i), and with HasQ the coordinate q moved.
  template <bool HasQ, class Force>
  static void first_half(const Gjf& g, double* __restrict q, double* __restrict v,
                         double* __restrict vp, std::size_t lo, std::size_t hi,
                         const Force& force) {
    for (std::size_t i = lo; i < hi; ++i) {
      const double dq = g.first(v[i], force(i), 0.0, vp[i]);
      if constexpr (HasQ) q[i] += dq;
    }
  }
  // The sum of every entry of the state: not finite when any is not.
  static double state_sum(const State& s) {
    return s.x.sum() + s.y.sum() + s.vx.sum() + s.vy.sum() + s.omega.sum() + s.z.sum() +
           s.vz.sum() + s.omega_x.sum() + s.omega_y.sum();
  }
  // v += h F/m, w += h M/I; with Drift, then x += dt v in the same pass
  // (each particle's updates in the order two passes would make them, so the
  // same numbers). A half-kick h_open left open by the step before is made
  // first, as its own addition.
  template <bool Drift = false>
  void kick(const Scene& scene, State& s, double h, double dt = 0, double h_open = 0) const {
    scene.for_blocks(s.size(), [&](std::size_t lo, std::size_t hi, int) {
      kick_range<Drift>(s, lo, hi, h, dt, h_open);
    });
  }
  // kick over the particles [lo, hi).
  template <bool Drift>
  void kick_range(State& s, std::size_t lo, std::size_t hi, double h, double dt,
                  double h_open) const {
    const double a = h / m_, b = h / I_;
    const double a0 = h_open / m_, b0 = h_open / I_;
    const bool three = s.three_d();
    // One component per loop over distinct arrays, which the compiler
    // vectorises; the spins drift nothing.
    const bool open = h_open != 0;
    kick_array<Drift>(open, s.vx.data(), f_.fx.data(), s.x.data(), a0, a, dt, lo, hi);
    kick_array<Drift>(open, s.vy.data(), f_.fy.data(), s.y.data(), a0, a, dt, lo, hi);
    if (three) kick_array<Drift>(open, s.vz.data(), f_.fz.data(), s.z.data(), a0, a, dt, lo, hi);
    kick_array<false>(open, s.omega.data(), f_.torque.data(), nullptr, b0, b, 0, lo, hi);
    if (three) {
      kick_array<false>(open, s.omega_x.data(), f_.torque_x.data(), nullptr, b0, b, 0, lo, hi);
      kick_array<false>(open, s.omega_y.data(), f_.torque_y.data(), nullptr, b0, b, 0, lo, hi);
    }
  }
  template <bool Drift>
  static void kick_array(bool open, double* v, const double* F, double* q, double c0, double c,
                         double dt, std::size_t lo, std::size_t hi) {
    if (open)
      kick_component<true, Drift>(v, F, q, c0, c, dt, lo, hi);
    else
      kick_component<false, Drift>(v, F, q, c0, c, dt, lo, hi);
  }
  // v += c0 F (Open), v += c F, then q += dt v (Drift), over [lo, hi).
  template <bool Open, bool Drift>
  static void kick_component(double* __restrict v, const double* __restrict F, double* __restrict q,
                             double c0, double c, double dt, std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      double vi = v[i];
      if constexpr (Open) vi += c0 * F[i];
      vi += c * F[i];
      v[i] = vi;
      if constexpr (Drift) q[i] += dt * vi;
    }
  }
  static void drift(const Scene& scene, State& s, double dt) {
    const std::size_t n = s.size();
    double* x = s.x.data();
    double* y = s.y.data();
    double* z = s.three_d() ? s.z.data() : nullptr;
    const double* vx = s.vx.data();
    const double* vy = s.vy.data();
    const double* vz = s.vz.data();
    scene.for_blocks(n, [&](std::size_t lo, std::size_t hi, int) {
      for (std::size_t i = lo; i < hi; ++i) {
        x[i] += dt * vx[i];
        y[i] += dt * vy[i];
      }
      if (z)
        for (std::size_t i = lo; i < hi; ++i) z[i] += dt * vz[i];
    });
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
      scene.for_blocks(n, [&](std::size_t lo, std::size_t hi, int) {
        for (std::size_t i = lo; i < hi; ++i) {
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
      });
    }
    // (A flow other than the linear one is evaluated by one thread.)
    auto relax_in_plane = [&](std::size_t lo, std::size_t hi, int) {
      for (std::size_t i = lo; i < hi; ++i) {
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
    };
    if (linear)
      scene.for_blocks(n, relax_in_plane);
    else
      relax_in_plane(0, n, 0);
  }
  void prime(Scene& scene) {
    rate_.assign(scene.history.size(), 0.0);
    scene.compute(scene.state, scene.history.data(), f_, rate_.data());
    primed_ = true;
  }
  double dt_, m_, I_;
  bool exact_drag_, gjf_;
  int refine_;
  // drag: gjf scratch: the new velocities' first part, the flow, and each
  // block's part of the motion: the largest |v - u|^2 in the plane and
  // v_z^2, the lowest and highest y.
  std::vector<double> vp_, ux_, uy_;
  struct MotionPart {
    double v2 = 0, vz2 = 0, y_lo = std::numeric_limits<double>::infinity(),
           y_hi = -std::numeric_limits<double>::infinity();
  };
  std::vector<MotionPart> partials_;
  // The motion of the state (refine > 0), from drag: gjf's last pass.
  ode::Motion motion_;
  bool motion_valid_ = false;
  std::array<std::uint64_t, 11> level_steps_{};  // steps taken at each level
  Forces f_;
  std::vector<double> rate_;
  bool primed_ = false;
  double open_kick_ = 0;  // a half-kick (its h) left to the next step
  ode::StepGuard guard_;
  std::uint64_t steps_ = 0;
};

Schema verlet_schema() {
  Schema s;
  s.params = {positive("dt", "s", 1e-10, "time step"),
              ranged("max_dt_omega", "-", 1.0, 0.0, 2.0,
                     "refuse dt omega above this (omega: the fastest oscillation met; 2 is the "
                     "stability bound, and the energy error grows like (dt omega)^2)")};
  ParamSpec refine = ranged("refine", "-", 0, 0, 10,
                            "let the step follow the state: steps of dt / 2^k, k <= refine, as "
                            "fine as the stiffest gap the state can reach asks (0: fixed dt)");
  refine.integer = true;
  s.params.push_back(refine);
  s.strings = {{"drag",
                {"explicit", "exact", "gjf"},
                "explicit",
                "the linear fluid drag: a force like any other (explicit), integrated exactly "
                "between the kicks (exact: lifts the 2 tau_rot limit, drift exact for dt << "
                "tau), or inside the Verlet step (gjf: drift and diffusion exact at any dt / "
                "tau)"}};
  return s;
}

const Registrar<Integrator> registrar{
    {"verlet", "velocity Verlet, fixed step; the linear fluid drag explicit or integrated exactly",
     verlet_schema()},
    [](const Params& p, const Medium& m) { return std::make_unique<Verlet>(p, m); }};

}  // namespace
}  // namespace coagulum
