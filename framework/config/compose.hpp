#pragma once
// Composing a validated scenario (framework/api/composition.hpp): the one place where plug-ins
// are built from their parameters. Validation composes each scenario it
// accepts, so that a plug-in's own checks (keys that exclude each other, a
// domain too small for a particle) are reported at the plug-in's place in the
// file; a run composes the same validated scenario again, which builds the
// same plug-ins in the same order. The engine (Scene::build) takes a
// composition and never sees the scenario or its YAML.
#include <cstddef>
#include <exception>
#include <functional>
#include <string>

#include "framework/api/composition.hpp"

namespace coagulum {

struct Scenario;

// Called for a plug-in whose factory throws, inside the handler (so that it
// may rethrow): where the scenario configures the plug-in ("interactions.vdw",
// "domain", "integrator"), its index in Scenario::interactions
// (kNotAnInteraction for the domain and the integrator), and what was thrown.
inline constexpr std::size_t kNotAnInteraction = static_cast<std::size_t>(-1);
using ComposeFailure =
    std::function<void(const std::string& path, std::size_t interaction, const std::exception&)>;

// Builds every plug-in of a validated scenario once: the interactions in the
// scenario's order, then the domain, then the integrator. A plug-in that fails
// is reported to `failed` and left out; the others are still built.
Composition compose(const Scenario& sc, const ComposeFailure& failed);
// The same; the first plug-in that fails with an Error is reported as the
// Error "SOURCE: PATH: message".
Composition compose(const Scenario& sc);

}  // namespace coagulum
