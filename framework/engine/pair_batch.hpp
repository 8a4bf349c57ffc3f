#pragma once
// The pair loop's arithmetic over a batch of neighbour-list entries
// (Scene::pair_rows): the separations of the entries' pairs, then the normal
// force over r of each and its product with the separation. Each entry is
// independent of the others, so these two passes run eight entries at a
// time with AVX-512F or four with AVX2 where the processor has it (decided
// once, at the first batch), and one at a time otherwise. Every way does the
// same IEEE operations in the same order, entry by entry (no fused
// multiply-add, no reassociation), so they give the same bits; the forces
// are then summed by the caller, one entry after the other, in list order.
#include <cstddef>
#include <cstdint>

#include "framework/api/box.hpp"
#include "framework/engine/profile.hpp"

namespace coagulum {

struct PairBatch {
  static constexpr std::size_t kSize = 256;
  std::size_t m = 0;  // entries in the batch
  // The entries' pairs (i < j), set by the caller to its own arrays: entry
  // k's particles are i[k] and j[k]. Eight at a time the passes read up
  // to the next multiple of eight (kLanes), so those must be particles too
  // (whose results are not used).
  static constexpr std::size_t kLanes = 8;
  const std::uint32_t* i = nullptr;
  const std::uint32_t* j = nullptr;
  // separations() puts d = x_j - x_i (nearest image) and r2 = |d|^2 here;
  // scale_by_normal() then replaces d by (F/r) d for the entries whose r2 the
  // table covers (see there).
  alignas(32) double dx[kSize];
  alignas(32) double dy[kSize];
  alignas(32) double dz[kSize];
  alignas(32) double r2[kSize];
};

// The images a separation is taken to, as Box<D>::separation takes them: the
// sheared (Lees-Edwards) image along the gradient axis first, then each
// periodic axis that is not the gradient.
struct PairImages {
  int dim = 3;
  unsigned plain = 0;  // bit k: axis k is periodic and not the gradient
  double L[3] = {0, 0, 0}, inv_L[3] = {0, 0, 0};
  int gradient = -1, flow = -1;
  double offset = 0;
  template <int D>
  static PairImages of(const Box<D>& box) {
    PairImages im;
    im.dim = D;
    for (int k = 0; k < D; ++k) {
      im.L[k] = box.period(k);
      im.inv_L[k] = box.inverse_period(k);
      if (box.periodic(k) && k != box.shear_gradient()) im.plain |= 1u << k;
    }
    im.gradient = box.shear_gradient();
    im.flow = box.shear_flow();
    im.offset = box.shear_offset();
    return im;
  }
};

// dx, dy, dz and r2 of entries [0, m) from the positions x, y, z (z unused
// in 2D, where dz is 0 and r2 = dx^2 + dy^2).
void separations(PairBatch& b, const double* x, const double* y, const double* z,
                 const PairImages& im);
// For the entries with r2_lo <= r2 < r2_max, dx, dy, dz times F/r as
// table(r2) gives it (0 beyond the table's end); +0 for the entries at r2_max
// and beyond; the others (below r2_lo: the contacts) keep their separation.
// Returns false, leaving every entry as it is, when the table does not cover
// r2_lo (it starts above it, or has no segments), has a segment of no
// interval, or intervals per block that are not a power of two.
bool scale_by_normal(PairBatch& b, const NormalProfile::PairTable& table, double r2_lo,
                     double r2_max);

// How many entries at a time the batches take: 8 (AVX-512F), 4 (AVX2) or
// 1, the widest the processor has up to the limit set_pair_lanes(1, 4 or 8)
// sets (8 unless set: for a test that compares them).
int pair_lanes();
void set_pair_lanes(int most);

}  // namespace coagulum
