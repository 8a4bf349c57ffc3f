#pragma once
// Neighbour search: a Verlet list with a skin, built from a cell grid, minimum
// image along a periodic x. Rebuilt when a pair might have closed the skin
// since the last build: in a linear shear flow u_x = G y the displacements are
// measured from the affine motion G y0 t (which moves neighbours apart only by
// G |y_i - y_j| t), so particles carried by the flow need no rebuild.
#include <cstdint>
#include <vector>

#include "framework/api/state.hpp"

namespace coagulum {

class NeighborList {
 public:
  // r_cut: the largest centre distance at which a pair interacts.
  // G: the shear rate of the flow the particles are carried by (0: quiescent).
  // r_near: entries closer than this at the build are listed once more as
  // near(); until the next build only they can come closer than r_near - skin.
  void configure(double r_cut, double skin, bool periodic_x, double Lx, double G = 0,
                 double r_near = 0);
  bool stale(const State& s) const;
  void build(const State& s);
  void ensure(const State& s) {
    if (stale(s)) build(s);
  }

  // Pairs (i < j) within r_cut + skin at the last build, as CSR rows.
  std::size_t rows() const { return start_.empty() ? 0 : start_.size() - 1; }
  const std::uint32_t* begin(std::size_t i) const { return list_.data() + start_[i]; }
  const std::uint32_t* end(std::size_t i) const { return list_.data() + start_[i + 1]; }
  std::size_t pairs() const { return list_.size(); }
  // The near entries: positions in the list (ascending) and their rows.
  const std::vector<std::uint32_t>& near() const { return near_; }
  const std::vector<std::uint32_t>& near_rows() const { return near_row_; }
  std::uint64_t builds() const { return builds_; }

 private:
  double r_cut_ = 0, skin_ = 0, Lx_ = 0, G_ = 0, t0_ = 0, r_near_ = 0;
  std::vector<std::uint32_t> near_, near_row_;
  bool periodic_ = false;
  Eigen::ArrayXd x0_, y0_;
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> list_;
  std::uint64_t builds_ = 0;
};

}  // namespace coagulum
