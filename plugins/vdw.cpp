// vdw: van der Waals attraction between two equal spheres, the full Hamaker
// form (eq 7), not its Derjaguin limit.
#include <cmath>

#include "framework/api/registry.hpp"

namespace coagulum {
namespace {

class Vdw final : public NormalTerm {
 public:
  Vdw(const Params& p, const Medium& m) : A_H_(p["A_H"]), R_(m.R_p), h_cut_(p["h_cut"]) {}

  // eq 7 with u = h + 2R and x = (2R/u)^2:
  // U = -(A_H/6) [x / (2(1 - x)) + x/2 + ln(1 - x)], where 1 - x = h (h + 4R) / u^2
  // is formed directly so that it keeps its digits near contact.
  double energy(double h) const override {
    const double u = h + 2 * R_;
    const double x = 4 * R_ * R_ / (u * u);
    const double one_minus_x = h * (h + 4 * R_) / (u * u);
    const double log_term = x < 0.5 ? std::log1p(-x) : std::log(one_minus_x);
    return -(A_H_ / 6) * (0.5 * x / one_minus_x + 0.5 * x + log_term);
  }
  // -dU/dh = -(32/3) A_H R^6 / (u^3 h^2 (h + 4R)^2).
  double force(double h) const override {
    const double u = h + 2 * R_;
    const double R3 = R_ * R_ * R_;
    const double hh = h * (h + 4 * R_);
    return -(32.0 / 3.0) * A_H_ * R3 * R3 / (u * u * u * hh * hh);
  }
  double h_cut() const override { return h_cut_; }

 private:
  double A_H_, R_, h_cut_;
};

const Registrar<NormalTerm> registrar{
    {"vdw",
     "van der Waals attraction, full Hamaker form for equal spheres (eq 7)",
     {{positive("A_H", "J", 1.3e-20, "Hamaker constant"),
       positive("h_cut", "m", 30e-9, "cutoff separation; the force is shifted to zero there")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<Vdw>(p, m); }};

}  // namespace
}  // namespace coagulum
