#include "framework/config/compose.hpp"

#include <fmt/format.h>

#include "framework/api/error.hpp"
#include "framework/config/scenario.hpp"

namespace coagulum {

Composition compose(const Scenario& sc, const ComposeFailure& failed) {
  Composition c;
  c.source = sc.source;
  c.medium = sc.medium;
  c.seed = sc.seed;
  c.pair_table = static_cast<int>(sc.numerics["pair_table"]);
  auto add = [&](const std::string& name, const Params& p, const std::string& path, std::size_t k) {
    try {
      c.add(name, p);
    } catch (const std::exception& e) {
      failed(path, k, e);
    }
  };
  for (std::size_t k = 0; k < sc.interactions.size(); ++k)
    add(sc.interactions[k].first, sc.interactions[k].second,
        "interactions." + sc.interactions[k].first, k);
  add(sc.domain_kind, sc.domain, "domain", kNotAnInteraction);
  add(sc.integrator_kind, sc.integrator, "integrator", kNotAnInteraction);
  return c;
}

Composition compose(const Scenario& sc) {
  return compose(sc, [&](const std::string& path, std::size_t, const std::exception& e) {
    if (dynamic_cast<const Error*>(&e))
      throw Error(fmt::format("{}: {}: {}", sc.source, path, e.what()));
    throw;
  });
}

}  // namespace coagulum
