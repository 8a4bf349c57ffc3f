#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "framework/api/box.hpp"
#include "framework/api/composition.hpp"
#include "framework/api/domain.hpp"
#include "framework/api/state.hpp"
#include "framework/api/terms.hpp"
#include "framework/engine/neighbors.hpp"
#include "framework/engine/profile.hpp"
#include "framework/engine/team.hpp"

namespace coagulum {

// A pair in contact (h < h_x at the last accepted step) and where its history
// lives in the history vector.
struct Contact {
  std::uint32_t i = 0, j = 0;
  std::size_t offset = 0;
};

// An update of the particles [lo, hi) of a state, made by
// Scene::end_step_and_compute (which says when): a callable by reference.
// With moves_by_velocity, the update moves each particle by the step's dt
// (end_step_and_compute's) times its velocity after it, up to rounding: the
// neighbour check may then follow the displacement from the velocities.
struct ParticleUpdate {
  void (*call)(const void*, std::size_t, std::size_t) = nullptr;
  const void* fn = nullptr;
  bool moves_by_velocity = false;
  template <class Fn>
  static ParticleUpdate of(const Fn& f, bool moves_by_velocity = false) {
    return {
        [](const void* p, std::size_t lo, std::size_t hi) { (*static_cast<const Fn*>(p))(lo, hi); },
        &f, moves_by_velocity};
  }
};

// A scene: the state plus exactly the plug-ins its scenario composes.
class Scene {
 public:
  // The scene of a composition (compose(scenario)), which it takes apart: its
  // terms and domain, joined and tabulated (its integrator is left unused).
  // Places the particles when `place` is set (then sorts them spatially,
  // sort_spatially).
  static std::unique_ptr<Scene> build(Composition c, bool place = true);

  Scene(Medium medium, std::unique_ptr<Domain> domain, std::unique_ptr<NormalProfile> profile,
        std::vector<std::unique_ptr<ContactTerm>> contact_terms,
        std::vector<std::unique_ptr<WallTerm>> wall_terms,
        std::vector<std::unique_ptr<ParticleTerm>> particle_terms);

  const Medium& medium() const { return medium_; }
  const Domain& domain() const { return *domain_; }
  const NormalProfile& profile() const { return *profile_; }
  const std::vector<std::unique_ptr<ParticleTerm>>& particle_terms() const {
    return particle_terms_;
  }
  const std::vector<std::unique_ptr<WallTerm>>& wall_terms() const { return wall_terms_; }
  // The scene's thermal noise (brownian), or null when it has none.
  const ThermalNoise* thermal() const { return thermal_.get(); }

  // The linear drag of the particle terms (stokes_drag, fluid_torque): summed
  // coefficients c_v (N s m^-1) and c_w (N m s) of F = c_v (u - v) and
  // M = c_w (w_F - w), for schemes that integrate it exactly.
  struct LinearDrag {
    double c_v = 0, c_w = 0;
  };
  LinearDrag linear_drag() const;
  // When on, compute leaves out every particle term that reports a drag
  // coefficient (the integrator treats that drag itself); terms reporting none
  // stay in the forces.
  void set_exact_drag(bool on);
  bool exact_drag() const { return exact_drag_; }
  bool has_pair_terms() const { return profile_->has_noncontact() || profile_->contact(); }

  State state;
  // Contact history: integrated state, laid out per contact (history_size() each).
  std::vector<double> history;
  const std::vector<Contact>& contacts() const { return contacts_; }
  int history_size() const { return history_size_; }

  // The right-hand side: forces and torques at state s with history hist, and
  // the history rates (when hist_rate is not null). Counts one evaluation.
  void compute(const State& s, const double* hist, Forces& f, double* hist_rate) const;

  // The history advanced by dt times hist_rate (the rates of the last
  // evaluation, as laid out for the current contacts) as end_step carries it
  // over, end_step, then compute at the scene's own state (the state
  // untouched in between), the new history rates into hist_rate (sized to
  // the history end_step leaves): one pass each over the history and the
  // particles fewer than the three calls. Returns end_step's answer.
  //
  // With an update (the integrator's kicks and drift into this state),
  // that update first. On one thread it is made block by block of the
  // particles in one pass with the neighbour list's check and the particle
  // and wall terms of the state it leaves (the forces' first additions, in
  // the order of compute): each particle's data is then read from memory
  // once for all of them. On more, the update and the list's check over
  // the threads' blocks in one pass before the rest. The update of
  // particles [lo, hi) may read the forces f of [lo, hi) alone, which the
  // pass then replaces; the state's time is already the new one. The same
  // numbers either way.
  bool end_step_and_compute(Forces& f, std::vector<double>& hist_rate, double dt,
                            ParticleUpdate update = {});

  // How the threads share n particles: threads_for(n) of them (OpenMP's
  // thread count; one below 512 particles and inside a parallel region).
  // The particles are cut into chunks of about equal pair-loop cost
  // (kChunksPerThread per thread, from the contact list alone:
  // update_row_cost); thread k takes a contiguous run of chunks, the
  // particles [cut[k], cut[k + 1]) of blocks(n, threads). The force loop
  // sums each chunk's pairs apart and adds what they spill onto later
  // chunks in chunk order, so the forces depend on the chunks alone, never
  // on which thread took which: the runs follow the threads' measured speed
  // (cores of unequal speed) and a run stays reproducible at a given thread
  // count. The force loop, end_step and the integrators' per-particle
  // passes all share the particles by blocks(), which keeps a particle's
  // data with one core.
  static constexpr std::size_t kChunksPerThread = 6;
  int threads_for(std::size_t n) const;
  const std::vector<std::size_t>& blocks(std::size_t n, int threads) const;
  // Shares the chunks of n particles among `speeds.size()` threads by these
  // speeds now, as measured ones would (they are measured anew from the next
  // evaluation on): for tests and benchmarks of the balance.
  void share_chunks(std::size_t n, const std::vector<double>& speeds) const;
  // fn(lo, hi, k) for each block k of the particles [0, n), block k on
  // thread k of the scene's team (team()); serially with one thread.
  // Returns the number of blocks.
  template <class Fn>
  int for_blocks(std::size_t n, Fn&& fn) const {
    const int threads = threads_for(n);
    const std::vector<std::size_t>& cut = blocks(n, threads);
    if (threads == 1) {
      fn(cut[0], cut[1], 0);
      return 1;
    }
    team(threads).run([&](int k) {
      const auto u = static_cast<std::size_t>(k);
      fn(cut[u], cut[u + 1], k);
    });
    return threads;
  }
  // The pipelined pass (end_step_and_compute on one thread) in blocks of
  // `rows` rows from `from` particles on: for tests of its blocks.
  void pipeline_blocks(std::size_t from, std::size_t rows) {
    pipeline_from_ = from;
    pipeline_rows_ = std::max<std::size_t>(rows, 1);
    reach_build_ = ~std::uint64_t{0};
  }
  // The threads the parallel passes run on (threads of them, kept between
  // calls while the number stays the same).
  Team& team(int threads) const;

  // Renumbers the particles so that neighbours in space are near in memory
  // (bands in y, by x within a band). Only before contacts exist.
  void sort_spatially();

  // Between accepted steps only: create history for pairs that entered contact,
  // drop it for those that left, project springs onto their limits. Returns true
  // when the integrated state changed discontinuously (adaptive integrators
  // re-initialise then).
  bool end_step();
  // Checkpoint restore: the contact list and history exactly as saved (after
  // `state` has been restored). Throws Error when they do not fit the scene.
  void restore_contacts(std::vector<Contact> contacts, std::vector<double> history);

  std::uint64_t rhs_evaluations() const { return rhs_evaluations_; }
  // The neighbour list of a 2D scene.
  const NeighborList<2>& neighbors() const { return neighbors_; }
  // The neighbour list's pairs and builds so far.
  std::size_t neighbor_pairs() const {
    return dim_ == 3 ? neighbors3_.pairs() : neighbors_.pairs();
  }
  std::uint64_t neighbor_builds() const {
    return dim_ == 3 ? neighbors3_.builds() : neighbors_.builds();
  }
  // The skin of the neighbour list now (it adapts at each build: Scene::
  // adapt_skin).
  double neighbor_skin() const { return dim_ == 3 ? neighbors3_.skin() : neighbors_.skin(); }
  // numerics.neighbor_skin: a fixed skin of this many R_p from the first
  // build on (0: adaptive). Before the first build only.
  void fix_neighbor_skin(double in_R_p);

  // The dimension of the scene (its domain's): 2 or 3.
  int dimension() const { return dim_; }
  // The domain's box (its periodic axes and walls), fixed at set-up: box() in
  // 2D, box3() in 3D.
  const Box2& box() const { return box_; }
  const Box3& box3() const { return box3_; }
  // The 3D box at time t: with Lees-Edwards images (lees_edwards_3d) the
  // image offset is Delta = G L_y t, taken modulo L_x (MODEL.md §8); any other
  // box does not change.
  Box3 box3_at(double t) const {
    if (!box3_.sheared()) return box3_;
    const double L_f = box3_.period(0), L_g = box3_.period(1);
    return box3_.with_shear_offset(std::fmod(domain_->shear_rate() * L_g * t, L_f));
  }
  // What j's nearest image across the sheared faces of b adds to the flow
  // component of v_i - v_j: m G L_y for the image m periods down the
  // gradient axis (0 unless sheared).
  double image_dv(const Box3& b, double y_i, double y_j) const {
    if (!b.sheared()) return 0.0;
    return domain_->shear_rate() * b.period(1) * Box3::periods(y_j - y_i, b.inverse_period(1));
  }
  // dx reduced to its nearest periodic image of period L (Box::nearest_image).
  static double nearest_image(double dx, double L, double inv_L) {
    return Box2::nearest_image(dx, L, inv_L);
  }
  // Separation vector from i to j: its nearest image in the domain's box.
  void separation(const State& s, std::size_t i, std::size_t j, double& dx, double& dy) const {
    const Box2::Vec d = box_.separation({s.x[i], s.y[i]}, {s.x[j], s.y[j]});
    dx = d[0];
    dy = d[1];
  }
  // The squared centre distance of i and j at their nearest image (2D or 3D).
  double distance2(const State& s, std::size_t i, std::size_t j) const {
    if (dim_ == 3) {
      const Box3::Vec d =
          box3_at(s.t).separation({s.x[i], s.y[i], s.z[i]}, {s.x[j], s.y[j], s.z[j]});
      return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    }
    double dx, dy;
    separation(s, i, j, dx, dy);
    return dx * dx + dy * dy;
  }
  // The square of the fastest angular frequency (s^-2) the contact terms'
  // springs give a pair in contact at gap h < h_x (ContactTerm::rate2,
  // summed: a bound on the fastest mode of their sum); 0 without a contact
  // model.
  double contact_rate2(double h) const;
  // Total potential energy (pair + wall) of state s, J.
  double potential_energy(const State& s) const;
  double kinetic_energy(const State& s) const;

 private:
  // What a chunk's pairs add to the particles of later threads' chunks: an
  // entry per write (fx, fy, torque, fz, torque_x, torque_y), by the chunk
  // written to. Particles below `direct_to` (the end of the thread's run of
  // chunks) are written straight into the forces.
  struct SpillEntry {
    std::uint32_t j;
    double v[6];
  };
  struct Spill {
    std::size_t chunk = 0, direct_to = 0;
    std::vector<std::vector<SpillEntry>> to;  // per chunk
    Approach near;
  };
  // The pairs of neighbour rows [begin, end) into f, in D dimensions (one
  // template for both), in batches of list entries (pair_batch.hpp): the
  // separations at the images of Box<D>::separation and the tabulated F/r,
  // then the forces added entry by entry in list order.
  // The contact terms see Kinematics<D>: scalars along t and z in 2D,
  // vectors in the tangent plane and spins in 3D (MODEL.md §8).
  // With a spill (the threaded loop, blocks()) the forces on the particles
  // of later chunks go there. Returns the closest approaches met.
  template <int D>
  Approach pair_rows(const State& s, std::size_t begin, std::size_t end, const double* hist,
                     double* hist_rate, Forces& f, Spill* spill) const;
  // end_step in D dimensions; on one thread over the near entries as
  // serial(part, n_near) has part(lo, hi) make them, in order; on more,
  // each thread k first calls before(k) in the same task (false, the same
  // on every thread: stop). False: it stopped, and the contacts are left as
  // they were.
  template <int D, class Serial, class Before>
  bool end_step_d(Serial&& serial, Before&& before);
  // end_step_and_compute's update and end_step on several threads in one
  // task: each thread updates its block of the particles (forces not
  // started) and measures it against the neighbour list, then after a
  // barrier makes end_step's contacts. The list must be that of the state
  // before the update (pipelined()). False where the list is stale after
  // the update: the update is complete, the list built anew, and end_step
  // remains to be made; changed is end_step's answer.
  template <int D>
  bool update_end_step(ParticleUpdate update, Forces& f, bool& changed);
  template <int D>
  NeighborList<D>& list() const {
    if constexpr (D == 3)
      return neighbors3_;
    else
      return neighbors_;
  }
  // Particle (fluid) and wall forces on particles [begin, end), added to f;
  // returns their smallest wall gap (infinite without wall terms).
  double particle_forces(const State& s, std::size_t begin, std::size_t end, Forces& f) const;
  // The forces on particles [begin, end) cleared, then particle_forces.
  double start_forces(const State& s, std::size_t begin, std::size_t end, Forces& f) const;
  // The particles a serial pass starts the forces of at a time (and with
  // an update, updates first): few enough that their data stays in the
  // core's cache from one to the next.
  static constexpr std::size_t kTermsBlock = 2048;
  // pipelined_step's blocks of rows: from pipeline_from_ particles on
  // (2^18: where their data outgrow the caches) pipeline_rows_ rows each,
  // below one of them all (the passes one after another, which measured
  // faster there).
  std::size_t pipeline_from_ = std::size_t{1} << 18, pipeline_rows_ = 4096;
  // The neighbour list for state s, with pair_slot_ matching it; with m2,
  // the state's largest squared displacement from the list's build, found
  // by the caller (displacement2 over every particle).
  void ensure_neighbors(const State& s, const double* m2 = nullptr) const;
  // end_step_and_compute's pass with an update (see there), into f: the
  // update and the neighbour list's check, with `terms` the particle and
  // wall terms too (on one thread; on more the threads' chunks start their
  // forces right before their pairs, which measured faster).
  void update_and_terms(ParticleUpdate update, Forces& f, bool terms, double dt);
  // How update_range measures the particles against the neighbour list:
  // not at all; their displacement since the build (displacement2, which
  // reads the positions at the build); or, for an update that moves each
  // particle by dt times its velocity after it, what the step changed of
  // that displacement (velocity2, from the velocities and positions the
  // update left in the cache), for drift_bound_.
  enum class Measure { none, exact, velocity };
  // The update of particles [lo, hi), chunk of them at a time, each chunk
  // then measured (the largest squared displacement or change into m2) and
  // its forces started (with `terms`: the least wall gap into gap).
  void update_range(ParticleUpdate update, Forces& f, std::size_t lo, std::size_t hi,
                    std::size_t chunk, Measure measure, double dt, bool terms, double& m2,
                    double& gap);
  // An upper bound on every particle's displacement from the affine motion
  // since the neighbour list's build drift_build_, for the state at time
  // drift_t_: 0 at the build, the largest one after each measure of it,
  // and after a step of dt whose largest change (velocity2) was c, with G
  // the shear rate: (bound + c)(1 + |G| dt) (the flow at a particle's
  // position after the step differs from that at its position at the
  // build by G times its displacement along the gradient, at most the
  // bound before plus c), plus the rounding of the coordinates. Only where
  // the bound may reach the skin is the displacement measured: the list
  // is rebuilt at the same steps as with the displacement measured every
  // step. A step from any other state (another time, another list)
  // measures the displacement.
  mutable double drift_bound_ = 0, drift_t_ = 0;
  mutable std::uint64_t drift_build_ = ~std::uint64_t{0};
  // The largest coordinate (absolute) at the list's build, for the rounding.
  mutable double build_extent_ = 0;
  // drift_bound_ set to bound, for the state now and the list as it is.
  void set_drift_bound(double bound) const {
    drift_bound_ = bound;
    drift_t_ = state.t;
    drift_build_ = neighbor_builds();
  }
  // Whether drift_bound_ holds for the state before a step of dt to now.
  bool drift_holds(double dt) const {
    return drift_build_ == neighbor_builds() && drift_t_ == state.t - dt;
  }
  // The bound after a step whose largest squared change was c2, and
  // whether the list holds with a bound (with a margin for the rounding of
  // the measures).
  double drift_after(double c2, double dt) const;
  bool holds_with(double bound) const;
  // A bound on the rounding error of a coordinate now.
  double coordinate_rounding() const;
  // The largest squared displacement of the particles [lo, hi) since the build.
  double displacement2(std::size_t lo, std::size_t hi) const;
  // Whether end_step_and_compute's pass with an update on one thread can
  // be pipelined (on more: update_end_step): the neighbour list is that of
  // the state before it and may hold. pipelined_step makes it: the update, the list's check, the
  // particle and wall terms, end_step and the pairs of compute, block by
  // block of pipeline_rows_ rows, each
  // block's pairs right after the particles they reach are updated: the
  // data of a particle is then read from memory once for all of them. The
  // same numbers as the passes one after another. Returns false where the
  // list is stale after the update: then the update is complete, the list
  // built anew, and end_step and compute remain to be made (neither has
  // changed the contacts or history); changed is end_step's answer.
  bool pipelined() const;
  template <int D>
  bool pipelined_step(Forces& f, std::vector<double>& hist_rate, ParticleUpdate update, double dt,
                      bool& changed);
  // pipelined_step's: the history rates it makes, and per block of rows
  // one past the highest particle they reach, for the list build reach_build_.
  std::vector<double> rate_next_;
  std::vector<std::uint32_t> block_reach_;
  std::uint64_t reach_build_ = ~std::uint64_t{0};
  // Set by update_and_terms until compute has run: the forces hold the
  // particle and wall terms of the state, whose least wall gap is terms_gap_.
  mutable bool terms_in_ = false;
  double terms_gap_ = 0;
  std::vector<double> thread_gap_;
  // Set by end_step_and_compute between its two calls: the list end_step
  // checked is that of the state compute evaluates.
  mutable bool neighbors_checked_ = false;
  // Set by end_step_and_compute for end_step: the history's rates and step.
  const double* advance_rate_ = nullptr;
  double advance_dt_ = 0;
  template <class Visit>
  void for_each_pair(const State& s, double range, Visit&& visit) const;

  Medium medium_;
  std::unique_ptr<Domain> domain_;
  std::unique_ptr<NormalProfile> profile_;
  std::vector<std::unique_ptr<ContactTerm>> contact_terms_;
  std::vector<int> history_offsets_;  // per contact term
  std::vector<std::unique_ptr<WallTerm>> wall_terms_;
  std::vector<std::unique_ptr<ParticleTerm>> particle_terms_;
  std::unique_ptr<ThermalNoise> thermal_;
  // The particle terms compute evaluates (in exact-drag mode, those that
  // report no drag coefficient), in the scenario's order.
  std::vector<const ParticleTerm*> force_particle_terms_;
  bool exact_drag_ = false;
  // Pair-loop constants, fixed at set-up.
  const ContactModel* cm_ = nullptr;
  double R2_ = 0, r2_max_ = 0, r2_hx_ = 0;
  std::vector<Wall> walls_;
  int history_size_ = 0;
  std::vector<Contact> contacts_;
  // Per neighbour-list entry: the number of its contact in contacts_, or -1.
  // Remapped from contacts_ whenever the list is rebuilt (slots_build_ is the
  // list build it matches), so the pair loop finds a history without a lookup.
  mutable std::vector<std::int32_t> pair_slot_;
  mutable std::uint64_t slots_build_ = ~std::uint64_t{0};
  // Scratch for end_step, kept to avoid allocating every step.
  std::vector<Contact> next_contacts_;
  std::vector<double> next_history_;
  std::vector<char> in_contact_;  // per near entry
  // The separations and their squares end_step found for the near entries
  // in contact: those of a range of entries [lo, hi) from lo on.
  struct NearSeparation {
    double d[3];
    double r2;
  };
  std::vector<NearSeparation> near_sep_;
  // Per contact (when the contact terms keep history), as end_step found
  // it: the separation, the distance, the unit normal (0 along z in 2D) and
  // the geometry. The pair loop reuses them where it meets the pair at that
  // separation, the geometry alone where at that h.
  struct ContactAt {
    double d[3];
    double r;
    double n[3];
    ContactGeom g;
  };
  std::vector<ContactAt> contact_at_;
  // Per contact: the kinematics end_step computed with them, valid for the
  // evaluation end_step_and_compute makes at the same state
  // (kinematics_current_ set), whose velocities they are.
  std::vector<Kinematics<2>> kin2_cache_;
  std::vector<Kinematics<3>> kin3_cache_;
  template <int D, class Self>
  static auto& kin_cache(Self& self) {
    if constexpr (D == 3)
      return self.kin3_cache_;
    else
      return self.kin2_cache_;
  }
  bool kinematics_current_ = false;
  // Prefix sums of the pair loop's cost per neighbour row, from the contact
  // list (update_row_cost): how the threads share the rows.
  std::vector<double> row_cost_;
  std::uint64_t row_cost_version_ = 0;
  void update_row_cost();
  // blocks(): the chunks (particle cuts), the runs of chunks of the
  // threads (chunk cuts), the particle cuts of the threads, what they were
  // made for, and the threads' measured speeds (cost per second).
  mutable std::vector<std::size_t> chunk_cut_, team_cut_, cut_;
  mutable std::size_t cut_n_ = 0;
  mutable int cut_threads_ = 0;
  mutable std::uint64_t cut_version_ = ~std::uint64_t{0};
  mutable std::vector<double> speed_;
  mutable std::uint64_t balanced_at_ = 0;
  // Sets the threads' runs of chunks by their speeds.
  void balance_team() const;
  std::vector<std::size_t> end_step_counts_;
  std::vector<int> end_step_changed_;
  Box2 box_;
  Box3 box3_;
  int dim_ = 2;
  double mass_ = 0, inertia_ = 0;
  mutable std::uint64_t rhs_evaluations_ = 0;
  static constexpr int kMaxHistory = 16;
  // The neighbour-list skin in units of R_p: where it starts, its bounds.
  // And the evaluations a list should last (adapt_skin).
  static constexpr double kSkinStart = 0.05, kSkinMin = 0.02, kSkinMax = 0.5;
  static constexpr std::uint64_t kListEvaluations = 250;
  mutable NeighborList<2> neighbors_;
  mutable NeighborList<3> neighbors3_;
  // The skin's adaptation (adapt_skin): its bounds, and the evaluations at
  // the last build.
  double skin_min_ = 0, skin_max_ = 0;
  mutable std::uint64_t evaluations_at_build_ = 0;
  // Before a build that a displacement made necessary: the skin for the
  // next list from how long the last one lasted.
  template <int D>
  void adapt_skin(NeighborList<D>& nl, double t) const;
  double r_near_for(double skin) const;
  mutable std::vector<Spill> spills_;  // one per chunk
  mutable std::vector<double> thread_seconds_;
  mutable std::vector<double> thread_part_;  // per thread: a pass's partial result
  mutable std::unique_ptr<Team> team_;
};

}  // namespace coagulum
