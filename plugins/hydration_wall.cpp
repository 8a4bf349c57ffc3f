// hydration_wall: short-range hydration repulsion between a particle and a wall
// (eq 20), on every wall of the domain, no torque.
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class HydrationWall final : public WallTerm {
 public:
  HydrationWall(const Params& p, const Medium& m) : F0_(p["F0"]), delta0_(p["delta0"]), R_(m.R_p) {}
  // eq 20: U = pi R_p F0 delta0^2 exp(-H/delta0); F = pi R_p F0 delta0 exp(-H/delta0).
  double energy(double H) const override {
    return pi * R_ * F0_ * delta0_ * delta0_ * std::exp(-H / delta0_);
  }
  double force(double H) const override { return pi * R_ * F0_ * delta0_ * std::exp(-H / delta0_); }
  // exp(-50) ~ 2e-22: beyond 50 delta0 the term is below round-off of any other force.
  double range() const override { return 50 * delta0_; }

 private:
  double F0_, delta0_, R_;
};

const Registrar<WallTerm> registrar{
    {"hydration_wall",
     "particle-wall hydration repulsion (eq 20)",
     {{positive("F0", "N m^-2", 2e8, "hydration force constant"),
       positive("delta0", "m", 3e-10, "hydration decay length")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<HydrationWall>(p, m); }};

}  // namespace
}  // namespace coagulum
