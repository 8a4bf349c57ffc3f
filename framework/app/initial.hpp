#pragma once
// How a scene starts (MODEL.md §10; the scenario's `initial` section, see
// docs/scenarios.md): the domain's random placement, a given configuration
// (an H5MD frame of coagulum or a CSV of positions), or random placement
// around seed aggregates bonded at the primary minimum.
#include <memory>

#include "framework/api/composition.hpp"
#include "framework/api/state.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum {

struct Scenario;

// The scene of a composition of `sc` (compose(sc)). When `fresh`, its
// particles start as sc.initial says, with the contacts of every pair closer
// than h_x made at t = 0 (zero springs); otherwise the state is left empty for
// the caller (a resumed run restores its checkpoint: the initial
// configuration is never applied again). Throws Error naming the scenario's
// file, the key and the reason.
std::unique_ptr<Scene> build_scene(const Scenario& sc, Composition c, bool fresh = true);

// The state of a given configuration (sc.initial.kind file), read and checked
// against `scene` (its box, particle count, least gaps and contact branch).
State read_initial_configuration(const Scenario& sc, const Scene& scene);

}  // namespace coagulum
