#pragma once
// Checks of a particle state: one a run can be in (a resumed checkpoint's), and
// no particle escaped from the domain (after every sample).
#include <string>

namespace coagulum {

class Scene;
struct Scenario;
struct State;

// Why a particle state is not one a run can be in (empty when it is): a
// centre outside the domain, a value that is not finite, two centres closer
// than R_p (far deeper than any contact gets).
std::string state_problem(const Scene& scene, const State& s, double R_p);

// A particle centre outside the domain (or not finite): what to report.
std::string escape_problem(const Scenario& sc, const Scene& scene, const State& s);

}  // namespace coagulum
