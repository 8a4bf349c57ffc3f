// The evaluation that follows end_step at the same state
// (Scene::end_step_and_compute, every step of the Verlet integrators) takes
// each contact's kinematics from end_step, which computed them to project
// the springs, instead of computing them again: the forces and history rates
// must be those of an evaluation that computes everything anew, bit for bit,
// in 2D and in 3D, on one thread and on two; and an evaluation at another
// state must not take what end_step found for a pair whose distance alone is
// unchanged.
#include <doctest/doctest.h>

#include <string>
#include <utility>
#include <vector>

#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"
#include "tests/run_support.hpp"

using namespace coagulum;

TEST_CASE(
    "kinematics reuse: the evaluation after end_step equals one computed anew - bit for bit") {
  // The run tests' small cell with contacts (tests/run_support.hpp).
  test::on_one_and_two_threads([](int threads) {
    for (const auto& sets : test::contact_cells()) {
      CAPTURE(threads);
      CAPTURE(sets.size());
      const Scenario sc = test::tiny(sets);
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
      // The same evaluation with nothing kept from end_step.
      scene->restore_contacts(scene->contacts(), scene->history);
      Forces anew;
      std::vector<double> rate_anew(scene->history.size(), -1.0);
      scene->compute(scene->state, scene->history.data(), anew, rate_anew.data());
      CHECK(test::same_forces(reused, anew));
      CHECK(rate == rate_anew);
      // A contact turned half round about its centre (its two particles'
      // places swapped) after end_step: the same distance, bit for bit, but
      // the opposite separation. The evaluation must see the new normal, as
      // one with nothing kept from end_step does.
      scene->end_step();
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
      CHECK(test::same_forces(turned, fresh));
      CHECK(rate_turned == rate_fresh);
    }
  });
}
