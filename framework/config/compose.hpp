#pragma once
// A composition: the plug-ins a validated scenario names, built, with the
// constants the engine needs besides them. It is the one place where plug-ins
// are built from their parameters. Validation composes each scenario it
// accepts, so that a plug-in's own checks (keys that exclude each other, a
// domain too small for a particle) are reported at the plug-in's place in the
// file; a run composes the same validated scenario again, which builds the
// same plug-ins in the same order. The engine (Scene::build) takes a
// composition and never sees the scenario or its YAML.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/api/domain.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/kinds.hpp"
#include "framework/api/medium.hpp"
#include "framework/api/params.hpp"
#include "framework/api/terms.hpp"

namespace coagulum {

struct Scenario;

// Where a composition keeps the plug-ins of a kind: the one plug-in (null when
// the scenario names none), or all of them in the scenario's order.
template <class Base>
using KindSlot = std::conditional_t<KindOf<Base>::count == KindCount::one, std::unique_ptr<Base>,
                                    std::vector<std::unique_ptr<Base>>>;

struct Composition {
  std::string source;  // the scenario's file, for messages
  Medium medium;
  std::uint64_t seed = 0;  // for the domain's initial state
  int pair_table = 0;      // numerics.pair_table (0: the pair force is evaluated analytically)

  // One member per row of the kind table (framework/api/kinds.hpp):
  // normal_terms, contact_model, contact_terms, wall_terms, particle_terms,
  // domain, integrator.
#define COAGULUM_KIND_MEMBER(Base, kind_, name_, noun_, section_, count_, slot_) \
  KindSlot<Base> slot_;
  COAGULUM_PLUGIN_KINDS(COAGULUM_KIND_MEMBER)
#undef COAGULUM_KIND_MEMBER

  // Builds the registered plug-in `name` from validated parameters and the
  // medium, and puts it in the member of its kind.
  void add(const std::string& name, const Params& p);
  // How many plug-ins of a kind it holds.
  std::size_t size(PluginKind kind) const;
};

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
