#pragma once
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "framework/api/terms.hpp"

namespace coagulum {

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

  // What the pair loop uses for h >= h_x: F(h)/r as a function of the squared
  // centre distance r2 = (2 R_p + h)^2, from the table when one is built
  // (tabulate), else from noncontact_force; the force on i is then -(F/r) d
  // with d the separation vector, and no square root or division is needed.
  double pair_force_over_r(double r2) const { return pair_table()(r2); }
  // pair_force_over_r as a value the pair loop keeps in registers (its
  // pointers and constants copied, so that the loop's stores to the force
  // arrays cannot be taken to change them).
  struct TableSegment {
    double s0 = 0, inv_w = 0;  // in r2, m^2
    std::size_t blocks = 0, offset = 0;
  };
  struct PairTable {
    const NormalProfile* profile = nullptr;
    const TableSegment* seg = nullptr;
    std::size_t segments = 0, per_block = 0;
    const double* FD = nullptr;  // F and D of each node, interleaved
    double R2 = 0;
    int shift = -1;  // log2(per_block) for a power of two, else -1
    // Out of line: the pair loop's rare way, kept off its registers.
    [[gnu::noinline]] double analytic(double r2) const {
      const double r = std::sqrt(r2);
      return profile->noncontact_force(r - R2) / r;
    }
    double operator()(double r2) const {
      if (segments == 0) return analytic(r2);
      const TableSegment* g = seg;
      for (std::size_t k = 1; k < segments; ++k)
        if (r2 >= seg[k].s0) g = seg + k;
      // Octave blocks in q = (r2 - s0)/w + 1: block b covers q in
      // [2^b, 2^(b+1)) with per_block equal intervals.
      const double q = (r2 - g->s0) * g->inv_w + 1.0;
      if (!(q >= 1.0)) return analytic(r2);
      // b is q's binary exponent, q / 2^b - 1 its mantissa.
      const auto bits = std::bit_cast<std::uint64_t>(q);
      const auto b = static_cast<std::size_t>((bits >> 52) - 1023);
      if (b >= g->blocks) return 0.0;  // beyond the range
      constexpr std::uint64_t kMantissa = 0x000FFFFFFFFFFFFFull, kOne = 0x3FF0000000000000ull;
      const std::uint64_t mantissa = bits & kMantissa;
      std::size_t k;
      double t;
      if (shift >= 0) {
        // per_block = 2^shift: the interval is the mantissa's first `shift`
        // bits, t the rest; the same numbers as below, without converting
        // a double to an integer and back.
        k = static_cast<std::size_t>(mantissa >> (52 - shift));
        t = std::bit_cast<double>(((mantissa << shift) & kMantissa) | kOne) - 1.0;
      } else {
        const double frac = std::bit_cast<double>(mantissa | kOne) - 1.0;
        const double u = frac * static_cast<double>(per_block);
        k = static_cast<std::size_t>(u);
        if (k >= per_block) k = per_block - 1;
        t = u - static_cast<double>(k);
      }
      const std::size_t n = g->offset + b * (per_block + 1) + k;
      const double* c = FD + 2 * n;  // F_n, D_n, F_n+1, D_n+1: one cache line or two
      const double t2 = t * t, t3 = t2 * t;
      return (2 * t3 - 3 * t2 + 1) * c[0] + (t3 - 2 * t2 + t) * c[1] + (-2 * t3 + 3 * t2) * c[2] +
             (t3 - t2) * c[3];
    }
  };
  PairTable pair_table() const {
    const bool pow2 = table_per_block_ > 0 && (table_per_block_ & (table_per_block_ - 1)) == 0;
    return {this,
            table_segments_.data(),
            table_segments_.size(),
            table_per_block_,
            table_FD_.data(),
            R2_,
            pow2 ? std::countr_zero(table_per_block_) : -1};
  }
  // The same as a force at separation h: pair_force_over_r((R2 + h)^2) (R2 + h).
  double pair_force(double h) const { return pair_force_over_r((R2_ + h) * (R2_ + h)) * (R2_ + h); }
  // Sets the pair loop up for particles of radius R2/2, and tabulates F/r
  // over r2 from h_x to range() (only in a scene with a contact model, which
  // bounds h from below): cubic Hermite, one segment between consecutive term
  // cutoffs (where the shifted force has a kink), each on blocks of doubling
  // width (the first about `first_width` of h wide, adjusted so that the
  // segment's end is a node), `per_block` intervals per block. 0: no table.
  void tabulate(int per_block, double R2, double first_width = 5e-11);
  bool tabulated() const { return !table_FD_.empty(); }
  // The largest |pair_force - noncontact_force| over a grid 7 times finer than
  // the table, N, and where it occurs.
  struct TableError {
    double max_abs = 0, at_h = 0, max_force = 0;
  };
  TableError table_error() const;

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
  // pair_force_over_r's table: G = F/r and (node spacing) dG/dr2 per node, blocks of
  // per_block + 1 nodes, segments of `blocks` blocks from `offset`.
  double R2_ = 0;  // 2 R_p
  std::vector<TableSegment> table_segments_;
  std::vector<double> table_FD_;
  std::size_t table_per_block_ = 0;
};

}  // namespace coagulum
