// shear_cell_2d: periodic in x, walls at y = 0 (fixed) and y = L/2 (moving),
// linear shear flow with zero velocity at y = R_p (MODEL.md §2).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/registry.hpp"
#include "framework/engine/capacity.hpp"
#include "framework/engine/cell_grid.hpp"

namespace coagulum {
namespace {

class ShearCell2d final : public Domain {
 public:
  ShearCell2d(const Params& p, const Medium& m)
      : L_(p["L"]), H_(0.5 * p["L"]), phi_(p["phi"]), G_(p["G"]), min_gap_(p["min_gap"]), m_(m) {
    if (H_ < 2 * (m.R_p + min_gap_))
      throw Error(
          fmt::format("L = {:g} m leaves no room for a particle of radius {:g} m", L_, m.R_p));
    const double n = phi_ * L_ * H_ / (pi * m.R_p * m.R_p);
    n_ = checked_particle_count(
        n,
        fmt::format("domain.L = {:g} m, domain.phi = {:g} and material.R_p = {:g} m make", L_, phi_,
                    m.R_p),
        "phi L^2/2 / (pi R_p^2)", "domain.L");
  }

  std::size_t count() const { return n_; }

  // Random sequential addition on the cell grid, no two surfaces closer than
  // min_gap, none closer to a wall than min_gap.
  void initialize(State& s, std::uint64_t seed) const override { place(s, 0, seed); }
  // The same around the first `fixed` particles of s, which stay.
  void initialize_around(State& s, std::size_t fixed, std::uint64_t seed) const override {
    if (fixed > count())
      throw Error(fmt::format("{} particles given beforehand, more than the {} of the domain",
                              fixed, count()));
    place(s, fixed, seed);
  }
  std::size_t particle_count() const override { return count(); }
  double min_gap() const override { return min_gap_; }
  // Periodic in x, walls at y = 0 and y = H.
  Box2 box() const override { return Box2{}.with_period(0, L_).with_walls(1, 0.0, H_); }
  std::vector<Wall> walls() const override {
    return {{0.0, +1, 0.0}, {H_, -1, G_ * (H_ - 2 * m_.R_p)}};
  }
  void fluid_velocity(double, double y, double& ux, double& uy) const override {
    ux = G_ * (y - m_.R_p);
    uy = 0;
  }
  double fluid_rotation() const override { return -0.5 * G_; }
  double shear_rate() const override { return G_; }
  bool linear_shear_flow(double& u0) const override {
    u0 = -G_ * m_.R_p;
    return true;
  }
  double area() const override { return L_ * H_; }

 private:
  // Random sequential addition of particles fixed..count() around the first
  // `fixed` of s. With fixed = 0 it is the placement of a fresh scene.
  void place(State& s, std::size_t fixed, std::uint64_t seed) const {
    const std::size_t n = count();
    const double R = m_.R_p, d_min = 2 * R + min_gap_;
    const double y_lo = R + min_gap_, y_hi = H_ - R - min_gap_;
    // Cells at least d_min wide over the box, and no more of them than about
    // two per particle however dilute the particles are.
    const Box2 b = box();
    CellGrid<2> grid;
    grid.layout(b, d_min, 2.0 * static_cast<double>(n) + 16);
    std::vector<std::vector<std::uint32_t>> cells(grid.cells());
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0, L_), uy(y_lo, y_hi);
    if (fixed == 0) {
      s.resize(n);
    } else {
      const State given = s;
      s.resize(n);
      for (std::size_t k = 0; k < fixed; ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        s.x[i] = given.x[i];
        s.y[i] = given.y[i];
        s.vx[i] = given.vx[i];
        s.vy[i] = given.vy[i];
        s.omega[i] = given.omega[i];
        cells[grid.cell_of({s.x[i], s.y[i]})].push_back(static_cast<std::uint32_t>(k));
      }
    }
    s.t = 0;
    const std::uint64_t max_attempts = 2000 * static_cast<std::uint64_t>(n) + 100000;
    std::uint64_t attempts = 0;
    for (std::size_t k = fixed; k < n;) {
      if (++attempts > max_attempts)
        throw Error(fmt::format(
            "random placement reached only phi = {:.4f} ({} of {} particles{}) after {} "
            "attempts; phi = {:g} is beyond what random sequential addition reaches here "
            "(about 0.5{})",
            k * pi * R * R / (L_ * H_), k, n,
            fixed ? fmt::format(", {} of them given beforehand", fixed) : "", max_attempts, phi_,
            fixed ? ", less around seed aggregates" : ""));
      const double x = ux(rng), y = uy(rng);
      const std::size_t c = grid.cell_of({x, y});
      bool ok = true;
      grid.for_each_neighbor_cell(c, [&](std::size_t c1) {
        for (std::size_t q = 0; ok && q < cells[c1].size(); ++q) {
          const std::uint32_t j = cells[c1][q];
          const Box2::Vec d = b.separation({x, y}, {s.x[j], s.y[j]});
          if (d[0] * d[0] + d[1] * d[1] < d_min * d_min) ok = false;
        }
      });
      if (!ok) continue;
      s.x[k] = x;
      s.y[k] = y;
      fluid_velocity(x, y, s.vx[k], s.vy[k]);
      s.omega[k] = fluid_rotation();
      cells[c].push_back(static_cast<std::uint32_t>(k));
      ++k;
    }
  }
  double L_, H_, phi_, G_, min_gap_;
  std::size_t n_ = 0;
  Medium m_;
};

const Registrar<Domain> registrar{
    {"shear_cell_2d",
     "periodic in x, walls at y = 0 and y = L/2, linear shear flow (MODEL.md §2)",
     {{positive("L", "m", 12.5e-6, "domain length; the domain is L x L/2"),
       ranged("phi", "-", 0.40, 0.0, 0.6, "area fraction of particles"),
       non_negative("G", "s^-1", 6.4e4, "shear rate"),
       non_negative("min_gap", "m", 1e-9, "least surface gap at placement")}}},
    [](const Params& p, const Medium& m) { return std::make_unique<ShearCell2d>(p, m); }};

}  // namespace
}  // namespace coagulum
