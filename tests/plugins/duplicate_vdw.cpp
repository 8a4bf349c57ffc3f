// A broken plug-in library for the tests: it registers a name already taken.
#include "framework/api/registry.hpp"

namespace {
class Nothing final : public coagulum::WallTerm {
 public:
  double energy(double) const override { return 0; }
  double force(double) const override { return 0; }
  double range() const override { return 0; }
};
const coagulum::Registrar<coagulum::WallTerm> registrar{
    {"vdw", "a second vdw, which the registry must refuse", {}},
    [](const coagulum::Params&, const coagulum::Medium&) { return std::make_unique<Nothing>(); }};
}  // namespace
