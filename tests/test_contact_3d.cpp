// The 3D contact mechanics (MODEL.md §5, §8), checked against the equations
// written out here: the kinematics v^r = (v_i + Omega_i x l n) - (v_j - Omega_j x
// l n), l = r/2, and each contact term's vector form (normal_dissipation,
// sliding, rolling, twisting), alone and all together, at random orientations
// of the pair normal, velocities, spins and springs:
//   * the closed forms of every force, couple and history rate;
//   * Newton's third law and the balance of angular momentum,
//     sum_i (r_i x F_i + M_i) = 0, about any origin, with the nearest image;
//   * rigid rotation of a bonded pair, triangle and tetrahedron about an
//     arbitrary axis: no slip, rolling or twisting, hence no tangential force,
//     no couple and no history rate;
//   * the caps: sliding |F_t| <= mu_f |F_ne + 2 F_C| (steady sliding at the
//     cap), rolling |xi_R| <= theta_crit R*, twisting |M| <= (2/3) a mu_f
//     |F_ne + 2 F_C|;
//   * the springs carried into the new tangent plane with their lengths
//     when the normal turns, and end_step reporting that change;
//   * a pair in the z = 0 plane spinning about z: the 3D scene gives the 2D
//     scene's forces, torques and history rates (the 3D vector forms reduce to
//     the paper's 2D scalars);
//   * twisting against its closed form k_Q Omega_T t, k_Q = (1/2) (8 G* a) a^2,
//     up to the cap;
//   * a 2D scenario naming twisting is refused;
//   * a sheared 3D cell of ~200 spheres with walls and every plug-in: the total
//     force is the drag plus the wall forces, and the pair forces and couples
//     carry no angular momentum.
// The constants come from tests/reference/contact_closed_forms.hpp (MODEL.md's
// defaults, formed independently); only F_ne and a are taken from the scene's
// contact model (ContactGeom), which tests/test_jkr_shifted.cpp checks.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "tests/reference/contact_closed_forms.hpp"

using namespace coagulum;
namespace ref = coagulum::test::ref;

namespace {

constexpr double eps = ref::eps;
constexpr double kMuF = 0.3, kAlphaF = 0.34, kAlphaT = 0.34, kThetaCrit = 0.01;

// The test's own 3-vectors.
struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double vdot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 vcross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double vnorm(V3 a) { return std::sqrt(vdot(a, a)); }
V3 unit(V3 a) { return (1 / vnorm(a)) * a; }
// a rotated by the angle th about the unit axis u (Rodrigues).
V3 rotated(V3 a, V3 u, double th) {
  return std::cos(th) * a + std::sin(th) * vcross(u, a) + (vdot(u, a) * (1 - std::cos(th))) * u;
}

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
  V3 box(double s) { return {u(-s, s), u(-s, s), u(-s, s)}; }
  V3 direction() {
    std::normal_distribution<double> N;
    for (;;) {
      const V3 v{N(g), N(g), N(g)};
      if (vnorm(v) > 1e-3) return unit(v);
    }
  }
  // A unit vector perpendicular to n.
  V3 tangent(V3 n) {
    for (;;) {
      const V3 v = direction();
      const V3 p = v - vdot(v, n) * n;
      if (vnorm(p) > 1e-2) return unit(p);
    }
  }
};

// MODEL.md §1 defaults (as ref::Material) and the non-contact terms of the
// paper, so that the contact model is JKR shifted onto DLVO (h_x > 0).
const std::string kMaterial =
    "material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }\n"
    "fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }\n";
const std::string kNormal =
    "  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }\n"
    "  edl:                { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }\n"
    "  jkr_shifted:        {}\n";
const std::string kNd = "  normal_dissipation: { alpha_f: 0.34 }\n";
const std::string kSl = "  sliding:            { mu_f: 0.3, alpha_t: 0.34 }\n";
const std::string kRo = "  rolling:            { theta_crit: 0.01 }\n";
const std::string kTw = "  twisting:           { mu_f: 0.3 }\n";
// A 2 um box without flow: particles placed by hand in its middle feel only
// their pair forces (no wall or fluid term is named).
constexpr double kL = 2e-6, kH = 2e-6, kW = 2e-6;
const std::string kBox3 =
    "domain: { kind: shear_cell_3d, L: 2e-6, H: 2e-6, W: 2e-6, phi: 0.01, G: 0 }\n";
const std::string kBox2 = "domain: { kind: shear_cell_2d, L: 2e-6, phi: 0.01, G: 0 }\n";

std::string scenario(const std::string& domain, const std::string& terms) {
  return "scenario: contact_3d\n" + kMaterial + domain + "interactions:\n" + kNormal + terms;
}
std::unique_ptr<Scene> scene3(const std::string& terms) {
  return test::scene_from(scenario(kBox3, terms));
}

// A composition and where each term's history sits (-1: absent).
struct Terms {
  std::string name, yaml;
  bool nd;
  int sl, ro, tw, size;
};
const std::vector<Terms> kSets = {
    {"normal_dissipation", kNd, true, -1, -1, -1, 0},
    {"sliding", kSl, false, 0, -1, -1, 3},
    {"rolling", kRo, false, -1, 0, -1, 3},
    {"twisting", kTw, false, -1, -1, 0, 1},
    {"all four", kNd + kSl + kRo + kTw, true, 0, 3, 6, 7},
};

// One particle: position (unwrapped), velocity, angular velocity.
struct Body {
  V3 r, v, w;
};
double wrap(double x, double L) { return x - L * std::floor(x / L); }
void put(State& s, std::size_t i, const Body& b) {
  s.x[i] = wrap(b.r.x, kL);
  s.y[i] = b.r.y;
  s.z[i] = wrap(b.r.z, kW);
  s.vx[i] = b.v.x;
  s.vy[i] = b.v.y;
  s.vz[i] = b.v.z;
  s.omega_x[i] = b.w.x;
  s.omega_y[i] = b.w.y;
  s.omega[i] = b.w.z;
}
V3 pos(const State& s, std::size_t i) { return {s.x[i], s.y[i], s.z[i]}; }
V3 force(const Forces& f, std::size_t i) { return {f.fx[i], f.fy[i], f.fz[i]}; }
V3 torque(const Forces& f, std::size_t i) { return {f.torque_x[i], f.torque_y[i], f.torque[i]}; }
V3 load3(const std::vector<double>& h, std::size_t off) { return {h[off], h[off + 1], h[off + 2]}; }
void store3(std::vector<double>& h, std::size_t off, V3 v) {
  h[off] = v.x;
  h[off + 1] = v.y;
  h[off + 2] = v.z;
}
// The separation from a to b at its nearest image in a box periodic in x
// (period Lx) and z (period Lz), written here.
V3 nearest(V3 a, V3 b, double Lx, double Lz) {
  V3 d = b - a;
  d.x -= Lx * std::round(d.x / Lx);
  d.z -= Lz * std::round(d.z / Lz);
  return d;
}

// The contact of the pair (i, j) with zero history: the old contacts dropped
// first, so that end_step creates every contact anew.
void fresh_contacts(Scene& scene) {
  scene.restore_contacts({}, {});
  scene.end_step();
}

// What the equations give for one pair in contact: forces and couples on i
// and j and the history rates, from the pair's state and springs.
struct Expected {
  V3 F_i, M_i, M_j, rate_sl, rate_ro;
  double Fn = 0, rate_tw = 0;                    // Fn: the normal force, > 0 repulsive
  double F_scale = 0, M_scale = 0, v_scale = 0;  // magnitudes for the tolerances
  double F_crit = 0, xi_crit = 0, M_crit = 0, k_T = 0, eta_T = 0, k_R = 0, k_Q = 0;
  bool edge = false;  // a spring within 1e-9 of its limit: the branch is ambiguous
  bool slip = false;  // the sliding trial force beyond its limit
};

Expected expected(const Scene& scene, const Terms& T, const Body& bi, const Body& bj, V3 d,
                  V3 xi_sl, V3 xi_ro, double xi_tw) {
  const ref::Material mat;
  const double r = vnorm(d), h = r - 2 * mat.R, l = 0.5 * r;
  const V3 n = (1 / r) * d;
  const ContactGeom g = scene.profile().contact()->geometry(h);
  const double F_C = mat.F_C(), a = g.a, x = a / mat.a0();
  const double limit = std::fabs(g.F_ne + 2 * F_C);  // |F_ne + 2 F_C|
  Expected e;
  // v^r at the contact point, its normal and tangential parts; rolling and
  // twisting rates (MODEL.md §8).
  const V3 vr = (bi.v + vcross(bi.w, l * n)) - (bj.v - vcross(bj.w, l * n));
  const double vn = vdot(vr, n);
  const V3 vs = vr - vn * n;
  const V3 dw = bi.w - bj.w;
  const V3 vL = -mat.R_star() * vcross(dw, n);
  const double wT = vdot(dw, n);
  // The springs turn with the normal: dn/dt = (1 - n n)(v_j - v_i)/r, and a
  // spring xi in the tangent plane gains -(xi . dn/dt) n (MODEL.md §8).
  const V3 dv = bj.v - bi.v;
  const V3 ndot = (1 / r) * (dv - vdot(dv, n) * n);
  auto turn = [&](V3 xi) { return -vdot(xi, ndot) * n; };
  e.v_scale = vnorm(bi.v) + vnorm(bj.v) + l * (vnorm(bi.w) + vnorm(bj.w));
  // Normal: JKR plus eta_N v_n (eqs 18-19), eta_N = alpha_f sqrt(m* 4/3 E* a).
  double Fn = g.F_ne;
  if (T.nd) Fn += kAlphaF * std::sqrt(mat.m_star() * 4.0 / 3.0 * mat.E_star() * a) * vn;
  V3 Ft, M_pair;
  e.F_scale = std::fabs(g.F_ne) + F_C;
  if (T.sl >= 0) {
    e.k_T = 8 * mat.G_star() * a;
    e.eta_T = kAlphaT * std::sqrt(mat.m_star() * 4.0 / 3.0 * mat.E_star() * a);
    e.F_crit = kMuF * limit;
    const V3 trial = -e.k_T * xi_sl - e.eta_T * vs;
    const double tn = vnorm(trial);
    e.slip = tn > e.F_crit;
    Ft = e.slip ? (e.F_crit / tn) * trial : trial;
    e.rate_sl = (e.slip ? V3{} : vs) + turn(xi_sl);
    e.edge = e.edge || std::fabs(tn - e.F_crit) < 1e-9 * e.F_crit;
    e.F_scale += e.k_T * vnorm(xi_sl) + e.eta_T * vnorm(vs);
  }
  if (T.ro >= 0) {
    e.k_R = 4 * F_C * x * std::sqrt(x);
    e.xi_crit = kThetaCrit * mat.R_star();
    const double len = vnorm(xi_ro);
    const V3 xi_c = len > e.xi_crit ? (e.xi_crit / len) * xi_ro : xi_ro;
    M_pair = M_pair + e.k_R * vcross(n, xi_c);
    // Saturated and driven outward, the spring only turns on its circle:
    // v_L less its part along the spring.
    const bool sat = len >= e.xi_crit && vdot(xi_ro, vL) > 0;
    e.rate_ro = (sat ? vL - (vdot(xi_ro, vL) / vdot(xi_ro, xi_ro)) * xi_ro : vL) + turn(xi_ro);
    e.edge = e.edge || std::fabs(len - e.xi_crit) < 1e-9 * e.xi_crit;
    e.M_scale += e.k_R * e.xi_crit;
  }
  if (T.tw >= 0) {
    e.k_Q = 0.5 * (8 * mat.G_star() * a) * a * a;
    e.M_crit = 2.0 / 3.0 * a * kMuF * limit;
    const double xi_max = e.M_crit / e.k_Q;
    const double xi_c = std::clamp(xi_tw, -xi_max, xi_max);
    M_pair = M_pair - (e.k_Q * xi_c) * n;
    const bool sat = std::fabs(xi_tw) >= xi_max && xi_tw * wT > 0;
    e.rate_tw = sat ? 0.0 : wT;
    e.edge = e.edge || std::fabs(std::fabs(xi_tw) - xi_max) < 1e-9 * xi_max;
    e.M_scale += e.M_crit;
  }
  e.F_scale += std::fabs(Fn - g.F_ne);
  e.Fn = Fn;
  e.F_i = -Fn * n + Ft;
  // F_t acts at the contact point, l n from i and -l n from j.
  const V3 arm = l * vcross(n, Ft);
  e.M_i = arm + M_pair;
  e.M_j = arm - M_pair;
  e.M_scale += l * e.F_scale;
  return e;
}

// A random bonded pair: i at a random place (near the periodic faces x = 0
// and z = 0 half the time), j at 2 R_p + h along a random n, h below h_x.
struct Pair {
  Body i, j;
  V3 n, d;
  double h;
};
Pair random_pair(const Scene& scene, Rng& rng) {
  const double R = scene.medium().R_p, h_x = scene.profile().h_x();
  Pair p;
  const bool edge = rng.u(0, 1) < 0.5;
  p.i.r = {edge ? rng.u(-80e-9, 80e-9) : rng.u(0.2 * kL, 0.8 * kL), rng.u(0.3 * kH, 0.7 * kH),
           edge ? rng.u(-80e-9, 80e-9) : rng.u(0.2 * kW, 0.8 * kW)};
  p.n = rng.direction();
  p.h = h_x - rng.u(0.02e-9, 6e-9);
  p.j.r = p.i.r + (2 * R + p.h) * p.n;
  p.i.v = rng.box(0.5);
  p.j.v = rng.box(0.5);
  p.i.w = rng.box(1e7);
  p.j.w = rng.box(1e7);
  return p;
}
// The pair put into the scene; n and d as the scene sees them (from the
// wrapped coordinates, at the nearest image).
void place_pair(Scene& scene, Pair& p) {
  scene.state.resize(2, 3);
  put(scene.state, 0, p.i);
  put(scene.state, 1, p.j);
  p.d = nearest(pos(scene.state, 0), pos(scene.state, 1), kL, kW);
  p.n = unit(p.d);
  p.h = vnorm(p.d) - 2 * scene.medium().R_p;
}

// The springs of one contact: random directions in the tangent plane, lengths
// reaching beyond each cap in part of the samples.
struct Springs {
  V3 sl, ro;
  double tw = 0;
};
Springs random_springs(V3 n, Rng& rng) {
  Springs s;
  s.sl = rng.u(0, 2e-9) * rng.tangent(n);   // F_crit / k_T is 0.5 ... 1 nm
  s.ro = rng.u(0, 5e-10) * rng.tangent(n);  // xi_crit = 0.25 nm
  s.tw = rng.u(-0.15, 0.15);                // xi_max = M_crit / k_Q is 0.04 ... 0.1
  return s;
}
void write_springs(Scene& scene, const Terms& T, std::size_t off, const Springs& s) {
  if (T.sl >= 0) store3(scene.history, off + T.sl, s.sl);
  if (T.ro >= 0) store3(scene.history, off + T.ro, s.ro);
  if (T.tw >= 0) scene.history[off + T.tw] = s.tw;
}

// sum_i (r_i - O) x F_i + M_i over the pair, r_j = r_i + d, and its scale.
struct Moment {
  V3 L;
  double scale = 0;
};
Moment pair_moment(V3 ri, V3 d, V3 O, V3 Fi, V3 Fj, V3 Mi, V3 Mj) {
  const V3 a = ri - O, b = ri + d - O;
  Moment m;
  m.L = vcross(a, Fi) + vcross(b, Fj) + Mi + Mj;
  m.scale = vnorm(a) * vnorm(Fi) + vnorm(b) * vnorm(Fj) + vnorm(Mi) + vnorm(Mj);
  return m;
}

}  // namespace

TEST_CASE(
    "contact 3d: forces - couples and history rates of each contact term at random orientations - "
    "third law and angular momentum") {
  for (const Terms& T : kSets) {
    CAPTURE(T.name);
    auto scene = scene3(T.yaml);
    REQUIRE(scene->history_size() == T.size);
    Rng rng(20261219);
    double worst_F = 0, worst_M = 0, worst_rate = 0, worst_L = 0;
    int n_edge = 0, n_slip = 0, n_sat_ro = 0, n_sat_tw = 0;
    for (int k = 0; k < 300; ++k) {
      Pair p = random_pair(*scene, rng);
      place_pair(*scene, p);
      scene->end_step();
      REQUIRE(scene->contacts().size() == 1);
      const std::size_t off = scene->contacts()[0].offset;
      const bool swapped = scene->contacts()[0].i != 0;  // the scene's i is our j
      REQUIRE(!swapped);
      const Springs sp = random_springs(p.n, rng);
      write_springs(*scene, T, off, sp);
      Forces f;
      std::vector<double> rate(scene->history.size(), -1.0);
      scene->compute(scene->state, scene->history.data(), f, rate.data());
      const Expected e = expected(*scene, T, p.i, p.j, p.d, sp.sl, sp.ro, sp.tw);
      n_slip += e.slip;
      if (T.ro >= 0) n_sat_ro += vnorm(sp.ro) > e.xi_crit;
      if (T.tw >= 0) n_sat_tw += std::fabs(sp.tw) > e.M_crit / e.k_Q;
      // Newton's third law, pair by pair: f_j = -f_i exactly.
      CHECK(f.fx[0] + f.fx[1] == 0.0);
      CHECK(f.fy[0] + f.fy[1] == 0.0);
      CHECK(f.fz[0] + f.fz[1] == 0.0);
      // The closed forms. a is the same in both (the same ContactGeom), the
      // kinematics are formed in another order here: 1e-12 of the force
      // scale bounds the round-off with room, while an error in a lever, a
      // sign or a coefficient is of the order of the force itself.
      worst_F = std::max(worst_F, vnorm(force(f, 0) - e.F_i) / e.F_scale);
      worst_M = std::max(
          worst_M, std::max(vnorm(torque(f, 0) - e.M_i), vnorm(torque(f, 1) - e.M_j)) / e.M_scale);
      if (e.edge) {
        ++n_edge;
      } else {
        double dr = 0;
        if (T.sl >= 0) dr = std::max(dr, vnorm(load3(rate, off + T.sl) - e.rate_sl));
        if (T.ro >= 0) dr = std::max(dr, vnorm(load3(rate, off + T.ro) - e.rate_ro));
        if (T.tw >= 0) dr = std::max(dr, std::fabs(rate[off + T.tw] - e.rate_tw) * 50e-9);
        worst_rate = std::max(worst_rate, dr / e.v_scale);
      }
      // Angular momentum about a random origin, the pair at its nearest image.
      const V3 O = {rng.u(0, kL), rng.u(0, kH), rng.u(0, kW)};
      const Moment m = pair_moment(pos(scene->state, 0), p.d, O, force(f, 0), force(f, 1),
                                   torque(f, 0), torque(f, 1));
      worst_L = std::max(worst_L, vnorm(m.L) / (m.scale * eps));
    }
    MESSAGE(fmt::format(
        "{}: worst |F - F_ref| = {:.2e} of the force scale, |M - M_ref| = {:.2e}, rate {:.2e} of "
        "the velocity scale; |sum r x F + M| = {:.2f} eps of its scale; {} samples at a limit's "
        "edge; slipping {}, rolling saturated {}, twist saturated {} of 300",
        T.name, worst_F, worst_M, worst_rate, worst_L, n_edge, n_slip, n_sat_ro, n_sat_tw));
    CHECK(worst_F <= 1e-12);
    CHECK(worst_M <= 1e-12);
    CHECK(worst_rate <= 1e-13);
    // A few roundings of each cross product's terms.
    CHECK(worst_L <= 16);
    CHECK(n_edge < 10);
    // Both sides of every limit were visited.
    if (T.sl >= 0) CHECK((n_slip > 30 && n_slip < 270));
    if (T.ro >= 0) CHECK((n_sat_ro > 30 && n_sat_ro < 270));
    if (T.tw >= 0) CHECK((n_sat_tw > 30 && n_sat_tw < 270));
  }
}

TEST_CASE(
    "contact 3d: rigid rotation of a bonded pair - triangle and tetrahedron gives no slip - "
    "rolling "
    "or twisting") {
  const ref::Material mat;
  const double R = mat.R;
  for (const Terms& T : kSets) {
    CAPTURE(T.name);
    auto scene = scene3(T.yaml);
    const double h_x = scene->profile().h_x();
    Rng rng(77);
    for (int size : {2, 3, 4}) {
      CAPTURE(size);
      for (int k = 0; k < 20; ++k) {
        // All pairs at the same centre distance dc (h = h_x - 1 ... 4 nm):
        // a segment, an equilateral triangle, a regular tetrahedron.
        const double h = h_x - rng.u(1e-9, 4e-9), dc = 2 * R + h;
        std::vector<V3> body;
        if (size == 2) body = {{-0.5 * dc, 0, 0}, {0.5 * dc, 0, 0}};
        if (size == 3)
          body = {{dc / std::sqrt(3.0), 0, 0},
                  {-dc / (2 * std::sqrt(3.0)), 0.5 * dc, 0},
                  {-dc / (2 * std::sqrt(3.0)), -0.5 * dc, 0}};
        if (size == 4) {
          const double c = dc / (2 * std::sqrt(2.0));
          body = {{c, c, c}, {c, -c, -c}, {-c, c, -c}, {-c, -c, c}};
        }
        // A random orientation, a random place (half the time astride the
        // periodic faces), a random translation and rotation rate.
        const V3 u1 = rng.direction(), u2 = rng.direction();
        const double a1 = rng.u(0, 6.3), a2 = rng.u(0, 6.3);
        const bool edge = k % 2 == 0;
        const V3 c0 = {edge ? 0.0 : 0.5 * kL, 0.5 * kH, edge ? 0.0 : 0.5 * kW};
        const V3 V = rng.box(0.5), Omega = rng.box(2e7);
        scene->state.resize(static_cast<std::size_t>(size), 3);
        std::vector<V3> arm(size);
        for (int q = 0; q < size; ++q) {
          arm[q] = rotated(rotated(body[q], u1, a1), u2, a2);
          put(scene->state, q, {c0 + arm[q], V + vcross(Omega, arm[q]), Omega});
        }
        fresh_contacts(*scene);
        const std::size_t pairs = static_cast<std::size_t>(size * (size - 1) / 2);
        REQUIRE(scene->contacts().size() == pairs);
        for (double v : scene->history) REQUIRE(v == 0.0);
        Forces f;
        std::vector<double> rate(scene->history.size(), -1.0);
        scene->compute(scene->state, scene->history.data(), f, rate.data());
        // Only the JKR force along each n: v_n = 0 (no damping), v_s = v_L =
        // 0 (no tangential force, no rolling couple), Omega_T = 0 (no twist).
        const ContactGeom g = scene->profile().contact()->geometry(h);
        const double vscale = vnorm(V) + vnorm(Omega) * dc;
        for (int q = 0; q < size; ++q) {
          V3 F_ref;
          for (int o = 0; o < size; ++o)
            if (o != q) F_ref = F_ref - g.F_ne * unit(arm[o] - arm[q]);
          // The JKR force of each pair agrees to the rounding of h (a few
          // eps of 2 R_p, over a stiffness of ~1 N/m: ~1e-22 N); the
          // tangential force from a slip of rounding size, eta_T |v_s| with
          // |v_s| ~ 1e-16 m/s, is ~1e-26 N.
          CHECK(vnorm(force(f, q) - F_ref) <= 1e-11 * mat.F_C());
          // A lever of R_p instead of r/2 would leave h Omega x n of slip:
          // eta_T |h| |Omega| ~ 1e-12 N, a couple of ~1e-19 N m.
          CHECK(vnorm(torque(f, q)) <= 1e-13 * mat.F_C() * R);
        }
        for (double v : rate) CHECK(std::fabs(v) <= 1e-14 * vscale);
      }
    }
  }
}

TEST_CASE("contact 3d: steady sliding sits on the Coulomb limit mu_f |F_ne + 2 F_C|") {
  for (const Terms* T : {&kSets[1], &kSets[4]}) {
    CAPTURE(T->name);
    auto scene = scene3(T->yaml);
    Rng rng(5);
    for (int k = 0; k < 10; ++k) {
      Pair p = random_pair(*scene, rng);
      // A steady slip along a tangent e: j slides past i at 0.2 m/s (the
      // dashpot alone gives eta_T |v_s| ~ 0.05 F_crit), no spin, no normal motion.
      const V3 e = rng.tangent(p.n);
      p.i.v = 0.1 * e;
      p.j.v = -0.1 * e;
      p.i.w = p.j.w = V3{};
      place_pair(*scene, p);
      fresh_contacts(*scene);
      REQUIRE(scene->contacts().size() == 1);
      const std::size_t off = scene->contacts()[0].offset;
      const Expected ex = expected(*scene, *T, p.i, p.j, p.d, {}, {}, 0.0);
      // The spring grows at v_s = 0.2 e until the cap: after a time
      // F_crit / (k_T |v_s|), ~4 ns; 80 steps of 0.1 ns go well beyond.
      const double dt = 1e-10;
      double worst = 0;
      for (int step = 0; step < 80; ++step) {
        Forces f;
        std::vector<double> rate(scene->history.size());
        scene->compute(scene->state, scene->history.data(), f, rate.data());
        const V3 F = force(f, 0), Ft = F - vdot(F, p.n) * p.n;
        worst = std::max(worst, vnorm(Ft) / ex.F_crit);
        for (std::size_t q = 0; q < rate.size(); ++q) scene->history[q] += dt * rate[q];
        scene->end_step();
      }
      CAPTURE(worst);
      CHECK(worst <= 1 + 4 * eps);
      // At the end: on the limit, against the slip, the spring in the tangent
      // plane and truncated so that its trial force is the limit.
      Forces f;
      scene->compute(scene->state, scene->history.data(), f, nullptr);
      const V3 F = force(f, 0), Ft = F - vdot(F, p.n) * p.n;
      CHECK(vnorm(Ft - (-ex.F_crit) * e) <= 1e-12 * ex.F_crit);
      const V3 xi = load3(scene->history, off + T->sl);
      CHECK(std::fabs(vdot(xi, p.n)) <= 1e-12 * vnorm(xi));
      const V3 trial = -ex.k_T * xi - ex.eta_T * (0.2 * e);
      CHECK(vnorm(trial) == doctest::Approx(ex.F_crit).epsilon(1e-12));
    }
  }
}

TEST_CASE("contact 3d: the caps of sliding - rolling and twisting against strong springs") {
  const Terms& T = kSets[4];
  auto scene = scene3(T.yaml);
  Rng rng(11);
  for (int k = 0; k < 100; ++k) {
    Pair p = random_pair(*scene, rng);
    place_pair(*scene, p);
    fresh_contacts(*scene);
    REQUIRE(scene->contacts().size() == 1);
    const std::size_t off = scene->contacts()[0].offset;
    // Springs of 2 ... 10 times their limits (the sliding one slightly out of
    // the tangent plane, as a spring left from the last step).
    const Expected e0 = expected(*scene, T, p.i, p.j, p.d, {}, {}, 0.0);
    const double s = rng.u(2, 10);
    Springs sp;
    sp.sl = (s * e0.F_crit / e0.k_T) * unit(rng.tangent(p.n) + 0.05 * p.n);
    sp.ro = (s * e0.xi_crit) * unit(rng.tangent(p.n) + 0.05 * p.n);
    sp.tw = (rng.u(0, 1) < 0.5 ? -s : s) * e0.M_crit / e0.k_Q;
    write_springs(*scene, T, off, sp);
    Forces f;
    scene->compute(scene->state, scene->history.data(), f, nullptr);
    // The sliding force: what acts on i besides the normal force (JKR and
    // damping, the same whatever the springs), out of the tangent plane too
    // when the spring is.
    const V3 Ft = force(f, 0) + e0.Fn * p.n;
    CHECK(vnorm(Ft) <= e0.F_crit * (1 + 4 * eps));
    CHECK(vnorm(Ft) >= e0.F_crit * (1 - 4 * eps));  // at the limit
    // The couple on i: the tangential force's l n x F_t, rolling's k_R n x
    // xi_R (tangent) and twisting's -k_Q xi_T n (normal).
    const V3 M = torque(f, 0) - 0.5 * vnorm(p.d) * vcross(p.n, Ft);
    const V3 M_roll = M - vdot(M, p.n) * p.n;
    CHECK(vnorm(M_roll) <= e0.k_R * e0.xi_crit * (1 + 1e-12));
    CHECK(std::fabs(vdot(M, p.n)) == doctest::Approx(e0.M_crit).epsilon(1e-12));
    // The same limits once end_step has projected the springs.
    scene->end_step();
    const V3 xs = load3(scene->history, off + T.sl), xr = load3(scene->history, off + T.ro);
    const double xt = scene->history[off + T.tw];
    const V3 vr = (p.i.v + vcross(p.i.w, 0.5 * vnorm(p.d) * p.n)) -
                  (p.j.v - vcross(p.j.w, 0.5 * vnorm(p.d) * p.n));
    const V3 vs = vr - vdot(vr, p.n) * p.n;
    CHECK(vnorm(-e0.k_T * xs - e0.eta_T * vs) == doctest::Approx(e0.F_crit).epsilon(1e-12));
    CHECK(std::fabs(vdot(xs, p.n)) <= 1e-12 * vnorm(xs));
    CHECK(vnorm(xr) <= e0.xi_crit * (1 + 4 * eps));
    CHECK(vnorm(xr) >= e0.xi_crit * (1 - 4 * eps));
    CHECK(std::fabs(vdot(xr, p.n)) <= 1e-12 * vnorm(xr));
    // The truncated rolling spring points where the old one pointed in the plane.
    const V3 ro_plane = unit(sp.ro - vdot(sp.ro, p.n) * p.n);
    CHECK(vnorm(unit(xr) - ro_plane) <= 1e-14);
    CHECK(std::fabs(xt) == doctest::Approx(e0.M_crit / e0.k_Q).epsilon(1e-14));
    CHECK(xt * sp.tw > 0);
  }
}

TEST_CASE("contact 3d: a saturated rolling spring stops growing outward and rolls on its circle") {
  const ref::Material mat;
  const Terms& T = kSets[2];
  auto scene = scene3(T.yaml);
  Rng rng(13);
  for (int k = 0; k < 10; ++k) {
    Pair p = random_pair(*scene, rng);
    // A relative spin perpendicular to n: v_L = -R* (Omega_i - Omega_j) x n.
    const V3 e = rng.tangent(p.n);
    p.i.v = p.j.v = V3{};
    p.i.w = 5e6 * e;
    p.j.w = -5e6 * e;
    place_pair(*scene, p);
    fresh_contacts(*scene);
    const std::size_t off = scene->contacts()[0].offset;
    const Expected ex = expected(*scene, T, p.i, p.j, p.d, {}, {}, 0.0);
    const V3 vL = -mat.R_star() * vcross(1e7 * e, p.n);
    // xi_crit / |v_L| = 2.5e-10 / 0.25 = 1 ns; 40 steps of 0.1 ns.
    const double dt = 1e-10;
    double worst = 0;
    for (int step = 0; step < 40; ++step) {
      Forces f;
      std::vector<double> rate(scene->history.size());
      scene->compute(scene->state, scene->history.data(), f, rate.data());
      for (std::size_t q = 0; q < rate.size(); ++q) scene->history[q] += dt * rate[q];
      scene->end_step();
      worst = std::max(worst, vnorm(load3(scene->history, off)) / ex.xi_crit);
    }
    CHECK(worst <= 1 + 4 * eps);
    // Saturated along v_L: the couple on i is k_R xi_crit n x v_L/|v_L|.
    const V3 xi = load3(scene->history, off);
    CHECK(vnorm(xi - ex.xi_crit * unit(vL)) <= 1e-14 * ex.xi_crit);
    Forces f;
    std::vector<double> rate(scene->history.size());
    scene->compute(scene->state, scene->history.data(), f, rate.data());
    const V3 M_ref = ex.k_R * ex.xi_crit * vcross(p.n, unit(vL));
    CHECK(vnorm(torque(f, 0) - M_ref) <= 1e-13 * vnorm(M_ref));
    CHECK(vnorm(torque(f, 1) + M_ref) <= 1e-13 * vnorm(M_ref));
    // Saturated and pushed outward: no rate along the spring.
    CHECK(std::fabs(vdot(load3(rate, off), xi)) <= 1e-13 * vnorm(vL) * vnorm(xi));
    // Reversed, the spring unwinds at the full rate.
    scene->state.omega_x *= -1;
    scene->state.omega_y *= -1;
    scene->state.omega *= -1;
    scene->compute(scene->state, scene->history.data(), f, rate.data());
    CHECK(vnorm(load3(rate, off) + vL) <= 1e-14 * vnorm(vL));
  }
}

TEST_CASE("contact 3d: springs are carried into the new tangent plane when the normal turns") {
  const Terms& T = kSets[4];
  auto scene = scene3(T.yaml);
  Rng rng(3);
  double worst_plane = 0, worst_len = 0, worst_dir = 0;
  for (int k = 0; k < 60; ++k) {
    Pair p = random_pair(*scene, rng);
    p.i.v = p.j.v = p.i.w = p.j.w = V3{};  // at rest: the springs alone set the forces
    place_pair(*scene, p);
    fresh_contacts(*scene);
    REQUIRE(scene->contacts().size() == 1);
    const std::size_t off = scene->contacts()[0].offset;
    const Expected e0 = expected(*scene, T, p.i, p.j, p.d, {}, {}, 0.0);
    // Springs below their caps, in the current tangent plane.
    Springs sp;
    sp.sl = (rng.u(0.1, 0.9) * e0.F_crit / e0.k_T) * rng.tangent(p.n);
    sp.ro = (rng.u(0.1, 0.9) * e0.xi_crit) * rng.tangent(p.n);
    sp.tw = rng.u(-0.9, 0.9) * e0.M_crit / e0.k_Q;
    write_springs(*scene, T, off, sp);
    // j turned about i by 5 ... 80 degrees about a random axis through i
    // (the centre distance kept), as the normal turns between steps.
    const V3 axis = rng.direction();
    const double th = rng.u(5, 80) * 3.14159265358979 / 180;
    const V3 d1 = rotated(p.d, axis, th);
    p.j.r = p.i.r + d1;
    put(scene->state, 1, p.j);
    const V3 n1 = unit(nearest(pos(scene->state, 0), pos(scene->state, 1), kL, kW));
    CHECK(scene->end_step());  // the springs changed
    REQUIRE(scene->contacts().size() == 1);
    const std::size_t o1 = scene->contacts()[0].offset;
    for (int which : {T.sl, T.ro}) {
      const V3 before = which == T.sl ? sp.sl : sp.ro;
      const V3 after = load3(scene->history, o1 + which);
      const V3 carried = unit(before - vdot(before, n1) * n1);
      worst_plane = std::max(worst_plane, std::fabs(vdot(after, n1)) / vnorm(after));
      worst_len = std::max(worst_len, std::fabs(vnorm(after) - vnorm(before)) / vnorm(before));
      worst_dir = std::max(worst_dir, vnorm(unit(after) - carried));
    }
    // The twist angle is a scalar about n: unchanged.
    CHECK(scene->history[o1 + T.tw] == sp.tw);
  }
  MESSAGE(fmt::format("worst |xi.n|/|xi| = {:.2e}, length change {:.2e}, direction {:.2e}",
                      worst_plane, worst_len, worst_dir));
  CHECK(worst_plane <= 1e-12);
  CHECK(worst_len <= 1e-14);
  CHECK(worst_dir <= 1e-13);
}

TEST_CASE(
    "contact 3d: end_step reports a spring carried into a new tangent plane with its first "
    "component unchanged") {
  // n = +y, springs along +z; j turned about the x axis through i by 30 deg:
  // n' = (0, cos, sin) and each spring becomes |xi| (0, -sin, cos). Its x
  // component stays exactly 0, the others change: the history changed
  // discontinuously, which end_step must report (an adaptive integrator
  // re-initialises from the scene only then).
  const ref::Material mat;
  const Terms& T = kSets[4];
  auto scene = scene3(T.yaml);
  const double h = scene->profile().h_x() - 2e-9, d = 2 * mat.R + h;
  Body bi{{1e-6, 1e-6, 1e-6}, {}, {}}, bj = bi;
  bj.r = bi.r + V3{0, d, 0};
  scene->state.resize(2, 3);
  put(scene->state, 0, bi);
  put(scene->state, 1, bj);
  fresh_contacts(*scene);
  REQUIRE(scene->contacts().size() == 1);
  const double s_sl = 0.2e-9, s_ro = 0.1e-9;
  std::size_t off = scene->contacts()[0].offset;
  store3(scene->history, off + T.sl, {0, 0, s_sl});
  store3(scene->history, off + T.ro, {0, 0, s_ro});
  CHECK_FALSE(scene->end_step());  // nothing to project
  const double th = 30 * 3.14159265358979323846 / 180;
  bj.r = bi.r + V3{0, d * std::cos(th), d * std::sin(th)};
  put(scene->state, 1, bj);
  const bool changed = scene->end_step();
  off = scene->contacts()[0].offset;
  const V3 xs = load3(scene->history, off + T.sl), xr = load3(scene->history, off + T.ro);
  CHECK(vnorm(xs - s_sl * V3{0, -std::sin(th), std::cos(th)}) <= 1e-15 * s_sl);
  CHECK(vnorm(xr - s_ro * V3{0, -std::sin(th), std::cos(th)}) <= 1e-15 * s_ro);
  CHECK(changed);
}

TEST_CASE(
    "contact 3d: under adams - a bonded pair turning in the y-z plane evolves as the same pair in "
    "a "
    "generic orientation") {
  // Rotation invariance with the adaptive integrator, which integrates the
  // springs as state and takes end_step's projection only when end_step
  // reports it. A bonded pair spinning about x with its springs along z: every
  // vector of the motion has x = 0, so the x component of each spring never
  // changes while the springs turn with the pair. The same pair turned by a
  // rotation Q must follow the turned trajectory; compared after 0.03 rad
  // of rotation (0.6 ns), in 3 calls to advance_to. Measured with every
  // change of a spring reported: |d| agrees to 6e-15 m, the springs to 3e-6,
  // the spins to 3e-6 of the spin; with the y-z pair's changes unreported,
  // |d| is off by 5e-13 m, the sliding spring by 1.5e-3, the rolling one by
  // 1.6e-5. (While the springs turned only by end_step's carry, the solver
  // restarted after every turn and the turned run took ~1e5 steps.)
  const ref::Material mat;
  constexpr double kSpin = 5e7;  // rad/s: 0.03 rad in 0.6 ns
  const std::string terms = kNd + kSl + kRo;
  const Scenario sc = parse_scenario(
      scenario(kBox3, terms) + "integrator: { kind: adams, rtol: 1e-9, atol: 1e-9 }\n", "<adams>");
  const double R = mat.R;
  Rng rng(41);
  const V3 u = rng.direction();
  const double th = 2.1;
  auto Q = [&](V3 v) { return rotated(v, u, th); };
  auto Qt = [&](V3 v) { return rotated(v, u, -th); };
  auto identity = [](V3 v) { return v; };
  struct Run {
    V3 d, w_i, w_j, xs, xr;
    std::uint64_t steps;
  };
  auto run = [&](auto&& rot) {
    auto scene = Scene::build(compose(sc), false);
    const double h = scene->profile().h_x() - 2e-9, dc = 2 * R + h;
    const V3 c{0.5 * kL, 0.5 * kH, 0.5 * kW}, Omega{kSpin, 0, 0};
    const V3 ai{0, -0.5 * dc, 0}, aj{0, 0.5 * dc, 0};
    scene->state.resize(2, 3);
    put(scene->state, 0, {c + rot(ai), rot(vcross(Omega, ai)), rot(Omega)});
    put(scene->state, 1, {c + rot(aj), rot(vcross(Omega, aj)), rot(Omega)});
    fresh_contacts(*scene);
    REQUIRE(scene->contacts().size() == 1);
    const ContactGeom g = scene->profile().contact()->geometry(h);
    const double F_crit = kMuF * std::fabs(g.F_ne + 2 * mat.F_C()), k_T = 8 * mat.G_star() * g.a;
    const std::size_t off = scene->contacts()[0].offset;
    store3(scene->history, off, rot((0.3 * F_crit / k_T) * V3{0, 0, 1}));
    store3(scene->history, off + 3, rot((0.5 * kThetaCrit * mat.R_star()) * V3{0, 0, 1}));
    auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
    for (int k = 1; k <= 3; ++k) in->advance_to(*scene, k * 0.2e-9);
    const State& s = scene->state;
    REQUIRE(scene->contacts().size() == 1);
    const std::size_t o = scene->contacts()[0].offset;
    return Run{nearest(pos(s, 0), pos(s, 1), kL, kW),
               {s.omega_x[0], s.omega_y[0], s.omega[0]},
               {s.omega_x[1], s.omega_y[1], s.omega[1]},
               load3(scene->history, o),
               load3(scene->history, o + 3),
               in->steps()};
  };
  const Run a = run(identity), b = run(Q);
  // b turned back onto a.
  const double dd = vnorm(Qt(b.d) - a.d), dw = vnorm(Qt(b.w_i) - a.w_i) + vnorm(Qt(b.w_j) - a.w_j);
  const double ds = vnorm(Qt(b.xs) - a.xs) / vnorm(a.xs), dr = vnorm(Qt(b.xr) - a.xr) / vnorm(a.xr);
  MESSAGE(fmt::format(
      "y-z plane vs turned: |d| differs by {:.2e} m, spins by {:.2e} rad/s, sliding spring {:.2e}, "
      "rolling spring {:.2e} (relative); the pair turned by {:.3f} rad; adams steps {} and {}",
      dd, dw, ds, dr, std::acos(std::clamp(vdot(unit(a.d), V3{0, 1, 0}), -1.0, 1.0)), a.steps,
      b.steps));
  // The motion stays in the y-z plane exactly.
  CHECK(a.d.x == 0.0);
  CHECK(a.xs.x == 0.0);
  CHECK(std::fabs(vdot(a.xs, unit(a.d))) <= 1e-12 * vnorm(a.xs));
  // Agreement to the integrator's accuracy.
  CHECK(dd <= 3e-14);
  CHECK(ds <= 3e-5);
  CHECK(dr <= 5e-6);
  CHECK(dw <= 6e-6 * kSpin);
}

TEST_CASE(
    "contact 3d: under adams - a turning bonded pair in 3D takes about the steps of the same pair "
    "in 2D") {
  // The same planar motion (a bonded pair spinning rigidly about z, springs
  // loaded along t) in the 2D and in the 3D scene, 10 ps under adams. In 3D
  // the springs turn with the normal in their rates, so end_step's carry into
  // the tangent plane corrects only the integrator's error and is no
  // discontinuity: the solver must not restart after every step (it did
  // while the carry was the only turning, 85407 steps against 8).
  const ref::Material mat;
  const std::string terms = kNd + kSl + kRo, adams = "integrator: { kind: adams }\n";
  const double R = mat.R, w = 5e7;
  auto steps = [&](const std::string& domain) {
    const Scenario sc = parse_scenario(scenario(domain, terms) + adams, "<adams steps>");
    auto scene = Scene::build(compose(sc), false);
    const int D = scene->dimension();
    const double h = scene->profile().h_x() - 2e-9, dc = 2 * R + h;
    State& s = scene->state;
    s.resize(2, D);
    for (int q = 0; q < 2; ++q) {
      const double a = q == 0 ? -0.5 * dc : 0.5 * dc;  // along x about the centre
      s.x[q] = 0.5 * kL + a;
      s.y[q] = 0.5e-6;
      s.vy[q] = w * a;  // Omega z x (a, 0, 0) = (0, w a, 0)
      s.omega[q] = w;
    }
    fresh_contacts(*scene);
    REQUIRE(scene->contacts().size() == 1);
    const ContactGeom g = scene->profile().contact()->geometry(h);
    const double F_crit = kMuF * std::fabs(g.F_ne + 2 * mat.F_C()), k_T = 8 * mat.G_star() * g.a;
    // t = (-n_y, n_x) = +y for n = +x: the springs along +y.
    const double xs = 0.3 * F_crit / k_T, xr = 0.5 * kThetaCrit * mat.R_star();
    const std::size_t o = scene->contacts()[0].offset;
    if (D == 2) {
      scene->history[o] = xs;
      scene->history[o + 1] = xr;
    } else {
      store3(scene->history, o, {0, xs, 0});
      store3(scene->history, o + 3, {0, xr, 0});
    }
    auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
    in->advance_to(*scene, 0.01e-9);
    return in->steps();
  };
  const std::uint64_t s2 = steps(kBox2), s3 = steps(kBox3);
  MESSAGE(fmt::format("adams steps over 10 ps: {} in 2D, {} in 3D", s2, s3));
  CHECK(s3 <= 3 * s2 + 20);
}

TEST_CASE(
    "contact 3d: a pair in the z = 0 plane spinning about z gives the 2D scene's forces - torques "
    "and history rates") {
  const Terms T{"nd+sliding+rolling", kNd + kSl + kRo, true, 0, 3, -1, 6};
  auto s3 = scene3(T.yaml);
  auto s2 = test::scene_from(scenario(kBox2, T.yaml));
  REQUIRE(s3->dimension() == 3);
  REQUIRE(s2->dimension() == 2);
  REQUIRE(s2->history_size() == 2);
  REQUIRE(s3->history_size() == 6);
  const double R = s3->medium().R_p, h_x = s3->profile().h_x();
  REQUIRE(s2->profile().h_x() == h_x);
  Rng rng(2);
  double worst_F = 0, worst_M = 0, worst_rate = 0, worst_proj = 0;
  int off_plane = 0;
  for (int k = 0; k < 200; ++k) {
    const double phi = rng.u(0, 6.283185307179586), h = h_x - rng.u(0.02e-9, 6e-9);
    const double xi_s = rng.u(-2e-9, 2e-9), xi_r = rng.u(-5e-10, 5e-10);
    // Half the samples astride the periodic face x = 0.
    const double x0 = k % 2 ? rng.u(0.3, 0.7) * kL : rng.u(-60e-9, 60e-9), y0 = 0.5e-6;
    const double c = std::cos(phi), s = std::sin(phi), r = 2 * R + h;
    double vx[2], vy[2], w[2];
    for (int q = 0; q < 2; ++q) {
      vx[q] = rng.u(-0.5, 0.5);
      vy[q] = rng.u(-0.5, 0.5);
      w[q] = rng.u(-1e7, 1e7);
    }
    State& a = s2->state;
    State& b = s3->state;
    a.resize(2, 2);
    b.resize(2, 3);
    const double xs[2] = {wrap(x0, kL), wrap(x0 + r * c, kL)}, ys[2] = {y0, y0 + r * s};
    for (int q = 0; q < 2; ++q) {
      a.x[q] = b.x[q] = xs[q];
      a.y[q] = b.y[q] = ys[q];
      a.vx[q] = b.vx[q] = vx[q];
      a.vy[q] = b.vy[q] = vy[q];
      a.omega[q] = b.omega[q] = w[q];
      b.z[q] = 0;
    }
    s2->end_step();
    s3->end_step();
    REQUIRE(s2->contacts().size() == 1);
    REQUIRE(s3->contacts().size() == 1);
    const std::size_t o2 = s2->contacts()[0].offset, o3 = s3->contacts()[0].offset;
    // t = (-n_y, n_x) of the 2D model, from the scene's own n.
    double dx, dy;
    s2->separation(a, 0, 1, dx, dy);
    const double rr = std::hypot(dx, dy);
    const V3 t{-dy / rr, dx / rr, 0};
    s2->history[o2] = xi_s;
    s2->history[o2 + 1] = xi_r;
    store3(s3->history, o3, xi_s * t);
    store3(s3->history, o3 + 3, xi_r * t);
    Forces f2, f3;
    std::vector<double> r2(s2->history.size()), r3(s3->history.size());
    s2->compute(a, s2->history.data(), f2, r2.data());
    s3->compute(b, s3->history.data(), f3, r3.data());
    const double Fs = std::fabs(f2.fx[0]) + std::fabs(f2.fy[0]) + 1e-12;
    const double Ms = std::fabs(f2.torque[0]) + std::fabs(f2.torque[1]) + 1e-12 * R;
    const double vs = std::fabs(vx[0]) + std::fabs(vx[1]) + std::fabs(vy[0]) + std::fabs(vy[1]) +
                      R * (std::fabs(w[0]) + std::fabs(w[1]));
    for (int q = 0; q < 2; ++q) {
      worst_F = std::max(
          {worst_F, std::fabs(f3.fx[q] - f2.fx[q]) / Fs, std::fabs(f3.fy[q] - f2.fy[q]) / Fs});
      worst_M = std::max(worst_M, std::fabs(f3.torque[q] - f2.torque[q]) / Ms);
      // Nothing out of the plane, exactly.
      off_plane += f3.fz[q] != 0 || f3.torque_x[q] != 0 || f3.torque_y[q] != 0;
    }
    // The 3D rates along t are the 2D scalars; their normal part only turns
    // the springs with the normal (in 2D the component along t turns with t).
    worst_rate = std::max({worst_rate, std::fabs(vdot(load3(r3, o3), t) - r2[o2]) / vs,
                           std::fabs(vdot(load3(r3, o3 + 3), t) - r2[o2 + 1]) / vs});
    // end_step's projection onto the limits, in both.
    s2->end_step();
    s3->end_step();
    const std::size_t p2 = s2->contacts()[0].offset, p3 = s3->contacts()[0].offset;
    worst_proj = std::max({worst_proj, vnorm(load3(s3->history, p3) - s2->history[p2] * t) / 2e-9,
                           vnorm(load3(s3->history, p3 + 3) - s2->history[p2 + 1] * t) / 5e-10});
  }
  MESSAGE(
      fmt::format("3D vs 2D: forces {:.2e}, torques {:.2e}, rates {:.2e}, projected springs "
                  "{:.2e} (relative)",
                  worst_F, worst_M, worst_rate, worst_proj));
  CHECK(off_plane == 0);
  // A handful of roundings.
  CHECK(worst_F <= 1e-14);
  CHECK(worst_M <= 1e-14);
  CHECK(worst_rate <= 1e-14);
  CHECK(worst_proj <= 1e-14);
}

TEST_CASE(
    "contact 3d: the twist couple is k_Q Omega_T t - k_Q = (1/2) (8 G* a) a^2 - up to its cap") {
  const ref::Material mat;
  for (const Terms* T : {&kSets[3], &kSets[4]}) {
    CAPTURE(T->name);
    auto scene = scene3(T->yaml);
    Rng rng(17);
    for (double sign : {1.0, -1.0}) {
      Pair p = random_pair(*scene, rng);
      // A common spin about n (a rigid rotation about the line of centres)
      // and a relative one, Omega_T = (Omega_i - Omega_j) . n = w.
      const double w = sign * 1e6, wc = rng.u(-1e7, 1e7);
      p.i.v = p.j.v = V3{};
      place_pair(*scene, p);
      p.i.w = (wc + 0.5 * w) * p.n;  // along the scene's n
      p.j.w = (wc - 0.5 * w) * p.n;
      put(scene->state, 0, p.i);
      put(scene->state, 1, p.j);
      fresh_contacts(*scene);
      REQUIRE(scene->contacts().size() == 1);
      const std::size_t off = scene->contacts()[0].offset + T->tw;
      // The closed form from the material: G* = G / (2 (2 - nu)), a from the
      // contact model at this h.
      const ContactGeom g = scene->profile().contact()->geometry(p.h);
      const double G = mat.E / (2 * (1 + mat.nu)), G_star = G / (2 * (2 - mat.nu));
      const double k_Q = 0.5 * (8 * G_star * g.a) * g.a * g.a;
      const double M_crit = 2.0 / 3.0 * g.a * kMuF * std::fabs(g.F_ne + 2 * mat.F_C());
      const double t_cap = M_crit / (k_Q * std::fabs(w));
      // About 60 steps to the cap, 120 in all.
      const double dt = t_cap / 60.3;
      for (int step = 0; step <= 120; ++step) {
        Forces f;
        std::vector<double> rate(scene->history.size());
        scene->compute(scene->state, scene->history.data(), f, rate.data());
        const double t = step * dt;
        const double M_ref = std::min(k_Q * std::fabs(w) * t, M_crit);
        CAPTURE(step);
        // The couple on i opposes the relative twist; j's is opposite.
        const V3 Mi = torque(f, 0), Mj = torque(f, 1);
        CHECK(vnorm(Mi - (-sign * M_ref) * p.n) <= 1e-12 * M_crit + 1e-14 * M_ref);
        CHECK(vnorm(Mj - (sign * M_ref) * p.n) <= 1e-12 * M_crit + 1e-14 * M_ref);
        // Before the cap the angle grows at Omega_T, at the cap not at all.
        if (k_Q * std::fabs(w) * (t + dt) < M_crit * (1 - 1e-9))
          CHECK(rate[off] == doctest::Approx(w).epsilon(1e-14));
        if (k_Q * std::fabs(w) * t > M_crit * (1 + 1e-9)) CHECK(rate[off] == 0.0);
        for (std::size_t q = 0; q < rate.size(); ++q) scene->history[q] += dt * rate[q];
        scene->end_step();
      }
    }
  }
}

TEST_CASE("contact 3d: a 2D scenario naming twisting is refused at interactions.twisting") {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Validation composes the scenario, so the file is refused as it is read ...
  const std::string read =
      message([] { parse_scenario(scenario(kBox2, kSl + kTw), "<2d twist>"); });
  CAPTURE(read);
  CHECK(read.find("interactions.twisting") != std::string::npos);
  CHECK(read.find("3D only") != std::string::npos);
  // ... and compose refuses it on its own: the 2D scenario given the
  // interactions of a valid 3D one.
  Scenario sc = parse_scenario(scenario(kBox2, kSl), "<2d>");
  sc.interactions = parse_scenario(scenario(kBox3, kSl + kTw), "<3d twist>").interactions;
  REQUIRE(sc.interactions.back().first == "twisting");
  const std::string composed = message([&] { compose(sc); });
  CAPTURE(composed);
  CHECK(composed.find("interactions.twisting") != std::string::npos);
  // The same terms in 3D compose.
  CHECK_NOTHROW(compose(parse_scenario(scenario(kBox3, kSl + kTw), "<3d twist>")));
}

namespace {

// MODEL.md §1 defaults for the fluid and walls; a 1.2 x 0.6 x 1.2 um cell at
// G = 1e6 s^-1, phi = 0.12: 198 spheres.
constexpr double kEta = 1.0e-3, kF0 = 2e8, kDelta0 = 3e-10;
constexpr double kCL = 1.2e-6, kCH = 0.6e-6, kCW = 1.2e-6, kG = 1e6;
const std::string kPairAll = kNormal + kNd + kSl + kRo + kTw;
std::string cell_scenario(const std::string& terms) {
  return "scenario: cell_3d\nseed: 9\n" + kMaterial +
         "domain: { kind: shear_cell_3d, L: 1.2e-6, H: 0.6e-6, W: 1.2e-6, phi: 0.12, G: 1e6 }\n"
         "interactions:\n" +
         terms + "integrator: { kind: verlet, dt: 1e-10 }\n";
}

// One pair's forces and couples, from a two-particle scene with the pair terms
// only (and the pair's history when it is a contact).
struct PairPart {
  std::size_t i, j;
  V3 Fi, Fj, Mi, Mj, d;
  bool contact;
};

std::vector<PairPart> pair_parts(const Scene& full, Scene& probe) {
  const State& s = full.state;
  const std::size_t n = s.size(), hs = static_cast<std::size_t>(full.history_size());
  const double R = full.medium().R_p, r_max = 2 * R + full.profile().range();
  std::vector<PairPart> out;
  for (std::size_t i0 = 0; i0 < n; ++i0)
    for (std::size_t j0 = i0 + 1; j0 < n; ++j0) {
      if (vnorm(nearest(pos(s, i0), pos(s, j0), kCL, kCW)) >= r_max) continue;
      // The pair in the scene's order when it is a contact.
      std::size_t i = i0, j = j0;
      std::vector<Contact> contact;
      std::vector<double> hist;
      for (const Contact& c : full.contacts())
        if ((c.i == i0 && c.j == j0) || (c.i == j0 && c.j == i0)) {
          i = c.i;
          j = c.j;
          contact.push_back({0, 1, 0});
          hist.assign(full.history.begin() + static_cast<std::ptrdiff_t>(c.offset),
                      full.history.begin() + static_cast<std::ptrdiff_t>(c.offset + hs));
        }
      State& p = probe.state;
      p.resize(2, 3);
      for (int k = 0; k < 2; ++k) {
        const std::size_t q = k == 0 ? i : j;
        p.x[k] = s.x[q];
        p.y[k] = s.y[q];
        p.z[k] = s.z[q];
        p.vx[k] = s.vx[q];
        p.vy[k] = s.vy[q];
        p.vz[k] = s.vz[q];
        p.omega_x[k] = s.omega_x[q];
        p.omega_y[k] = s.omega_y[q];
        p.omega[k] = s.omega[q];
      }
      probe.restore_contacts(contact, hist);
      Forces f;
      probe.compute(p, probe.history.data(), f, nullptr);
      out.push_back({i, j, force(f, 0), force(f, 1), torque(f, 0), torque(f, 1),
                     nearest(pos(s, i), pos(s, j), kCL, kCW), !contact.empty()});
    }
  return out;
}

struct BalanceResult {
  double force = 0, parts = 0, moment = 0;  // worst error over its bound
  double bound = 0;                         // the round-off bound of the total force, N
  double wall = 0, drag = 0, pair_contact = 0, contact_couple = 0, L_shift = 0;
  double L_bound = 0;  // eps times the round-off scale of the angular momentum, N m
  std::size_t contacts = 0, straddling = 0;
};

// The balances of the full cell at its current state: the scene's forces
// against the test's drag (eq 5), fluid torque (eq 6) and wall forces (eq 20)
// plus the pair parts.
BalanceResult balance(const Scene& full, Scene& probe) {
  const State& s = full.state;
  const std::size_t n = s.size();
  const double R = full.medium().R_p;
  const double c_v = 6 * ref::PI * kEta * R, c_w = ref::PI * kEta * 8 * R * R * R;
  Forces F;
  full.compute(s, full.history.data(), F, nullptr);
  std::vector<V3> ext(n), ext_torque(n), pairF(n);
  // Per particle: the magnitudes of the force and torque terms summed into
  // it, and their number (the round-off scales).
  std::vector<double> mag(n), magM(n), terms(n, 4);
  BalanceResult out;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = kG * (s.y[i] - R);
    const V3 drag = c_v * (V3{u, 0, 0} - V3{s.vx[i], s.vy[i], s.vz[i]});
    const double wb = ref::PI * R * kF0 * kDelta0 * std::exp(-(s.y[i] - R) / kDelta0);
    const double wt = -ref::PI * R * kF0 * kDelta0 * std::exp(-(kCH - s.y[i] - R) / kDelta0);
    ext[i] = drag + V3{0, wb + wt, 0};
    ext_torque[i] = c_w * (V3{0, 0, -0.5 * kG} - V3{s.omega_x[i], s.omega_y[i], s.omega[i]});
    // The drag formula's own rounding is c (|u| + |v|).
    mag[i] = vnorm(drag) + std::fabs(wb) + std::fabs(wt) +
             c_v * (std::fabs(u) + std::fabs(s.vx[i]) + std::fabs(s.vy[i]) + std::fabs(s.vz[i]));
    magM[i] =
        vnorm(ext_torque[i]) + c_w * (0.5 * kG + vnorm(V3{s.omega_x[i], s.omega_y[i], s.omega[i]}));
    out.wall += std::fabs(wb) + std::fabs(wt);
    out.drag += vnorm(drag);
  }
  const std::vector<PairPart> parts = pair_parts(full, probe);
  V3 L_shift;  // what the periodic images add: (r_j - r_i - d) x F_j per pair
  double shift_scale = 0;
  for (const PairPart& p : parts) {
    pairF[p.i] = pairF[p.i] + p.Fi;
    pairF[p.j] = pairF[p.j] + p.Fj;
    mag[p.i] += vnorm(p.Fi);
    mag[p.j] += vnorm(p.Fj);
    magM[p.i] += vnorm(p.Mi);
    magM[p.j] += vnorm(p.Mj);
    terms[p.i] += 1;
    terms[p.j] += 1;
    const V3 shift = (pos(s, p.j) - pos(s, p.i)) - p.d;
    if (vnorm(shift) > 0) ++out.straddling;
    L_shift = L_shift + vcross(shift, p.Fj);
    shift_scale += vnorm(shift) * vnorm(p.Fj);
    if (p.contact) {
      out.pair_contact += vnorm(p.Fi);
      out.contact_couple += vnorm(p.Mi) + vnorm(p.Mj);
      ++out.contacts;
    }
  }
  REQUIRE(out.contacts == full.contacts().size());
  out.L_shift = vnorm(L_shift);
  // sum (r_i - O) x F_i^pair + M_i^pair from the scene's forces less the
  // test's external ones, about the cell's centre.
  const V3 O{0.5 * kCL, 0.5 * kCH, 0.5 * kCW};
  V3 L;
  long double sx = 0, sy = 0, sz = 0;
  double L_scale = shift_scale;
  for (std::size_t i = 0; i < n; ++i) {
    const V3 Fi = force(F, i), Mi = torque(F, i);
    sx += static_cast<long double>(Fi.x) - ext[i].x;
    sy += static_cast<long double>(Fi.y) - ext[i].y;
    sz += static_cast<long double>(Fi.z) - ext[i].z;
    // Each addition into particle i rounds by eps/2 (per component) of a
    // partial sum bounded by mag[i]; the drag and wall formulas here and in
    // the plug-ins differ by a few roundings.
    const double b = terms[i] * eps * mag[i];
    out.bound += b;
    // The pair parts add up to the scene's force on i.
    out.parts = std::max(out.parts, vnorm(Fi - ext[i] - pairF[i]) / b);
    const V3 a = pos(s, i) - O;
    L = L + vcross(a, Fi - ext[i]) + (Mi - ext_torque[i]);
    L_scale += vnorm(a) * terms[i] * mag[i] + terms[i] * magM[i];
  }
  out.force = std::max({std::fabs(static_cast<double>(sx)), std::fabs(static_cast<double>(sy)),
                        std::fabs(static_cast<double>(sz))}) /
              out.bound;
  out.L_bound = eps * L_scale;
  out.moment = vnorm(L - L_shift) / out.L_bound;
  return out;
}

}  // namespace

TEST_CASE(
    "contact 3d: in a sheared cell with walls and every plug-in - the total force is drag plus "
    "walls and the pair forces carry no angular momentum") {
  const Scenario sc =
      parse_scenario(cell_scenario(kPairAll + "  hydration_wall:     { F0: 2e8, delta0: 3e-10 }\n"
                                              "  stokes_drag:        {}\n"
                                              "  fluid_torque:       {}\n"),
                     "<cell_3d>");
  auto scene = Scene::build(compose(sc));
  auto probe = Scene::build(compose(parse_scenario(cell_scenario(kPairAll), "<probe>")), false);
  State& s = scene->state;
  const std::size_t n = s.size();
  REQUIRE(n == 198);
  REQUIRE(scene->dimension() == 3);
  REQUIRE(scene->history_size() == 7);
  const double R = scene->medium().R_p, h_x = scene->profile().h_x();
  Rng rng(31);
  auto clear_of_others = [&](std::size_t q, std::size_t skip) {
    for (std::size_t o = 0; o < n; ++o)
      if (o != q && o != skip && vnorm(nearest(pos(s, q), pos(s, o), kCL, kCW)) < 2 * R + 1e-9)
        return false;
    return true;
  };
  // Four spheres pressed against the walls (gaps 0.3 ... 1.5 nm): the lowest
  // two moved down, the highest two up, where no other sphere is in the way.
  std::vector<std::size_t> by_y(n);
  for (std::size_t q = 0; q < n; ++q) by_y[q] = q;
  std::sort(by_y.begin(), by_y.end(),
            [&](std::size_t a, std::size_t b) { return s.y[a] < s.y[b]; });
  std::vector<char> used(n, 0);
  const double gaps[4] = {0.3e-9, 1.0e-9, 0.5e-9, 1.5e-9};
  for (int k = 0; k < 4; ++k) {
    const std::size_t q = k < 2 ? by_y[k] : by_y[n - 1 - (k - 2)];
    const double y_old = s.y[q];
    s.y[q] = k < 2 ? R + gaps[k] : kCH - R - gaps[k];
    if (!clear_of_others(q, q)) s.y[q] = y_old;
    used[q] = 1;
  }
  // Twelve bonded pairs: sphere j moved next to sphere i along a random n
  // (h = h_x - 0.1 ... 4 nm), clear of every other sphere and of the walls.
  int bonded = 0;
  for (std::size_t i = 0; i < n && bonded < 12; i += 7) {
    if (used[i]) continue;
    const std::size_t j = (i + 3) % n;
    if (used[j]) continue;
    const V3 old = pos(s, j);
    bool ok = false;
    for (int attempt = 0; attempt < 50 && !ok; ++attempt) {
      const V3 rj = pos(s, i) + (2 * R + h_x - rng.u(0.1e-9, 4e-9)) * rng.direction();
      s.x[j] = wrap(rj.x, kCL);
      s.y[j] = rj.y;
      s.z[j] = wrap(rj.z, kCW);
      ok = rj.y > R + 5e-9 && rj.y < kCH - R - 5e-9 && clear_of_others(j, i);
    }
    if (!ok) {
      s.x[j] = old.x;
      s.y[j] = old.y;
      s.z[j] = old.z;
      continue;
    }
    used[i] = used[j] = 1;
    ++bonded;
  }
  REQUIRE(bonded >= 8);
  // Velocities off the flow by up to 0.3 m/s, spins off the fluid's by up to 1e7 rad/s.
  for (std::size_t q = 0; q < n; ++q) {
    s.vx[q] = kG * (s.y[q] - R) + rng.u(-0.3, 0.3);
    s.vy[q] = rng.u(-0.3, 0.3);
    s.vz[q] = rng.u(-0.3, 0.3);
    s.omega_x[q] = rng.u(-1e7, 1e7);
    s.omega_y[q] = rng.u(-1e7, 1e7);
    s.omega[q] = -0.5 * kG + rng.u(-1e7, 1e7);
  }
  fresh_contacts(*scene);
  REQUIRE(scene->contacts().size() >= static_cast<std::size_t>(bonded));
  // Random springs in each contact's tangent plane.
  for (const Contact& c : scene->contacts()) {
    const V3 nn = unit(nearest(pos(s, c.i), pos(s, c.j), kCL, kCW));
    const Springs sp = random_springs(nn, rng);
    write_springs(*scene, kSets[4], c.offset, sp);
  }

  auto report = [&](const BalanceResult& b, const char* when) {
    MESSAGE(fmt::format(
        "{}: |sum F - drag - walls| = {:.3f} of its round-off bound ({:.2e} N), pair parts "
        "{:.3f}; |sum r x F + M| of the pair terms = {:.3f} eps of its scale (the images' share "
        "{:.2e} N m); wall forces {:.2e} N, drag {:.2e} N, contact forces {:.2e} N, contact "
        "couples {:.2e} N m; {} contacts, {} pairs across a periodic face",
        when, b.force, b.bound, b.parts, b.moment, b.L_shift, b.wall, b.drag, b.pair_contact,
        b.contact_couple, b.contacts, b.straddling));
    CHECK(b.force <= 1.0);
    CHECK(b.parts <= 1.0);
    CHECK(b.moment <= 4.0);
    // What was balanced is far above the bounds.
    CHECK(b.wall > 1e6 * b.bound);
    CHECK(b.drag > 1e6 * b.bound);
    CHECK(b.pair_contact > 1e6 * b.bound);
    CHECK(b.contact_couple > 1e6 * b.L_bound);
    CHECK(b.contacts > 0);
  };
  const BalanceResult b0 = balance(*scene, *probe);
  report(b0, "initial");
  CHECK(b0.straddling > 0);
  // 300 steps of velocity Verlet (30 ns): the springs now the code's own.
  auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
  in->advance_to(*scene, 300 * 1e-10);
  const BalanceResult b1 = balance(*scene, *probe);
  report(b1, "after 300 steps");
  // Every spring in its contact's tangent plane, the rolling and twisting ones
  // within their limits.
  const ref::Material mat;
  for (const Contact& c : scene->contacts()) {
    const V3 d = nearest(pos(s, c.i), pos(s, c.j), kCL, kCW), nn = unit(d);
    const V3 xs = load3(scene->history, c.offset), xr = load3(scene->history, c.offset + 3);
    CHECK(std::fabs(vdot(xs, nn)) <= 1e-12 * vnorm(xs) + 1e-30);
    CHECK(std::fabs(vdot(xr, nn)) <= 1e-12 * vnorm(xr) + 1e-30);
    CHECK(vnorm(xr) <= kThetaCrit * mat.R_star() * (1 + 4 * eps));
    const ContactGeom g = scene->profile().contact()->geometry(vnorm(d) - 2 * R);
    const double k_Q = 0.5 * 8 * mat.G_star() * g.a * g.a * g.a;
    const double M_crit = 2.0 / 3.0 * g.a * kMuF * std::fabs(g.F_ne + 2 * mat.F_C());
    CHECK(std::fabs(scene->history[c.offset + 6]) <= M_crit / k_Q * (1 + 1e-12));
  }
}
