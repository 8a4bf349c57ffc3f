#pragma once
// The small shear-cell run shared by the tests of the run loop and of its
// output directory, and the helpers that run it.
#include <doctest/doctest.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <string>
#include <vector>

#include "framework/api/state.hpp"
#include "framework/app/run.hpp"
#include "framework/config/scenario.hpp"

namespace coagulum::test {

// 57 particles in a 1.5 um x 0.75 um shear cell, all nine force plug-ins, a
// weak double layer so that doublets (with sliding and rolling springs) form
// within the 300 steps.
inline const char* kTiny = R"(scenario: tiny_shear
seed: 3
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 1.5e-6, phi: 0.40, G: 1.0e6, min_gap: 1e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:                { psi0: -0.010, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  hydration_wall:     { F0: 2e8, delta0: 3e-10 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:      { t_end: 3e-8, sample_dt: 2e-9, checkpoint_every: 4 }
)";

inline Scenario tiny(const std::vector<std::string>& sets = {}) {
  return parse_scenario(kTiny, "<tiny>", sets);
}

// tiny()'s overrides for a cell with contacts: 5 um long (about 640 discs:
// above the 512 from which the loops run in parallel) and sheared at
// 1e7 s^-1, so that contacts with springs form within 100 steps of 1e-10 s;
// in 3D about 1760 spheres, with twisting.
inline std::vector<std::vector<std::string>> contact_cells() {
  const std::vector<std::string> common{"domain.L=5e-6", "domain.G=1.0e7"};
  std::vector<std::vector<std::string>> cells{
      {"interactions.edl.psi0=-0.040"},
      {"domain.kind=shear_cell_3d", "domain.L=1.6e-6", "domain.H=1.2e-6", "domain.W=1.2e-6",
       "interactions.twisting={}"}};
  for (auto& c : cells) c.insert(c.begin(), common.begin(), common.end());
  return cells;
}

// fn(threads) with OpenMP's thread count at 1, then at 2 (where OpenMP is
// built in), restored after.
template <class Fn>
void on_one_and_two_threads(Fn&& fn) {
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    fn(threads);
  }
  omp_set_num_threads(saved);
#else
  fn(1);
#endif
}

// The forces and torques of a and b equal bit for bit, and with `approach`
// their closest approach too.
inline bool same_forces(const Forces& a, const Forces& b, bool approach = false) {
  const bool forces = (a.fx == b.fx).all() && (a.fy == b.fy).all() &&
                      (a.torque == b.torque).all() && a.fz.size() == b.fz.size() &&
                      (a.fz == b.fz).all() && (a.torque_x == b.torque_x).all() &&
                      (a.torque_y == b.torque_y).all();
  if (!approach) return forces;
  return forces && a.approach.r2_free == b.approach.r2_free &&
         a.approach.r2_contact_min == b.approach.r2_contact_min &&
         a.approach.r2_contact_max == b.approach.r2_contact_max &&
         a.approach.wall_gap == b.approach.wall_gap && a.approach.valid == b.approach.valid;
}

inline RunOptions options(const std::string& dir, bool resume = false, bool overwrite = false) {
  spdlog::set_level(spdlog::level::warn);
  RunOptions o;
  o.out_dir = dir;
  o.resume = resume;
  o.overwrite = overwrite;
  o.progress = false;
  o.handle_signals = false;
  return o;
}

// Runs in a child process that kills itself (SIGKILL: no clean-up of any
// kind) right after sample `kill_after` is on disk.
inline void run_and_kill(const Scenario& sc, const RunOptions& opt, std::size_t kill_after) {
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    RunOptions o = opt;
    o.after_sample = [kill_after](std::size_t k) {
      if (k == kill_after) ::raise(SIGKILL);
    };
    try {
      run_scenario(sc, o);
    } catch (...) {
    }
    ::_exit(3);  // not killed: the test fails below
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);
}

}  // namespace coagulum::test
