#pragma once
#include <memory>
#include <string>
#include <vector>

#include "framework/terms.hpp"

namespace coagulum {

// Where the non-contact profile peaks for h > 0 (the DLVO barrier).
struct Barrier {
  bool exists = false;  // an interior maximum with U > 0
  double h = 0;         // m
  double U = 0;         // J
};

// The particle-particle normal interaction of a scene: the sum of its
// non-contact terms, each force-shifted to zero at its own cutoff, joined below
// h_x to the contact model's branch when the scene has one (MODEL.md §3.4).
class NormalProfile {
 public:
  NormalProfile(std::vector<std::unique_ptr<NormalTerm>> terms,
                std::unique_ptr<ContactModel> contact);

  // Non-contact sum, force-shifted (what the dynamics uses for h >= h_x).
  double noncontact_energy(double h) const;
  double noncontact_force(double h) const;
  // Non-contact sum without the shift (eq 9 as written).
  double unshifted_energy(double h) const;
  double unshifted_force(double h) const;

  // The joined profile.
  double energy(double h) const;
  double force(double h) const;

  bool has_noncontact() const { return !terms_.empty(); }
  const ContactModel* contact() const { return contact_.get(); }
  // Below this separation a pair is in contact (-inf without a contact model).
  double h_x() const;
  // The largest separation at which any term acts.
  double range() const { return range_; }
  // Barrier of the shifted (simulated) or unshifted non-contact sum.
  Barrier barrier(bool shifted = true) const;

 private:
  std::vector<std::unique_ptr<NormalTerm>> terms_;
  std::vector<double> U_cut_, F_cut_;  // raw values at each term's cutoff
  std::unique_ptr<ContactModel> contact_;
  double range_ = 0;
  double U_at_h_x_ = 0;
};

}  // namespace coagulum
