// brownian-accuracy: the stochastic scheme's accuracy against the step size
// (docs/accuracy.md, "Thermal noise"). For a scenario with brownian and verlet
// (drag: exact), and each dt given, it starts from one equilibrated state,
// runs for a fixed simulated time and prints one row per dt:
//   kT_kin_t  m <|v - u|^2> / (2 kT)   translational kinetic temperature / T
//   kT_kin_r  I <(w - w_F)^2> / kT     rotational kinetic temperature / T
//   kT_conf   <sum_i |F_i|^2> / <sum_i laplacian_i U> / kT: the configurational
//             temperature of the conservative forces (pairs and walls; the
//             laplacian from the analytic pair force, differentiated by a
//             central difference of 1e-13 m)
//   D_y       <dy^2> / (2 t) over windows of t_window, over kT/zeta
// each with its standard error from 10 blocks of the run. A step that fails
// (the stability guard, a non-finite state) is reported as such.
//   brownian-accuracy SCENARIO T_EQUIL T_RUN T_WINDOW DT...
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "framework/api/integrator.hpp"
#include "framework/config/compose.hpp"
#include "framework/config/scenario.hpp"
#include "framework/engine/scene.hpp"

using namespace coagulum;

namespace {

struct Blocks {
  std::vector<double> num, den;  // per block: the sums of a ratio's numerator and denominator
  explicit Blocks(int n) : num(n, 0.0), den(n, 0.0) {}
  void add(int b, double x, double w = 1) {
    num[b] += x;
    den[b] += w;
  }
  double value() const {
    double a = 0, c = 0;
    for (std::size_t k = 0; k < num.size(); ++k) a += num[k], c += den[k];
    return a / c;
  }
  // Standard error of the ratio from the spread of the block ratios.
  double error() const {
    const double v = value();
    double s = 0;
    int n = 0;
    for (std::size_t k = 0; k < num.size(); ++k)
      if (den[k] > 0) {
        const double d = num[k] / den[k] - v;
        s += d * d;
        ++n;
      }
    return n > 1 ? std::sqrt(s / (n - 1) / n) : NAN;
  }
};

// The conservative forces' |F|^2 and laplacian of U summed over the particles.
void configurational(const Scene& scene, Forces& f, double& F2, double& lap) {
  const State& s = scene.state;
  scene.compute(s, scene.history.data(), f, nullptr);  // exact-drag mode: no drag in f
  F2 = (f.fx.square() + f.fy.square()).sum();
  lap = 0;
  const NormalProfile& prof = scene.profile();
  const double R = scene.medium().R_p, r_max = 2 * R + prof.range(), e = 1e-13;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double dx, dy;
      scene.separation(s, i, j, dx, dy);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= r_max * r_max) continue;
      const double r = std::sqrt(r2), h = r - 2 * R;
      const double F = prof.force(h), dF = (prof.force(h + e) - prof.force(h - e)) / (2 * e);
      // U(r) with U' = -F, U'' = -dF/dh; in 2D the laplacian with respect to
      // either particle is U'' + U'/r.
      lap += 2 * (-dF - F / r);
    }
  for (const auto& term : scene.wall_terms())
    for (const Wall& w : scene.domain().walls())
      for (std::size_t i = 0; i < n; ++i) {
        const double H = w.side * (s.y[i] - w.y) - R;
        if (H >= term->range()) continue;
        lap += -(term->force(H + e) - term->force(H - e)) / (2 * e);
      }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    fmt::print(stderr, "usage: {} SCENARIO T_EQUIL T_RUN T_WINDOW DT...\n", argv[0]);
    return 2;
  }
  try {
    const std::string path = argv[1];
    const double t_eq = std::atof(argv[2]), t_run = std::atof(argv[3]), t_win = std::atof(argv[4]);
    const Scenario base = load_scenario(path);
    const double kT = base.medium.kT(), m = base.medium.mass(), I = base.medium.inertia();
    const double zeta = 6 * pi * base.medium.eta_F * base.medium.R_p;
    // One equilibrated start for every dt: the scenario's own dt over t_eq.
    Composition parts = compose(base);
    auto in = std::move(parts.integrator);
    auto scene = Scene::build(std::move(parts));
    in->advance_to(*scene, t_eq);
    const State start = scene->state;
    const std::size_t n = start.size();
    fmt::print(
        "# {}: {} particles, equilibrated {:g} s at dt = {:g} s; runs of {:g} s, D over "
        "windows of {:g} s\n",
        path, n, t_eq, static_cast<double>(base.integrator["dt"]), t_run, t_win);
    fmt::print("dt\tkT_kin_t\terr\tkT_kin_r\terr\tkT_conf\terr\tD_y\terr\tstatus\n");
    constexpr int kBlocks = 10;
    for (int a = 5; a < argc; ++a) {
      const double dt = std::atof(argv[a]);
      Scenario sc = base;
      sc.integrator.set("dt", dt);
      Composition p = compose(sc);
      auto integ = std::move(p.integrator);
      auto sc_scene = Scene::build(std::move(p), false);
      Scene& S = *sc_scene;
      S.state = start;
      S.state.t = 0;
      S.end_step();
      Blocks kt(kBlocks), kr(kBlocks), conf(kBlocks), D(kBlocks);
      Forces f;
      const double w_F = S.domain().fluid_rotation();
      const auto steps = static_cast<long long>(std::llround(t_run / dt));
      const long long every = std::max(1LL, std::llround(2e-10 / dt));
      const long long win = std::max(1LL, std::llround(t_win / dt));
      std::vector<double> y0(start.y.data(), start.y.data() + n);
      std::string status = "ok";
      try {
        for (long long k = 1; k <= steps; ++k) {
          integ->advance_to(S, static_cast<double>(k) * dt);
          const int b = static_cast<int>((k - 1) * kBlocks / steps);
          const State& s = S.state;
          if (k % every == 0) {
            for (std::size_t i = 0; i < n; ++i) {
              double ux, uy;
              S.domain().fluid_velocity(s.x[i], s.y[i], ux, uy);
              const double vx = s.vx[i] - ux, vy = s.vy[i] - uy, w = s.omega[i] - w_F;
              kt.add(b, 0.5 * m * (vx * vx + vy * vy) / kT);
              kr.add(b, I * w * w / kT);
            }
            double F2, lap;
            configurational(S, f, F2, lap);
            conf.add(b, F2 / kT, lap);
          }
          if (k % win == 0) {
            for (std::size_t i = 0; i < n; ++i) {
              const double dy = s.y[i] - y0[i];
              D.add(b, dy * dy / (2 * static_cast<double>(win) * dt) / (kT / zeta));
              y0[i] = s.y[i];
            }
          }
        }
      } catch (const std::exception& e) {
        status = std::string("failed: ") + e.what();
        for (char& c : status)
          if (c == '\t' || c == '\n') c = ' ';
      }
      fmt::print("{:.3g}\t{:.5f}\t{:.5f}\t{:.5f}\t{:.5f}\t{:.5f}\t{:.5f}\t{:.5f}\t{:.5f}\t{}\n", dt,
                 kt.value(), kt.error(), kr.value(), kr.error(), conf.value(), conf.error(),
                 D.value(), D.error(), status);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "brownian-accuracy: {}\n", e.what());
    return 1;
  }
  return 0;
}
