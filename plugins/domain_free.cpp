// free: unbounded, quiescent space holding the head-on pair of the two-particle
// test (MODEL.md §6): particles on the x axis, surface gap h0, each moving toward
// the other with the speed v that makes its kinetic energy Pe k_B T (eq 23).
#include <cmath>

#include "framework/api/domain.hpp"
#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class FreeDomain final : public Domain {
 public:
  FreeDomain(const Params& p, const Medium& m) : h0_(p["h0"]), Pe_(p["Pe"]), m_(m) {}
  Box2 box() const override { return {}; }  // unbounded along x and y
  bool linear_shear_flow(double& u0) const override {
    u0 = 0;
    return true;  // quiescent
  }
  void initialize(State& s, std::uint64_t) const override {
    s.resize(2);
    s.t = 0;
    const double half = m_.R_p + 0.5 * h0_;
    const double v = std::sqrt(2 * Pe_ * m_.kT() / m_.mass());
    s.x[0] = -half;
    s.x[1] = half;
    s.vx[0] = v;
    s.vx[1] = -v;
  }

 private:
  double h0_, Pe_;
  Medium m_;
};

const Registrar<Domain> registrar{
    {"free",
     "unbounded quiescent space with two particles approaching head-on (MODEL.md §6)",
     {{positive("h0", "m", 250e-9, "initial surface gap; keep it beyond every cutoff"),
       non_negative("Pe", "-", 10.0,
                    "approach Peclet number of each particle, m v^2 / (2 k_B T)")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<FreeDomain>(p, m); }};

}  // namespace
}  // namespace coagulum
