// lees_edwards_3d (MODEL.md §8): in a dilute suspension of Brownian spheres
// (drag, fluid torque and noise only, no pair forces) the mean velocity at
// height y is the imposed flow u = G (y - H/2) everywhere in the box, in the
// bins that touch the moving faces as in the middle. Coordinates are never
// wrapped during a run, so the particles diffuse through the y faces and
// carry the extended flow with them; folded back into the primary box by m
// periods (y - m H) a particle's image moves at v_x - m G H (the image
// velocity). A profile that left that out would be off by G H times the
// fraction of folded samples, which this test makes large.
//
// The parameters: a viscosity of 1e-6 Pa s, so that a sphere moves about its
// radius per momentum relaxation time tau = m / zeta and diffuses across the
// box (H = 20 R_p) in H^2 / 2D = 200 tau; nothing here depends on the
// viscosity otherwise (the expected profile is the flow's). G H = 0.1 m/s,
// about sqrt(kT/m): the flow stands out of the thermal velocities, and the
// image velocity of a folded sample is as large as the flow across the box.
//
// Statistics: 8 bins across H (the first and last touch the faces), samples
// 5 tau apart, the standard errors from block averages over 40 blocks of
// 150 tau each (the naive error, every sample independent, is printed
// beside: they agree, the samples being nearly uncorrelated). Each bin's mean
// v_x must equal G (<y>_bin - H/2) within 5 standard errors (about 3.5e-4
// m/s, 0.4 % of sqrt(kT/m)), the fitted slope G within 5 of its standard
// error (about 0.4 % of G), and the line vanish at H/2 likewise. Folding
// without the image velocity puts the bins off by up to 0.07 m/s, 200
// standard errors: the test checks that too.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/api/registry.hpp"
#include "tests/support.hpp"

using namespace coagulum;

namespace {

constexpr double kR = 50e-9, kRho = 1050, kEta = 1e-6, kT_K = 298.15;
constexpr double kPi = 3.14159265358979323846, kBoltzmann = 1.380649e-23;
constexpr double kL = 2e-6, kH = 1e-6, kW = 2e-6, kG = 1e5;
const double kT = kBoltzmann * kT_K;
const double kMass = 4.0 / 3.0 * kPi * kR * kR * kR * kRho;
const double kZeta = 6 * kPi * kEta * kR, kTau = kMass / kZeta;

constexpr int kBins = 8;
constexpr int kBlocks = 40;

// Per bin and time block: the sums of the samples' values, for a block
// average (the ratio estimator of a mean over blocks of unequal counts).
struct Blocked {
  std::vector<double> n, s;  // [block]
  Blocked() : n(kBlocks, 0.0), s(kBlocks, 0.0) {}
  void add(int b, double v) {
    n[b] += 1;
    s[b] += v;
  }
  double count() const {
    double c = 0;
    for (double x : n) c += x;
    return c;
  }
  double mean() const {
    double c = 0, t = 0;
    for (int b = 0; b < kBlocks; ++b) {
      c += n[b];
      t += s[b];
    }
    return t / c;
  }
  // The standard error of mean() from the scatter of the block means,
  // weighted by their counts: blocks far longer than the correlation time
  // are independent whatever the correlation within them.
  double se() const {
    const double m = mean(), nbar = count() / kBlocks;
    double q = 0;
    for (int b = 0; b < kBlocks; ++b) {
      const double d = (s[b] - m * n[b]) / nbar;
      q += d * d;
    }
    return std::sqrt(q / (kBlocks * (kBlocks - 1.0)));
  }
};

struct Profile {
  Blocked v[kBins], y[kBins], r[kBins];  // v_x, y and v_x - G (y - H/2), folded
  test::Mean naive[kBins];               // r, as if every sample were independent
};

}  // namespace

TEST_CASE(
    "lees_edwards_3d: the mean velocity of a dilute Brownian suspension is the linear flow "
    "G (y - H/2) across the moving faces") {
  const double dt = kTau / 4;
  const std::string text = fmt::format(
      "scenario: le_profile\nseed: 7\n"
      "material: {{ R_p: {:.17g}, rho_p: {:.17g} }}\nfluid: {{ eta_F: {:.17g}, T: {:.17g} }}\n"
      "domain: {{ kind: lees_edwards_3d, L: {:.17g}, H: {:.17g}, W: {:.17g}, phi: 0.05, "
      "G: {:.17g} }}\n"
      "interactions:\n  stokes_drag: {{}}\n  fluid_torque: {{}}\n  brownian: {{}}\n"
      "integrator: {{ kind: verlet, dt: {:.17g}, drag: exact }}\nrun: {{ t_end: 1e-9 }}\n",
      kR, kRho, kEta, kT_K, kL, kH, kW, kG, dt);
  auto c = compose(parse_scenario(text, "<le_profile>"));
  auto in = std::move(c.integrator);
  auto scene = Scene::build(std::move(c), true);
  State& s = scene->state;
  REQUIRE(s.three_d());
  const std::size_t n = s.size();
  // The flow the domain imposes vanishes at mid-height, y0 = H/2.
  {
    double ux = 0, uy = 0;
    scene->domain().fluid_velocity(0, 0.5 * kH, ux, uy);
    REQUIRE(ux == 0);
    scene->domain().fluid_velocity(0, kH, ux, uy);
    REQUIRE(ux == doctest::Approx(0.5 * kG * kH).epsilon(1e-12));
  }
  long long step = 0;
  auto advance = [&](int k) {
    for (int q = 0; q < k; ++q) in->advance_to(*scene, static_cast<double>(++step) * dt);
  };
  advance(static_cast<int>(std::lround(20 * kTau / dt)));  // the velocities thermalise
  // Samples 5 tau apart (a velocity relative to the flow keeps exp(-5) =
  // 0.7 % of itself), 1200 rounds: 6000 tau, over which a sphere diffuses
  // sqrt(2 D t) = 5.5 H in y (D = kT / zeta).
  const int every = static_cast<int>(std::lround(5 * kTau / dt)), rounds = 1200;
  Profile p, broken;  // broken: folded without the image velocity
  double folded = 0, samples = 0;
  for (int k = 0; k < rounds; ++k) {
    advance(every);
    const int block = k * kBlocks / rounds;
    for (std::size_t i = 0; i < n; ++i) {
      const double m = std::floor(s.y[i] / kH);
      const double yf = s.y[i] - m * kH;
      const double vf = s.vx[i] - m * kG * kH;  // the image's velocity
      const int b = std::min(kBins - 1, static_cast<int>(yf / kH * kBins));
      const double u = kG * (yf - 0.5 * kH);
      p.v[b].add(block, vf);
      p.y[b].add(block, yf);
      p.r[b].add(block, vf - u);
      p.naive[b].add(vf - u);
      broken.v[b].add(block, s.vx[i]);
      broken.r[b].add(block, s.vx[i] - u);
      folded += m != 0;
      samples += 1;
    }
  }
  const double sv = std::sqrt(kT / kMass);
  MESSAGE(fmt::format(
      "{} spheres, {} steps of tau/4, tau = {:.3g} s; G H = {:.4g} m/s, sqrt(kT/m) = {:.4g} m/s; "
      "{:.1f} % of the samples folded",
      n, step, kTau, kG * kH, sv, 100 * folded / samples));
  // The image velocity matters: most samples are of spheres that left the box.
  CHECK(folded > 0.5 * samples);

  // Each bin, the faces' included: mean v_x against G (<y>_bin - H/2), the
  // error from the block averages (40 blocks of 150 tau); the naive error,
  // taking every sample as independent, beside it.
  int broken_off = 0;
  std::vector<double> yb(kBins), vb(kBins), wb(kBins);
  for (int b = 0; b < kBins; ++b) {
    const double expected = kG * (p.y[b].mean() - 0.5 * kH);
    MESSAGE(fmt::format(
        "bin {} (y/H in [{:.3f}, {:.3f})): {:.0f} samples, <y> = {:.4f} H, <v_x> = {:.5f} m/s, "
        "G (<y> - H/2) = {:.5f} m/s, difference {:+.5f} +- {:.5f} m/s (naive {:.5f}); "
        "without the image velocity {:+.4f} m/s off",
        b, b / double(kBins), (b + 1) / double(kBins), p.v[b].count(), p.y[b].mean() / kH,
        p.v[b].mean(), expected, p.r[b].mean(), p.r[b].se(), p.naive[b].se(), broken.r[b].mean()));
    CHECK(p.v[b].count() > 0.08 * samples);  // about 1/8 of the samples in each bin
    CHECK(std::abs(p.r[b].mean()) <= 5 * p.r[b].se());
    broken_off += std::abs(broken.r[b].mean()) > 5 * broken.r[b].se();
    yb[b] = p.y[b].mean();
    vb[b] = p.v[b].mean();
    wb[b] = 1 / (p.v[b].se() * p.v[b].se());
  }
  // The profile folded without the image velocity fails the same check.
  CHECK(broken_off > 0);

  // The weighted least-squares line through the bin means: slope G, zero at
  // y = H/2, each within five of its standard errors.
  double sw = 0, swy = 0, swv = 0;
  for (int b = 0; b < kBins; ++b) {
    sw += wb[b];
    swy += wb[b] * yb[b];
    swv += wb[b] * vb[b];
  }
  const double ym = swy / sw, vm = swv / sw;
  double sxx = 0, sxv = 0;
  for (int b = 0; b < kBins; ++b) {
    sxx += wb[b] * (yb[b] - ym) * (yb[b] - ym);
    sxv += wb[b] * (yb[b] - ym) * (vb[b] - vm);
  }
  const double slope = sxv / sxx, slope_se = std::sqrt(1 / sxx);
  const double at_mid = vm + slope * (0.5 * kH - ym);
  const double at_mid_se = std::sqrt(1 / sw + (0.5 * kH - ym) * (0.5 * kH - ym) / sxx);
  double chi2 = 0;
  for (int b = 0; b < kBins; ++b) {
    const double d = vb[b] - (vm + slope * (yb[b] - ym));
    chi2 += wb[b] * d * d;
  }
  MESSAGE(fmt::format(
      "fitted slope {:.6g} +- {:.3g} s^-1 (G = {:.6g}, ratio {:.5f} +- {:.5f}); v_x at y = H/2 "
      "{:+.5f} +- {:.5f} m/s; chi^2 = {:.2f} for {} degrees of freedom",
      slope, slope_se, kG, slope / kG, slope_se / kG, at_mid, at_mid_se, chi2, kBins - 2));
  CHECK(std::abs(slope - kG) <= 5 * slope_se);
  CHECK(std::abs(at_mid) <= 5 * at_mid_se);
}
