#include "framework/profile.hpp"

#include <algorithm>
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

void NormalProfile::tabulate(int per_block, double first_width) {
  table_F_.clear();
  table_D_.clear();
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
  // dF/dh by a fourth-order central difference on a step far below the node
  // spacing; near a cutoff (where F has a kink) one-sided, away from it (at
  // the cutoff itself: into the segment, `side`).
  auto dF = [&](double h, double side) {
    const double d = 1e-4 * std::max(std::fabs(h), 1e-11);
    for (const auto& t : terms_)
      if (std::fabs(h - t->h_cut()) < 4 * d) {
        const double s = h > t->h_cut() ? 1.0 : h < t->h_cut() ? -1.0 : side;
        return s *
               (-3 * noncontact_force(h) + 4 * noncontact_force(h + s * d) -
                noncontact_force(h + 2 * s * d)) /
               (2 * d);
      }
    return (noncontact_force(h - 2 * d) - 8 * noncontact_force(h - d) +
            8 * noncontact_force(h + d) - noncontact_force(h + 2 * d)) /
           (12 * d);
  };
  double h0 = h_lo;
  for (const double h_end : ends) {
    TableSegment g;
    g.h0 = h0;
    g.offset = table_F_.size();
    // The first width is adjusted (down to half) so that h_end is the last node.
    g.blocks = static_cast<std::size_t>(std::ceil(std::log2((h_end - h0) / first_width + 1.0)));
    const double w = (h_end - h0) / (std::ldexp(1.0, static_cast<int>(g.blocks)) - 1.0);
    g.inv_w = 1.0 / w;
    for (std::size_t b = 0; b < g.blocks; ++b) {
      const double q0 = std::ldexp(1.0, static_cast<int>(b));
      const double dq = q0 / static_cast<double>(per_block);
      for (int k = 0; k <= per_block; ++k) {
        const double h = std::min(h0 + (q0 + k * dq - 1.0) * w, h_end);
        // Inside the segment: at its start the right side, at its end the left.
        const double side = k == 0 && b == 0 ? 1.0 : -1.0;
        table_F_.push_back(noncontact_force(h));
        table_D_.push_back(dF(h, side) * dq * w);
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
  // table interval.
  for (std::size_t s = 0; s < table_segments_.size(); ++s) {
    const TableSegment& g = table_segments_[s];
    const double h_end = s + 1 < table_segments_.size() ? table_segments_[s + 1].h0 : range_;
    const double q_max = (h_end - g.h0) * g.inv_w + 1.0;
    const std::size_t n = g.blocks * table_per_block_ * 7;
    for (std::size_t k = 0; k <= n; ++k) {
      const double q =
          std::exp2(std::log2(q_max) * static_cast<double>(k) / static_cast<double>(n));
      const double h = std::min(g.h0 + (q - 1.0) / g.inv_w, h_end);
      const double F = noncontact_force(h);
      const double err = std::fabs(pair_force(h) - F);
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
