#pragma once
// The plug-in API for physical terms. A term is a small evaluator: it maps the
// geometry of one particle, pair or particle-wall gap to forces, torques and
// energies. The loops that call them are written once, in the framework.
//
// Sign conventions: h is the surface-surface separation (h < 0: overlap);
// a normal force F > 0 is repulsive. In a pair (i, j), n is the unit vector from
// i to j and, in 2D, t = (-n_y, n_x).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "framework/api/domain.hpp"
#include "framework/api/medium.hpp"
#include "framework/api/state.hpp"

namespace coagulum {

// A non-contact normal pair potential (vdw, edl): analytic, raw (unshifted)
// energy and force. The framework force-shifts each term to zero at h_cut().
class NormalTerm {
 public:
  virtual ~NormalTerm() = default;
  virtual double energy(double h) const = 0;  // J
  virtual double force(double h) const = 0;   // N, = -dU/dh
  virtual double h_cut() const = 0;           // m
};

// What the contact model (jkr_shifted) computes once per pair in contact and
// shares with the contact sub-models (dissipation, sliding, rolling).
struct ContactGeom {
  double h = 0;      // separation, m
  double delta = 0;  // JKR overlap on the shifted axis, delta = delta(x_lim) + (h_x - h), m
  double x = 0;      // a / a0
  double a = 0;      // contact radius, m
  double F_ne = 0;   // JKR normal force, N (> 0 repulsive)
  double k_N = 0;    // normal stiffness 4/3 E* a, N m^-1
};

// Constants of the contact model, fixed at set-up.
struct ContactConstants {
  double a0 = 0, delta_c = 0, F_C = 0;  // eqs 10, 13, 15
  double R_star = 0, E_star = 0, G_star = 0, m_star = 0;
  double h_x = 0;            // below h_x a pair is in contact
  double delta_lim = 0;      // delta(x_lim) < 0
  double h_primary_min = 0;  // where the joined force is zero on the contact branch
};

// Where the non-contact profile peaks for h > 0 (the DLVO barrier).
struct Barrier {
  bool exists = false;  // an interior maximum with U > 0
  double h = 0;         // m
  double U = 0;         // J
};

// The scene's non-contact normal profile as the contact model sees it: the sum
// of the non-contact terms, each force-shifted to zero at its cutoff.
class NoncontactCurve {
 public:
  virtual ~NoncontactCurve() = default;
  virtual bool empty() const = 0;             // the scene has no non-contact term
  virtual double force(double h) const = 0;   // N, > 0 repulsive
  virtual double energy(double h) const = 0;  // J
  virtual double range() const = 0;           // the largest cutoff, m
  virtual Barrier barrier() const = 0;        // the peak for h > 0, when there is one
};

// The contact model: the JKR branch joined to the non-contact profile (§3.4).
class ContactModel {
 public:
  virtual ~ContactModel() = default;
  // Called once by the framework with the scene's non-contact profile, which may
  // be empty (then JKR is unshifted).
  virtual void join(const NoncontactCurve& noncontact) = 0;
  virtual const ContactConstants& constants() const = 0;
  virtual ContactGeom geometry(double h) const = 0;  // for h < h_x
  // Energy on the contact branch relative to its value at h_x: U(h) - U(h_x).
  virtual double energy_below_h_x(double h) const = 0;
};

// Tangent vectors and spins of a pair in D dimensions (TVec<D>). In 2D a
// tangent vector is its component along t = (-n_y, n_x) and a spin (a couple,
// an angular velocity) its component along z; in 3D both are 3-vectors. The
// operations a contact term needs are defined for both, so that one template
// serves 2D and 3D (MODEL.md §8): n x (s t) = s z and (w z) x n = w t make
// the 2D scalars exactly the components of the 3D vectors.
struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend Vec3 operator/(const Vec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
  Vec3& operator+=(const Vec3& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  Vec3& operator-=(const Vec3& b) {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
};
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double norm(double a) { return std::fabs(a); }
// v rescaled to length len (> 0; v must not be zero).
inline double scaled_to(double v, double len) { return std::copysign(len, v); }
inline Vec3 scaled_to(const Vec3& v, double len) { return (len / norm(v)) * v; }
// v shortened to length len when longer.
inline double clamped_to(double v, double len) { return std::clamp(v, -len, len); }
inline Vec3 clamped_to(const Vec3& v, double len) { return norm(v) > len ? scaled_to(v, len) : v; }
inline double dot(double a, double b) { return a * b; }

template <int D>
using TVec = std::conditional_t<D == 2, double, Vec3>;

// Relative motion of a pair in contact at the contact point (eqs 16-17, §8).
template <int D>
struct Kinematics;
template <>
struct Kinematics<2> {
  double vn = 0;  // (v_i^c - v_j^c) . n, > 0 approaching
  double vs = 0;  // (v_i^c - v_j^c) . t, the tangential slip velocity
  double vL = 0;  // -R* (Omega_i - Omega_j), the rolling velocity
};
template <>
struct Kinematics<3> {
  double vn = 0;  // (v_i^c - v_j^c) . n, > 0 approaching
  Vec3 vs;        // the slip velocity, v^r - (v^r . n) n
  Vec3 vL;        // -R* (Omega_i - Omega_j) x n, the rolling velocity
  double wT = 0;  // (Omega_i - Omega_j) . n, the twisting rate
  Vec3 n;         // the unit normal from i to j
  Vec3 ndot;      // dn/dt, the rate at which the normal turns
};
using PairKinematics = Kinematics<2>;

// n x v for a tangent vector v: the couple of a tangential force of unit arm.
inline double n_cross(const Kinematics<2>&, double v) { return v; }
inline Vec3 n_cross(const Kinematics<3>& k, const Vec3& v) { return cross(k.n, v); }
// A spring carried into the current tangent plane with its length kept (the
// contact normal turns between steps, §8; turning() keeps it there to the
// integrator's accuracy); in 2D it is there already.
inline double in_tangent_plane(const Kinematics<2>&, double v) { return v; }
inline Vec3 in_tangent_plane(const Kinematics<3>& k, const Vec3& v) {
  const Vec3 p = v - dot(v, k.n) * k.n;
  const double lp = norm(p), lv = norm(v);
  return lp > 0 ? (lv / lp) * p : Vec3{};
}
// The rate that turns a spring v in the tangent plane with the normal,
// -(v . dn/dt) n, so that d(v . n)/dt = 0 (§8); none in 2D, where the spring
// is a component along t and turns with it.
inline double turning(const Kinematics<2>&, double) { return 0; }
inline Vec3 turning(const Kinematics<3>& k, const Vec3& v) { return -dot(v, k.ndot) * k.n; }
// History values of a tangent vector: one in 2D, three in 3D.
inline void load(const double* h, double& v) { v = h[0]; }
inline void load(const double* h, Vec3& v) { v = {h[0], h[1], h[2]}; }
inline void store(double* h, double v) { h[0] = v; }
inline void store(double* h, const Vec3& v) {
  h[0] = v.x;
  h[1] = v.y;
  h[2] = v.z;
}

// What contact terms add for a pair. Fn > 0 repulsive (force on i is -Fn n,
// on j +Fn n). Ft acts on i in the tangent plane at the contact point (on j:
// -Ft); the framework adds its torques. M_i, M_j: extra couples (rolling,
// twisting).
template <int D>
struct ContactForce {
  double Fn = 0;
  TVec<D> Ft{}, M_i{}, M_j{};
};
using PairForce = ContactForce<2>;

// A contact sub-model (normal_dissipation, sliding, rolling, twisting).
// Active for h < h_x. A term may own history (springs): its rate is
// integrated state; the framework calls project_history only between
// accepted steps. A term implements the dimensions it has a form in
// (dimensions()); ContactTermFor below derives all of them from one template.
class ContactTerm {
 public:
  virtual ~ContactTerm() = default;
  // Bit d set: the term has a form in d dimensions (2D: 4, 3D: 8).
  virtual unsigned dimensions() const { return 1u << 2; }
  virtual int history_size(int /*dim*/ = 2) const { return 0; }
  virtual void add(const ContactGeom& g, const ContactConstants& c, const Kinematics<2>& k,
                   const double* history, ContactForce<2>& out) const = 0;
  virtual void history_rate(const ContactGeom&, const ContactConstants&, const Kinematics<2>&,
                            const double* /*history*/, double* /*rate*/) const {}
  virtual void project_history(const ContactGeom&, const ContactConstants&, const Kinematics<2>&,
                               double* /*history*/) const {}
  virtual void add(const ContactGeom&, const ContactConstants&, const Kinematics<3>&,
                   const double* /*history*/, ContactForce<3>&) const {
    no_3d();
  }
  virtual void history_rate(const ContactGeom&, const ContactConstants&, const Kinematics<3>&,
                            const double* /*history*/, double* /*rate*/) const {}
  virtual void project_history(const ContactGeom&, const ContactConstants&, const Kinematics<3>&,
                               double* /*history*/) const {}
  // add and history_rate at once, as the pair loop calls them (a term
  // whose two share their work overrides it; the numbers are those of the
  // two calls).
  virtual void add_with_rate(const ContactGeom& g, const ContactConstants& c,
                             const Kinematics<2>& k, const double* history, ContactForce<2>& out,
                             double* rate) const {
    add(g, c, k, history, out);
    history_rate(g, c, k, history, rate);
  }
  virtual void add_with_rate(const ContactGeom& g, const ContactConstants& c,
                             const Kinematics<3>& k, const double* history, ContactForce<3>& out,
                             double* rate) const {
    add(g, c, k, history, out);
    history_rate(g, c, k, history, rate);
  }
  // The square of the fastest angular frequency (s^-2) this term's spring
  // gives a pair in contact at g, for particles of mass m and moment of
  // inertia I with the contact at `lever` from their centres: the step
  // guard's bound (StepGuard::level). 0 for a term without a spring.
  virtual double rate2(const ContactGeom& /*g*/, const ContactConstants& /*c*/, double /*m*/,
                       double /*I*/, double /*lever*/) const {
    return 0;
  }

 private:
  [[noreturn]] static void no_3d();
};

// A contact term written once for both dimensions: Impl defines
//   template <int D> void add_d(g, c, const Kinematics<D>&, history, ContactForce<D>&) const
// and, when it keeps history, history_rate_d<D>, project_history_d<D> and
// history_size(dim); add_with_rate_d<D> where add and history_rate share
// work. A term with a form in one dimension only overrides dimensions().
template <class Impl>
class ContactTermFor : public ContactTerm {
 public:
  unsigned dimensions() const override { return (1u << 2) | (1u << 3); }
  void add(const ContactGeom& g, const ContactConstants& c, const Kinematics<2>& k, const double* h,
           ContactForce<2>& out) const override {
    self().template add_d<2>(g, c, k, h, out);
  }
  void add(const ContactGeom& g, const ContactConstants& c, const Kinematics<3>& k, const double* h,
           ContactForce<3>& out) const override {
    self().template add_d<3>(g, c, k, h, out);
  }
  void history_rate(const ContactGeom& g, const ContactConstants& c, const Kinematics<2>& k,
                    const double* h, double* rate) const override {
    self().template history_rate_d<2>(g, c, k, h, rate);
  }
  void history_rate(const ContactGeom& g, const ContactConstants& c, const Kinematics<3>& k,
                    const double* h, double* rate) const override {
    self().template history_rate_d<3>(g, c, k, h, rate);
  }
  void project_history(const ContactGeom& g, const ContactConstants& c, const Kinematics<2>& k,
                       double* h) const override {
    self().template project_history_d<2>(g, c, k, h);
  }
  void project_history(const ContactGeom& g, const ContactConstants& c, const Kinematics<3>& k,
                       double* h) const override {
    self().template project_history_d<3>(g, c, k, h);
  }
  void add_with_rate(const ContactGeom& g, const ContactConstants& c, const Kinematics<2>& k,
                     const double* h, ContactForce<2>& out, double* rate) const override {
    both<2>(g, c, k, h, out, rate);
  }
  void add_with_rate(const ContactGeom& g, const ContactConstants& c, const Kinematics<3>& k,
                     const double* h, ContactForce<3>& out, double* rate) const override {
    both<3>(g, c, k, h, out, rate);
  }
  // Defaults for a term without history.
  template <int D>
  void history_rate_d(const ContactGeom&, const ContactConstants&, const Kinematics<D>&,
                      const double*, double*) const {}
  template <int D>
  void project_history_d(const ContactGeom&, const ContactConstants&, const Kinematics<D>&,
                         double*) const {}

 private:
  const Impl& self() const { return static_cast<const Impl&>(*this); }
  template <int D>
  void both(const ContactGeom& g, const ContactConstants& c, const Kinematics<D>& k,
            const double* h, ContactForce<D>& out, double* rate) const {
    if constexpr (requires { self().template add_with_rate_d<D>(g, c, k, h, out, rate); }) {
      self().template add_with_rate_d<D>(g, c, k, h, out, rate);
    } else {
      self().template add_d<D>(g, c, k, h, out);
      self().template history_rate_d<D>(g, c, k, h, rate);
    }
  }
};

// A particle-wall term (hydration_wall): energy and force against the
// surface-wall gap H; F > 0 pushes the particle away from the wall.
class WallTerm {
 public:
  virtual ~WallTerm() = default;
  virtual double energy(double H) const = 0;
  virtual double force(double H) const = 0;
  virtual double range() const = 0;  // beyond this gap the term is skipped
};

// What a per-particle term sees of one particle and of the flow at its centre.
struct ParticleSample {
  double vx = 0, vy = 0, omega = 0;           // particle
  double ux = 0, uy = 0, fluid_rotation = 0;  // fluid velocity, local rotation rate (omega/2)
};

// A per-particle (fluid) term: stokes_drag, fluid_torque. Linear in the
// particle's velocity and rotation rate: F = c_v (u - v), M = c_w (w_F - w).
class ParticleTerm {
 public:
  virtual ~ParticleTerm() = default;
  // Bit d set: the term has a form in d dimensions (2D: 4, 3D: 8). In 3D the
  // framework calls add_block alone, which a 3D term overrides.
  virtual unsigned dimensions() const { return 1u << 2; }
  virtual void add(const ParticleSample& p, double& fx, double& fy, double& torque) const = 0;
  // The term on the particles [begin, end) of s in the flow of `flow`, added
  // to f: what the framework calls. The default samples the flow at each
  // particle (Domain::fluid_velocity, fluid_rotation) and calls add(); a term
  // may evaluate the block in a loop of its own (stokes_drag does in a linear
  // shear flow, Domain::linear_shear_flow), which must give what add() gives.
  virtual void add_block(const State& s, std::size_t begin, std::size_t end, const Domain& flow,
                         Forces& f) const;
  // The linear drag coefficients (N s m^-1 and N m s), for schemes that treat
  // the drag exactly.
  virtual double translational_coefficient() const { return 0; }
  virtual double rotational_coefficient() const { return 0; }
};

// Thermal noise (brownian): the random forces and torques that
// fluctuation-dissipation ties to the scene's linear drag (MODEL.md §9). The
// plug-in supplies the temperature and the random numbers; an integrator that
// integrates the drag exactly (verlet with drag: exact) turns them into the
// exact Ornstein-Uhlenbeck step of the velocities and spins, with the drag
// coefficients of the scene's particle terms.
class ThermalNoise {
 public:
  virtual ~ThermalNoise() = default;
  virtual double kT() const = 0;  // J
  // Keys the random stream from the scenario's seed; called once, before any normals().
  virtual void set_seed(std::uint64_t seed) = 0;
  // n independent standard normals (n <= 1024) for one particle at one step
  // into out: a pure function of (seed, step, particle), so that a run is the
  // same at any thread count and after a resume.
  virtual void normals(std::uint64_t step, std::uint32_t particle, double* out, int n) const = 0;
};

}  // namespace coagulum
