// Conservation laws of the pair loop (MODEL.md §5 "checks that any
// implementation must pass"): for every pair term alone and all together,
// f_i = -f_j and sum (r x f) + torques = 0 to round-off, at random orientations,
// separations on both sides of h_x, velocities, spins and histories; a rigidly
// rotating bonded pair has v_s = v_L = 0, hence no tangential force and no
// rolling couple; a pair across the periodic boundary feels what the same pair
// feels in the middle of the cell.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "tests/reference/contact_closed_forms.hpp"

using namespace coagulum;
namespace ref = coagulum::test::ref;

namespace {

const std::string vdw = "  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }\n";
const std::string edl = "  edl: { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }\n";
const std::string jkr = "  jkr_shifted: {}\n";
const std::string nd = "  normal_dissipation: { alpha_f: 0.34 }\n";
const std::string sl = "  sliding: { mu_f: 0.3, alpha_t: 0.34 }\n";
const std::string ro = "  rolling: { theta_crit: 0.01 }\n";

// A composition, and the scale of each history slot in file order (sliding:
// stretches of ~nm, so that the Coulomb limit is reached in part of the
// samples; rolling: up to 2 xi_crit).
struct TermSet {
  std::string name, interactions;
  std::vector<double> history_scale;
  bool contact;
};

const std::vector<TermSet> compositions = {
    {"vdw", vdw, {}, false},
    {"edl", edl, {}, false},
    {"vdw+edl", vdw + edl, {}, false},
    {"jkr_shifted (unshifted)", jkr, {}, true},
    {"vdw+edl+jkr_shifted", vdw + edl + jkr, {}, true},
    {"+normal_dissipation", vdw + edl + jkr + nd, {}, true},
    {"+sliding", vdw + edl + jkr + sl, {1e-9}, true},
    {"+rolling", vdw + edl + jkr + ro, {5e-10}, true},
    {"all", vdw + edl + jkr + nd + sl + ro, {1e-9, 5e-10}, true},
};

struct Sampler {
  std::mt19937_64 rng{20240613};
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
};

// Random motion of the two particles.
void randomize_motion(State& s, Sampler& r) {
  for (int k = 0; k < 2; ++k) {
    s.vx[k] = r.u(-0.5, 0.5);
    s.vy[k] = r.u(-0.5, 0.5);
    s.omega[k] = r.u(-1e7, 1e7);
  }
}

// Puts s into the scene, creates the contacts and fills their history.
void set_history(Scene& scene, const State& s, const std::vector<double>& scale, Sampler& r) {
  scene.state = s;
  scene.end_step();
  REQUIRE(static_cast<std::size_t>(scene.history_size()) == scale.size());
  for (const Contact& c : scene.contacts())
    for (std::size_t k = 0; k < scale.size(); ++k)
      scene.history[c.offset + k] = r.u(-2, 2) * scale[k];
}

// A separation on either side of h_x.
double random_h(const Scene& scene, bool contact, Sampler& r) {
  if (!contact) return std::exp(r.u(std::log(0.3e-9), std::log(29e-9)));  // vdw, edl: h > 0
  return scene.profile().h_x() + r.u(-6e-9, 6e-9);
}

}  // namespace

TEST_CASE(
    "pair terms: f_i = -f_j and angular momentum balance for each term alone and all together") {
  const ref::Material mat;
  for (const TermSet& comp : compositions) {
    CAPTURE(comp.name);
    auto scene = ref::free_scene(comp.interactions);
    Sampler r;
    int in_contact = 0, with_torque = 0, outside = 0;
    for (int sample = 0; sample < 400; ++sample) {
      const double h = random_h(*scene, comp.contact, r);
      State s = ref::pair_state(r.u(-mat.R, mat.R), r.u(-mat.R, mat.R), 2 * mat.R + h,
                                r.u(0, 2 * ref::PI));
      randomize_motion(s, r);
      set_history(*scene, s, comp.history_scale, r);
      Forces f;
      std::vector<double> rate(scene->history.size());
      scene->compute(scene->state, scene->history.data(), f, rate.data());
      CAPTURE(h);
      const double F = std::hypot(f.fx[0], f.fy[0]);
      if (h < scene->profile().h_x())
        ++in_contact;
      else
        ++outside;
      if (f.torque[0] != 0.0 || f.torque[1] != 0.0) ++with_torque;
      // Newton's third law: the loop adds the same pair force to i and
      // subtracts it from j, so the sum is exact; allow 4 roundings anyway.
      CHECK(std::fabs(f.fx[0] + f.fx[1]) <= 4 * ref::eps * F);
      CHECK(std::fabs(f.fy[0] + f.fy[1]) <= 4 * ref::eps * F);
      // Angular momentum about the origin. Every term of the sum is of size at
      // most S; forming them and the code's lever r/2 and direction n costs a
      // few tens of roundings, so 1e-14 S (~45 eps) is round-off. A lever off
      // by h/2 (R_p instead of r/2) leaves ~1e-3 S.
      const double terms[] = {s.x[0] * f.fy[0],  -s.y[0] * f.fx[0], s.x[1] * f.fy[1],
                              -s.y[1] * f.fx[1], f.torque[0],       f.torque[1]};
      double L = 0, S = 0;
      for (double t : terms) {
        L += t;
        S += std::fabs(t);
      }
      CHECK(std::fabs(L) <= 1e-14 * S);
    }
    // Both sides of h_x were sampled, and the tangential terms were active.
    CHECK(outside > 50);
    if (comp.contact) CHECK(in_contact > 50);
    if (!comp.history_scale.empty()) CHECK(with_torque == in_contact);
  }
}

TEST_CASE(
    "a bonded pair in rigid rotation has v_s = v_L = 0 and so no tangential force and no couple") {
  const ref::Material mat;
  for (const TermSet& comp : {compositions[5], compositions[6], compositions[7], compositions[8]}) {
    CAPTURE(comp.name);
    auto scene = ref::free_scene(comp.interactions);
    const double h_x = scene->profile().h_x();
    Sampler r;
    for (int sample = 0; sample < 200; ++sample) {
      const double h = h_x - r.u(0.01e-9, 6e-9);
      const double cx = r.u(-mat.R, mat.R), cy = r.u(-mat.R, mat.R), theta = r.u(0, 2 * ref::PI);
      const double rr = 2 * mat.R + h;
      State s;
      s.resize(2);
      s.x[0] = cx - 0.5 * rr * std::cos(theta);
      s.y[0] = cy - 0.5 * rr * std::sin(theta);
      s.x[1] = cx + 0.5 * rr * std::cos(theta);
      s.y[1] = cy + 0.5 * rr * std::sin(theta);
      const double W = r.u(-1e7, 1e7);
      const double Vx = sample % 2 ? r.u(-0.3, 0.3) : 0.0, Vy = sample % 2 ? r.u(-0.3, 0.3) : 0.0;
      for (int k = 0; k < 2; ++k) {  // v = V + Omega z x (p - c), spin Omega
        s.vx[k] = Vx - W * (s.y[k] - cy);
        s.vy[k] = Vy + W * (s.x[k] - cx);
        s.omega[k] = W;
      }
      State rest = s;
      rest.vx.setZero();
      rest.vy.setZero();
      rest.omega.setZero();

      // Zero history (a fresh contact): forces as at rest, no torque.
      scene->state = s;
      scene->end_step();
      REQUIRE(scene->contacts().size() == 1);
      // The pair (0, 1) keeps its history from the previous sample: reset it.
      std::fill(scene->history.begin(), scene->history.end(), 0.0);
      Forces f, f0;
      std::vector<double> rate(scene->history.size(), -1.0);
      scene->compute(s, scene->history.data(), f, rate.data());
      scene->compute(rest, scene->history.data(), f0, nullptr);
      // Round-off of the contact-point velocities: v and the levers are formed
      // from positions of size |c| + r and speeds |V| + |W| (|c| + r); a few
      // tens of roundings of that speed.
      const double v_scale = std::hypot(Vx, Vy) + std::fabs(W) * (std::hypot(cx, cy) + rr);
      const double tol_v = 64 * ref::eps * v_scale;
      for (double q : rate) CHECK(std::fabs(q) <= tol_v);  // v_s and v_L
      // The damping that such a residual velocity can cause:
      // eta <= alpha sqrt(m* 4/3 E* a), a from the reference JKR branch.
      const double x = mat.x_of_delta(mat.delta_lim() + (h_x - h));
      const double tol_F = mat.eta_N(0.34, x) * tol_v;
      CAPTURE(h);
      CHECK(std::fabs(f.fx[0] - f0.fx[0]) <= tol_F);
      CHECK(std::fabs(f.fy[0] - f0.fy[0]) <= tol_F);
      CHECK(f0.torque[0] == 0.0);
      CHECK(std::fabs(f.torque[0]) <= 0.5 * rr * tol_F);
      CHECK(std::fabs(f.torque[1]) <= 0.5 * rr * tol_F);

      // With a stretched history the springs act, but do not stretch further.
      if (scene->history_size() > 0) {
        for (double& q : scene->history) q = r.u(-1, 1) * 2e-10;
        scene->compute(s, scene->history.data(), f, rate.data());
        for (double q : rate) CHECK(std::fabs(q) <= tol_v);
      }

      // Controls, the same geometry in non-rigid motion (slow enough to stick):
      // orbiting without spin slips at v_s = -W r; opposite spins roll at
      // v_L = -R* (W - (-W)).
      const bool has_sliding = comp.interactions.find("sliding") != std::string::npos;
      const bool has_rolling = comp.interactions.find("rolling") != std::string::npos;
      const double Wc = 1e-2 * W;
      State orbit = rest, roll = rest;
      for (int k = 0; k < 2; ++k) {
        orbit.vx[k] = -Wc * (s.y[k] - cy);
        orbit.vy[k] = Wc * (s.x[k] - cx);
      }
      roll.omega[0] = Wc;
      roll.omega[1] = -Wc;
      for (const State* c : {&orbit, &roll}) {
        scene->state = *c;
        scene->end_step();
        std::fill(scene->history.begin(), scene->history.end(), 0.0);
        scene->compute(*c, scene->history.data(), f, rate.data());
        const bool orbiting = c == &orbit;
        if (has_sliding)
          CHECK(rate[0] == doctest::Approx(orbiting ? -Wc * rr : 0.0).epsilon(1e-12));
        if (has_rolling)
          CHECK(rate[has_sliding ? 1 : 0] ==
                doctest::Approx(orbiting ? 0.0 : -2 * mat.R_star() * Wc).epsilon(1e-12));
        if (has_sliding && orbiting) CHECK(f.torque[0] != 0.0);
      }
    }
  }
}

TEST_CASE("a pair across the periodic boundary feels what the same pair feels mid-cell") {
  const ref::Material mat;
  const double L = 12.5e-6, H = 0.5 * L;
  auto scene = test::scene_from(
      "scenario: t\nmaterial: {}\nfluid: {}\n"
      "domain: { kind: shear_cell_2d, L: 12.5e-6, phi: 0.1, G: 6.4e4 }\ninteractions:\n" +
      compositions[8].interactions);
  auto wrap = [&](double x) { return x < 0 ? x + L : (x >= L ? x - L : x); };
  Sampler r;
  int straddling_contacts = 0;
  for (int sample = 0; sample < 300; ++sample) {
    const double h = scene->profile().h_x() + r.u(-6e-9, 6e-9);
    const double rr = 2 * mat.R + h;
    double theta;
    do theta = r.u(0, 2 * ref::PI);
    while (std::fabs(std::cos(theta)) < 0.2);
    const double half_dx = 0.5 * rr * std::cos(theta), half_dy = 0.5 * rr * std::sin(theta);
    // Centre within 0.9 |half_dx| of x = 0: one particle on each side.
    const double xc = r.u(-0.9, 0.9) * std::fabs(half_dx), yc = 0.5 * H;
    State across;
    across.resize(2);
    across.x[0] = wrap(xc - half_dx);
    across.x[1] = wrap(xc + half_dx);
    across.y[0] = yc - half_dy;
    across.y[1] = yc + half_dy;
    randomize_motion(across, r);
    REQUIRE(std::fabs(across.x[1] - across.x[0]) > 0.5 * L);  // it does straddle
    State middle = across;
    middle.x[0] = 0.5 * L + xc - half_dx;
    middle.x[1] = 0.5 * L + xc + half_dx;

    const std::vector<double> hist = {r.u(-2, 2) * 1e-9, r.u(-2, 2) * 5e-10};
    auto evaluate = [&](const State& s, Forces& f, std::vector<double>& rate) {
      scene->state = s;
      scene->end_step();
      for (const Contact& c : scene->contacts())
        for (std::size_t k = 0; k < hist.size(); ++k) scene->history[c.offset + k] = hist[k];
      rate.assign(scene->history.size(), 0.0);
      scene->compute(s, scene->history.data(), f, rate.data());
      return scene->contacts().size();
    };
    Forces fa, fm;
    std::vector<double> ra, rm;
    const std::size_t na = evaluate(across, fa, ra), nm = evaluate(middle, fm, rm);
    CAPTURE(h);
    CHECK(na == nm);
    if (na == 1) ++straddling_contacts;
    // The images differ only in the rounding of the positions: |dx| is off by
    // a few ulp(L) ~ 4e-21 m. Pair stiffnesses are below 10 N/m (vdW at h_x,
    // JKR ~ F_C/delta_c = 0.34 N/m), so forces agree to ~4e-20 N; 1e-18 N
    // (1.4e-9 F_C) bounds that, torques by (r/2) times it. The direction n
    // turns by ~4e-14 rad, moving v_s by < 1e-13 m/s.
    for (int k = 0; k < 2; ++k) {
      CHECK(std::fabs(fa.fx[k] - fm.fx[k]) <= 1e-18);
      CHECK(std::fabs(fa.fy[k] - fm.fy[k]) <= 1e-18);
      CHECK(std::fabs(fa.torque[k] - fm.torque[k]) <= 0.5 * rr * 1e-18);
    }
    for (std::size_t q = 0; q < ra.size(); ++q) CHECK(std::fabs(ra[q] - rm[q]) <= 1e-12);
    // Not trivially zero.
    CHECK(std::hypot(fm.fx[0], fm.fy[0]) > 1e-3 * ref::Material().F_C() * 1e-3);
  }
  CHECK(straddling_contacts > 50);
}
