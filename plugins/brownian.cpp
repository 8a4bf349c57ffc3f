// brownian: thermal fluctuations of the particles (MODEL.md §9). The random
// forces and torques are those that fluctuation-dissipation ties to the
// scene's linear drag: <F_B(t) F_B(t')> = 2 kT c_v delta(t - t') per
// component, the torque likewise with c_w, where c_v and c_w are the drag
// coefficients of the scene's particle terms (stokes_drag, fluid_torque). The
// temperature is the fluid's (fluid.T). The plug-in supplies kT and the
// standard normals; the integrator that integrates the drag exactly (verlet
// with drag: exact) makes of them the exact Ornstein-Uhlenbeck step of each
// particle's velocity relative to the flow and of its spin relative to the
// fluid's rotation.
//
// Random numbers: Philox4x32-10 (framework/engine/random.hpp) keyed by the
// scenario's seed, with a purpose tag of its own in the counter (the domain's
// placement draws from another generator), one counter per (particle, step):
// a run is the same at any thread count and after --resume.
#include "framework/api/registry.hpp"
#include "framework/engine/random.hpp"

namespace coagulum {
namespace {

// The counter's purpose tag for the thermal forces: "BRN" in ASCII.
constexpr std::uint32_t kPurpose = 0x42524Eu;

class Brownian final : public ThermalNoise {
 public:
  Brownian(const Params&, const Medium& m) : kT_(m.kT()), stream_(0, kPurpose) {}
  double kT() const override { return kT_; }
  void set_seed(std::uint64_t seed) override { stream_ = random::Stream(seed, kPurpose); }
  void normals(std::uint64_t step, std::uint32_t particle, double* out, int n) const override {
    stream_.normals(step, particle, out, n);
  }

 private:
  double kT_;
  random::Stream stream_;
};

const Registrar<ThermalNoise> registrar{
    {"brownian",
     "thermal forces and torques at the fluid's temperature, consistent with the linear drag "
     "(needs stokes_drag, and verlet with drag: exact)",
     {}},
    [](const Params& p, const Medium& m) { return std::make_unique<Brownian>(p, m); }};

}  // namespace
}  // namespace coagulum
