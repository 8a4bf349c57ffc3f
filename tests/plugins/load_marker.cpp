// A plug-in library for the tests that shows whether it was loaded: when it is,
// it creates the file that COAGULUM_TEST_LOAD_MARKER names.
#include <cstdlib>
#include <fstream>

#include "framework/api/registry.hpp"

namespace {
const bool marked = [] {
  if (const char* f = std::getenv("COAGULUM_TEST_LOAD_MARKER")) std::ofstream(f) << "loaded\n";
  return true;
}();

class Nothing final : public coagulum::WallTerm {
 public:
  double energy(double) const override { return 0; }
  double force(double) const override { return 0; }
  double range() const override { return 0; }
};
const coagulum::Registrar<coagulum::WallTerm> registrar{
    {"load_marker", "a wall term of no force, whose library marks that it was loaded", {}},
    [](const coagulum::Params&, const coagulum::Medium&) { return std::make_unique<Nothing>(); }};
}  // namespace
