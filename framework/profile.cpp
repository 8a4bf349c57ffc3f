#include "framework/profile.hpp"

#include <cmath>
#include <limits>

#include "framework/numerics.hpp"

namespace coagulum {

NormalProfile::NormalProfile(std::vector<std::unique_ptr<NormalTerm>> terms,
                             std::unique_ptr<ContactModel> contact)
    : terms_(std::move(terms)), contact_(std::move(contact)) {
  for (const auto& t : terms_) {
    U_cut_.push_back(t->energy(t->h_cut()));
    F_cut_.push_back(t->force(t->h_cut()));
    range_ = std::max(range_, t->h_cut());
  }
  if (contact_) {
    contact_->join(*this);
    U_at_h_x_ = noncontact_energy(contact_->constants().h_x);
    range_ = std::max(range_, contact_->constants().h_x);
  }
}

// Force shift (MODEL.md §3.2, docs/model.md): U_s = U - U_c + (h - h_c) F_c and
// F_s = F - F_c below h_c, both zero beyond, so that F_s = -dU_s/dh everywhere.
double NormalProfile::noncontact_energy(double h) const {
  double U = 0;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const double hc = terms_[k]->h_cut();
    if (h < hc) U += terms_[k]->energy(h) - U_cut_[k] + (h - hc) * F_cut_[k];
  }
  return U;
}

double NormalProfile::noncontact_force(double h) const {
  double F = 0;
  for (std::size_t k = 0; k < terms_.size(); ++k)
    if (h < terms_[k]->h_cut()) F += terms_[k]->force(h) - F_cut_[k];
  return F;
}

double NormalProfile::unshifted_energy(double h) const {
  double U = 0;
  for (const auto& t : terms_) U += t->energy(h);
  return U;
}

double NormalProfile::unshifted_force(double h) const {
  double F = 0;
  for (const auto& t : terms_) F += t->force(h);
  return F;
}

double NormalProfile::h_x() const {
  return contact_ ? contact_->constants().h_x : -std::numeric_limits<double>::infinity();
}

double NormalProfile::energy(double h) const {
  if (contact_ && h < contact_->constants().h_x) return U_at_h_x_ + contact_->energy_below_h_x(h);
  return noncontact_energy(h);
}

double NormalProfile::force(double h) const {
  if (contact_ && h < contact_->constants().h_x) return contact_->geometry(h).F_ne;
  return noncontact_force(h);
}

Barrier NormalProfile::barrier(bool shifted) const {
  Barrier b;
  if (terms_.empty()) return b;
  auto F = [&](double h) { return shifted ? noncontact_force(h) : unshifted_force(h); };
  auto U = [&](double h) { return shifted ? noncontact_energy(h) : unshifted_energy(h); };
  // Scan h > 0 on a geometric grid for the largest U, then refine F = 0.
  const double lo = 1e-12, hi = range_;
  const int n = 4000;
  const double ratio = std::pow(hi / lo, 1.0 / (n - 1));
  int best = -1;
  double best_U = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const double h = lo * std::pow(ratio, k);
    const double u = U(h);
    if (u > best_U) {
      best_U = u;
      best = k;
    }
  }
  if (best <= 0 || best >= n - 1 || best_U <= 0) return b;
  const double a = lo * std::pow(ratio, best - 1), c = lo * std::pow(ratio, best + 1);
  if ((F(a) > 0) == (F(c) > 0)) return b;
  b.h = find_root(F, a, c);
  b.U = U(b.h);
  b.exists = true;
  return b;
}

}  // namespace coagulum
