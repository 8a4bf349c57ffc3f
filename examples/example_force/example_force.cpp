// An out-of-tree plug-in: a screened-Coulomb-like repulsion, U = B exp(-h / lambda).
// Build it as a shared library linked against coagulum_core and list it in a
// scenario under `plugins:`; see docs/plugins-authoring.md.
#include <cmath>

#include "framework/api/registry.hpp"

namespace {

class ExponentialRepulsion final : public coagulum::NormalTerm {
 public:
  ExponentialRepulsion(const coagulum::Params& p, const coagulum::Medium&)
      : B_(p["B"]), lambda_(p["lambda"]), h_cut_(p["h_cut"]) {}
  double energy(double h) const override { return B_ * std::exp(-h / lambda_); }
  double force(double h) const override { return B_ / lambda_ * std::exp(-h / lambda_); }
  double h_cut() const override { return h_cut_; }

 private:
  double B_, lambda_, h_cut_;
};

const coagulum::Registrar<coagulum::NormalTerm> registrar{
    {"example_exponential",
     "example out-of-tree term: exponential repulsion B exp(-h/lambda)",
     {{coagulum::positive("B", "J", 1e-20, "amplitude"),
       coagulum::positive("lambda", "m", 1e-9, "decay length"),
       coagulum::positive("h_cut", "m", 20e-9, "cutoff separation")}}},
    [](const coagulum::Params& p, const coagulum::Medium& m) {
      return std::make_unique<ExponentialRepulsion>(p, m);
    }};

}  // namespace
