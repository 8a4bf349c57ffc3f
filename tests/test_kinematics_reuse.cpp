// The evaluation that follows end_step at the same state
// (Scene::end_step_and_compute, every step of the Verlet integrators) takes
// each contact's kinematics from end_step, which computed them to project
// the springs, instead of computing them again: the forces and history rates
// must be those of an evaluation that computes everything anew, bit for bit,
// in 2D and in 3D, on one thread and on two; and an evaluation at another
// state must not take what end_step found for a pair whose distance alone is
// unchanged.
#include <doctest/doctest.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <string>
#include <utility>
#include <vector>

#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

using namespace coagulum;

namespace {

// 637 discs at phi = 0.40, sheared at 1e7 s^-1 with every paper plug-in, so
// that contacts with springs form within the 100 steps; the 3D cell (about
// 1760 spheres) adds twisting and a low barrier.
const char* kCell = R"(scenario: reuse
seed: 5
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 5e-6, phi: 0.40, G: 1.0e7, min_gap: 1e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:                { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  hydration_wall:     { F0: 2e8, delta0: 3e-10 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:      { t_end: 1e-8, sample_dt: 1e-9 }
)";

bool same(const Forces& a, const Forces& b) {
  return (a.fx == b.fx).all() && (a.fy == b.fy).all() && (a.torque == b.torque).all() &&
         a.fz.size() == b.fz.size() && (a.fz == b.fz).all() && (a.torque_x == b.torque_x).all() &&
         (a.torque_y == b.torque_y).all();
}

}  // namespace

TEST_CASE(
    "kinematics reuse: the evaluation after end_step equals one computed anew - bit for bit") {
  const std::vector<std::vector<std::string>> cells{
      {},
      {"domain.kind=shear_cell_3d", "domain.L=1.6e-6", "domain.H=1.2e-6", "domain.W=1.2e-6",
       "interactions.edl.psi0=-0.010", "interactions.twisting={}"}};
  for (const int threads : {1, 2}) {
#ifdef _OPENMP
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
#else
    if (threads > 1) break;
#endif
    for (const auto& sets : cells) {
      CAPTURE(threads);
      CAPTURE(sets.size());
      const Scenario sc = parse_scenario(kCell, "<reuse>", sets);
      auto scene = Scene::build(compose(sc));
      auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
      const double dt = 1e-10;
      for (int k = 1; k <= 100; ++k) in->advance_to(*scene, k * dt);
      REQUIRE(scene->contacts().size() > 10);
      REQUIRE(!scene->history.empty());
      // The rates at this state, then a step of the history and end_step
      // with the evaluation that reuses its kinematics.
      Forces f0;
      std::vector<double> rate(scene->history.size());
      scene->compute(scene->state, scene->history.data(), f0, rate.data());
      Forces reused;
      scene->end_step_and_compute(reused, rate, dt);
      REQUIRE(scene->contacts().size() > 10);
      Forces anew;
      std::vector<double> rate_anew(scene->history.size(), -1.0);
      scene->compute(scene->state, scene->history.data(), anew, rate_anew.data());
      CHECK(same(reused, anew));
      CHECK(rate == rate_anew);
      // A contact turned half round about its centre (its two particles'
      // places swapped): the same distance, bit for bit, but the opposite
      // separation. The evaluation must see the new normal, as one with
      // nothing kept from end_step does.
      const Contact c = scene->contacts().front();
      State& st = scene->state;
      std::swap(st.x[c.i], st.x[c.j]);
      std::swap(st.y[c.i], st.y[c.j]);
      if (st.three_d()) std::swap(st.z[c.i], st.z[c.j]);
      Forces turned, fresh;
      std::vector<double> rate_turned(scene->history.size()), rate_fresh(scene->history.size());
      scene->compute(st, scene->history.data(), turned, rate_turned.data());
      scene->restore_contacts(scene->contacts(), scene->history);  // drops what end_step kept
      scene->compute(st, scene->history.data(), fresh, rate_fresh.data());
      CHECK(same(turned, fresh));
      CHECK(rate_turned == rate_fresh);
    }
#ifdef _OPENMP
    omp_set_num_threads(saved);
#endif
  }
}
