// Scene::end_step_and_compute with an update (the Verlet integrators' kicks
// and drift) makes the update, on one thread, block by block in one pass
// with the neighbour list's check and the particle and wall terms (on two,
// over the threads' blocks first): the state, forces, closest approach,
// history rates, contacts and neighbour builds must be those of the update
// made over all particles first and the evaluation after it, bit for bit,
// in 2D and in 3D, on one thread and on two, also where the update moves
// the particles far enough to need a new neighbour list.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"
#include "tests/run_support.hpp"

using namespace coagulum;

namespace {

bool same(const State& a, const State& b) {
  return a.t == b.t && (a.x == b.x).all() && (a.y == b.y).all() && (a.z == b.z).all() &&
         (a.vx == b.vx).all() && (a.vy == b.vy).all() && (a.vz == b.vz).all() &&
         (a.omega == b.omega).all() && (a.omega_x == b.omega_x).all() &&
         (a.omega_y == b.omega_y).all();
}

// A kick by the forces f of [lo, hi) and a drift, plus a shift along x of
// `shift` (m) that the flow does not make, of the particles from `from` on.
void update(State& s, const Forces& f, double dt, double shift, std::size_t from, std::size_t lo,
            std::size_t hi) {
  const double c = dt / 1e-16;
  for (std::size_t i = lo; i < hi; ++i) {
    s.vx[i] += c * f.fx[i];
    s.vy[i] += c * f.fy[i];
    s.omega[i] += 1e3 * c * f.torque[i];
    s.x[i] += dt * s.vx[i] + (i >= from ? shift : 0.0);
    s.y[i] += dt * s.vy[i];
  }
}

// fn(sc, rows) for each cell with contacts (tests/run_support.hpp) and
// pipelined blocks of `rows` rows (0: the scene's own), on 1 and 2 threads.
template <class Fn>
void each_cell(Fn&& fn) {
  test::on_one_and_two_threads([&](int threads) {
    for (const auto& sets : test::contact_cells())
      for (const std::size_t rows : {std::size_t{0}, std::size_t{128}}) {
        CAPTURE(threads);
        CAPTURE(sets.size());
        CAPTURE(rows);
        fn(test::tiny(sets), rows);
      }
  });
}

}  // namespace

TEST_CASE("fused update: end_step_and_compute with an update equals the update then the call") {
  // The run tests' small cell with contacts (tests/run_support.hpp); on one
  // thread also with the pipelined pass in blocks of 128 rows (which large
  // scenes take), whose pairs then reach into later blocks.
  each_cell([](const Scenario& sc, std::size_t rows) {
    // Two scenes run alike to the same state.
    auto fused = Scene::build(compose(sc));
    auto plain = Scene::build(compose(sc));
    const double dt = 1e-10;
    for (Scene* scene : {fused.get(), plain.get()}) {
      auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
      for (int k = 1; k <= 100; ++k) in->advance_to(*scene, k * dt);
    }
    REQUIRE(same(fused->state, plain->state));
    REQUIRE(fused->contacts().size() > 10);
    if (rows > 0) fused->pipeline_blocks(0, rows);
    // A step within the skin, then one that moves every particle by a
    // particle radius, then one that moves the last 20 alone: the list
    // must be built anew.
    const std::size_t n = fused->state.size();
    for (const auto& [shift, from] :
         {std::pair{0.0, std::size_t{0}}, std::pair{sc.medium.R_p, std::size_t{0}},
          std::pair{sc.medium.R_p, n - 20}}) {
      CAPTURE(shift);
      CAPTURE(from);
      Forces ff, fp;
      std::vector<double> rf(fused->history.size()), rp(plain->history.size());
      fused->compute(fused->state, fused->history.data(), ff, rf.data());
      plain->compute(plain->state, plain->history.data(), fp, rp.data());
      REQUIRE(test::same_forces(ff, fp, true));
      const auto builds = fused->neighbor_builds();
      REQUIRE(plain->neighbor_builds() == builds);
      fused->state.t += dt;
      plain->state.t += dt;
      const auto kick = [&](std::size_t lo, std::size_t hi) {
        update(fused->state, ff, dt, shift, from, lo, hi);
      };
      const bool changed_f = fused->end_step_and_compute(ff, rf, dt, ParticleUpdate::of(kick));
      update(plain->state, fp, dt, shift, from, 0, plain->state.size());
      const bool changed_p = plain->end_step_and_compute(fp, rp, dt);
      CHECK(same(fused->state, plain->state));
      CHECK(test::same_forces(ff, fp, true));
      CHECK(rf == rp);
      CHECK(changed_f == changed_p);
      CHECK(fused->contacts().size() == plain->contacts().size());
      CHECK(fused->history == plain->history);
      CHECK(fused->neighbor_builds() == plain->neighbor_builds());
      if (shift > 0) CHECK(fused->neighbor_builds() > builds);
    }
  });
}

TEST_CASE("fused update: an update that throws on either thread reaches the caller") {
  // On two threads the update and end_step share a task with a barrier
  // between them: the thread that throws must still meet the other there.
  test::on_one_and_two_threads([](int threads) {
    CAPTURE(threads);
    const Scenario sc = test::tiny(test::contact_cells()[0]);
    auto scene = Scene::build(compose(sc));
    auto in = Registry::global().make<Integrator>(sc.integrator_kind, sc.integrator, sc.medium);
    const double dt = 1e-10;
    for (int k = 1; k <= 20; ++k) in->advance_to(*scene, k * dt);
    const std::size_t n = scene->state.size();
    for (const std::size_t bad : {std::size_t{0}, n - 1}) {
      CAPTURE(bad);
      Forces f;
      std::vector<double> rate(scene->history.size());
      scene->compute(scene->state, scene->history.data(), f, rate.data());
      scene->state.t += dt;
      const auto kick = [&](std::size_t lo, std::size_t hi) {
        if (lo <= bad && bad < hi) throw Error("update failed");
      };
      CHECK_THROWS_WITH_AS(scene->end_step_and_compute(f, rate, dt, ParticleUpdate::of(kick)),
                           "update failed", Error);
      // The scene goes on: a step without an update.
      CHECK_NOTHROW(scene->end_step_and_compute(f, rate, dt));
    }
  });
}

TEST_CASE(
    "fused update: an update that moves by the velocities has the list rebuilt at the same steps") {
  // With moves_by_velocity the neighbour check follows a bound on the
  // displacement from the velocities (Scene::drift_bound_) and measures
  // the displacement only where the bound may reach the skin: the list
  // must be rebuilt at exactly the steps the displacement measured at
  // every step gives, so the two runs stay the same bit for bit. On one
  // thread also through the pipelined pass in blocks of 128 rows.
  each_cell([](const Scenario& sc, std::size_t rows) {
    auto fused = Scene::build(compose(sc));
    auto plain = Scene::build(compose(sc));
    if (rows > 0) fused->pipeline_blocks(0, rows);
    const double dt = 1e-10;
    Forces ff, fp;
    std::vector<double> rf, rp;
    fused->compute(fused->state, fused->history.data(), ff, nullptr);
    plain->compute(plain->state, plain->history.data(), fp, nullptr);
    const auto builds = fused->neighbor_builds();
    for (int k = 0; k < 400; ++k) {
      fused->state.t += dt;
      plain->state.t += dt;
      const auto kick = [&](std::size_t lo, std::size_t hi) {
        update(fused->state, ff, dt, 0.0, 0, lo, hi);
      };
      rf.resize(fused->history.size());
      rp.resize(plain->history.size());
      fused->end_step_and_compute(ff, rf, dt, ParticleUpdate::of(kick, true));
      update(plain->state, fp, dt, 0.0, 0, 0, plain->state.size());
      plain->end_step_and_compute(fp, rp, dt);
      REQUIRE(fused->neighbor_builds() == plain->neighbor_builds());
      REQUIRE(same(fused->state, plain->state));
    }
    CHECK(test::same_forces(ff, fp, true));
    CHECK(fused->history == plain->history);
    // The runs met rebuilds for the bound to be tested against.
    CHECK(fused->neighbor_builds() >= builds + 3);
  });
}
