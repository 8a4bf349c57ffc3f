#include "framework/engine/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "framework/api/error.hpp"
#include "framework/engine/pair_batch.hpp"

namespace coagulum {

Scene::Scene(Medium medium, std::unique_ptr<Domain> domain, std::unique_ptr<NormalProfile> profile,
             std::vector<std::unique_ptr<ContactTerm>> contact_terms,
             std::vector<std::unique_ptr<WallTerm>> wall_terms,
             std::vector<std::unique_ptr<ParticleTerm>> particle_terms)
    : medium_(medium),
      domain_(std::move(domain)),
      profile_(std::move(profile)),
      contact_terms_(std::move(contact_terms)),
      wall_terms_(std::move(wall_terms)),
      particle_terms_(std::move(particle_terms)),
      walls_(domain_->walls()),
      mass_(medium.mass()),
      inertia_(medium.inertia()) {
  set_exact_drag(false);
  cm_ = profile_->contact();
  R2_ = 2 * medium_.R_p;
  r2_max_ = (R2_ + profile_->range()) * (R2_ + profile_->range());
  // In contact below (2 R_p + h_x)^2: the pair loop and end_step agree on it.
  r2_hx_ = cm_ ? (R2_ + profile_->h_x()) * (R2_ + profile_->h_x()) : 0.0;
  dim_ = domain_->dimension();
  if (dim_ != 2 && dim_ != 3)
    throw Error(fmt::format("a domain of dimension {} (only 2 and 3 exist)", dim_));
  box_ = domain_->box();
  box3_ = domain_->box3();
  for (const auto& t : contact_terms_) {
    if (!(t->dimensions() & (1u << dim_)))
      throw Error(fmt::format("a contact sub-model of the scene has no {}D form", dim_));
    history_offsets_.push_back(history_size_);
    history_size_ += t->history_size(dim_);
  }
  for (const auto& t : particle_terms_)
    if (!(t->dimensions() & (1u << dim_)))
      throw Error(fmt::format("a particle term of the scene has no {}D form", dim_));
  if (history_size_ > kMaxHistory)
    throw Error(fmt::format(
        "the contact terms need {} history values per contact; at most {} are supported",
        history_size_, kMaxHistory));
  // The skin starts at 0.05 R_p and adapts at each build (adapt_skin).
  const double r_cut = 2 * medium_.R_p + std::max(profile_->range(), profile_->h_x());
  skin_min_ = kSkinMin * medium_.R_p;
  skin_max_ = kSkinMax * medium_.R_p;
  const double skin = kSkinStart * medium_.R_p;
  const double r_near = r_near_for(skin);
  double u0 = 0;
  if (dim_ == 3 && !domain_->linear_shear_flow(u0)) u0 = 0;
  if (dim_ == 3)
    neighbors3_.configure(r_cut, skin, box3_, domain_->shear_rate(), r_near, u0);
  else
    neighbors_.configure(r_cut, skin, box_, domain_->shear_rate(), r_near);
}

std::unique_ptr<Scene> Scene::build(Composition c, bool place) {
  std::unique_ptr<NormalProfile> profile;
  try {
    profile =
        std::make_unique<NormalProfile>(std::move(c.normal_terms), std::move(c.contact_model));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: interactions: {}", c.source, e.what()));
  }
  profile->tabulate(c.pair_table, 2 * c.medium.R_p);
  auto scene = std::make_unique<Scene>(c.medium, std::move(c.domain), std::move(profile),
                                       std::move(c.contact_terms), std::move(c.wall_terms),
                                       std::move(c.particle_terms));
  scene->fix_neighbor_skin(c.neighbor_skin);
  scene->thermal_ = std::move(c.thermal_noise);
  if (scene->thermal_) scene->thermal_->set_seed(c.seed);
  if (place) {
    try {
      scene->domain().initialize(scene->state, c.seed);
    } catch (const Error& e) {
      throw Error(fmt::format("{}: domain: {}", c.source, e.what()));
    }
    scene->sort_spatially();
    scene->end_step();
  }
  return scene;
}

void Scene::sort_spatially() {
  State& s = state;
  const std::size_t n = s.size();
  if (n < 2) return;
  // Bands in y as high as a neighbour-list cell, in 3D each band in rows
  // as deep in z, by x within a band (a row): the neighbours of a particle
  // then lie in a few runs of nearby particles in memory (its own row, the
  // rows beside it, the band above), which a loop over the particles walks
  // in step, and stay there under a shear along x.
  const double band = 2 * medium_.R_p + std::max(profile_->range(), profile_->h_x());
  const double y_lo = s.y.minCoeff();
  const double z_lo = s.three_d() ? s.z.minCoeff() : 0.0;
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  auto key = [&](std::uint32_t i) {
    return std::array<double, 2>{std::floor((s.y[i] - y_lo) / band),
                                 s.three_d() ? std::floor((s.z[i] - z_lo) / band) : 0.0};
  };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const std::array<double, 2> ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : s.x[a] < s.x[b];
  });
  State sorted;
  sorted.resize(n, s.dim);
  sorted.t = s.t;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    sorted.x[k] = s.x[i];
    sorted.y[k] = s.y[i];
    sorted.vx[k] = s.vx[i];
    sorted.vy[k] = s.vy[i];
    sorted.omega[k] = s.omega[i];
    if (s.three_d()) {
      sorted.z[k] = s.z[i];
      sorted.vz[k] = s.vz[i];
      sorted.omega_x[k] = s.omega_x[i];
      sorted.omega_y[k] = s.omega_y[i];
    }
  }
  s = std::move(sorted);
}

Scene::LinearDrag Scene::linear_drag() const {
  LinearDrag d;
  for (const auto& t : particle_terms_) {
    d.c_v += t->translational_coefficient();
    d.c_w += t->rotational_coefficient();
  }
  return d;
}

void Scene::set_exact_drag(bool on) {
  exact_drag_ = on;
  force_particle_terms_.clear();
  for (const auto& t : particle_terms_) {
    const bool linear = t->translational_coefficient() != 0 || t->rotational_coefficient() != 0;
    if (on && linear) continue;  // the integrator's
    force_particle_terms_.push_back(t.get());
  }
}

void Scene::fix_neighbor_skin(double in_R_p) {
  if (neighbor_builds() > 0) throw Error("the neighbour skin is fixed before the first build only");
  if (!(in_R_p > 0)) return;
  skin_min_ = skin_max_ = in_R_p * medium_.R_p;
  neighbors_.set_skin(skin_min_, r_near_for(skin_min_));
  neighbors3_.set_skin(skin_min_, r_near_for(skin_min_));
}

double Scene::r_near_for(double skin) const {
  // end_step looks only at the near entries: those that can reach contact
  // (2 R_p + h_x) before the next build.
  return profile_->contact() ? 2 * medium_.R_p + profile_->h_x() + skin : 0.0;
}

template <int D>
void Scene::adapt_skin(NeighborList<D>& nl, double t) const {
  // A wider skin makes more pairs to visit at every step and more near
  // entries for end_step; a narrower one, builds more often. A build costs
  // about five steps: the skin is widened by half when the list lasted fewer
  // than kListEvaluations / 2 evaluations, narrowed by a third when it lasted
  // more than 2 kListEvaluations, so that the builds take a few per cent.
  // Only for a list that displacements made stale (not a state from before
  // the build, not the first). Which pairs interact, and the order in which
  // they are summed, do not depend on the skin: only the time does.
  const std::uint64_t lasted = rhs_evaluations_ - evaluations_at_build_;
  evaluations_at_build_ = rhs_evaluations_;
  if (nl.builds() == 0 || !(t > nl.built_at())) return;
  double skin = nl.skin();
  if (lasted < kListEvaluations / 2)
    skin = std::min(skin_max_, 1.5 * skin);
  else if (lasted > 2 * kListEvaluations)
    skin = std::max(skin_min_, skin / 1.5);
  nl.set_skin(skin, r_near_for(skin));
}

void Scene::ensure_neighbors(const State& s, const double* m2) const {
  // Whether list nl misses a pair: its particles' largest displacement
  // measured by the threads' blocks of them.
  double measured = -1;  // the displacement measured, if it was
  auto stale = [&](const auto& nl, const auto& p) {
    if (!nl.comparable(s.t, s.size())) return true;
    if (m2) {
      measured = *m2;
    } else {
      thread_part_.assign(static_cast<std::size_t>(threads_for(s.size())), 0.0);
      for_blocks(s.size(), [&](std::size_t lo, std::size_t hi, int k) {
        thread_part_[static_cast<std::size_t>(k)] = nl.displacement2(s.t, p, lo, hi);
      });
      measured = *std::max_element(thread_part_.begin(), thread_part_.end());
    }
    return nl.beyond_skin(s.t, measured);
  };
  bool built = false;
  if (neighbors_checked_) {
    // end_step_and_compute: end_step checked the list at this very state.
  } else if (dim_ == 3) {
    const NeighborList<3>::Points p{s.x.data(), s.y.data(), s.z.data()};
    if (stale(neighbors3_, p)) {
      // A sheared box's images move: the list is built at the offset of now.
      if (box3_.sheared()) neighbors3_.set_box(box3_at(s.t));
      adapt_skin(neighbors3_, s.t);
      neighbors3_.build(s.t, p, s.size());
      built = true;
    }
  } else {
    const NeighborList<2>::Points p{s.x.data(), s.y.data()};
    if (stale(neighbors_, p)) {
      adapt_skin(neighbors_, s.t);
      neighbors_.build(s.t, p, s.size());
      built = true;
    }
  }
  if (&s == &state && (built || measured >= 0)) {
    if (built) {
      build_extent_ = 0;
      for (const auto* a : {&s.x, &s.y, &s.z})
        if (a->size() > 0) build_extent_ = std::max(build_extent_, a->abs().maxCoeff());
    }
    set_drift_bound(built ? 0.0 : std::sqrt(measured));
  }
  if (slots_build_ == neighbor_builds()) return;
  slots_build_ = neighbor_builds();
  auto remap = [&](const auto& nl) {
    pair_slot_.assign(nl.pairs(), -1);
    const std::uint32_t* base = nl.begin(0);
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      const Contact& c = contacts_[k];
      if (c.i >= nl.rows()) continue;
      const std::uint32_t* p = std::lower_bound(nl.begin(c.i), nl.end(c.i), c.j);
      // A contact no longer in the list has moved apart by more than the skin:
      // it is not evaluated, and end_step drops it.
      if (p != nl.end(c.i) && *p == c.j) pair_slot_[p - base] = static_cast<std::int32_t>(k);
    }
  };
  if (dim_ == 3)
    remap(neighbors3_);
  else
    remap(neighbors_);
}

// Every pair whose centre distance is below 2 R_p + range (range at most the
// profile's range).
template <class Visit>
void Scene::for_each_pair(const State& s, double range, Visit&& visit) const {
  ensure_neighbors(s);
  const double r_max = 2 * medium_.R_p + range;
  const double r2_max = r_max * r_max;
  auto pairs = [&](const auto& nl) {
    for (std::size_t i = 0; i < nl.rows(); ++i)
      for (const std::uint32_t* p = nl.begin(i); p != nl.end(i); ++p) {
        const std::size_t j = *p;
        const double r2 = distance2(s, i, j);
        if (r2 < r2_max) visit(i, j, std::sqrt(r2));
      }
  };
  if (dim_ == 3)
    pairs(neighbors3_);
  else
    pairs(neighbors_);
}

namespace {

// end_step_d's drivers: one serial pass over every near entry; nothing
// before the threads' passes.
constexpr auto kAllEntries = [](auto& part, std::size_t n_near) {
  part(0, n_near);
  return true;
};
constexpr auto kNothingBefore = [](int) { return true; };
// Relative motion at the contact point. The contact point divides the centre
// line in the ratio of the radii, so each lever arm is r/2 for equal particles:
// rigid rotation of a pair then gives exactly zero slip. Both forms are
// inlined into their callers (end_step's carry-over and the pair loop's
// contact branch): out of line, their results went through memory, and
// scene D ran 6 % slower (docs/performance.md, What made it fast).
[[gnu::always_inline]] inline PairKinematics kinematics(const State& s, std::size_t i,
                                                        std::size_t j, double nx, double ny,
                                                        double lever, double R_star) {
  const double tx = -ny, ty = nx;
  const double rvx = s.vx[i] - s.vx[j], rvy = s.vy[i] - s.vy[j];
  PairKinematics k;
  k.vn = rvx * nx + rvy * ny;
  k.vs = rvx * tx + rvy * ty + lever * (s.omega[i] + s.omega[j]);
  k.vL = -R_star * (s.omega[i] - s.omega[j]);
  return k;
}
// In 3D (MODEL.md §8): v^r = (v_i + Omega_i x l n) - (v_j - Omega_j x l n),
// the slip its part in the tangent plane.
Vec3 spin(const State& s, std::size_t i) { return {s.omega_x[i], s.omega_y[i], s.omega[i]}; }
// With Lees-Edwards images, j's image `m` periods down the gradient axis
// moves at v_j - m G L_y along the flow: image_dv = m G L_y is added to the
// flow component of v_i - v_j.
[[gnu::always_inline]] inline Kinematics<3> kinematics3(const State& s, std::size_t i,
                                                        std::size_t j, const Vec3& n, double lever,
                                                        double R_star, double image_dv) {
  const Vec3 rv{s.vx[i] - s.vx[j] + image_dv, s.vy[i] - s.vy[j], s.vz[i] - s.vz[j]};
  const Vec3 wi = spin(s, i), wj = spin(s, j);
  Kinematics<3> k;
  k.n = n;
  k.vn = dot(rv, n);
  k.vs = rv - k.vn * n + lever * cross(wi + wj, n);
  k.vL = -R_star * cross(wi - wj, n);
  k.wT = dot(wi - wj, n);
  // dn/dt = (1 - n n)(v_j - v_i) / r, r = 2 lever.
  k.ndot = (-0.5 / lever) * (rv - dot(rv, n) * n);
  return k;
}
}  // namespace

double Scene::particle_forces(const State& s, std::size_t begin, std::size_t end, Forces& f) const {
  for (const ParticleTerm* t : force_particle_terms_) t->add_block(s, begin, end, *domain_, f);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (wall_terms_.empty() || walls_.empty()) return kInf;
  // Face by face (each term, each of its walls: the order of a particle's
  // forces), in blocks of particles: the gaps with four running minima (the
  // smallest is the same in any order) and the particles within the term's
  // range noted, then the term's force on those alone. The loop over the
  // many particles out of range then holds no call.
  const double* y = s.y.data();
  double* fy = f.fy.data();
  const double R_p = medium_.R_p;
  constexpr std::size_t kBlock = 256;
  std::uint32_t hit[kBlock];
  double g0 = kInf, g1 = kInf, g2 = kInf, g3 = kInf;
  for (std::size_t lo = begin; lo < end; lo += kBlock) {
    const std::size_t hi = std::min(end, lo + kBlock);
    for (const auto& term : wall_terms_) {
      const double range = term->range();
      for (const Wall& w : walls_) {
        const double side = w.side, wy = w.y;
        auto gap = [&](std::size_t i) { return side * (y[i] - wy) - R_p; };
        std::size_t hits = 0;
        auto note = [&](std::size_t i, double H) {
          hit[hits] = static_cast<std::uint32_t>(i - lo);
          hits += H < range;
        };
        std::size_t i = lo;
        for (; i + 4 <= hi; i += 4) {
          const double H0 = gap(i), H1 = gap(i + 1), H2 = gap(i + 2), H3 = gap(i + 3);
          g0 = std::min(g0, H0);
          g1 = std::min(g1, H1);
          g2 = std::min(g2, H2);
          g3 = std::min(g3, H3);
          note(i, H0);
          note(i + 1, H1);
          note(i + 2, H2);
          note(i + 3, H3);
        }
        for (; i < hi; ++i) {
          const double H = gap(i);
          g0 = std::min(g0, H);
          note(i, H);
        }
        for (std::size_t q = 0; q < hits; ++q) {
          const std::size_t k = lo + hit[q];
          fy[k] += side * term->force(gap(k));
        }
      }
    }
  }
  return std::min(std::min(g0, g1), std::min(g2, g3));
}

double Scene::start_forces(const State& s, std::size_t begin, std::size_t end, Forces& f) const {
  for (double* a : {f.fx.data(), f.fy.data(), f.torque.data()}) std::fill(a + begin, a + end, 0.0);
  if (dim_ == 3)
    for (double* a : {f.fz.data(), f.torque_x.data(), f.torque_y.data()})
      std::fill(a + begin, a + end, 0.0);
  return particle_forces(s, begin, end, f);
}

int Scene::threads_for(std::size_t n) const {
#ifdef _OPENMP
  // Inside an enclosing parallel region its threads are the parallelism.
  if (n < 512 || omp_in_parallel()) return 1;
  return std::max(1, std::min(omp_get_max_threads(), omp_get_thread_limit()));
#else
  (void)n;
  return 1;
#endif
}

Team& Scene::team(int threads) const {
  if (!team_ || team_->size() != threads) {
    team_.reset();
    team_ = std::make_unique<Team>(threads);
  }
  return *team_;
}

const std::vector<std::size_t>& Scene::blocks(std::size_t n, int threads) const {
  const auto team = static_cast<std::size_t>(threads);
  if (cut_n_ != n || cut_threads_ != threads || cut_version_ != row_cost_version_) {
    const std::size_t chunks = team == 1 ? 1 : std::min(n, team * kChunksPerThread);
    chunk_cut_.assign(chunks + 1, n);
    chunk_cut_[0] = 0;
    // By the rows' cost (a pair in contact costs many pairs out of contact),
    // so that the cut, and with it the sums, depend only on the state;
    // evenly where the costs are of another state.
    const bool costed = row_cost_.size() == n + 1;
    for (std::size_t k = 1; k < chunks; ++k) {
      if (!costed) {
        chunk_cut_[k] = n * k / chunks;
        continue;
      }
      const double goal = row_cost_.back() * static_cast<double>(k) / static_cast<double>(chunks);
      chunk_cut_[k] = static_cast<std::size_t>(
          std::lower_bound(row_cost_.begin(), row_cost_.end(), goal) - row_cost_.begin());
      chunk_cut_[k] = std::clamp(chunk_cut_[k], chunk_cut_[k - 1], n);
    }
    if (cut_threads_ != threads || team_cut_.size() != team + 1) {
      speed_.assign(team, 1.0);
      team_cut_.assign(team + 1, chunks);
      for (std::size_t k = 0; k < team; ++k) team_cut_[k] = chunks * k / team;
    }
    cut_n_ = n;
    cut_threads_ = threads;
    cut_version_ = row_cost_version_;
  }
  cut_.resize(team + 1);
  for (std::size_t k = 0; k <= team; ++k) cut_[k] = chunk_cut_[team_cut_[k]];
  return cut_;
}

void Scene::share_chunks(std::size_t n, const std::vector<double>& speeds) const {
  blocks(n, static_cast<int>(speeds.size()));
  speed_ = speeds;
  balance_team();
  balanced_at_ = rhs_evaluations_;
}

void Scene::balance_team() const {
  const std::size_t team = speed_.size(), chunks = chunk_cut_.size() - 1;
  if (team < 2 || chunks < team) return;
  const std::size_t n = cut_n_;
  const bool costed = row_cost_.size() == n + 1;
  auto cost_to = [&](std::size_t c) {  // the cost of the chunks before c
    const std::size_t i = chunk_cut_[c];
    return costed ? row_cost_[i] : static_cast<double>(i);
  };
  double total_speed = 0;
  for (const double v : speed_) total_speed += v;
  // Thread k's run ends at the chunk boundary nearest its share of the cost,
  // leaving at least one chunk to each thread after it.
  double share = 0;
  for (std::size_t k = 1; k < team; ++k) {
    share += speed_[k - 1] / total_speed;
    const double goal = share * cost_to(chunks);
    std::size_t c = team_cut_[k - 1] + 1;
    while (c + (team - k) < chunks &&
           std::fabs(cost_to(c + 1) - goal) < std::fabs(cost_to(c) - goal))
      ++c;
    team_cut_[k] = c;
  }
}

void Scene::compute(const State& s, const double* hist, Forces& f, double* hist_rate) const {
  ++rhs_evaluations_;
  const std::size_t n = s.size();
  if (hist_rate) std::fill(hist_rate, hist_rate + history.size(), 0.0);
  const bool pairs = has_pair_terms();
  if (pairs) ensure_neighbors(s);
  const std::size_t rows = !pairs ? 0 : dim_ == 3 ? neighbors3_.rows() : neighbors_.rows();
  auto rows_into = [&](std::size_t begin, std::size_t end, Forces& out, Spill* spill) {
    begin = std::min(begin, rows);
    end = std::min(end, rows);
    if (dim_ == 3) return pair_rows<3>(s, begin, end, hist, hist_rate, out, spill);
    return pair_rows<2>(s, begin, end, hist, hist_rate, out, spill);
  };
  const int threads = threads_for(n);
  const auto n3 = static_cast<Eigen::Index>(dim_ == 3 ? n : 0);
  f.fx.resize(static_cast<Eigen::Index>(n));
  f.fy.resize(static_cast<Eigen::Index>(n));
  f.torque.resize(static_cast<Eigen::Index>(n));
  f.fz.resize(n3);
  f.torque_x.resize(n3);
  f.torque_y.resize(n3);
  const bool terms_in = terms_in_;
  terms_in_ = false;
  if (threads == 1) {
    // Cleared and given their particle and wall terms block by block, so
    // that the terms find the forces in the cache.
    double gap = terms_in ? terms_gap_ : std::numeric_limits<double>::infinity();
    for (std::size_t lo = 0; !terms_in && lo < n; lo += kTermsBlock)
      gap = std::min(gap, start_forces(s, lo, std::min(n, lo + kTermsBlock), f));
    f.approach = rows_into(0, rows, f, nullptr);
    f.approach.wall_gap = gap;
    f.approach.valid = true;
    return;
  }
  // Each chunk of the particles (blocks()) is done apart: its forces
  // cleared, its particle and wall forces added and the pairs of its rows
  // summed (a pair's second particle has the higher number). The threads
  // take runs of chunks, each run from its last chunk down: a chunk's pairs
  // then add to the later chunks of the same run straight away, after those
  // chunks' own terms and after the chunks above, and to the chunks of later
  // runs through its spill. After a barrier each chunk adds the spills onto
  // it, from the chunk below it down. Every particle of chunk u so sums its
  // own chunk's terms first, then those of the chunks u - 1, u - 2, ..., 0 in
  // turn, whichever runs the threads take; the time each takes sets the runs
  // of later evaluations.
  const std::vector<std::size_t>& cut = blocks(n, threads);
  const auto team = static_cast<std::size_t>(threads);
  const std::size_t chunks = chunk_cut_.size() - 1;
  const std::array<double*, 6> out{f.fx.data(), f.fy.data(),       f.torque.data(),
                                   f.fz.data(), f.torque_x.data(), f.torque_y.data()};
  const int width = dim_ == 3 ? 6 : 3;
  spills_.resize(chunks);
  for (std::size_t c = 0; c < chunks; ++c) {
    spills_[c].chunk = c;
    spills_[c].to.resize(chunks);
  }
  thread_seconds_.assign(team, 0.0);
  // Chunk c of a run whose particles end at run_end.
  auto own = [&](std::size_t c, std::size_t run_end) {
    const std::size_t lo = chunk_cut_[c], hi = chunk_cut_[c + 1];
    const double gap = terms_in ? terms_gap_ : start_forces(s, lo, hi, f);
    Spill& sp = spills_[c];
    for (auto& to : sp.to) to.clear();
    sp.direct_to = run_end;
    sp.near = rows_into(lo, hi, f, &sp);
    sp.near.wall_gap = gap;
  };
  auto run = [&](std::size_t first, std::size_t last) {  // chunks [first, last)
    for (std::size_t c = last; c-- > first;) own(c, chunk_cut_[last]);
  };
  auto gather = [&](std::size_t u) {
    for (std::size_t c = u; c-- > 0;)
      for (const SpillEntry& e : spills_[c].to[u])
        for (int k = 0; k < width; ++k) out[k][e.j] += e.v[k];
  };
  Team& t = this->team(threads);
  t.run([&](int k) {
    const auto me = static_cast<std::size_t>(k);
    const auto t0 = std::chrono::steady_clock::now();
    run(team_cut_[me], team_cut_[me + 1]);
    thread_seconds_[me] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.barrier();
    for (std::size_t c = team_cut_[me]; c < team_cut_[me + 1]; ++c) gather(c);
  });
  Approach a;
  for (const Spill& sp : spills_) a.merge(sp.near);
  a.valid = true;
  f.approach = a;
  // The threads' speeds (cost per second, smoothed), and every so many
  // evaluations their runs of chunks anew.
  const bool costed = row_cost_.size() == n + 1;
  for (std::size_t k = 0; k < team; ++k) {
    const double cost = costed ? row_cost_[cut[k + 1]] - row_cost_[cut[k]]
                               : static_cast<double>(cut[k + 1] - cut[k]);
    if (thread_seconds_[k] > 0 && cost > 0)
      speed_[k] = 0.8 * speed_[k] + 0.2 * cost / thread_seconds_[k];
  }
  if (rhs_evaluations_ - balanced_at_ >= 16) {
    balanced_at_ = rhs_evaluations_;
    balance_team();
  }
}

// The pairs of neighbour rows [begin, end): the joined normal force, and in
// contact the contact sub-models with their history.
template <int D>
Approach Scene::pair_rows(const State& s, std::size_t begin, std::size_t end, const double* hist,
                          double* hist_rate, Forces& f, Spill* spill) const {
  static const double zeros[kMaxHistory] = {};
  if (begin >= end) return {};
  const NeighborList<D>& nl = list<D>();
  const std::uint32_t* base = nl.begin(0);
  const ContactConstants* cc = cm_ ? &cm_->constants() : nullptr;
  double* fx = f.fx.data();
  double* fy = f.fy.data();
  double* tq = f.torque.data();
  // Locals, not members: the stores to the force arrays could otherwise be
  // taken to change them, and every pair would reload them.
  const NormalProfile::PairTable table = profile_->pair_table();
  const double r2_max = r2_max_, r2_hx = r2_hx_;
  const double* x = s.x.data();
  const double* y = s.y.data();
  [[maybe_unused]] const double* z = D == 3 ? s.z.data() : nullptr;
  [[maybe_unused]] double* fz = D == 3 ? f.fz.data() : nullptr;
  [[maybe_unused]] const Box3 box3 = box3_at(s.t);
  // The forces on a pair's second particle go straight into f, or for the
  // particles of later threads' chunks into the spill onto that chunk.
  const std::size_t j_from = spill ? spill->direct_to : std::numeric_limits<std::size_t>::max();
  auto spill_to = [&](std::size_t j, double a0, double a1, double a2, double a3, double a4,
                      double a5) __attribute__((noinline)) {
    const auto u = static_cast<std::size_t>(
        std::upper_bound(chunk_cut_.begin() + static_cast<std::ptrdiff_t>(spill->chunk) + 1,
                         chunk_cut_.end(), j) -
        chunk_cut_.begin() - 1);
    spill->to[u].push_back({static_cast<std::uint32_t>(j), {a0, a1, a2, a3, a4, a5}});
  };
  const Kinematics<D>* const kin_now =
      kinematics_current_ && &s == &state && kin_cache<D>(*this).size() == contact_at_.size()
          ? kin_cache<D>(*this).data()
          : nullptr;
  // The closest approaches met (Approach), in locals for the same reason:
  // those of the pairs not in contact, and those of the contacts.
  Approach near, touching;
  // A pair in contact (r2 < r2_hx): the contact model's geometry and every
  // contact term. Out of line, so that the loop over the many pairs that are
  // not in contact keeps its values in registers.
  auto contact_pair = [&](std::size_t i, std::size_t j, const std::uint32_t* p, double dx,
                          double dy, double dz, double r2) __attribute__((noinline)) {
    touching.r2_contact_min = std::min(touching.r2_contact_min, r2);
    touching.r2_contact_max = std::max(touching.r2_contact_max, r2);
    // The distance, normal and geometry end_step computed for this pair
    // where its separation is the one end_step found (the same numbers as
    // computed here), or anew; the geometry alone also where only the
    // distance is that of end_step (a pair turning about its centre).
    const std::int32_t slot = pair_slot_[static_cast<std::size_t>(p - base)];
    const bool known = slot >= 0 && static_cast<std::size_t>(slot) < contact_at_.size();
    const ContactAt* at = known ? &contact_at_[static_cast<std::size_t>(slot)] : nullptr;
    const bool cached = known && at->d[0] == dx && at->d[1] == dy && at->d[2] == dz;
    double r, nx, ny, nz;
    ContactGeom g;
    if (cached) {
      r = at->r;
      nx = at->n[0];
      ny = at->n[1];
      nz = at->n[2];
      g = at->g;
    } else {
      r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      nx = dx * inv_r;
      ny = dy * inv_r;
      nz = dz * inv_r;
      const double h = r - R2_;
      g = known && at->g.h == h ? at->g : cm_->geometry(h);
    }
    const double lever = 0.5 * r;
    // end_step's kinematics of this pair where they are of this very state
    // (the first evaluation after it); the same numbers as computed here.
    Kinematics<D> k;
    if (cached && kin_now) {
      k = kin_now[slot];
    } else if constexpr (D == 2) {
      k = kinematics(s, i, j, nx, ny, lever, cc->R_star);
    } else {
      k = kinematics3(s, i, j, {nx, ny, nz}, lever, cc->R_star, image_dv(box3, y[i], y[j]));
    }
    const double* hp = zeros;
    double* rp = nullptr;
    if (history_size_ > 0) {
      if (slot >= 0) {
        const std::size_t off = static_cast<std::size_t>(slot) * history_size_;
        hp = hist + off;
        if (hist_rate) rp = hist_rate + off;
      }
    }
    ContactForce<D> pf;
    for (std::size_t t = 0; t < contact_terms_.size(); ++t) {
      const int off = history_offsets_[t];
      if (rp)
        contact_terms_[t]->add_with_rate(g, *cc, k, hp + off, pf, rp + off);
      else
        contact_terms_[t]->add(g, *cc, k, hp + off, pf);
    }
    const double Fn = g.F_ne + pf.Fn;
    if constexpr (D == 2) {
      const double Ft = pf.Ft;
      const double Mi = lever * Ft + pf.M_i;
      const double Mj = lever * Ft + pf.M_j;
      const double tx = -ny, ty = nx;
      const double ex = -Fn * nx + Ft * tx, ey = -Fn * ny + Ft * ty;  // on i
      fx[i] += ex;
      fy[i] += ey;
      tq[i] += Mi;
      if (j < j_from) [[likely]] {
        fx[j] -= ex;
        fy[j] -= ey;
        tq[j] += Mj;
      } else {
        spill_to(j, -ex, -ey, Mj, 0, 0, 0);
      }
    } else {
      // The tangential force acts at the contact point, l n from i and
      // -l n from j: the same couple l n x Ft on both.
      const Vec3 e = -Fn * k.n + pf.Ft;  // on i
      const Vec3 arm = lever * cross(k.n, pf.Ft);
      const Vec3 Mi = arm + pf.M_i, Mj = arm + pf.M_j;
      fx[i] += e.x;
      fy[i] += e.y;
      fz[i] += e.z;
      f.torque_x[i] += Mi.x;
      f.torque_y[i] += Mi.y;
      tq[i] += Mi.z;
      if (j < j_from) [[likely]] {
        fx[j] -= e.x;
        fy[j] -= e.y;
        fz[j] -= e.z;
        f.torque_x[j] += Mj.x;
        f.torque_y[j] += Mj.y;
        tq[j] += Mj.z;
      } else {
        spill_to(j, -e.x, -e.y, Mj.z, -e.z, Mj.x, Mj.y);
      }
    }
  };
  // The rows' entries go through in batches (pair_batch.hpp): their
  // separations, then F/r times the separation where the table covers the
  // pair, then the forces added here entry by entry in list order, each
  // contact where it comes: every force receives its terms in the order of
  // one loop over the pairs. A pair beyond the range adds a zero, which
  // leaves every sum as it is (at most a force of -0 becomes +0), and needs
  // no branch.
  const PairImages images = D == 3 ? PairImages::of(box3) : PairImages::of(box_);
  PairBatch b;
  // Copies that no lambda above captures, so that the stores into the force
  // arrays cannot be taken to change them: they stay in registers.
  double* const Fx = fx;
  double* const Fy = fy;
  [[maybe_unused]] double* const Fz = fz;
  const std::size_t J_from = j_from;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // The entries of rows [begin, end) in batches that point into the list
  // and its rows of entries: no test for where a row ends (which a branch
  // predictor cannot know, and whose load misses the caches with many
  // particles), no copy.
  const std::uint32_t* p = nl.begin(begin);
  const std::uint32_t* const last = nl.end(end - 1);
  const std::uint32_t* const row_of = nl.rows_of_entries();
  while (p != last) {
    const std::uint32_t* const first = p;
    b.m = std::min<std::size_t>(PairBatch::kSize, static_cast<std::size_t>(last - p));
    b.i = row_of + (p - base);
    b.j = p;
    p += b.m;
    separations(b, x, y, z, images);
    const bool scaled = scale_by_normal(b, table, r2_hx, r2_max);
    for (std::size_t k = 0; k < b.m; ++k) {
      const double r2 = b.r2[k];
      const std::size_t ii = b.i[k], j = b.j[k];
      if (!(r2 >= r2_hx)) [[unlikely]] {  // in contact: the batch holds the separation
        contact_pair(ii, j, first + k, b.dx[k], b.dy[k], b.dz[k], r2);
        continue;
      }
      // Not in contact: (F/r) d, zero beyond the range (adding it changes
      // nothing), or the table's own evaluation where the batch has none.
      double gx = b.dx[k], gy = b.dy[k], gz = b.dz[k];
      if (!scaled) [[unlikely]] {
        if (r2 >= r2_max) continue;
        const double G = table(r2);
        gx = G * gx;
        gy = G * gy;
        gz = G * gz;
      }
      near.r2_free = std::min(near.r2_free, r2 < r2_max ? r2 : kInf);
      Fx[ii] -= gx;
      Fy[ii] -= gy;
      if constexpr (D == 3) Fz[ii] -= gz;
      if (j < J_from) [[likely]] {
        Fx[j] += gx;
        Fy[j] += gy;
        if constexpr (D == 3) Fz[j] += gz;
      } else if (r2 < r2_max) {
        spill_to(j, gx, gy, 0, gz, 0, 0);
      }
    }
  }
  near.r2_contact_min = touching.r2_contact_min;
  near.r2_contact_max = touching.r2_contact_max;
  return near;
}

double Scene::contact_rate2(double h) const {
  if (!cm_) return 0;
  const ContactGeom g = cm_->geometry(std::min(h, cm_->constants().h_x));
  double w2 = 0;
  for (const auto& t : contact_terms_)
    w2 += t->rate2(g, cm_->constants(), mass_, inertia_, medium_.R_p);
  return w2;
}

bool Scene::end_step() {
  return dim_ == 3 ? end_step_d<3>(kAllEntries, kNothingBefore)
                   : end_step_d<2>(kAllEntries, kNothingBefore);
}

double Scene::displacement2(std::size_t lo, std::size_t hi) const {
  const double t = state.t;
  return dim_ == 3 ? neighbors3_.displacement2(t, {state.x.data(), state.y.data(), state.z.data()},
                                               lo, hi)
                   : neighbors_.displacement2(t, {state.x.data(), state.y.data()}, lo, hi);
}

double Scene::coordinate_rounding() const {
  // The coordinates now are at most those at the build carried by the flow
  // (|G| t y0 + |u0| t) and displaced by the bound; each operation on one
  // rounds by half an ulp (1.1e-16 of it): ample for the few a step makes.
  const double G = dim_ == 3 ? neighbors3_.shear_rate() : neighbors_.shear_rate();
  const double u0 = dim_ == 3 ? neighbors3_.flow_offset() : neighbors_.flow_offset();
  const double since = state.t - (dim_ == 3 ? neighbors3_.built_at() : neighbors_.built_at());
  const double extent =
      build_extent_ * (1 + std::fabs(G) * since) + std::fabs(u0) * since + drift_bound_;
  return 1e-15 * extent;
}

double Scene::drift_after(double c2, double dt) const {
  const double G = dim_ == 3 ? neighbors3_.shear_rate() : neighbors_.shear_rate();
  return (drift_bound_ + std::sqrt(c2) * (1 + 1e-12)) * (1 + std::fabs(G) * dt) +
         coordinate_rounding();
}

bool Scene::holds_with(double bound) const {
  // With a margin for the rounding of the displacement's own measure.
  const double b = bound * (1 + 1e-9) + coordinate_rounding();
  return dim_ == 3 ? !neighbors3_.beyond_skin(state.t, b * b)
                   : !neighbors_.beyond_skin(state.t, b * b);
}

void Scene::update_range(ParticleUpdate update, Forces& f, std::size_t lo, std::size_t hi,
                         std::size_t chunk, Measure measure, double dt, bool terms, double& m2,
                         double& gap) {
  for (std::size_t b = lo; b < hi; b += chunk) {
    const std::size_t e = std::min(hi, b + chunk);
    update.call(update.fn, b, e);
    if (measure == Measure::exact) {
      m2 = std::max(m2, displacement2(b, e));
    } else if (measure == Measure::velocity) {
      const State& s = state;
      m2 = std::max(m2, dim_ == 3
                            ? neighbors3_.velocity2(dt, {s.vx.data(), s.vy.data(), s.vz.data()},
                                                    {s.x.data(), s.y.data(), s.z.data()}, b, e)
                            : neighbors_.velocity2(dt, {s.vx.data(), s.vy.data()},
                                                   {s.x.data(), s.y.data()}, b, e));
    }
    if (terms) gap = std::min(gap, start_forces(state, b, e, f));
  }
}

void Scene::update_and_terms(ParticleUpdate update, Forces& f, bool terms, double dt) {
  const std::size_t n = state.size();
  const int threads = threads_for(n);
  const auto team = static_cast<std::size_t>(threads);
  const bool pairs = has_pair_terms();
  const double t = state.t;
  const bool measured =
      pairs && (dim_ == 3 ? neighbors3_.comparable(t, n) : neighbors_.comparable(t, n));
  // On one thread, an update that moves by the velocities by drift_bound_
  // where it holds (the displacement measured only where it may not).
  const Measure measure = !measured ? Measure::none
                          : threads == 1 && update.moves_by_velocity && drift_holds(dt)
                              ? Measure::velocity
                              : Measure::exact;
  thread_part_.assign(team, 0.0);
  thread_gap_.assign(team, std::numeric_limits<double>::infinity());
  for_blocks(n, [&](std::size_t lo, std::size_t hi, int k) {
    double m2 = 0, gap = std::numeric_limits<double>::infinity();
    update_range(update, f, lo, hi, kTermsBlock, measure, dt, terms, m2, gap);
    thread_part_[static_cast<std::size_t>(k)] = m2;
    thread_gap_[static_cast<std::size_t>(k)] = gap;
  });
  terms_gap_ = *std::min_element(thread_gap_.begin(), thread_gap_.end());
  if (pairs) {
    double m2 = *std::max_element(thread_part_.begin(), thread_part_.end());
    bool held = false;
    if (measure == Measure::velocity) {
      const double bound = drift_after(m2, dt);
      held = holds_with(bound);
      if (held)
        set_drift_bound(bound);
      else
        m2 = displacement2(0, n);
    }
    neighbors_checked_ = held;
    ensure_neighbors(state, &m2);  // with held: the slots alone
    neighbors_checked_ = true;
  }
  terms_in_ = terms;
}

bool Scene::pipelined() const {
  if (!has_pair_terms()) return false;
  const std::size_t n = state.size();
  auto ready = [&](const auto& nl) {
    return nl.comparable(state.t, n) && nl.rows() == n && slots_build_ == nl.builds() &&
           !nl.beyond_skin(state.t, 0.0);
  };
  return dim_ == 3 ? ready(neighbors3_) : ready(neighbors_);
}

template <int D>
bool Scene::pipelined_step(Forces& f, std::vector<double>& hist_rate, ParticleUpdate update,
                           double dt, bool& changed) {
  const NeighborList<D>& nl = list<D>();
  const std::size_t n = state.size(), rows = nl.rows();  // pipelined(): rows == n
  const double t = state.t;
  const auto H = static_cast<std::size_t>(history_size_);
  // How far each block of rows reaches: one past its highest second
  // particle, from the list's rows (each ascending).
  const std::size_t block = n < pipeline_from_ ? std::max<std::size_t>(rows, 1) : pipeline_rows_;
  if (block < rows && reach_build_ != nl.builds()) {
    reach_build_ = nl.builds();
    block_reach_.assign((rows + block - 1) / block, 0);
    for (std::size_t i = 0; i < rows; ++i) {
      std::uint32_t& r = block_reach_[i / block];
      if (nl.end(i) != nl.begin(i)) r = std::max(r, nl.end(i)[-1] + 1);
    }
  }
  double m2 = 0, gap = std::numeric_limits<double>::infinity();
  std::size_t updated = 0;
  const std::size_t chunk = std::min(kTermsBlock, block);
  // An update that moves by the velocities by drift_bound_ while it holds
  // (m2 the largest squared change, velocity2), then by the displacement
  // (m2 its largest square).
  Measure measure =
      update.moves_by_velocity && drift_holds(dt) ? Measure::velocity : Measure::exact;
  auto update_to = [&](std::size_t need) {
    if (updated >= need) return;
    const std::size_t e = std::min(n, updated + (need - updated + chunk - 1) / chunk * chunk);
    update_range(update, f, updated, e, chunk, measure, dt, true, m2, gap);
    updated = e;
  };
  // Whether the list holds for the particles updated so far.
  auto holds = [&] {
    if (measure == Measure::velocity) {
      if (holds_with(drift_after(m2, dt))) return true;
      measure = Measure::exact;
      m2 = displacement2(0, updated);
    }
    return !nl.beyond_skin(t, m2);
  };
  Approach a;
  rate_next_.clear();
  // Block by block of rows: the particles they reach updated (and their
  // forces started), the list checked against them, the contacts of the
  // block's near entries made (part), then the block's pairs summed with
  // the new contacts' history. Stops where the list is found stale.
  auto blocks = [&](auto& part) {
    const std::array<std::uint32_t, 2>* const near_ij = nl.near_pairs().data();
    const std::size_t n_near = nl.near_pairs().size();
    std::size_t e0 = 0;
    for (std::size_t b = 0; b < rows; b += block) {
      const std::size_t e = std::min(rows, b + block);
      update_to(e < rows ? std::max<std::size_t>(e, block_reach_[b / block]) : n);
      if (!holds()) return false;
      std::size_t e1 = e0;
      while (e1 < n_near && near_ij[e1][0] < e) ++e1;
      part(e0, e1);
      e0 = e1;
      rate_next_.resize(next_contacts_.size() * H);
      a.merge(pair_rows<D>(state, b, e, next_history_.data(), rate_next_.data(), f, nullptr));
    }
    update_to(n);
    return holds();
  };
  bool done = false;
  if (profile_->contact()) {
    neighbors_checked_ = kinematics_current_ = true;
    changed =
        end_step_d<D>([&](auto& part, std::size_t) { return done = blocks(part); }, kNothingBefore);
  } else {
    auto none = [](std::size_t, std::size_t) {};
    next_contacts_.clear();
    changed = false;
    done = blocks(none);
  }
  if (!done) {
    // Stale (found by the displacement): the rest updated and the list
    // built anew by the caller's passes, which start the forces again.
    update_to(n);
    neighbors_checked_ = false;
    ensure_neighbors(state, &m2);
    neighbors_checked_ = true;
    return false;
  }
  set_drift_bound(measure == Measure::velocity ? drift_after(m2, dt) : std::sqrt(m2));
  ++rhs_evaluations_;
  std::swap(hist_rate, rate_next_);
  a.wall_gap = gap;
  a.valid = true;
  f.approach = a;
  return true;
}

template <int D>
bool Scene::update_end_step(ParticleUpdate update, Forces& f, bool& changed) {
  const NeighborList<D>& nl = list<D>();
  const std::size_t n = state.size();
  const int threads = threads_for(n);
  const std::vector<std::size_t>& cut = blocks(n, threads);
  thread_part_.assign(static_cast<std::size_t>(threads), 0.0);
  bool done = true;
  std::atomic<bool> failed{false};
  // Every thread reads the same maxima after the barrier: the same answer.
  // A thread whose update throws still meets the others at the barrier,
  // and then every thread stops (Team::run passes the exception on).
  auto before = [&](int k) {
    const auto u = static_cast<std::size_t>(k);
    double m2 = 0, gap = 0;
    std::exception_ptr error;
    try {
      update_range(update, f, cut[u], cut[u + 1], kTermsBlock, Measure::exact, 0, false, m2, gap);
    } catch (...) {
      error = std::current_exception();
      failed = true;
    }
    thread_part_[u] = m2;
    team(threads).barrier();
    if (error) std::rethrow_exception(error);
    if (failed) return false;
    return !nl.beyond_skin(state.t, *std::max_element(thread_part_.begin(), thread_part_.end()));
  };
  neighbors_checked_ = kinematics_current_ = true;
  changed = end_step_d<D>(kAllEntries, [&](int k) { return done = before(k); });
  terms_in_ = false;
  const double m2 = *std::max_element(thread_part_.begin(), thread_part_.end());
  if (done) {
    set_drift_bound(std::sqrt(m2));
    return true;
  }
  neighbors_checked_ = kinematics_current_ = false;
  ensure_neighbors(state, &m2);
  neighbors_checked_ = true;
  return false;
}

bool Scene::end_step_and_compute(Forces& f, std::vector<double>& hist_rate, double dt,
                                 ParticleUpdate update) {
  const auto n = static_cast<Eigen::Index>(state.size());
  // On one thread only: with more, the threads' chunks start their forces
  // right before their pairs (compute), which measured faster.
  const bool fused = update.call && threads_for(state.size()) == 1 && f.fx.size() == n &&
                     f.fy.size() == n && f.torque.size() == n && (dim_ != 3 || f.fz.size() == n);
  if (hist_rate.size() == history.size() && profile_->contact()) {
    advance_rate_ = hist_rate.data();
    advance_dt_ = dt;
  } else {
    for (std::size_t k = 0; k < std::min(history.size(), hist_rate.size()); ++k)
      history[k] += dt * hist_rate[k];
  }
  bool changed = false;
  try {
    if (fused && pipelined()) {
      const bool done = dim_ == 3 ? pipelined_step<3>(f, hist_rate, update, dt, changed)
                                  : pipelined_step<2>(f, hist_rate, update, dt, changed);
      kinematics_current_ = terms_in_ = false;
      if (done) {
        advance_rate_ = nullptr;
        neighbors_checked_ = false;
        return changed;
      }
    } else if (update.call && threads_for(state.size()) > 1 && profile_->contact() && pipelined()) {
      const bool done = dim_ == 3 ? update_end_step<3>(update, f, changed)
                                  : update_end_step<2>(update, f, changed);
      if (done) {
        advance_rate_ = nullptr;
        hist_rate.resize(history.size());
        compute(state, history.data(), f, hist_rate.data());
        neighbors_checked_ = kinematics_current_ = terms_in_ = false;
        return changed;
      }
    } else if (update.call) {
      update_and_terms(update, f, fused, dt);
    }
  } catch (...) {
    advance_rate_ = nullptr;
    neighbors_checked_ = terms_in_ = kinematics_current_ = false;
    throw;
  }
  try {
    changed = end_step();
  } catch (...) {
    advance_rate_ = nullptr;
    neighbors_checked_ = terms_in_ = false;
    throw;
  }
  advance_rate_ = nullptr;
  hist_rate.resize(history.size());
  // end_step checks the list only when there are contacts to keep.
  neighbors_checked_ = neighbors_checked_ || profile_->contact() != nullptr;
  kinematics_current_ = profile_->contact() != nullptr;
  try {
    compute(state, history.data(), f, hist_rate.data());
  } catch (...) {
    neighbors_checked_ = kinematics_current_ = terms_in_ = false;
    throw;
  }
  neighbors_checked_ = kinematics_current_ = terms_in_ = false;
  return changed;
}

template <int D, class Serial, class Before>
bool Scene::end_step_d(Serial&& serial, Before&& before) {
  const ContactModel* cm = profile_->contact();
  if (!cm) return false;
  ensure_neighbors(state);
  const NeighborList<D>& nl = list<D>();
  const double R2 = 2 * medium_.R_p;
  const auto H = static_cast<std::size_t>(history_size_);
  const ContactConstants& cc = cm->constants();
  const std::vector<std::uint32_t>& near = nl.near();
  const std::array<std::uint32_t, 2>* const near_ij = nl.near_pairs().data();
  const std::size_t n_near = near.size();
  // Three passes over the near entries (those that can be in contact), each
  // thread over the entries of the rows of its block of particles (blocks(),
  // as the force loop shares them): mark the entries in contact and
  // count them; place each thread's contacts after those of the threads
  // before it; then fill in contacts, histories (carried over through the
  // entry's slot, new ones at zero) and the projection of the springs. The
  // contacts come out in entry order at any thread count, exactly as one
  // thread makes them. Scratch storage is kept between steps.
  in_contact_.resize(n_near);
  near_sep_.resize(n_near);
  const int threads = threads_for(state.size());
  std::vector<std::size_t>& counts = end_step_counts_;
  counts.assign(static_cast<std::size_t>(threads) + 1, 0);
  std::vector<Contact>& now = next_contacts_;
  std::vector<double>& hist = next_history_;
  // What fill() met, as bits: kJump, a discontinuity of the integrated state
  // (a new contact, a spring carried onto its limit); kNew, a new contact.
  constexpr int kJump = 1, kNew = 2;
  int any_changed = 0;
  // The 3D box at this state's time, taken once (its Lees-Edwards offset).
  [[maybe_unused]] const Box3 b3 = box3_at(state.t);
  // The separations of the entries [lo, hi) in contact go to near_sep_
  // from lo on, one after the other (fill reads them in the same order):
  // few lines of it are written.
  auto mark = [&](std::size_t lo, std::size_t hi) {
    std::size_t c = 0;
    for (std::size_t e = lo; e < hi; ++e) {
      const std::size_t i = near_ij[e][0], j = near_ij[e][1];
      NearSeparation q;  // the pair loop's separation and test
      if constexpr (D == 2) {
        separation(state, i, j, q.d[0], q.d[1]);
        q.d[2] = 0;
        q.r2 = q.d[0] * q.d[0] + q.d[1] * q.d[1];
      } else {
        const Box3::Vec d = b3.separation({state.x[i], state.y[i], state.z[i]},
                                          {state.x[j], state.y[j], state.z[j]});
        q.d[0] = d[0];
        q.d[1] = d[1];
        q.d[2] = d[2];
        q.r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      }
      const bool in = q.r2 < r2_hx_;
      in_contact_[e] = in;
      near_sep_[lo + c] = q;
      c += in;
    }
    return c;
  };
  // Contacts [k, ...) from the near entries [lo, hi): in two loops, so that
  // the first (the carry-over, each contact's distance and geometry: a
  // chain of a root, a division and the geometry's own) holds little else,
  // and the chains of successive contacts overlap.
  auto fill = [&](std::size_t lo, std::size_t hi, std::size_t k) {
    int changed = 0;
    const std::size_t k0 = k;
    std::size_t sep = lo;  // the next contact's separation in near_sep_
    for (std::size_t e = lo; e < hi; ++e) {
      std::int32_t& slot = pair_slot_[near[e]];
      if (!in_contact_[e]) {
        slot = -1;
        continue;
      }
      const std::size_t i = near_ij[e][0], j = near_ij[e][1];
      Contact c{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), k * H};
      double* hp0 = hist.data() + c.offset;
      if (slot >= 0) {
        // Carried over, advanced over the step first (end_step_and_compute).
        const double* from = history.data() + static_cast<std::size_t>(slot) * H;
        if (advance_rate_) {
          const double* rate = advance_rate_ + static_cast<std::size_t>(slot) * H;
          for (std::size_t q = 0; q < H; ++q) hp0[q] = from[q] + advance_dt_ * rate[q];
        } else {
          std::copy(from, from + H, hp0);
        }
      } else {
        std::fill(hp0, hp0 + H, 0.0);
        changed = kJump | kNew;
      }
      if (H > 0) {
        // The distance and normal as the pair loop takes them (d times
        // 1/r), so that the pair loop at this state can reuse them.
        const NearSeparation& q = near_sep_[sep];
        ContactAt& at = contact_at_[k];
        for (int a = 0; a < 3; ++a) at.d[a] = q.d[a];
        at.r = std::sqrt(q.r2);
        const double inv_r = 1.0 / at.r;
        for (int a = 0; a < 3; ++a) at.n[a] = q.d[a] * inv_r;
        at.g = cm->geometry(at.r - R2);
      }
      now[k] = c;
      ++sep;
      slot = static_cast<std::int32_t>(k);
      ++k;
    }
    if (H == 0) return changed;
    // The kinematics (kept for the pair loop at this state), then the
    // projection of the springs term by term, each over every contact: the
    // contacts' chains of roots and divisions overlap (a term changes its
    // own history alone, so the order of the terms is free).
    for (std::size_t q = k0; q < k; ++q) {
      const std::size_t i = now[q].i, j = now[q].j;
      const ContactAt& at = contact_at_[q];
      Kinematics<D>& kin = kin_cache<D>(*this)[q];
      if constexpr (D == 2)
        kin = kinematics(state, i, j, at.n[0], at.n[1], 0.5 * at.r, cc.R_star);
      else
        kin = kinematics3(state, i, j, {at.n[0], at.n[1], at.n[2]}, 0.5 * at.r, cc.R_star,
                          image_dv(b3, state.y[i], state.y[j]));
    }
    const Kinematics<D>* kin = kin_cache<D>(*this).data();
    for (std::size_t t = 0; t < contact_terms_.size(); ++t) {
      const ContactTerm& term = *contact_terms_[t];
      const int m = term.history_size(D);
      if (m == 0) continue;  // nothing to project
      for (std::size_t q = k0; q < k; ++q) {
        double* hp = hist.data() + now[q].offset + history_offsets_[t];
        std::array<double, kMaxHistory> before;
        std::copy(hp, hp + m, before.begin());
        term.project_history(contact_at_[q].g, cc, kin[q], hp);
        if constexpr (D == 2) {
          if (!std::equal(hp, hp + m, before.begin())) changed |= kJump;
        } else {
          // The carry into the tangent plane corrects the integrated
          // turning by rounding and the integrator's error: a change only
          // beyond 1e-6 of the spring (a cap, a release) is a discontinuity.
          double scale = 0, jump = 0;
          for (int w = 0; w < m; ++w) {
            scale = std::max(scale, std::fabs(before[w]));
            jump = std::max(jump, std::fabs(hp[w] - before[w]));
          }
          if (jump > 1e-6 * scale) changed |= kJump;
        }
      }
    }
    return changed;
  };
  if (threads == 1) {
    // The near entries [lo, hi) after those before them, in the calls the
    // serial pass makes (one over them all, or the pipelined pass's one
    // per block of rows); it may stop before the last (returns false):
    // then the contacts and history are as they were (the entries' slots
    // are remapped by the list's build that follows).
    std::size_t made = 0;
    auto part = [&](std::size_t lo, std::size_t hi) {
      const std::size_t total = made + mark(lo, hi);
      now.resize(total);
      hist.resize(total * H);
      kin_cache<D>(*this).resize(H > 0 ? total : 0);
      contact_at_.resize(H > 0 ? total : 0);
      any_changed |= fill(lo, hi, made);
      made = total;
    };
    if (!serial(part, n_near)) return false;
  } else {
    const std::vector<std::size_t>& cut = blocks(state.size(), threads);
    std::vector<int>& changed_by = end_step_changed_;
    changed_by.assign(static_cast<std::size_t>(threads), 0);
    Team& t = team(threads);
    bool stopped = false;
    t.run([&](int k) {
      if (!before(k)) {
        if (k == 0) stopped = true;
        return;
      }
      const auto me = static_cast<std::size_t>(k);
      const auto size = static_cast<std::size_t>(threads);
      // The entries of this thread's rows.
      auto entry = [&](std::size_t b) {
        return static_cast<std::size_t>(
            std::partition_point(
                near_ij, near_ij + n_near,
                [&](const std::array<std::uint32_t, 2>& q) { return q[0] < cut[b]; }) -
            near_ij);
      };
      const std::size_t lo = me == 0 ? 0 : entry(me), hi = me + 1 == size ? n_near : entry(me + 1);
      counts[me + 1] = mark(lo, hi);
      t.barrier();
      if (me == 0) {
        for (std::size_t u = 1; u <= size; ++u) counts[u] += counts[u - 1];
        now.resize(counts[size]);
        hist.resize(counts[size] * H);
        kin_cache<D>(*this).resize(H > 0 ? counts[size] : 0);
        contact_at_.resize(H > 0 ? counts[size] : 0);
      }
      t.barrier();
      changed_by[me] = fill(lo, hi, counts[me]);
    });
    if (stopped) return false;
    for (const int c : changed_by) any_changed |= c;
  }
  // The same number of contacts and none new: the same pairs in contact.
  const bool same_pairs = (any_changed & kNew) == 0 && now.size() == contacts_.size();
  const bool changed = (any_changed & kJump) != 0 || !same_pairs;
  std::swap(contacts_, next_contacts_);
  std::swap(history, next_history_);
  // The row costs depend on which pairs are in contact alone: unchanged
  // unless a contact came or went.
  if (!same_pairs || row_cost_.size() != state.size() + 1) update_row_cost();
  return changed;
}

void Scene::update_row_cost() {
  // Prefix sums of the cost of each row: one, plus kContactCost per contact.
  constexpr double kContactCost = 10;
  const std::size_t n = state.size();
  ++row_cost_version_;
  row_cost_.assign(n + 1, 0.0);
  for (const Contact& c : contacts_)
    if (c.i < n) row_cost_[c.i + 1] += kContactCost;
  for (std::size_t i = 0; i < n; ++i) row_cost_[i + 1] += row_cost_[i] + 1.0;
}

void Scene::restore_contacts(std::vector<Contact> contacts, std::vector<double> hist) {
  const std::size_t h = static_cast<std::size_t>(history_size_);
  if (hist.size() != contacts.size() * h)
    throw Error(fmt::format("restoring contacts: {} history values for {} contacts of {} each",
                            hist.size(), contacts.size(), h));
  for (const Contact& c : contacts)
    if (c.i >= c.j || c.j >= state.size() || c.offset + h > hist.size())
      throw Error(
          fmt::format("restoring contacts: pair ({}, {}) at offset {} does not fit {} "
                      "particles",
                      c.i, c.j, c.offset, state.size()));
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (contacts[k].offset != k * h)
      throw Error(fmt::format("restoring contacts: contact {} at offset {}, expected {}", k,
                              contacts[k].offset, k * h));
  contacts_ = std::move(contacts);
  history = std::move(hist);
  slots_build_ = ~std::uint64_t{0};  // remap on the next evaluation
  contact_at_.clear();
  kin2_cache_.clear();
  kin3_cache_.clear();
  update_row_cost();
}

double Scene::potential_energy(const State& s) const {
  double U = 0;
  for (const auto& term : wall_terms_)
    for (const Wall& w : walls_)
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double H = w.side * (s.y[i] - w.y) - medium_.R_p;
        if (H < term->range()) U += term->energy(H);
      }
  if (has_pair_terms())
    for_each_pair(s, profile_->range(), [&](std::size_t, std::size_t, double r) {
      U += profile_->energy(r - 2 * medium_.R_p);
    });
  return U;
}

double Scene::kinetic_energy(const State& s) const {
  if (s.three_d())
    return 0.5 * mass_ * (s.vx.square() + s.vy.square() + s.vz.square()).sum() +
           0.5 * inertia_ * (s.omega_x.square() + s.omega_y.square() + s.omega.square()).sum();
  return 0.5 * mass_ * (s.vx.square() + s.vy.square()).sum() +
         0.5 * inertia_ * s.omega.square().sum();
}

}  // namespace coagulum
