#include "framework/analysis/analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/connected_components.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "framework/api/box.hpp"
#include "framework/api/constants.hpp"
#include "framework/api/error.hpp"
#include "framework/engine/cell_grid.hpp"

namespace coagulum {

namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

// The bond graph on the cell grid: cells at least r_c = 2 R_p + h_bond wide, so
// that every bonded pair lies in the same or in adjacent cells. Vertices are the
// particles in cell order (order[v] is the particle of vertex v), which keeps
// both the pair search and the component search local in memory.
struct BondGraph {
  std::vector<std::uint32_t> order;
  std::vector<Edge> edges;  // both directions of every bonded pair
};

template <int D>
BondGraph bond_graph(const std::array<const double*, D>& p, std::size_t n, const BondGeometry& g) {
  BondGraph bg;
  const double r_c = 2 * g.R_p + g.h_bond, r2 = r_c * r_c;
  Box<D> box;
  if constexpr (D == 3)
    box = g.box3;
  else if (g.periodic_x)
    box = box.with_period(0, g.Lx);

  // Keep the grid O(N) however sparse the particles are: at most ~2 cells
  // per particle.
  CellGrid<D> grid;
  typename CellGrid<D>::Guard guard;
  guard.where = "find_aggregates";
  grid.bin(box, p, n, r_c, 2.0 * static_cast<double>(n) + 16, guard);
  bg.order = grid.order();
  // The coordinates in cell order, taken into the periods (a sheared box's
  // gradient axis first, moving the point along the flow by the offset).
  std::vector<typename Box<D>::Vec> sp(n);
  for (std::size_t v = 0; v < n; ++v) {
    for (int a = 0; a < D; ++a) sp[v][a] = p[a][bg.order[v]];
    box.wrap(sp[v]);
  }

  bg.edges.reserve(4 * n);
  grid.for_each_candidate([&](std::size_t v, std::size_t u) {
    const typename Box<D>::Vec d = box.separation(sp[v], sp[u]);
    double d2 = 0;
    for (int a = 0; a < D; ++a) d2 += d[a] * d[a];
    // h = u - 2 R_p < h_bond  <=>  u^2 < (2 R_p + h_bond)^2
    if (d2 < r2) {
      bg.edges.emplace_back(static_cast<std::uint32_t>(v), static_cast<std::uint32_t>(u));
      bg.edges.emplace_back(static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(v));
    }
  });
  return bg;
}

// Least-squares line y = a + b t.
struct Line {
  bool ok = false;
  double a = 0, b = 0;
};

// Fit over the samples idx of (t, v); times are shifted to the first sample for
// conditioning.
template <class Index>
Line fit_line(const std::vector<double>& t, const std::vector<double>& v, const Index& idx) {
  Line l;
  if (idx.size() < 2) return l;
  const double t0 = t[idx.front()];
  long double n = 0, st = 0, sv = 0;
  for (auto i : idx) {
    n += 1;
    st += t[i] - t0;
    sv += v[i];
  }
  const long double tm = st / n, vm = sv / n;
  long double stt = 0, stv = 0;
  for (auto i : idx) {
    const long double dt = t[i] - t0 - tm;
    stt += dt * dt;
    stv += dt * (v[i] - vm);
  }
  if (!(stt > 0)) return l;
  l.ok = true;
  l.b = static_cast<double>(stv / stt);
  l.a = static_cast<double>(vm - (stv / stt) * tm) - l.b * t0;
  return l;
}

// The largest slope of the centred least-squares lines of width w (see the
// header) in O(T) per width: the window sums slide along the samples, taken
// relative to a reference time that is reset (and the sums recomputed) after
// as many updates as the window holds, so that neither rounding nor the
// magnitude of t accumulates however long the run.
struct SlopeMax {
  bool ok = false;
  double slope = 0, t = 0;
};

class Smoother {
 public:
  Smoother(const std::vector<double>& t, const std::vector<double>& v) : t_(t), v_(v) {}

  double span() const { return t_.back() - t_.front(); }

  SlopeMax max_slope(double w) const {
    SlopeMax r;
    const std::size_t n = t_.size();
    const double half = 0.5 * w, eps = 1e-9 * span();
    const double t_first = t_.front(), t_last = t_.back();
    std::size_t lo = 0, hi = 0;  // the window [lo, hi) whose terms are in the sums
    std::size_t updates = 0;
    bool fresh = false;
    double ref = 0;
    long double s1 = 0, s2 = 0, sv = 0, stv = 0;
    auto add = [&](std::size_t j, long double sign) {
      const long double u = t_[j] - ref;
      s1 += sign * u;
      s2 += sign * u * u;
      sv += sign * v_[j];
      stv += sign * u * v_[j];
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (t_[i] - half < t_first - eps) continue;
      if (t_[i] + half > t_last + eps) break;
      std::size_t new_lo = lo, new_hi = std::max(hi, i + 1);
      while (t_[new_lo] < t_[i] - half - eps) ++new_lo;
      while (new_hi < n && t_[new_hi] <= t_[i] + half + eps) ++new_hi;
      const std::size_t moved = (new_lo - lo) + (new_hi - hi);
      if (!fresh || updates + moved > std::max<std::size_t>(new_hi - new_lo, 16)) {
        ref = t_[i];
        s1 = s2 = sv = stv = 0;
        for (std::size_t j = new_lo; j < new_hi; ++j) add(j, 1);
        updates = 0;
        fresh = true;
      } else {
        for (std::size_t j = hi; j < new_hi; ++j) add(j, 1);
        for (std::size_t j = lo; j < new_lo; ++j) add(j, -1);
        updates += moved;
      }
      lo = new_lo;
      hi = new_hi;
      const long double m = static_cast<long double>(hi - lo);
      if (m < 3) continue;
      const long double den = m * s2 - s1 * s1;
      if (!(den > 0)) continue;
      const double slope = static_cast<double>((m * stv - s1 * sv) / den);
      if (!r.ok || slope > r.slope) {
        r.ok = true;
        r.slope = slope;
        r.t = t_[i];
      }
    }
    return r;
  }

 private:
  const std::vector<double>& t_;
  const std::vector<double>& v_;
};

double median_spacing(const std::vector<double>& t) {
  std::vector<double> d(t.size() - 1);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) d[i] = t[i + 1] - t[i];
  auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  return *mid;
}

// Net doublet formations the steepest window must hold for the automatic width
// (relative counting noise sqrt(1.2 / 50) ~ 15%); each adds 2 to n_p2.
constexpr double kAutoFormations = 50;
constexpr double kAutoLadder = 1.25;

void doublet_rate(const std::vector<double>& t, const std::vector<double>& np2,
                  const KineticsParams& p, Kinetics& k) {
  if (t.size() < 3) return;
  const Smoother sm(t, np2);
  SlopeMax best;
  double w_used = 0;
  if (p.smooth_window > 0) {
    w_used = std::min(p.smooth_window, sm.span());
    best = sm.max_slope(w_used);
    if (!best.ok)
      throw Error(fmt::format(
          "analysis.smooth_window = {} s holds fewer than 3 samples (median spacing {} s)",
          p.smooth_window, median_spacing(t)));
  } else {
    // The smallest width whose steepest window holds kAutoFormations; when
    // none does, the one whose steepest window holds the most.
    const double w_max = 0.25 * sm.span();
    double w = std::min(4 * median_spacing(t), w_max);
    SlopeMax most;
    double w_most = 0;
    for (;;) {
      const SlopeMax m = sm.max_slope(w);
      if (m.ok && m.slope * w >= 2 * kAutoFormations) {
        best = m;
        w_used = w;
        break;
      }
      if (m.ok && (!most.ok || m.slope * w > most.slope * w_most)) {
        most = m;
        w_most = w;
      }
      if (w >= w_max) break;
      w = std::min(w * kAutoLadder, w_max);
    }
    if (!best.ok && most.ok) {
      best = most;
      w_used = w_most;
    }
    if (!best.ok) {  // too few samples for any window on the ladder
      w_used = sm.span();
      best = sm.max_slope(w_used);
    }
  }
  if (!best.ok) return;
  k.smooth_window_used = w_used;
  k.r11_max = std::max(0.0, 0.5 * best.slope);  // r11 = 1/2 d n_p2/dt
  k.t_r11_max = best.t;
  // Variance of a least-squares slope over a Poisson stream of rate r: 1.2 r / w.
  const double formations = k.r11_max * w_used;
  k.r11_rel_noise = formations > 0 ? std::sqrt(1.2 / formations) : 0;
}

void characteristic_time(const std::vector<double>& t, const std::vector<double>& np,
                         const KineticsParams& p, Kinetics& k) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  k.t_c = nan;
  k.lag_a = k.lag_b = k.growth_a = k.growth_b = nan;
  auto fail = [&](std::string why) {
    k.t_c_reached = false;
    k.t_c_note = std::move(why);
  };
  const std::size_t n = t.size();
  if (n == 0) return fail("no samples");
  const double M = *std::max_element(np.begin(), np.end());
  if (!(M > 0)) return fail("no aggregates formed (n_p = 0 throughout)");

  // Lag line: samples before n_p first reaches lag_fraction M.
  std::size_t i_lag = 0;
  while (i_lag < n && np[i_lag] < p.lag_fraction * M) ++i_lag;
  std::vector<std::size_t> lag;
  for (std::size_t i = 0; i < i_lag; ++i) lag.push_back(i);
  const Line l = fit_line(t, np, lag);
  if (l.ok) {
    k.lag_a = l.a;
    k.lag_b = l.b;
  }

  // Growth line: the first passage from growth_lo M to growth_hi M.
  std::size_t i_lo = 0;
  while (i_lo < n && np[i_lo] < p.growth_lo * M) ++i_lo;
  std::size_t i_hi = i_lo;
  while (i_hi < n && np[i_hi] <= p.growth_hi * M) ++i_hi;
  std::vector<std::size_t> growth;
  for (std::size_t i = i_lo; i < i_hi; ++i)
    if (np[i] >= p.growth_lo * M && np[i] <= p.growth_hi * M) growth.push_back(i);
  const Line gl = fit_line(t, np, growth);
  if (gl.ok) {
    k.growth_a = gl.a;
    k.growth_b = gl.b;
  }

  if (!l.ok)
    return fail(fmt::format("lag line not fitted: {} sample(s) before n_p reaches {} x max",
                            lag.size(), p.lag_fraction));
  if (!gl.ok)
    return fail(fmt::format("growth line not fitted: {} sample(s) with {} <= n_p/max <= {}",
                            growth.size(), p.growth_lo, p.growth_hi));
  if (!(gl.b > l.b)) return fail("the growth line is not steeper than the lag line");
  k.t_c = (l.a - gl.a) / (gl.b - l.b);  // a_l + b_l t = a_g + b_g t
  if (k.t_c < t.front())
    return fail(fmt::format(
        "the two lines intersect at t = {:.4g} s, before the run starts: no distinct lag phase",
        k.t_c));
  if (k.t_c > t.back())
    return fail(fmt::format("the two lines intersect at t = {:.4g} s, after the run ends", k.t_c));

  // The plateau: the final stretch, as long as the growth window, must come
  // after it and have levelled off.
  const double D = t[growth.back()] - t[growth.front()];
  std::size_t f = n;
  while (f > 0 && t[f - 1] >= t.back() - D) --f;
  f = std::min(f, n >= 3 ? n - 3 : std::size_t{0});
  k.t_c_awaits_plateau = true;
  if (i_hi >= n || f <= growth.back())
    return fail("the run ends before n_p levels off (no plateau after the growth window)");
  std::vector<std::size_t> tail;
  for (std::size_t i = f; i < n; ++i) tail.push_back(i);
  const Line pl = fit_line(t, np, tail);
  if (!pl.ok || pl.b > p.plateau_slope_fraction * gl.b)
    return fail(fmt::format(
        "the run ends before n_p levels off (final slope {:.3g} s^-1 > {} x growth slope "
        "{:.3g} s^-1)",
        pl.b, p.plateau_slope_fraction, gl.b));
  k.t_c_reached = true;
  k.t_c_awaits_plateau = false;
  k.t_c_note.clear();
}

}  // namespace

ClusterStats find_aggregates(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                             const BondGeometry& g, std::vector<int>* labels) {
  if (g.dim == 3) throw Error("find_aggregates: a 3D geometry needs the z coordinates");
  return find_aggregates(x, y, Eigen::ArrayXd(), g, labels);
}

ClusterStats find_aggregates(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                             const Eigen::ArrayXd& z, const BondGeometry& g,
                             std::vector<int>* labels) {
  if (x.size() != y.size() || (g.dim == 3 && z.size() != x.size()))
    throw Error(fmt::format("find_aggregates: {} x, {} y and {} z coordinates", x.size(), y.size(),
                            z.size()));
  if (g.dim == 3 && !z.isFinite().all())
    throw Error("find_aggregates: non-finite particle position");
  if (!(g.R_p > 0)) throw Error(fmt::format("find_aggregates: R_p = {} must be > 0", g.R_p));
  if (!(2 * g.R_p + g.h_bond > 0))
    throw Error(fmt::format("find_aggregates: h_bond = {} must be > -2 R_p", g.h_bond));
  if (g.periodic_x && !(g.Lx > 0 && std::isfinite(g.Lx)))
    throw Error(fmt::format("find_aggregates: periodic Lx = {} must be > 0", g.Lx));
  if (!x.isFinite().all() || !y.isFinite().all())
    throw Error("find_aggregates: non-finite particle position");
  const std::size_t n = static_cast<std::size_t>(x.size());
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw Error("find_aggregates: too many particles");

  ClusterStats st;
  if (n == 0) {
    if (labels) labels->clear();
    return st;
  }
  const BondGraph bg = g.dim == 3 ? bond_graph<3>({x.data(), y.data(), z.data()}, n, g)
                                  : bond_graph<2>({x.data(), y.data()}, n, g);
  if (bg.edges.empty()) {
    // No bond: every particle is a component of its own, numbered as it is
    // (what the graph search below gives, without it; a stable suspension
    // is sampled so for most of its run).
    st.largest = 1;
    if (labels) {
      labels->resize(n);
      for (std::size_t i = 0; i < n; ++i) (*labels)[i] = static_cast<int>(i);
    }
    return st;
  }

  // A compressed-sparse-row graph rather than an adjacency_list: built from
  // the edge list in O(E) without an allocation per vertex or edge, it labels
  // 1e6 particles several times faster. Directed, with both directions of
  // every bond, its components are those of the undirected bond graph.
  using Graph =
      boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                         boost::no_property, std::uint32_t, std::uint32_t>;
  const Graph graph(boost::edges_are_unsorted_multi_pass, bg.edges.begin(), bg.edges.end(), n);
  std::vector<int> vcomp(n);
  const int nc = boost::connected_components(graph, vcomp.data());

  // Renumber in order of each component's lowest particle index.
  std::vector<int> comp(n), rename(static_cast<std::size_t>(nc), -1);
  std::vector<int> by_particle(n);
  for (std::size_t v = 0; v < n; ++v) by_particle[bg.order[v]] = vcomp[v];
  int next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int& r = rename[static_cast<std::size_t>(by_particle[i])];
    if (r < 0) r = next++;
    comp[i] = r;
  }

  std::vector<std::size_t> size(static_cast<std::size_t>(nc), 0);
  for (int c : comp) ++size[static_cast<std::size_t>(c)];
  st.largest = 1;
  for (std::size_t s : size) {
    if (s >= 2) {
      st.n_p += s;
      ++st.n_aggregates;
    }
    if (s == 2) st.n_p2 += 2;
    st.largest = std::max(st.largest, s);
  }
  if (labels) *labels = std::move(comp);
  return st;
}

Kinetics analyze_kinetics(const std::vector<SeriesPoint>& series, const KineticsInputs& in,
                          const KineticsParams& p) {
  if (in.N == 0) throw Error("analyze_kinetics: N must be > 0");
  if (!(in.A_T > 0) && !(in.V_T > 0))
    throw Error(fmt::format("analyze_kinetics: A_T = {} or V_T = {} must be > 0", in.A_T, in.V_T));
  if (!(in.R_p > 0)) throw Error(fmt::format("analyze_kinetics: R_p = {} must be > 0", in.R_p));
  if (!(in.kT > 0)) throw Error(fmt::format("analyze_kinetics: kT = {} must be > 0", in.kT));
  if (!(in.eta_F >= 0) || !(in.G >= 0)) throw Error("analyze_kinetics: eta_F and G must be >= 0");
  if (!(p.lag_fraction > 0 && p.lag_fraction < 1))
    throw Error(fmt::format("analysis.lag_fraction = {} must be in (0, 1)", p.lag_fraction));
  if (!(p.growth_lo > 0 && p.growth_lo < p.growth_hi && p.growth_hi <= 1))
    throw Error(fmt::format("analysis: need 0 < growth_lo < growth_hi <= 1 (got {}, {})",
                            p.growth_lo, p.growth_hi));
  if (!(p.smooth_window >= 0))
    throw Error(fmt::format("analysis.smooth_window = {} must be >= 0", p.smooth_window));
  if (!(p.plateau_slope_fraction > 0))
    throw Error(
        fmt::format("analysis.plateau_slope_fraction = {} must be > 0", p.plateau_slope_fraction));
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!std::isfinite(series[i].t))
      throw Error(fmt::format("analyze_kinetics: sample {} has time {}", i, series[i].t));
    if (i > 0 && !(series[i].t > series[i - 1].t))
      throw Error(fmt::format("analyze_kinetics: times not increasing at sample {}", i));
  }

  Kinetics k;
  const double R3 = in.R_p * in.R_p * in.R_p;
  k.Pe = 3 * pi * R3 * in.eta_F * in.G / in.kT;  // flow Peclet number (MODEL.md §4)
  k.k11_smoluchowski = 32 * R3 * in.G / 3;       // eq 24
  k.beta_2d = 4 * in.G * in.R_p * in.R_p;        // 2D analogue: G (2 R_p)^2

  std::vector<double> t(series.size()), np(series.size()), np2(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    t[i] = series[i].t;
    np[i] = static_cast<double>(series[i].s.n_p);
    np2[i] = static_cast<double>(series[i].s.n_p2);
  }
  doublet_rate(t, np2, p, k);

  const double N = static_cast<double>(in.N);
  // eq 22 in 2D: V_p A_T / A_p with A_p = pi R_p^2; in 3D the true volume.
  const double V_T = in.V_T > 0 ? in.V_T : 4.0 / 3.0 * in.R_p * in.A_T;
  k.k11 = 2 * V_T * k.r11_max / (N * N);                         // eq 21
  k.beta = in.V_T > 0 ? 0.0 : 2 * in.A_T * k.r11_max / (N * N);  // eq 21 with A_T for V_T
  const double c = N / V_T;                                      // initial number concentration
  k.t_c11 = k.k11 > 0 ? 1 / (c * k.k11) : std::numeric_limits<double>::infinity();  // eq 25

  characteristic_time(t, np, p, k);
  return k;
}

}  // namespace coagulum
