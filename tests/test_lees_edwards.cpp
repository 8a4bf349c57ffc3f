// lees_edwards_3d (MODEL.md §8): bulk shear with Lees-Edwards images. The
// physics of a pair is the same wherever it sits in the flow (a shift along
// the gradient adds a uniform velocity, which neither the drag relative to
// the flow nor the contact forces see), so a bonded pair straddling the
// moving y face must evolve exactly as the same pair in the middle of the
// box: same relative position, spins and contact history, step after step,
// while the images slide past each other many times.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "framework/analysis/analysis.hpp"
#include "framework/api/domain.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

constexpr double R = 50e-9, L = 0.6e-6, G = 1e6;

std::string scenario(const std::string& domain_kind, double phi) {
  return "scenario: le\nseed: 3\n"
         "material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }\n"
         "fluid: { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }\n"
         "domain: { kind: " +
         domain_kind + ", L: 0.6e-6, H: 0.6e-6, W: 0.6e-6, phi: " + std::to_string(phi) +
         ", G: 1e6 }\n"
         "interactions:\n"
         "  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }\n"
         "  edl: { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }\n"
         "  jkr_shifted: {}\n  normal_dissipation: {}\n  sliding: {}\n  rolling: {}\n"
         "  twisting: {}\n  stokes_drag: {}\n  fluid_torque: {}\n"
         "integrator: { kind: verlet, dt: 1e-10, drag: exact }\n"
         "run: { t_end: 1e-6 }\n";
}

// A bonded pair centred at height yc, its axis tilted off the gradient, each
// particle moving with the flow at its centre and spinning with the fluid.
void place_pair(Scene& s, double yc) {
  const double gap = s.profile().contact()->constants().h_primary_min;
  const double d = 2 * R + gap;
  const double ax = 0.3, ay = 0.9, az = 0.3, an = std::sqrt(ax * ax + ay * ay + az * az);
  State& st = s.state;
  st.resize(2, 3);
  for (int k = 0; k < 2; ++k) {
    const double sgn = k == 0 ? -0.5 : 0.5;
    st.x[k] = 0.3 * L + sgn * d * ax / an;
    st.y[k] = yc + sgn * d * ay / an;
    st.z[k] = 0.5 * L + sgn * d * az / an;
    double uy = 0;
    s.domain().fluid_velocity(st.x[k], st.y[k], st.vx[k], uy);
    st.omega[k] = s.domain().fluid_rotation();
  }
  // The particle above the face wrapped to the bottom, as a fresh scene
  // holds it: its image above the face is the partner.
  if (st.y[1] >= L) {
    st.y[1] -= L;
    st.vx[1] -= G * L;
  }
  s.end_step();
}

// The separation from 0 to 1 at the nearest image.
Box3::Vec separation(const Scene& s) {
  const State& st = s.state;
  return s.box3_at(st.t).separation({st.x[0], st.y[0], st.z[0]}, {st.x[1], st.y[1], st.z[1]});
}

}  // namespace

TEST_CASE("lees_edwards_3d: a bonded pair across the moving face evolves as one inside the box") {
  auto inside = test::scene_from(scenario("lees_edwards_3d", 0.01));
  auto across = test::scene_from(scenario("lees_edwards_3d", 0.01));
  place_pair(*inside, 0.5 * L);
  place_pair(*across, L);
  REQUIRE(inside->contacts().size() == 1);
  REQUIRE(across->contacts().size() == 1);
  REQUIRE(across->state.y[1] < 0.5 * L);  // the partner is an image across the face
  auto integrate = [](const std::string& yaml) {
    return compose(parse_scenario(yaml, "<test>")).integrator;
  };
  auto vi = integrate(scenario("lees_edwards_3d", 0.01));
  auto va = integrate(scenario("lees_edwards_3d", 0.01));
  // 2e-5 s: the images of the face slide past each other G L t / L = 20
  // times, and the pair turns over in the shear.
  const double t_end = 2e-5;
  const int checks = 200;
  double worst_d = 0, worst_w = 0, worst_h = 0, h_scale = 0;
  int face_crossings = 0;
  long last_side = std::lround(std::floor(across->state.y[0] / L));
  for (int c = 1; c <= checks; ++c) {
    const double t = t_end * c / checks;
    vi->advance_to(*inside, t);
    va->advance_to(*across, t);
    REQUIRE(inside->contacts().size() == 1);
    REQUIRE(across->contacts().size() == 1);
    // The aggregate search sees the bond across the face at the offset of now.
    const BondGeometry bonds{R, across->profile().h_x(), true, L, 3, across->box3_at(t)};
    const State& sa = across->state;
    REQUIRE(find_aggregates(sa.x, sa.y, sa.z, bonds).n_p == 2);
    const Box3::Vec di = separation(*inside), da = separation(*across);
    for (int k = 0; k < 3; ++k) worst_d = std::max(worst_d, std::fabs(di[k] - da[k]));
    const State &a = inside->state, &b = across->state;
    for (int k = 0; k < 2; ++k) {
      worst_w = std::max({worst_w, std::fabs(a.omega[k] - b.omega[k]),
                          std::fabs(a.omega_x[k] - b.omega_x[k]),
                          std::fabs(a.omega_y[k] - b.omega_y[k])});
    }
    REQUIRE(inside->history.size() == across->history.size());
    for (std::size_t k = 0; k < inside->history.size(); ++k) {
      worst_h = std::max(worst_h, std::fabs(inside->history[k] - across->history[k]));
      h_scale = std::max(h_scale, std::fabs(inside->history[k]));
    }
    const long side = std::lround(std::floor(b.y[0] / L));
    face_crossings += side != last_side;
    last_side = side;
  }
  const double slide = G * L * t_end / L;
  MESSAGE("image slides " << slide << ", face crossings of particle 0 " << face_crossings
                          << ", worst |d_in - d_across| " << worst_d << " m, spins " << worst_w
                          << " rad/s, history " << worst_h << " (scale " << h_scale << ")");
  CHECK(slide >= 10);
  // Rounding: positions near L carry 1e-16 L absolute error per operation.
  CHECK(worst_d < 1e-6 * R);
  CHECK(worst_w < 1e-6 * G);
  CHECK(h_scale > 0);
  CHECK(worst_h <= 1e-6 * h_scale);
}
