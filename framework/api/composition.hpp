#pragma once
// A composition: the plug-ins a scene is made of, built, with the constants
// the engine needs besides them. framework/config/compose.hpp makes one from a
// validated scenario (the one place where plug-ins are built from their
// parameters); the engine (Scene::build) takes it and never sees the scenario
// or its YAML.
#include <cstddef>
#include <cstdint>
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

// Where a composition keeps the plug-ins of a kind: the one plug-in (null when
// the scenario names none), or all of them in the scenario's order.
template <class Base>
using KindSlot = std::conditional_t<KindOf<Base>::count == KindCount::one, std::unique_ptr<Base>,
                                    std::vector<std::unique_ptr<Base>>>;

struct Composition {
  std::string source;  // the scenario's file, for messages
  Medium medium;
  std::uint64_t seed = 0;    // for the domain's initial state
  int pair_table = 0;        // numerics.pair_table (0: the pair force is evaluated analytically)
  double neighbor_skin = 0;  // numerics.neighbor_skin in R_p (0: adaptive)

  // One member per row of the kind table (framework/api/kinds.hpp):
  // normal_terms, contact_model, contact_terms, wall_terms, particle_terms, thermal_noise,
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

}  // namespace coagulum
