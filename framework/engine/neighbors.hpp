#pragma once
// Neighbour search: a Verlet list with a skin, built from the cell grid
// (cell_grid.hpp), with the box's nearest images (box.hpp). Rebuilt when a
// pair might have closed the skin since the last build: in a linear shear
// flow u_x = G y (flow along axis 0, gradient along axis 1) the displacements
// are measured from the affine motion G y0 t (which moves neighbours apart
// only by G |y_i - y_j| t), so particles carried by the flow need no rebuild.
//
// The dimension D is a compile-time parameter: the positions come as D
// coordinate arrays. NeighborList<2> serves the 2D engine (with overloads
// taking its State); NeighborList<3> is instantiated for the 3D engine. With
// a sheared (Lees-Edwards) box, the box given to configure() fixes the image
// offset of the build: a box whose offset moves with time is passed anew
// (set_box) before each build. Its images then move with the affine flow
// extended across the faces (the offset grows at G L_gradient), so that the
// displacements stale() measures from the affine motion need no correction.
#include <array>
#include <cstdint>
#include <vector>

#include "framework/api/box.hpp"
#include "framework/api/state.hpp"
#include "framework/engine/cell_grid.hpp"

namespace coagulum {

template <int D>
class NeighborList {
 public:
  using Points = std::array<const double*, D>;

  // r_cut: the largest centre distance at which a pair interacts.
  // box: the periodic axes and their images.
  // G: the shear rate of the flow the particles are carried by (0: quiescent).
  // r_near: entries closer than this at the build are listed once more as
  // near(); until the next build only they can come closer than r_near - skin.
  // u0: the flow's velocity along axis 0 at coordinate 0 of axis 1 (the flow
  // is u0 + G y), so that a uniform part of the flow is no displacement either.
  void configure(double r_cut, double skin, const Box<D>& box, double G = 0, double r_near = 0,
                 double u0 = 0);
  // The box of the next build (a sheared box at its current offset), the
  // list kept until then.
  void set_box(const Box<D>& box) { box_ = box; }
  // The skin and r_near of the next build; call it right before build(), as
  // stale() measures the list it has against the skin it was built with.
  void set_skin(double skin, double r_near) {
    skin_ = skin;
    r_near_ = r_near;
  }
  double skin() const { return skin_; }
  // The time of the last build.
  double built_at() const { return t0_; }
  // Whether the list may miss a pair of the n points p at time t:
  // !comparable(t, n) || beyond_skin(t, displacement2(t, p, 0, n)), the
  // parts a caller can share among threads.
  bool stale(double t, const Points& p, std::size_t n) const {
    return !comparable(t, n) || beyond_skin(t, displacement2(t, p, 0, n));
  }
  // Whether n points at time t can be measured against the list at all.
  bool comparable(double t, std::size_t n) const {
    return !start_.empty() && n == p0_[0].size() && t - t0_ >= 0;
  }
  // The largest squared displacement of the points [lo, hi) from the
  // affine motion since the build.
  double displacement2(double t, const Points& p, std::size_t lo, std::size_t hi) const;
  // Whether a largest squared displacement m2 at time t may bring a pair
  // from outside the list into r_cut.
  bool beyond_skin(double t, double m2) const;
  // The largest squared dt (v - u(p)) of the points [lo, hi): what a step
  // of dt that moves each point by dt times its velocity v after it
  // changes of its displacement from the affine motion u (the flow at the
  // point's position after the step; see Scene::drift_bound_).
  double velocity2(double dt, const Points& v, const Points& p, std::size_t lo,
                   std::size_t hi) const;
  // The shear rate and the velocity at coordinate 0 of the affine motion.
  double shear_rate() const { return G_; }
  double flow_offset() const { return u0_; }
  void build(double t, const Points& p, std::size_t n);
  void ensure(double t, const Points& p, std::size_t n) {
    if (stale(t, p, n)) build(t, p, n);
  }
  // The same for a 2D state (x and y arrays). Member templates, so that an
  // explicit instantiation for another D does not instantiate them.
  template <int E = D>
  requires(E == 2) bool stale(const State& s) const {
    return stale(s.t, Points{s.x.data(), s.y.data()}, s.size());
  }
  template <int E = D>
  requires(E == 2) void build(const State& s) {
    build(s.t, Points{s.x.data(), s.y.data()}, s.size());
  }
  template <int E = D>
  requires(E == 2) void ensure(const State& s) {
    ensure(s.t, Points{s.x.data(), s.y.data()}, s.size());
  }

  // Pairs (i < j) within r_cut + skin at the last build, as CSR rows.
  std::size_t rows() const { return start_.empty() ? 0 : start_.size() - 1; }
  const std::uint32_t* begin(std::size_t i) const { return list_.data() + start_[i]; }
  const std::uint32_t* end(std::size_t i) const { return list_.data() + start_[i + 1]; }
  std::size_t pairs() const { return start_.empty() ? 0 : start_.back(); }
  // Each entry's row (its pair's first particle), entry by entry: a loop over
  // the entries in order then needs no test for where a row ends. After the
  // last entry, both the entries and their rows hold kTail entries more of
  // particle 0, which a loop eight entries at a time may read.
  static constexpr std::size_t kTail = 7;
  const std::uint32_t* rows_of_entries() const { return row_.data(); }
  // The near entries: positions in the list (ascending; their rows are
  // rows_of_entries() there).
  const std::vector<std::uint32_t>& near() const { return near_; }
  // The near entries' pairs (row, second particle), as near(): a loop over
  // them then reads the list nowhere else.
  const std::vector<std::array<std::uint32_t, 2>>& near_pairs() const { return near_pairs_; }
  std::uint64_t builds() const { return builds_; }

 private:
  double r_cut_ = 0, skin_ = 0, G_ = 0, t0_ = 0, r_near_ = 0, u0_ = 0;
  Box<D> box_;
  std::vector<std::uint32_t> near_;
  std::vector<std::array<std::uint32_t, 2>> near_pairs_;
  std::array<std::vector<double>, D> p0_;  // positions at the build
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> list_, row_;
  std::uint64_t builds_ = 0;
};

}  // namespace coagulum
