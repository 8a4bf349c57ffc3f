#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "framework/domain.hpp"
#include "framework/neighbors.hpp"
#include "framework/profile.hpp"
#include "framework/state.hpp"
#include "framework/terms.hpp"

namespace coagulum {

struct Scenario;

// Forces and torques on every particle (N, N m).
struct Forces {
  Eigen::ArrayXd fx, fy, torque;
  void reset(std::size_t n) {
    const auto m = static_cast<Eigen::Index>(n);
    fx.setZero(m);
    fy.setZero(m);
    torque.setZero(m);
  }
};

// A pair in contact (h < h_x at the last accepted step) and where its history
// lives in the history vector.
struct Contact {
  std::uint32_t i = 0, j = 0;
  std::size_t offset = 0;
};

// A scene: the state plus exactly the plug-ins its scenario composes.
class Scene {
 public:
  // Builds the composition; places the particles when `place` is set.
  static std::unique_ptr<Scene> build(const Scenario& sc, bool place = true);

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
  bool has_pair_terms() const { return profile_->has_noncontact() || profile_->contact(); }

  State state;
  // Contact history: integrated state, laid out per contact (history_size() each).
  std::vector<double> history;
  const std::vector<Contact>& contacts() const { return contacts_; }
  int history_size() const { return history_size_; }

  // The right-hand side: forces and torques at state s with history hist, and
  // the history rates (when hist_rate is not null). Counts one evaluation.
  void compute(const State& s, const double* hist, Forces& f, double* hist_rate) const;

  // Between accepted steps only: create history for pairs that entered contact,
  // drop it for those that left, project springs onto their limits. Returns true
  // when the integrated state changed discontinuously (adaptive integrators
  // re-initialise then).
  bool end_step();
  // Checkpoint restore: the contact list and history exactly as saved (after
  // `state` has been restored). Throws Error when they do not fit the scene.
  void restore_contacts(std::vector<Contact> contacts, std::vector<double> history);

  // Flat state vector for generic ODE integrators:
  // [x(N) y(N) vx(N) vy(N) omega(N) history(H)].
  std::size_t flat_size() const { return 5 * state.size() + history.size(); }
  void pack(double* y) const;
  void unpack(const double* y);
  void rhs(double t, const double* y, double* ydot) const;

  std::uint64_t rhs_evaluations() const { return rhs_evaluations_; }
  const NeighborList& neighbors() const { return neighbors_; }

  // Separation vector from i to j under the domain's periodicity.
  void separation(const State& s, std::size_t i, std::size_t j, double& dx, double& dy) const;
  // Total potential energy (pair + wall) of state s, J.
  double potential_energy(const State& s) const;
  double kinetic_energy(const State& s) const;

 private:
  void pair_row(const State& s, std::size_t i, const double* hist, double* hist_rate,
                Forces& f) const;
  template <class Visit>
  void for_each_pair(const State& s, double range, Visit&& visit) const;

  Medium medium_;
  std::unique_ptr<Domain> domain_;
  std::unique_ptr<NormalProfile> profile_;
  std::vector<std::unique_ptr<ContactTerm>> contact_terms_;
  std::vector<int> history_offsets_;  // per contact term
  std::vector<std::unique_ptr<WallTerm>> wall_terms_;
  std::vector<std::unique_ptr<ParticleTerm>> particle_terms_;
  std::vector<Wall> walls_;
  int history_size_ = 0;
  std::vector<Contact> contacts_;
  std::unordered_map<std::uint64_t, std::size_t> contact_index_;  // (i << 32 | j) -> offset
  // Scratch for end_step, kept to avoid allocating every step.
  std::vector<Contact> next_contacts_;
  std::vector<double> next_history_;
  std::unordered_map<std::uint64_t, std::size_t> next_index_;
  double mass_ = 0, inertia_ = 0;
  mutable std::uint64_t rhs_evaluations_ = 0;
  static constexpr int kMaxHistory = 16;
  mutable NeighborList neighbors_;
  mutable std::vector<Forces> thread_forces_;  // rebuilt lazily for whatever state is evaluated
};

}  // namespace coagulum
