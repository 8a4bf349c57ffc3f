#pragma once
// The box the particles live in. Each axis is either
//   * periodic with period L: a coordinate is taken into [0, L) when wrapped,
//     and a separation is reduced to its nearest image;
//   * bounded by walls at lo and hi: a particle centre belongs to the box when
//     lo <= x <= hi;
//   * open (unbounded).
// This is the one place where the program takes periodic images: the pair
// loop, the neighbour list, the cell grid, placement and the aggregate search
// all take them from here.
//
// Lees-Edwards images (MODEL.md §8, bulk shear). A sheared box names a
// gradient axis g and a flow axis f, both periodic, and an offset Delta: the
// image of a point one period up along g, p + L_g e_g, is moved by +Delta
// along f (for a steady shear rate G, Delta = G L_g t, taken modulo L_f by the
// caller or not: the flow axis is periodic, so any multiple of L_f is the
// same image). The nearest image then takes the image along g first, shifts
// the flow component by the image count times Delta, and takes the images of
// the other periodic axes (f included) after it. A point wrapped across a g
// face moves by -Delta along f per period it crosses; wrap() returns the
// crossings, so that the caller can shift the velocity along f by the
// matching -G L_g. No domain of the 2D engine shears its box.
//
// The dimension is a compile-time parameter: Box<2> (Box2) for the 2D engine,
// Box<3> (Box3) for the 3D one (axes x, y, z: 0, 1, 2).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "framework/api/error.hpp"

namespace coagulum {

template <int D>
class Box {
  static_assert(D == 2 || D == 3, "a box has two or three axes");

 public:
  using Vec = std::array<double, D>;
  enum class Boundary : unsigned char { open, periodic, walls };

  // Open along every axis.
  Box() {
    for (int a = 0; a < D; ++a) {
      lo_[a] = -std::numeric_limits<double>::infinity();
      hi_[a] = std::numeric_limits<double>::infinity();
    }
  }

  // The same box with `axis` periodic of period L (> 0, finite).
  Box with_period(int axis, double L) const {
    check_axis(axis);
    if (!(L > 0 && L < std::numeric_limits<double>::infinity()))
      throw Error("a periodic axis needs a finite period > 0, not " + text(L));
    Box b = *this;
    b.boundary_[axis] = Boundary::periodic;
    if (axis != b.gradient_) b.plain_ |= 1u << axis;
    b.L_[axis] = L;
    b.inv_L_[axis] = 1.0 / L;
    b.lo_[axis] = -std::numeric_limits<double>::infinity();
    b.hi_[axis] = std::numeric_limits<double>::infinity();
    return b;
  }
  // The same box with `axis` bounded by walls at lo < hi (either may be
  // infinite: a half space).
  Box with_walls(int axis, double lo, double hi) const {
    check_axis(axis);
    if (!(lo < hi)) throw Error("walls need lo < hi, not " + text(lo) + " and " + text(hi));
    if (axis == gradient_ || axis == flow_)
      throw Error("the gradient and flow axes of a sheared box stay periodic");
    Box b = *this;
    b.boundary_[axis] = Boundary::walls;
    b.plain_ &= ~(1u << axis);
    b.L_[axis] = b.inv_L_[axis] = 0;
    b.lo_[axis] = lo;
    b.hi_[axis] = hi;
    return b;
  }
  // The same box with Lees-Edwards images: across the faces normal to
  // `gradient` the images are offset by `offset` along `flow` (both axes
  // periodic and distinct).
  Box with_shear(int gradient, int flow, double offset) const {
    check_axis(gradient);
    check_axis(flow);
    if (gradient == flow || !periodic(gradient) || !periodic(flow))
      throw Error("a sheared box needs distinct periodic gradient and flow axes");
    Box b = *this;
    b.gradient_ = gradient;
    b.flow_ = flow;
    b.plain_ &= ~(1u << gradient);
    return b.with_shear_offset(offset);
  }
  // The same sheared box at another offset (a steady shear moves it with time).
  Box with_shear_offset(double offset) const {
    if (!sheared()) throw Error("only a sheared box has an image offset");
    if (!std::isfinite(offset)) throw Error("the image offset must be finite");
    Box b = *this;
    b.offset_ = offset;
    return b;
  }

  Boundary boundary(int axis) const { return boundary_[axis]; }
  bool periodic(int axis) const { return boundary_[axis] == Boundary::periodic; }
  bool walled(int axis) const { return boundary_[axis] == Boundary::walls; }
  // The period and its inverse; 0 unless the axis is periodic.
  double period(int axis) const { return L_[axis]; }
  double inverse_period(int axis) const { return inv_L_[axis]; }
  // The walls; -inf and +inf unless the axis is walled.
  double lo(int axis) const { return lo_[axis]; }
  double hi(int axis) const { return hi_[axis]; }
  bool sheared() const { return gradient_ >= 0; }
  int shear_gradient() const { return gradient_; }  // -1 unless sheared
  int shear_flow() const { return flow_; }          // -1 unless sheared
  double shear_offset() const { return offset_; }

  // The number of periods in a separation d: d * inv_L rounded to the
  // nearest integer (halves to even), as a double, by adding and taking away
  // 1.5 * 2^52, which leaves no fraction to a sum of that size. Two additions
  // instead of a conversion to an integer and back (whose latency was a
  // fifth of the 3D pair loop). It takes the same integer as truncating
  // q +- 0.5, as earlier versions did, except for a quotient within one
  // rounding of a half: a pair half a period apart, which interacts with
  // neither image.
  // |d| must stay below 2^51 periods.
  static double periods(double d, double inv_L) {
    constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
    return (d * inv_L + kRound) - kRound;
  }
  // d reduced to its nearest image along a periodic axis of period L.
  static double nearest_image(double d, double L, double inv_L) {
    return d - L * periods(d, inv_L);
  }

  // The separation vector from a to b, b - a at its nearest image. With
  // Lees-Edwards images it is the nearest whenever the pair is closer than
  // half of every period (the only pairs that interact).
  Vec separation(const Vec& a, const Vec& b) const {
    Vec d;
    for (int k = 0; k < D; ++k) d[k] = b[k] - a[k];
    if (gradient_ >= 0) d = shear_image(d);
    for (int k = 0; k < D; ++k)
      if (plain_ & (1u << k)) d[k] = nearest_image(d[k], L_[k], inv_L_[k]);
    return d;
  }

  // Whether a particle centre at p lies in the box: on the inner side of
  // every wall, lo <= p <= hi (false for a coordinate that is not a number;
  // a periodic or open axis is never left).
  bool contains(const Vec& p) const {
    for (int k = 0; k < D; ++k)
      if (boundary_[k] == Boundary::walls && !((p[k] - lo_[k]) >= 0 && (hi_[k] - p[k]) >= 0))
        return false;
    return true;
  }

  // A coordinate along `axis` taken into [0, L) when the axis is periodic
  // (x - L floor(x / L), a rounding to L taken as 0); unchanged otherwise.
  double wrap(int axis, double x) const {
    std::int64_t m;
    return boundary_[axis] == Boundary::periodic ? wrap_period(x, L_[axis], m) : x;
  }
  // Every periodic coordinate of p taken into [0, L), the gradient axis of a
  // sheared box first (moving p along the flow axis by -offset per period).
  // Returns the periods subtracted along each axis (0 along the others).
  std::array<std::int64_t, D> wrap(Vec& p) const {
    std::array<std::int64_t, D> m{};
    if (gradient_ >= 0) {
      p[gradient_] = wrap_period(p[gradient_], L_[gradient_], m[gradient_]);
      p[flow_] -= offset_ * static_cast<double>(m[gradient_]);
    }
    for (int k = 0; k < D; ++k)
      if (plain_ & (1u << k)) p[k] = wrap_period(p[k], L_[k], m[k]);
    return m;
  }

 private:
  static void check_axis(int axis) {
    if (axis < 0 || axis >= D)
      throw Error("a box axis must lie in [0, " + std::to_string(D) + "), not " +
                  std::to_string(axis));
  }
  // d at its image along a sheared gradient axis, the flow component moved
  // by the image count times the offset. Out of line and by value, so that
  // the separation of an unsheared box keeps its components in registers.
  [[gnu::noinline]] Vec shear_image(Vec d) const {
    const double m = periods(d[gradient_], inv_L_[gradient_]);
    d[gradient_] -= L_[gradient_] * m;
    d[flow_] -= offset_ * m;
    return d;
  }
  static std::string text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }
  // x - L m in [0, L), m = floor(x / L) corrected for rounding.
  static double wrap_period(double x, double L, std::int64_t& m) {
    double f = std::floor(x / L);
    double r = x - L * f;
    if (r < 0) {  // x / L rounded up to the integer above a tiny negative remainder
      r += L;
      f -= 1;
    }
    if (r >= L) {  // a remainder within rounding of L
      r = 0;
      f += 1;
    }
    m = static_cast<std::int64_t>(f);
    return r;
  }

  std::array<Boundary, D> boundary_{};
  std::array<double, D> L_{}, inv_L_{};
  std::array<double, D> lo_{}, hi_{};
  unsigned plain_ = 0;  // the periodic axes imaged on their own (not a sheared gradient axis)
  int gradient_ = -1, flow_ = -1;
  double offset_ = 0;
};

using Box2 = Box<2>;
using Box3 = Box<3>;

}  // namespace coagulum
