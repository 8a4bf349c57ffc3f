// Momentum balance of a sheared suspension (eqs 2-4): with all nine force
// plug-ins and velocity Verlet, the change of the total particle momentum
// equals the time integral of the total external force, the Stokes drag
// (eq 5) plus the wall hydration force (eq 20): pair forces, contact terms
// included, cancel by Newton's third law.
//
// The external force is evaluated here, from the equations, at the states at
// which velocity Verlet evaluates its forces. A step from t_n to t_n + dt is
//   v' = v_n + (dt/2) F_n / m,  x_{n+1} = x_n + dt v',
//   F_{n+1} = F(x_{n+1}, v'),   v_{n+1} = v' + (dt/2) F_{n+1} / m,
// so sum_i m (v_{n+1} - v_n) = (dt/2) (sum F_n + sum F_{n+1}) exactly, with
// F_n evaluated at (x_n, v_{n-1/2}) (at (x_0, v_0) for the first). The test
// steps the integrator one step at a time, rebuilds v' from v_n and F_n
// (checked against x_{n+1}), evaluates the scene's forces there, and
// accumulates (dt/2)(E_n + E_{n+1}) with E its own drag and wall forces.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

using namespace coagulum;

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double eps = 2.220446049250313e-16;

// MODEL.md §1 defaults, written out.
constexpr double R = 50e-9, rho = 1050, eta = 1.0e-3, F0 = 2e8, delta0 = 3e-10;
constexpr double L = 1.5e-6, H = 0.5 * L, G = 1e7, kDt = 1e-10;
constexpr int kSteps = 300;

const std::string kMaterial =
    "material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }\n"
    "fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }\n"
    "domain:   { kind: shear_cell_2d, L: 1.5e-6, phi: 0.40, G: 1.0e7, min_gap: 1e-9 }\n";
const std::string kPairTerms =
    "  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }\n"
    "  edl:                { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }\n"
    "  jkr_shifted:        {}\n"
    "  normal_dissipation: { alpha_f: 0.34 }\n"
    "  sliding:            { mu_f: 0.3 }\n"
    "  rolling:            { theta_crit: 0.01 }\n";
const std::string kOtherTerms =
    "  hydration_wall:     { F0: 2e8, delta0: 3e-10 }\n"
    "  stokes_drag:        {}\n"
    "  fluid_torque:       {}\n";

// 57 particles in a 1.5 um x 0.75 um cell at G = 1e7 s^-1 (top wall at
// 7.4 m/s): collisions within a few steps.
std::string scenario(const std::string& terms) {
  return "scenario: momentum\nseed: 4\n" + kMaterial + "interactions:\n" + terms +
         "integrator: { kind: verlet, dt: 1e-10 }\n";
}

double mass() { return 4.0 / 3.0 * PI * R * R * R * rho; }

// eq 20, on the particle, +y away from the bottom wall, -y away from the top.
double wall_bottom(double y) { return PI * R * F0 * delta0 * std::exp(-(y - R) / delta0); }
double wall_top(double y) { return -PI * R * F0 * delta0 * std::exp(-(H - y - R) / delta0); }

struct External {
  std::vector<double> fx, fy;      // drag + walls, per particle
  std::vector<double> mag;         // |drag_x| + |drag_y| + |wall| per particle
  std::vector<double> drag_round;  // the rounding of the drag formula, c (|u| + |v|)
  double bottom = 0, top = 0;      // total wall force from each wall (y)
};

// The test's own external forces at state s: eq 5 with v_F = G (y - R_p) and
// eq 20 from both walls (no cutoff: beyond 15 nm it is below 2e-30 N).
External external(const State& s) {
  const double c = 6 * PI * eta * R;
  External e;
  const std::size_t n = s.size();
  e.fx.resize(n);
  e.fy.resize(n);
  e.mag.resize(n);
  e.drag_round.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = G * (s.y[i] - R);
    const double dx = c * (u - s.vx[i]), dy = c * (0 - s.vy[i]);
    const double wb = wall_bottom(s.y[i]), wt = wall_top(s.y[i]);
    e.fx[i] = dx;
    e.fy[i] = dy + wb + wt;
    e.mag[i] = std::fabs(dx) + std::fabs(dy) + std::fabs(wb) + std::fabs(wt);
    e.drag_round[i] = c * (std::fabs(u) + std::fabs(s.vx[i]) + std::fabs(s.vy[i]));
    e.bottom += wb;
    e.top += wt;
  }
  return e;
}

// Every pair force, one pair at a time: a two-particle scene with the pair
// terms only, with the pair's contact history when it has one. For the
// round-off bounds (the magnitude of each term summed into a particle's force)
// and to see which pairs are in contact.
struct PairScan {
  std::vector<double> mag;   // per particle: sum of |f_x| + |f_y| of its pair terms
  std::vector<int> terms;    // per particle: number of pair terms summed
  double contact_force = 0;  // sum over pairs in contact (h < h_x) of |f|
  double total_force = 0;    // sum over all pairs of |f|
  std::size_t in_contact = 0;
  double third_law = 0;  // largest |f_on_0 + f_on_1| over the pairs
};

class PairProbe {
 public:
  PairProbe()
      : scene_(Scene::build(compose(parse_scenario(scenario(kPairTerms), "<pairs>")), false)) {
    scene_->state.resize(2);
  }
  PairScan scan(const Scene& full, const State& s) {
    const std::size_t n = s.size(), hs = static_cast<std::size_t>(full.history_size());
    PairScan out;
    out.mag.assign(n, 0.0);
    out.terms.assign(n, 0);
    const double r_max = 2 * R + full.profile().range(), h_x = full.profile().h_x();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        double dx, dy;
        full.separation(s, i, j, dx, dy);
        const double r = std::sqrt(dx * dx + dy * dy);
        if (r >= r_max) continue;
        State& p = scene_->state;
        for (int k = 0; k < 2; ++k) {
          const std::size_t q = k == 0 ? i : j;
          p.x[k] = s.x[q];
          p.y[k] = s.y[q];
          p.vx[k] = s.vx[q];
          p.vy[k] = s.vy[q];
          p.omega[k] = s.omega[q];
        }
        std::vector<Contact> contact;
        std::vector<double> hist;
        for (const Contact& c : full.contacts())
          if (c.i == i && c.j == j) {
            contact.push_back({0, 1, 0});
            hist.assign(full.history.begin() + static_cast<std::ptrdiff_t>(c.offset),
                        full.history.begin() + static_cast<std::ptrdiff_t>(c.offset + hs));
          }
        scene_->restore_contacts(contact, hist);
        Forces f;
        scene_->compute(p, scene_->history.data(), f, nullptr);
        const double m = std::fabs(f.fx[0]) + std::fabs(f.fy[0]);
        out.mag[i] += m;
        out.mag[j] += m;
        ++out.terms[i];
        ++out.terms[j];
        out.total_force += m;
        out.third_law =
            std::max(out.third_law, std::fabs(f.fx[0] + f.fx[1]) + std::fabs(f.fy[0] + f.fy[1]));
        if (r - 2 * R < h_x) {
          out.contact_force += m;
          ++out.in_contact;
        }
      }
    return out;
  }

 private:
  std::unique_ptr<Scene> scene_;
};

// m sum v, summed in long double (its rounding is then far below the bound).
long double momentum(double m, const Eigen::ArrayXd& v) {
  long double p = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) p += v[i];
  return static_cast<long double>(m) * p;
}

}  // namespace

TEST_CASE("momentum balance: the momentum change equals the impulse of drag and walls") {
  const Scenario sc = parse_scenario(scenario(kPairTerms + kOtherTerms), "<momentum>");
  auto scene = Scene::build(compose(sc));
  State& s = scene->state;
  const std::size_t n = s.size();
  REQUIRE(n == 57);
  // The scene's mass and moment of inertia, as the integrator divides by them
  // (m is eq 2's 4/3 pi R^3 rho).
  const double m = scene->medium().mass(), I = scene->medium().inertia();
  REQUIRE(m == doctest::Approx(mass()).epsilon(1e-15));

  // The lowest particle moved straight down to 1 nm from the bottom wall and
  // the highest straight up to 1.5 nm from the top one (away from all others,
  // so no overlap), with the flow's velocity there. Then every particle is
  // given the same extra velocity (0.2, -0.1) m/s relative to the flow, which the
  // drag takes away within a few tau = 0.58 ns: a momentum change of about
  // 57 m (0.2, 0.1) = (6e-18, 3e-18) kg m/s, on top of what collisions and
  // walls do.
  Eigen::Index lo, hi;
  s.y.minCoeff(&lo);
  s.y.maxCoeff(&hi);
  s.y[lo] = R + 1e-9;
  s.y[hi] = H - R - 1.5e-9;
  for (Eigen::Index q : {lo, hi}) s.vx[q] = G * (s.y[q] - R);
  s.vx += 0.2;
  s.vy -= 0.1;
  scene->end_step();

  auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  PairProbe probe;

  // The evaluation at (x_0, v_0), as the integrator's first one.
  Forces F;
  scene->compute(s, scene->history.data(), F, nullptr);
  External E = external(s);

  // Round-off bounds (stated once, used per evaluation):
  //  * the scene's total force: particle i's force is the sum of its drag, its
  //    wall forces and its pair terms, k_i + 2 additions whose partial sums are
  //    bounded by A_i = sum of the terms' magnitudes: |error| <= (k_i + 2) eps A_i
  //    (twice the eps/2 of each addition, for the component sums);
  //  * the drag and wall formulas evaluated here and in the plug-ins: a few
  //    roundings each, 4 eps of c (|u| + |v|) and of the wall force (the gap
  //    H is formed from y by the same operations, so exp sees the same
  //    argument: a difference in H of one rounding of y would cost
  //    eps y / delta0 ~ 2000 eps);
  //  * every half-kick v += (dt/2) F / m rounds to eps/2 |v| plus eps |dv|.
  // Pair forces that fail to cancel would leave the pair impulse itself, which
  // is asserted to exceed the bound by many orders.
  auto force_bound = [&](const PairScan& ps, const External& e) {
    double b = 0;
    for (std::size_t i = 0; i < n; ++i)
      b += (ps.terms[i] + 2) * eps * (ps.mag[i] + e.mag[i]) + 4 * eps * e.drag_round[i] +
           4 * eps * (e.mag[i]);
    return b;
  };
  auto check_cancellation = [&](const Forces& f, const External& e, double bound) {
    long double sx = 0, sy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sx += static_cast<long double>(f.fx[i]) - e.fx[i];
      sy += static_cast<long double>(f.fy[i]) - e.fy[i];
    }
    return std::max(std::fabs(static_cast<double>(sx)), std::fabs(static_cast<double>(sy))) / bound;
  };

  PairScan ps = probe.scan(*scene, s);
  double b_prev = force_bound(ps, E);
  double worst_cancel = check_cancellation(F, E, b_prev);
  const long double Px0 = momentum(m, s.vx), Py0 = momentum(m, s.vy);
  long double Jx = 0, Jy = 0;        // impulse of the external forces, test's quadrature
  double tol = 0;                    // the round-off bound on |Delta P - J|
  double J_pair = 0, J_contact = 0;  // impulse magnitudes of pair forces, all and in contact
  double J_bottom = 0, J_top = 0, J_drag = 0;
  double worst_x = 0, worst_v = 0, worst_third = ps.third_law;
  std::size_t contact_steps = 0, max_contacts = 0;

  for (int k = 1; k <= kSteps; ++k) {
    const State before = s;
    in->advance_to(*scene, k * kDt);
    const double dt = s.t - before.t, h = 0.5 * dt;
    // The half-step velocities v' at which the integrator evaluated F_{n+1}.
    State at = s;
    for (std::size_t i = 0; i < n; ++i) {
      // (the integrator's arithmetic: (h/m) F, (h/I) M)
      at.vx[i] = before.vx[i] + (h / m) * F.fx[i];
      at.vy[i] = before.vy[i] + (h / m) * F.fy[i];
      at.omega[i] = before.omega[i] + (h / I) * F.torque[i];
      // x_{n+1} = x_n + dt v': confirms the reconstruction (to a rounding of x).
      const double ex = std::fabs(s.x[i] - (before.x[i] + dt * at.vx[i])) / (eps * L);
      const double ey = std::fabs(s.y[i] - (before.y[i] + dt * at.vy[i])) / (eps * L);
      worst_x = std::max({worst_x, ex, ey});
    }
    Forces F_new;
    scene->compute(at, scene->history.data(), F_new, nullptr);
    const External E_new = external(at);
    // v_{n+1} = v' + (dt/2) F_{n+1} / m: the scene's forces at v' are the ones
    // the integrator used.
    for (std::size_t i = 0; i < n; ++i) {
      const double vx = at.vx[i] + (h / m) * F_new.fx[i], vy = at.vy[i] + (h / m) * F_new.fy[i];
      worst_v = std::max({worst_v, std::fabs(s.vx[i] - vx) / (eps * (std::fabs(vx) + 1e-300)),
                          std::fabs(s.vy[i] - vy) / (eps * (std::fabs(vy) + 1e-300))});
    }
    ps = probe.scan(*scene, at);
    const double b_new = force_bound(ps, E_new);
    worst_cancel = std::max(worst_cancel, check_cancellation(F_new, E_new, b_new));
    worst_third = std::max(worst_third, ps.third_law);

    for (std::size_t i = 0; i < n; ++i) {
      Jx += static_cast<long double>(h) * (static_cast<long double>(E.fx[i]) + E_new.fx[i]);
      Jy += static_cast<long double>(h) * (static_cast<long double>(E.fy[i]) + E_new.fy[i]);
      tol += m * eps *
             (0.5 * (std::fabs(at.vx[i]) + std::fabs(at.vy[i]) + std::fabs(s.vx[i]) +
                     std::fabs(s.vy[i])) +
              std::fabs(at.vx[i] - before.vx[i]) + std::fabs(at.vy[i] - before.vy[i]) +
              std::fabs(s.vx[i] - at.vx[i]) + std::fabs(s.vy[i] - at.vy[i]));
      J_drag += dt * (std::fabs(E_new.fx[i]) + std::fabs(E_new.fy[i]));
    }
    tol += h * (b_prev + b_new);
    J_pair += dt * ps.total_force;
    J_contact += dt * ps.contact_force;
    J_bottom += dt * std::fabs(E_new.bottom);
    J_top += dt * std::fabs(E_new.top);
    if (ps.in_contact > 0) ++contact_steps;
    max_contacts = std::max(max_contacts, scene->contacts().size());

    F = F_new;
    E = E_new;
    b_prev = b_new;
  }

  const double dPx = static_cast<double>(momentum(m, s.vx) - Px0);
  const double dPy = static_cast<double>(momentum(m, s.vy) - Py0);
  const double ex = std::fabs(static_cast<double>(momentum(m, s.vx) - Px0 - Jx));
  const double ey = std::fabs(static_cast<double>(momentum(m, s.vy) - Py0 - Jy));
  MESSAGE(fmt::format(
      "dP = ({:.6e}, {:.6e}) kg m/s, |dP - J| = ({:.2e}, {:.2e}), bound {:.2e}; impulses: pair "
      "{:.2e}, in contact {:.2e}, bottom wall {:.2e}, top wall {:.2e}, drag {:.2e}; contacts in "
      "{} of {} steps (at most {}); worst cancellation {:.2e} of its bound; reconstruction "
      "{:.2f} eps L in x and {:.2f} eps in v; worst pair |f_i + f_j| {:.2e} N",
      dPx, dPy, ex, ey, tol, J_pair, J_contact, J_bottom, J_top, J_drag, contact_steps, kSteps,
      max_contacts, worst_cancel, worst_x, worst_v, worst_third));

  // The test's model of the integrator is right: x_{n+1} = x_n + dt v'.
  CHECK(worst_x <= 2.0);
  CHECK(worst_v <= 2.0);
  // Pair forces cancel at every evaluation, to the round-off of the sums.
  CHECK(worst_cancel <= 1.0);
  CHECK(worst_third == 0.0);  // f_j = -f_i exactly, pair by pair
  // The balance itself.
  CHECK(ex <= tol);
  CHECK(ey <= tol);
  // What was tested: contacts between particles and with both walls took
  // place, their impulses dwarf the bound, and momentum did change.
  CHECK(contact_steps > 0);
  CHECK(max_contacts > 0);
  CHECK(J_contact > 1e6 * tol);
  CHECK(J_pair > 1e6 * tol);
  CHECK(J_bottom > 1e6 * tol);
  CHECK(J_top > 1e6 * tol);
  CHECK(std::fabs(dPx) + std::fabs(dPy) > 1e6 * tol);
}
