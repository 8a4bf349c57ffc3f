#include "framework/config/compose.hpp"

#include <fmt/format.h>

#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/scenario.hpp"

namespace coagulum {
namespace {

// Thermal noise needs the drag it is tied to (fluctuation-dissipation) and an
// integrator with a stochastic step.
void check_noise(const Scenario& sc, const Composition& c, const ComposeFailure& failed) {
  std::size_t k = 0;
  while (k < sc.interactions.size() &&
         Registry::global().find(sc.interactions[k].first)->kind != PluginKind::noise)
    ++k;
  const std::string name = k < sc.interactions.size() ? sc.interactions[k].first : "brownian";
  auto fail = [&](const std::string& path, std::size_t at, const std::string& why) {
    try {
      throw Error(why);
    } catch (const std::exception& e) {
      failed(path, at, e);
    }
  };
  double c_v = 0;
  for (const auto& t : c.particle_terms) c_v += t->translational_coefficient();
  if (!(c_v > 0))
    fail("interactions." + name, k,
         "thermal noise needs the translational drag it belongs to (fluctuation-dissipation): "
         "add stokes_drag to the interactions");
  if (c.integrator) {
    const std::string why = c.integrator->noise_refusal();
    if (!why.empty())
      fail("integrator", kNotAnInteraction,
           fmt::format("integrator '{}' cannot integrate the thermal noise of interactions.{}: {}",
                       sc.integrator_kind, name, why));
  }
}

// Every contact sub-model and particle term needs a form in the domain's
// dimension (twisting is 3D only; an out-of-tree term may be 2D only).
void check_dimensions(const Scenario& sc, const Composition& c, const ComposeFailure& failed) {
  const int dim = c.domain->dimension();
  std::size_t ci = 0, pi = 0;
  for (std::size_t k = 0; k < sc.interactions.size(); ++k) {
    const PluginInfo* info = Registry::global().find(sc.interactions[k].first);
    unsigned dims = ~0u;
    if (info && info->kind == PluginKind::contact_term && ci < c.contact_terms.size())
      dims = c.contact_terms[ci++]->dimensions();
    else if (info && info->kind == PluginKind::particle && pi < c.particle_terms.size())
      dims = c.particle_terms[pi++]->dimensions();
    if (dims & (1u << dim)) continue;
    try {
      throw Error(fmt::format("{} has no {}D form, and domain '{}' is {}D{}",
                              sc.interactions[k].first, dim, sc.domain_kind, dim,
                              dims == (1u << 3) ? " (it acts in 3D only)" : ""));
    } catch (const std::exception& e) {
      failed("interactions." + sc.interactions[k].first, k, e);
    }
  }
}

}  // namespace

Composition compose(const Scenario& sc, const ComposeFailure& failed) {
  Composition c;
  c.source = sc.source;
  c.medium = sc.medium;
  c.seed = sc.seed;
  c.pair_table = static_cast<int>(sc.numerics["pair_table"]);
  c.neighbor_skin = sc.numerics["neighbor_skin"];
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
  if (c.thermal_noise) check_noise(sc, c, failed);
  if (c.domain) check_dimensions(sc, c, failed);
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
