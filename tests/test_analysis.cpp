// Aggregates and kinetics (MODEL.md §4): cluster counting on hand-built
// configurations, t_c and k11 on synthetic curves with known answers, and the
// closed-form constants.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "framework/analysis/analysis.hpp"
#include "framework/api/constants.hpp"
#include "framework/api/error.hpp"

using namespace coagulum;

namespace {

constexpr double R = 50e-9;        // R_p
constexpr double hb = 1e-9;        // h_bond
constexpr double L = 12.5e-6;      // the paper's L
constexpr double d_in = 100.5e-9;  // centre distance of a bonded pair: h = 0.5 nm

struct Pos {
  Eigen::ArrayXd x, y;
  void add(double xi, double yi) {
    x.conservativeResize(x.size() + 1);
    y.conservativeResize(y.size() + 1);
    x[x.size() - 1] = xi;
    y[y.size() - 1] = yi;
  }
};

BondGeometry open_geometry() { return BondGeometry{R, hb, false, 0}; }
BondGeometry periodic_geometry(double Lx = L) { return BondGeometry{R, hb, true, Lx}; }

// An independent O(N^2) reference: union-find over all pairs, labels numbered
// by each component's lowest index (the order find_aggregates promises).
std::vector<int> brute_labels(const Pos& p, const BondGeometry& g) {
  const int n = static_cast<int>(p.x.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double dx = p.x[j] - p.x[i];
      if (g.periodic_x) dx -= g.Lx * std::round(dx / g.Lx);
      const double dy = p.y[j] - p.y[i];
      if (std::sqrt(dx * dx + dy * dy) - 2 * g.R_p < g.h_bond) parent[root(i)] = root(j);
    }
  std::map<int, int> id;
  std::vector<int> out(n);
  for (int i = 0; i < n; ++i) {
    const int r = root(i);
    if (!id.count(r)) {
      const int next = static_cast<int>(id.size());
      id[r] = next;
    }
    out[i] = id[r];
  }
  return out;
}

ClusterStats stats_of(const std::vector<int>& labels) {
  std::map<int, std::size_t> size;
  for (int l : labels) ++size[l];
  ClusterStats s;
  s.largest = labels.empty() ? 0 : 1;
  for (auto [l, n] : size) {
    if (n >= 2) {
      s.n_p += n;
      ++s.n_aggregates;
    }
    if (n == 2) s.n_p2 += 2;
    s.largest = std::max(s.largest, n);
  }
  return s;
}

void check_stats(const ClusterStats& s, std::size_t n_p, std::size_t n_p2, std::size_t n_agg,
                 std::size_t largest) {
  CHECK(s.n_p == n_p);
  CHECK(s.n_p2 == n_p2);
  CHECK(s.n_aggregates == n_agg);
  CHECK(s.largest == largest);
}

}  // namespace

TEST_CASE("isolated particles: no aggregates - every particle its own component") {
  Pos p;
  for (int i = 0; i < 5; ++i) p.add(1e-6 + i * 300e-9, 2e-6);
  std::vector<int> lab;
  check_stats(find_aggregates(p.x, p.y, periodic_geometry(), &lab), 0, 0, 0, 1);
  CHECK(lab == std::vector<int>{0, 1, 2, 3, 4});
}

TEST_CASE("an empty configuration has no aggregates") {
  std::vector<int> lab{7};
  check_stats(find_aggregates(Eigen::ArrayXd(), Eigen::ArrayXd(), open_geometry(), &lab), 0, 0, 0,
              0);
  CHECK(lab.empty());
}

TEST_CASE("a straight chain is one aggregate") {
  Pos p;
  for (int i = 0; i < 10; ++i) p.add(1e-6 + i * d_in, 3e-6 + 1e-10 * i);
  std::vector<int> lab;
  check_stats(find_aggregates(p.x, p.y, open_geometry(), &lab), 10, 0, 1, 10);
  CHECK(std::all_of(lab.begin(), lab.end(), [](int l) { return l == 0; }));
}

TEST_CASE("doublets and isolated particles") {
  Pos p;
  for (int k = 0; k < 3; ++k) {  // three doublets, differently oriented
    const double a = 0.7 * k, x0 = 1e-6 + k * 1e-6, y0 = 2e-6;
    p.add(x0, y0);
    p.add(x0 + d_in * std::cos(a), y0 + d_in * std::sin(a));
  }
  p.add(5e-6, 1e-6);
  p.add(5e-6 + 2 * R + 2 * hb, 1e-6);  // h = 2 h_bond: not bonded
  std::vector<int> lab;
  check_stats(find_aggregates(p.x, p.y, open_geometry(), &lab), 6, 6, 3, 2);
  CHECK(lab[0] == lab[1]);
  CHECK(lab[2] == lab[3]);
  CHECK(lab[4] == lab[5]);
  CHECK(lab[0] != lab[2]);
  CHECK(lab[6] != lab[7]);
}

TEST_CASE("two separate aggregates: a chain of 4 and a triangle") {
  Pos p;
  for (int i = 0; i < 4; ++i) p.add(1e-6 + i * d_in, 1e-6);
  p.add(4e-6, 4e-6);
  p.add(4e-6 + d_in, 4e-6);
  p.add(4e-6 + 0.5 * d_in, 4e-6 + d_in * std::sqrt(3.0) / 2);
  p.add(2e-6, 5e-6);  // a loner
  std::vector<int> lab;
  check_stats(find_aggregates(p.x, p.y, periodic_geometry(), &lab), 7, 0, 2, 4);
  CHECK(lab == std::vector<int>{0, 0, 0, 0, 1, 1, 1, 2});
}

TEST_CASE("a pair just below h_bond is bonded - just above it is not") {
  // 1e-6 relative in h is 1e-15 m, far above the ~1e-21 m rounding of
  // coordinates near 3 um, so the two sides of the threshold are resolved.
  for (double f : {1 - 1e-6, 1 + 1e-6}) {
    Pos p;
    p.add(3e-6, 2e-6);
    p.add(3e-6 + (2 * R + f * hb) * 0.6, 2e-6 + (2 * R + f * hb) * 0.8);
    const ClusterStats s = find_aggregates(p.x, p.y, periodic_geometry());
    CAPTURE(f);
    CHECK(s.n_p2 == (f < 1 ? 2u : 0u));
  }
}

TEST_CASE("a pair bonded only through the periodic image") {
  Pos p;
  p.add(20e-9, 1e-6);
  p.add(L - 80.5e-9, 1e-6);  // image distance 100.5 nm, direct distance ~ L
  check_stats(find_aggregates(p.x, p.y, periodic_geometry()), 2, 2, 1, 2);
  check_stats(find_aggregates(p.x, p.y, open_geometry()), 0, 0, 0, 1);
  // Coordinates outside [0, L) are wrapped.
  p.x[1] -= L;
  check_stats(find_aggregates(p.x, p.y, periodic_geometry()), 2, 2, 1, 2);
}

TEST_CASE("a ring across the periodic boundary at x = 0/L is one aggregate") {
  const int K = 12;
  const double r = d_in / (2 * std::sin(pi / K));  // neighbours at d_in
  Pos p;
  for (int k = 0; k < K; ++k) {
    double x = r * std::cos(2 * pi * (k + 0.5) / K);  // centred on x = 0
    if (x < 0) x += L;
    p.add(x, 2e-6 + r * std::sin(2 * pi * (k + 0.5) / K));
  }
  std::vector<int> lab;
  check_stats(find_aggregates(p.x, p.y, periodic_geometry(), &lab), K, 0, 1, K);
  CHECK(std::all_of(lab.begin(), lab.end(), [](int l) { return l == 0; }));
  // Without periodicity it falls apart into the halves on either side of x = 0.
  check_stats(find_aggregates(p.x, p.y, open_geometry()), K, 0, 2, K / 2);
}

TEST_CASE("random configurations agree with an all-pairs reference") {
  std::mt19937_64 rng(12345);
  struct Case {
    bool periodic;
    double Lx;
    int n;
  };
  // Mean bond count ~2 per particle (below percolation: many aggregates). A
  // period of 2.5 r_c gives a single cell across, 3.5 r_c the smallest grid
  // (3 cells) whose stencil wraps.
  for (Case c : {Case{true, 10e-6, 1000}, Case{false, 10e-6, 1000}, Case{true, 2.5 * 101e-9, 30},
                 Case{true, 3.5 * 101e-9, 40}}) {
    std::uniform_real_distribution<double> ux(0, c.Lx), uy(0, 1.5e-6);
    Pos p;
    for (int i = 0; i < c.n; ++i) p.add(ux(rng), uy(rng));
    const BondGeometry g{R, hb, c.periodic, c.Lx};
    std::vector<int> lab;
    const ClusterStats s = find_aggregates(p.x, p.y, g, &lab);
    const std::vector<int> ref = brute_labels(p, g);
    CAPTURE(c.periodic);
    CAPTURE(c.Lx);
    CHECK(lab == ref);
    const ClusterStats rs = stats_of(ref);
    check_stats(s, rs.n_p, rs.n_p2, rs.n_aggregates, rs.largest);
    CHECK(s.n_aggregates > 0);  // the comparison saw bonds at all
  }
}

TEST_CASE("widely spread particles do not blow up the grid") {
  Pos p;
  p.add(0, 0);
  p.add(d_in, 0);
  p.add(1.0, 1.0);  // a metre away: the grid must not be (1 m / 101 nm)^2 cells
  check_stats(find_aggregates(p.x, p.y, open_geometry()), 2, 2, 1, 2);
}

TEST_CASE("a million particles: 1000 rings of 1000 around the periodic box") {
  const int rows = 1000, cols = 1000;
  const double Lx = cols * d_in;  // each row closes on itself through x = 0/Lx
  const double dy = 2 * R + 2 * hb;
  Pos p;
  p.x.resize(rows * cols);
  p.y.resize(rows * cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      p.x[r * cols + c] = c * d_in + (r % 2) * 0.5 * d_in;
      p.y[r * cols + c] = r * dy;
    }
  std::vector<int> lab;
  check_stats(find_aggregates(p.x, p.y, periodic_geometry(Lx), &lab), rows * cols, 0, rows, cols);
  CHECK(lab[0] == 0);
  CHECK(lab[cols - 1] == 0);
  CHECK(lab[cols] == 1);
  CHECK(lab[rows * cols - 1] == rows - 1);
}

TEST_CASE("find_aggregates rejects bad input") {
  Pos p;
  p.add(0, 0);
  p.add(std::nan(""), 0);
  CHECK_THROWS_AS(find_aggregates(p.x, p.y, open_geometry()), Error);
  p.x[1] = 1e-6;
  CHECK_THROWS_AS(find_aggregates(p.x, p.y, BondGeometry{0, hb, false, 0}), Error);
  CHECK_THROWS_AS(find_aggregates(p.x, p.y, BondGeometry{R, hb, true, 0}), Error);
  CHECK_THROWS_AS(find_aggregates(p.x, p.y.head(1), open_geometry()), Error);
}

// ---------------------------------------------------------------------------
// Kinetics

namespace {

KineticsInputs paper_inputs() {
  KineticsInputs in;
  in.N = 4000;
  in.A_T = L * L / 2;
  in.R_p = R;
  in.eta_F = 1e-3;
  in.G = 6.4e4;
  in.kT = k_B * 298.15;
  return in;
}

SeriesPoint point(double t, double n_p, double n_p2 = 0) {
  SeriesPoint s;
  s.t = t;
  s.s.n_p = static_cast<std::size_t>(std::llround(n_p));
  s.s.n_p2 = static_cast<std::size_t>(std::llround(n_p2));
  return s;
}

// n_p: lag line 1e6 s^-1 from 0 to 200 (= 0.05 x 4000) at t_k = 2e-4 s, then
// growth at 4e7 s^-1 to 4000, then flat; one sample per microsecond, every
// value an integer, so both fitted lines are exact and t_c = t_k.
std::vector<SeriesPoint> sigmoid_like(int samples = 600, double creep = 0) {
  std::vector<SeriesPoint> s;
  for (int i = 0; i < samples; ++i) {
    const double growth = 200.0 + 40.0 * (i - 200);
    double n = i <= 200 ? i : std::min(4000.0, growth);
    // With creep: from 3800 on, n_p grows on at creep x the growth slope.
    if (creep > 0 && i > 290) n = 3800.0 + creep * 40.0 * (i - 290);
    s.push_back(point(i * 1e-6, n));
  }
  return s;
}

}  // namespace

TEST_CASE("closed forms at the paper's defaults (MODEL.md §7)") {
  const Kinetics k = analyze_kinetics({}, paper_inputs(), {});
  // Exact formulas to rounding: 32 R^3 G / 3, 4 G R^2.
  CHECK(k.k11_smoluchowski == doctest::Approx(32.0 * 1.25e-22 * 6.4e4 / 3).epsilon(1e-12));
  CHECK(k.beta_2d == doctest::Approx(6.4e-10).epsilon(1e-12));
  // MODEL.md quotes 8.5e-17 m^3/s and Pe = 18.3, to the digits shown.
  CHECK(k.k11_smoluchowski == doctest::Approx(8.5e-17).epsilon(0.006));
  CHECK(k.Pe == doctest::Approx(18.3).epsilon(0.003));
  // And Pe = 258 at G = 9.0e5 s^-1.
  KineticsInputs hi = paper_inputs();
  hi.G = 9.0e5;
  CHECK(analyze_kinetics({}, hi, {}).Pe == doctest::Approx(258).epsilon(0.002));
  CHECK_FALSE(k.t_c_reached);
  CHECK(k.r11_max == 0);
  CHECK(std::isinf(k.t_c11));
}

TEST_CASE("k11 from n_p2 with a known largest slope") {
  // n_p2 rises by 1 per sample, then by 4 per sample (slope 4e8 s^-1), then
  // falls by 1 per sample; every phase is 300 samples of 10 ns. A window inside
  // one phase fits it exactly, one across a kink gives a slope in between, so
  // the maximum is 4e8 s^-1 to rounding: r11_max = 2e8 s^-1.
  std::vector<SeriesPoint> s;
  double v = 0;
  for (int i = 0; i < 900; ++i) {
    s.push_back(point(i * 1e-8, 0, v));
    v += i < 300 ? 1 : i < 600 ? 4 : -1;
  }
  for (double w : {0.0, 1e-6}) {  // automatic and explicit windows
    KineticsParams p;
    p.smooth_window = w;
    const Kinetics k = analyze_kinetics(s, paper_inputs(), p);
    CAPTURE(w);
    CHECK(k.r11_max == doctest::Approx(2e8).epsilon(1e-9));
    CHECK(k.t_r11_max > 3e-6);
    CHECK(k.t_r11_max < 6e-6);
    // V_T = 4/3 R_p A_T = 5.2083e-18 m^3 (eq 22); k11 = 2 V_T r11 / N^2 (eq 21).
    CHECK(k.k11 == doctest::Approx(1.30208333e-16).epsilon(1e-8));
    CHECK(k.beta == doctest::Approx(2 * 7.8125e-11 * 2e8 / 1.6e7).epsilon(1e-9));
    // eq 25: t_c11 = 1 / (c k11) = N / (2 r11) = 1e-5 s.
    CHECK(k.t_c11 == doctest::Approx(1e-5).epsilon(1e-9));
    if (w > 0) {
      CHECK(k.smooth_window_used == w);
    } else {
      // The smallest ladder width with slope x w >= 100: 4e-8 x 1.25^9 s.
      CHECK(k.smooth_window_used == doctest::Approx(4e-8 * std::pow(1.25, 9)).epsilon(1e-9));
    }
  }
}

TEST_CASE("a short-lived rise of n_p2 still gives its slope") {
  // n_p2 rises by 2 per 100 ns sample (2e7 s^-1) to 40 at 2 us, falls back to
  // 0 by 6 us and stays there to 20 us: only 20 formations, fewer than the
  // automatic rule asks for, so the window is the one whose steepest fit holds
  // the most (slope x w largest). On this tent that window spans the rise and
  // reaches up to one ladder step (25%) past the peak, which flattens the fit
  // by at most 15%: r11_max in [0.85, 1] x 1e7 s^-1. A quarter-run window
  // would see only the fall and give 0.
  std::vector<SeriesPoint> s;
  for (int i = 0; i <= 200; ++i) {
    const double n2 = i <= 20 ? 2.0 * i : std::max(0.0, 40.0 - (i - 20));
    s.push_back(point(i * 1e-7, 0, n2));
  }
  const Kinetics k = analyze_kinetics(s, paper_inputs(), {});
  CHECK(k.r11_max >= 0.85e7);
  CHECK(k.r11_max <= 1e7 * (1 + 1e-9));
  CHECK(k.smooth_window_used >= 2e-6 / 1.25);
  CHECK(k.smooth_window_used <= 2e-6 * 1.25);
  CHECK(k.r11_rel_noise > 0.2);  // ~20 formations: the noise is reported as large
}

TEST_CASE("doublet rate of a regular staircase on uneven sampling") {
  // One formation (+2 in n_p2) every 100 ns, i.e. 1e7 s^-1, for 20 us, then
  // none; samples every ~1 ns with a deterministic jitter. The staircase stays
  // within +-1 of a line, so a least-squares slope over w is off by at most
  // 3/w; the automatic w holds >= 50 formations (w >= 5 us), hence <= 3%.
  std::vector<SeriesPoint> s;
  for (int i = 0; i < 30000; ++i) {
    const double t = (i + 0.3 * std::sin(1.7 * i)) * 1e-9;
    const double n2 = 2 * std::floor(std::min(t, 2e-5) / 1e-7);
    s.push_back(point(t, 0, n2));
  }
  const Kinetics k = analyze_kinetics(s, paper_inputs(), {});
  CHECK(k.smooth_window_used >= 5e-6);
  CHECK(k.smooth_window_used <= 5e-6 * 1.25);
  CHECK(k.r11_max == doctest::Approx(1e7).epsilon(0.03));
}

TEST_CASE("doublet rate of a Poisson stream of formations") {
  // Rate 1e7 s^-1 for 40 us (about 400 formations), then none. With the
  // automatic window (~50 formations, noise ~15%) the maximum over the burst
  // leans high: over ten seeds it came out 1.33 +- 0.14 times the rate, so
  // [0.9, 1.8] is three standard deviations either side (the draws depend on
  // the standard library's distributions). A factor-2 error in the rate fails.
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> gap(1e7);
  std::vector<double> events;
  for (double t = gap(rng); t < 4e-5; t += gap(rng)) events.push_back(t);
  std::vector<SeriesPoint> s;
  std::size_t e = 0;
  for (int i = 0; i <= 6000; ++i) {
    const double t = i * 1e-8;
    while (e < events.size() && events[e] <= t) ++e;
    s.push_back(point(t, 0, 2.0 * static_cast<double>(e)));
  }
  const Kinetics k = analyze_kinetics(s, paper_inputs(), {});
  CHECK(k.r11_max > 0.9e7);
  CHECK(k.r11_max < 1.8e7);
  CHECK(k.r11_max * k.smooth_window_used >= 50);
  CHECK(k.r11_rel_noise == doctest::Approx(std::sqrt(1.2 / (k.r11_max * k.smooth_window_used))));
  CHECK(k.r11_rel_noise <= 0.155);
}

TEST_CASE("t_c of a piecewise-linear lag - growth and plateau is the kink") {
  const Kinetics k = analyze_kinetics(sigmoid_like(), paper_inputs(), {});
  CHECK(k.t_c_reached);
  CHECK(k.t_c_note.empty());
  CHECK(k.t_c == doctest::Approx(2e-4).epsilon(1e-9));
  CHECK(k.lag_a == doctest::Approx(0).scale(1e-6));
  CHECK(k.lag_b == doctest::Approx(1e6).epsilon(1e-9));
  CHECK(k.growth_b == doctest::Approx(4e7).epsilon(1e-9));
  CHECK(k.growth_a == doctest::Approx(200 - 4e7 * 2e-4).epsilon(1e-9));
}

TEST_CASE("the growth window follows growth_lo and growth_hi") {
  // Growth at 4e7 s^-1 up to 2000, then at 2e7 s^-1 to 4000.
  std::vector<SeriesPoint> s;
  for (int i = 0; i < 700; ++i) {
    double n = i <= 200 ? i : 200.0 + 40.0 * (i - 200);
    if (n > 2000) n = std::min(4000.0, 2000.0 + 20.0 * (i - 245));
    s.push_back(point(i * 1e-6, n));
  }
  const Kinetics dflt = analyze_kinetics(s, paper_inputs(), {});
  CHECK(dflt.t_c_reached);
  CHECK(dflt.growth_b < 3.9e7);  // the band 800..3200 straddles both slopes
  CHECK(dflt.growth_b > 2.1e7);
  KineticsParams p;
  p.growth_lo = 0.06;  // 240 .. 1800: the first slope only
  p.growth_hi = 0.45;
  const Kinetics k = analyze_kinetics(s, paper_inputs(), p);
  CHECK(k.t_c_reached);
  CHECK(k.growth_b == doctest::Approx(4e7).epsilon(1e-9));
  CHECK(k.t_c == doctest::Approx(2e-4).epsilon(1e-9));
}

TEST_CASE("a run that ends during growth reports t_c not reached") {
  // Ends at n_p = 3400: max(n_p) is not the plateau.
  const Kinetics mid = analyze_kinetics(sigmoid_like(281), paper_inputs(), {});
  CHECK_FALSE(mid.t_c_reached);
  CHECK(mid.t_c_note.find("levels off") != std::string::npos);
  CHECK(std::isfinite(mid.t_c));  // the provisional intersection is still there
  // Ends 5 samples into the plateau: shorter than the growth window (~60).
  const Kinetics knee = analyze_kinetics(sigmoid_like(300), paper_inputs(), {});
  CHECK_FALSE(knee.t_c_reached);
  // The same curve run long enough is reached (see above); a 120-sample
  // plateau is enough.
  CHECK(analyze_kinetics(sigmoid_like(420), paper_inputs(), {}).t_c_reached);
}

TEST_CASE("a plateau that still creeps counts by plateau_slope_fraction") {
  // From 3800 on, n_p keeps growing at 5% of the growth slope, to 4420 at the
  // end: max(n_p) is the last sample, yet the growth has clearly stopped.
  const auto s = sigmoid_like(600, 0.05);
  CHECK(analyze_kinetics(s, paper_inputs(), {}).t_c_reached);  // 5% < 10%
  KineticsParams strict;
  strict.plateau_slope_fraction = 0.01;
  CHECK_FALSE(analyze_kinetics(s, paper_inputs(), strict).t_c_reached);
}

TEST_CASE("t_c not reached when a line cannot be fitted") {
  std::vector<SeriesPoint> jump;  // 0 at the first sample, 4000 from the second
  for (int i = 0; i < 100; ++i) jump.push_back(point(i * 1e-6, i == 0 ? 0 : 4000));
  const Kinetics k = analyze_kinetics(jump, paper_inputs(), {});
  CHECK_FALSE(k.t_c_reached);
  CHECK(k.t_c_note.find("lag line") != std::string::npos);
  CHECK(std::isnan(k.lag_b));

  std::vector<SeriesPoint> none;
  for (int i = 0; i < 100; ++i) none.push_back(point(i * 1e-6, 0));
  const Kinetics z = analyze_kinetics(none, paper_inputs(), {});
  CHECK_FALSE(z.t_c_reached);
  CHECK(z.r11_max == 0);
  CHECK(std::isinf(z.t_c11));
}

TEST_CASE("analyze_kinetics rejects bad input") {
  auto s = sigmoid_like();
  std::swap(s[10], s[11]);
  CHECK_THROWS_AS(analyze_kinetics(s, paper_inputs(), {}), Error);
  KineticsInputs in = paper_inputs();
  in.N = 0;
  CHECK_THROWS_AS(analyze_kinetics({}, in, {}), Error);
  KineticsParams p;
  p.growth_lo = 0.9;
  CHECK_THROWS_AS(analyze_kinetics({}, paper_inputs(), p), Error);
  KineticsParams w;
  w.smooth_window = 1e-7;  // a tenth of the sample spacing
  CHECK_THROWS_AS(analyze_kinetics(sigmoid_like(), paper_inputs(), w), Error);
}
