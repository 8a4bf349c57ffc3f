#include "framework/engine/profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/api/numerics.hpp"

namespace coagulum {

namespace {

// The non-contact part of a profile as the contact model sees it when it joins
// it (ContactModel::join).
class Noncontact final : public NoncontactCurve {
 public:
  explicit Noncontact(const NormalProfile& p) : p_(p) {}
  bool empty() const override { return !p_.has_noncontact(); }
  double force(double h) const override { return p_.noncontact_force(h); }
  double energy(double h) const override { return p_.noncontact_energy(h); }
  // Before the join the profile's range is that of its non-contact terms.
  double range() const override { return p_.range(); }
  Barrier barrier() const override { return p_.barrier(true); }

 private:
  const NormalProfile& p_;
};

}  // namespace

NormalProfile::NormalProfile(std::vector<std::unique_ptr<NormalTerm>> terms,
                             std::unique_ptr<ContactModel> contact)
    : terms_(std::move(terms)), contact_(std::move(contact)) {
  for (const auto& t : terms_) {
    U_cut_.push_back(t->energy(t->h_cut()));
    F_cut_.push_back(t->force(t->h_cut()));
    range_ = std::max(range_, t->h_cut());
  }
  if (contact_) {
    contact_->join(Noncontact(*this));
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

void NormalProfile::tabulate(int per_block, double R2, double first_width) {
  R2_ = R2;
  table_FD_.clear();
  table_segments_.clear();
  if (per_block <= 0 || terms_.empty() || !contact_) return;
  table_per_block_ = static_cast<std::size_t>(per_block);
  // Segment ends: the term cutoffs above h_x, and range().
  std::vector<double> ends;
  const double h_lo = contact_->constants().h_x;
  for (const auto& t : terms_)
    if (t->h_cut() > h_lo) ends.push_back(t->h_cut());
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  auto G = [&](double s) {
    const double r = std::sqrt(s);
    return noncontact_force(r - R2) / r;
  };
  // dG/ds by a fourth-order central difference on a step far below the node
  // spacing; near a cutoff (where F has a kink) one-sided, away from it (at
  // the cutoff itself: into the segment, `side`).
  auto dG = [&](double s, double side) {
    const double r = std::sqrt(s), h = r - R2;
    const double d = 2 * r * 1e-4 * std::max(std::fabs(h), 1e-11);
    for (const auto& t : terms_) {
      const double sc = (R2 + t->h_cut()) * (R2 + t->h_cut());
      if (std::fabs(s - sc) < 4 * d) {
        const double u = s > sc ? 1.0 : s < sc ? -1.0 : side;
        return u * (-3 * G(s) + 4 * G(s + u * d) - G(s + 2 * u * d)) / (2 * d);
      }
    }
    return (G(s - 2 * d) - 8 * G(s - d) + 8 * G(s + d) - G(s + 2 * d)) / (12 * d);
  };
  double h0 = h_lo;
  for (const double h_end : ends) {
    TableSegment g;
    g.s0 = (R2 + h0) * (R2 + h0);
    const double s_end = (R2 + h_end) * (R2 + h_end);
    g.offset = table_FD_.size() / 2;
    // In r2 a width dh is about 2 r dh. The first width is adjusted (down to
    // half) so that s_end is the last node.
    const double w0 = 2 * (R2 + h0) * first_width;
    g.blocks = static_cast<std::size_t>(std::ceil(std::log2((s_end - g.s0) / w0 + 1.0)));
    const double w = (s_end - g.s0) / (std::ldexp(1.0, static_cast<int>(g.blocks)) - 1.0);
    g.inv_w = 1.0 / w;
    for (std::size_t b = 0; b < g.blocks; ++b) {
      const double q0 = std::ldexp(1.0, static_cast<int>(b));
      const double dq = q0 / static_cast<double>(per_block);
      for (int k = 0; k <= per_block; ++k) {
        const double sn = std::min(g.s0 + (q0 + k * dq - 1.0) * w, s_end);
        // Inside the segment: at its start the right side, at its end the left.
        const double side = k == 0 && b == 0 ? 1.0 : -1.0;
        table_FD_.push_back(G(sn));
        table_FD_.push_back(dG(sn, side) * dq * w);
      }
    }
    table_segments_.push_back(g);
    h0 = h_end;
  }
}

NormalProfile::TableError NormalProfile::table_error() const {
  TableError e;
  if (!tabulated()) return e;
  // Per segment, uniform in log2(q) (every block sampled alike), 7 points per
  // table interval; the error of the force pair_force(h) against noncontact_force(h).
  for (std::size_t k = 0; k < table_segments_.size(); ++k) {
    const TableSegment& g = table_segments_[k];
    const double s_end = k + 1 < table_segments_.size() ? table_segments_[k + 1].s0
                                                        : (R2_ + range_) * (R2_ + range_);
    const double q_max = (s_end - g.s0) * g.inv_w + 1.0;
    const std::size_t n = g.blocks * table_per_block_ * 7;
    for (std::size_t i = 0; i <= n; ++i) {
      const double q =
          std::exp2(std::log2(q_max) * static_cast<double>(i) / static_cast<double>(n));
      const double s = std::min(g.s0 + (q - 1.0) / g.inv_w, s_end);
      const double r = std::sqrt(s), h = r - R2_;
      const double F = noncontact_force(h);
      const double err = std::fabs(pair_force_over_r(s) * r - F);
      e.max_force = std::max(e.max_force, std::fabs(F));
      if (err > e.max_abs) {
        e.max_abs = err;
        e.at_h = h;
      }
    }
  }
  return e;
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
