#pragma once
// The critical Peclet number of the two-particle test (MODEL.md §6, the
// paper's Figure 2), found dynamically: a bisection on the free domain's Pe,
// each trial a fresh scene integrated until its outcome is decided.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace coagulum {

struct Scenario;

enum class Outcome { capture, rebound };

struct PecOptions {
  // Bisection until hi - lo <= rel_tol (hi + lo) / 2.
  double rel_tol = 1e-4;
  // First bracket Pe_c_theory (1 - bracket, 1 + 0.618 bracket); each end that
  // turns out on the wrong side moves out by a factor 2 until the bracket holds.
  double bracket = 0.02;
  // Longest simulated time of one trial, s; 0: 50 h0 / (2 v) + run.t_end, with
  // v the approach speed of each particle.
  double t_max = 0;
  int max_trials = 200;
};

struct Trial {
  double Pe = 0;
  Outcome outcome = Outcome::rebound;
  double t_decided = 0;  // s
  std::uint64_t steps = 0, rhs_evaluations = 0;
};

struct PecResult {
  std::string integrator;
  double Pe_c = 0;         // midpoint of the final bracket
  double lo = 0, hi = 0;   // rebound at lo, capture at hi
  double Pe_c_theory = 0;  // (U_max - U(h0)) / (2 k_B T) on the scene's profile
  double rel_error = 0;    // |Pe_c - Pe_c_theory| / Pe_c_theory
  std::uint64_t rhs_evaluations = 0, steps = 0;  // over all trials
  double wall_s = 0;
  int bisections = 0;  // midpoint trials (the bracket's own trials not counted)
  std::vector<Trial> trials;
};

// The energy prediction (U_max - U(h0)) / (2 k_B T) of the scenario's profile.
double pec_theory(const Scenario& sc);

// One head-on collision at the given Pe: a fresh scene from the scenario with
// domain.Pe = Pe, integrated in steps of run.sample_dt until the pair is
// captured (h < h_x with too little energy left to leave contact: the kinetic
// energy of the relative motion plus U(h) is below U(h_x)) or rebounds (the gap
// exceeds h0 while the pair separates). Throws when neither happens by t_max.
Trial collide(const Scenario& sc, double Pe, const PecOptions& opt = {});

// Bisection on Pe. Needs the free domain, a barrier, h0 beyond every cutoff.
PecResult find_pec(const Scenario& sc, const PecOptions& opt = {});

// `key: value` lines of `coagulum pec`, in order.
std::vector<std::pair<std::string, std::string>> pec_report(const PecResult& r);

}  // namespace coagulum
