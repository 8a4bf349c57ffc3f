#include "framework/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "framework/error.hpp"
#include "framework/registry.hpp"
#include "framework/scenario.hpp"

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
  for (const auto& t : contact_terms_) {
    history_offsets_.push_back(history_size_);
    history_size_ += t->history_size();
  }
  if (history_size_ > kMaxHistory)
    throw Error(fmt::format(
        "the contact terms need {} history values per contact; at most {} are supported",
        history_size_, kMaxHistory));
  // Skin 0.2 R_p: at G = 6.4e4 s^-1 and dt = 1e-10 s the fastest particle needs
  // over a hundred steps to cross half of it.
  const double r_cut = 2 * medium_.R_p + std::max(profile_->range(), profile_->h_x());
  neighbors_.configure(r_cut, 0.2 * medium_.R_p, domain_->periodic_x(), domain_->Lx());
}

std::unique_ptr<Scene> Scene::build(const Scenario& sc, bool place) {
  const Registry& reg = Registry::global();
  auto make_err = [&](const std::string& name, const std::exception& e) {
    return Error(fmt::format("{}: interactions.{}: {}", sc.source, name, e.what()));
  };
  std::vector<std::unique_ptr<NormalTerm>> normal;
  std::unique_ptr<ContactModel> contact;
  std::vector<std::unique_ptr<ContactTerm>> contact_terms;
  std::vector<std::unique_ptr<WallTerm>> walls;
  std::vector<std::unique_ptr<ParticleTerm>> particles;
  for (const auto& [name, params] : sc.interactions) {
    const PluginInfo* info = reg.find(name);
    try {
      switch (info->kind) {
        case PluginKind::normal:
          normal.push_back(reg.make<NormalTerm>(name, params, sc.medium));
          break;
        case PluginKind::contact: contact = reg.make<ContactModel>(name, params, sc.medium); break;
        case PluginKind::contact_term:
          contact_terms.push_back(reg.make<ContactTerm>(name, params, sc.medium));
          break;
        case PluginKind::wall: walls.push_back(reg.make<WallTerm>(name, params, sc.medium)); break;
        case PluginKind::particle:
          particles.push_back(reg.make<ParticleTerm>(name, params, sc.medium));
          break;
        default: break;
      }
    } catch (const Error& e) {
      throw make_err(name, e);
    }
  }
  std::unique_ptr<NormalProfile> profile;
  try {
    profile = std::make_unique<NormalProfile>(std::move(normal), std::move(contact));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: interactions: {}", sc.source, e.what()));
  }
  std::unique_ptr<Domain> domain;
  try {
    domain = reg.make<Domain>(sc.domain_kind, sc.domain, sc.medium);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: domain: {}", sc.source, e.what()));
  }
  auto scene =
      std::make_unique<Scene>(sc.medium, std::move(domain), std::move(profile),
                              std::move(contact_terms), std::move(walls), std::move(particles));
  if (place) {
    try {
      scene->domain().initialize(scene->state, sc.seed);
    } catch (const Error& e) {
      throw Error(fmt::format("{}: domain: {}", sc.source, e.what()));
    }
    scene->end_step();
  }
  return scene;
}

void Scene::separation(const State& s, std::size_t i, std::size_t j, double& dx, double& dy) const {
  dx = s.x[j] - s.x[i];
  dy = s.y[j] - s.y[i];
  if (domain_->periodic_x()) {
    const double L = domain_->Lx();
    dx -= L * std::nearbyint(dx / L);
  }
}

// Every pair whose centre distance is below 2 R_p + range (range at most the
// profile's range).
template <class Visit>
void Scene::for_each_pair(const State& s, double range, Visit&& visit) const {
  neighbors_.ensure(s);
  const double r_max = 2 * medium_.R_p + range;
  const double r2_max = r_max * r_max;
  for (std::size_t i = 0; i < neighbors_.rows(); ++i)
    for (const std::uint32_t* p = neighbors_.begin(i); p != neighbors_.end(i); ++p) {
      const std::size_t j = *p;
      double dx, dy;
      separation(s, i, j, dx, dy);
      const double r2 = dx * dx + dy * dy;
      if (r2 < r2_max) visit(i, j, dx, dy, std::sqrt(r2));
    }
}

namespace {
std::uint64_t pair_key(std::size_t i, std::size_t j) {
  return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(j);
}

// Relative motion at the contact point. The contact point divides the centre
// line in the ratio of the radii, so each lever arm is r/2 for equal particles:
// rigid rotation of a pair then gives exactly zero slip.
PairKinematics kinematics(const State& s, std::size_t i, std::size_t j, double nx, double ny,
                          double lever, double R_star) {
  const double tx = -ny, ty = nx;
  const double rvx = s.vx[i] - s.vx[j], rvy = s.vy[i] - s.vy[j];
  PairKinematics k;
  k.vn = rvx * nx + rvy * ny;
  k.vs = rvx * tx + rvy * ty + lever * (s.omega[i] + s.omega[j]);
  k.vL = -R_star * (s.omega[i] - s.omega[j]);
  return k;
}
}  // namespace

void Scene::compute(const State& s, const double* hist, Forces& f, double* hist_rate) const {
  ++rhs_evaluations_;
  const std::size_t n = s.size();
  f.reset(n);
  if (hist_rate) std::fill(hist_rate, hist_rate + history.size(), 0.0);

  if (!particle_terms_.empty()) {
    const double w_F = domain_->fluid_rotation();
    for (std::size_t i = 0; i < n; ++i) {
      ParticleSample p{s.vx[i], s.vy[i], s.omega[i], 0, 0, w_F};
      domain_->fluid_velocity(s.x[i], s.y[i], p.ux, p.uy);
      for (const auto& t : particle_terms_) t->add(p, f.fx[i], f.fy[i], f.torque[i]);
    }
  }

  for (const auto& term : wall_terms_) {
    const double range = term->range();
    for (const Wall& w : walls_)
      for (std::size_t i = 0; i < n; ++i) {
        const double H = w.side * (s.y[i] - w.y) - medium_.R_p;
        if (H < range) f.fy[i] += w.side * term->force(H);
      }
  }

  if (!has_pair_terms()) return;
  neighbors_.ensure(s);
  const std::size_t rows = neighbors_.rows();
#ifdef _OPENMP
  const int threads = n >= 512 ? omp_get_max_threads() : 1;
#else
  const int threads = 1;
#endif
  if (threads == 1) {
    for (std::size_t i = 0; i < rows; ++i) pair_row(s, i, hist, hist_rate, f);
    return;
  }
  // Each thread sums into its own buffer over a static share of the rows; the
  // buffers are then added in thread order, so a run is reproducible at a given
  // thread count and differs across thread counts only by round-off. The team
  // may be smaller than asked for (OMP_THREAD_LIMIT, a nested region, dynamic
  // adjustment): only the buffers of the threads that ran are added.
  thread_forces_.resize(static_cast<std::size_t>(threads));
  int team = 1;
#pragma omp parallel num_threads(threads)
  {
    const int me = omp_get_thread_num();
    if (me == 0) team = omp_get_num_threads();
    Forces& mine = thread_forces_[static_cast<std::size_t>(me)];
    mine.reset(n);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < rows; ++i) pair_row(s, i, hist, hist_rate, mine);
  }
  for (int t = 0; t < team; ++t) {
    const Forces& b = thread_forces_[static_cast<std::size_t>(t)];
    f.fx += b.fx;
    f.fy += b.fy;
    f.torque += b.torque;
  }
}

// The pairs of neighbour row i: the joined normal force, and in contact the
// contact sub-models with their history.
void Scene::pair_row(const State& s, std::size_t i, const double* hist, double* hist_rate,
                     Forces& f) const {
  const ContactModel* cm = profile_->contact();
  const double h_x = profile_->h_x();
  const double R2 = 2 * medium_.R_p;
  const double r_max = R2 + profile_->range(), r2_max = r_max * r_max;
  static const double zeros[kMaxHistory] = {};
  for (const std::uint32_t* p = neighbors_.begin(i); p != neighbors_.end(i); ++p) {
    const std::size_t j = *p;
    double dx, dy;
    separation(s, i, j, dx, dy);
    const double r2 = dx * dx + dy * dy;
    if (r2 >= r2_max) continue;
    const double r = std::sqrt(r2);
    const double h = r - R2;
    const double nx = dx / r, ny = dy / r;
    double Fn, Ft = 0, Mi = 0, Mj = 0;
    if (h >= h_x) {
      Fn = profile_->noncontact_force(h);
    } else {
      const ContactGeom g = cm->geometry(h);
      const ContactConstants& cc = cm->constants();
      const double lever = 0.5 * r;
      const PairKinematics k = kinematics(s, i, j, nx, ny, lever, cc.R_star);
      const double* hp = zeros;
      double* rp = nullptr;
      if (history_size_ > 0) {
        auto it = contact_index_.find(pair_key(i, j));
        if (it != contact_index_.end()) {
          hp = hist + it->second;
          if (hist_rate) rp = hist_rate + it->second;
        }
      }
      PairForce pf;
      for (std::size_t t = 0; t < contact_terms_.size(); ++t) {
        const int off = history_offsets_[t];
        contact_terms_[t]->add(g, cc, k, hp + off, pf);
        if (rp) contact_terms_[t]->history_rate(g, cc, k, hp + off, rp + off);
      }
      Fn = g.F_ne + pf.Fn;
      Ft = pf.Ft;
      Mi = lever * Ft + pf.M_i;
      Mj = lever * Ft + pf.M_j;
    }
    const double tx = -ny, ty = nx;
    const double fx = -Fn * nx + Ft * tx, fy = -Fn * ny + Ft * ty;  // on i
    f.fx[i] += fx;
    f.fy[i] += fy;
    f.fx[j] -= fx;
    f.fy[j] -= fy;
    f.torque[i] += Mi;
    f.torque[j] += Mj;
  }
}

bool Scene::end_step() {
  const ContactModel* cm = profile_->contact();
  if (!cm) return false;
  const double h_x = profile_->h_x();
  // The next contact list, its history and index are built in scratch storage
  // kept between steps (no allocation once it has grown), then swapped in.
  std::vector<Contact>& now = next_contacts_;
  std::vector<double>& hist = next_history_;
  auto& index = next_index_;
  now.clear();
  hist.clear();
  index.clear();
  bool changed = false;
  const ContactConstants& cc = cm->constants();
  for_each_pair(state, h_x, [&](std::size_t i, std::size_t j, double dx, double dy, double r) {
    const double h = r - 2 * medium_.R_p;
    if (h >= h_x) return;
    Contact c{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), hist.size()};
    auto it = contact_index_.find(pair_key(i, j));
    for (int k = 0; k < history_size_; ++k)
      hist.push_back(it != contact_index_.end() ? history[it->second + k] : 0.0);
    if (it == contact_index_.end()) changed = true;
    if (history_size_ > 0) {
      const ContactGeom g = cm->geometry(h);
      const PairKinematics k = kinematics(state, i, j, dx / r, dy / r, 0.5 * r, cc.R_star);
      for (std::size_t t = 0; t < contact_terms_.size(); ++t) {
        double* hp = hist.data() + c.offset + history_offsets_[t];
        const int m = contact_terms_[t]->history_size();
        std::array<double, kMaxHistory> before;
        std::copy(hp, hp + m, before.begin());
        contact_terms_[t]->project_history(g, cc, k, hp);
        if (!std::equal(hp, hp + m, before.begin())) changed = true;
      }
    }
    index.emplace(pair_key(i, j), c.offset);
    now.push_back(c);
  });
  if (now.size() != contacts_.size()) changed = true;
  std::swap(contacts_, next_contacts_);
  std::swap(history, next_history_);
  std::swap(contact_index_, next_index_);
  return changed;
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
  contacts_ = std::move(contacts);
  history = std::move(hist);
  contact_index_.clear();
  for (const Contact& c : contacts_) contact_index_.emplace(pair_key(c.i, c.j), c.offset);
}

void Scene::pack(double* y) const {
  const std::size_t n = state.size();
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = state.x[i];
    y[n + i] = state.y[i];
    y[2 * n + i] = state.vx[i];
    y[3 * n + i] = state.vy[i];
    y[4 * n + i] = state.omega[i];
  }
  std::copy(history.begin(), history.end(), y + 5 * n);
}

void Scene::unpack(const double* y) {
  const std::size_t n = state.size();
  for (std::size_t i = 0; i < n; ++i) {
    state.x[i] = y[i];
    state.y[i] = y[n + i];
    state.vx[i] = y[2 * n + i];
    state.vy[i] = y[3 * n + i];
    state.omega[i] = y[4 * n + i];
  }
  std::copy(y + 5 * n, y + 5 * n + history.size(), history.begin());
}

void Scene::rhs(double t, const double* y, double* ydot) const {
  const std::size_t n = state.size();
  State s;
  s.resize(n);
  s.t = t;
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = y[i];
    s.y[i] = y[n + i];
    s.vx[i] = y[2 * n + i];
    s.vy[i] = y[3 * n + i];
    s.omega[i] = y[4 * n + i];
  }
  Forces f;
  compute(s, y + 5 * n, f, ydot + 5 * n);
  for (std::size_t i = 0; i < n; ++i) {
    ydot[i] = s.vx[i];
    ydot[n + i] = s.vy[i];
    ydot[2 * n + i] = f.fx[i] / mass_;
    ydot[3 * n + i] = f.fy[i] / mass_;
    ydot[4 * n + i] = f.torque[i] / inertia_;
  }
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
    for_each_pair(s, profile_->range(), [&](std::size_t, std::size_t, double, double, double r) {
      U += profile_->energy(r - 2 * medium_.R_p);
    });
  return U;
}

double Scene::kinetic_energy(const State& s) const {
  return 0.5 * mass_ * (s.vx.square() + s.vy.square()).sum() +
         0.5 * inertia_ * s.omega.square().sum();
}

}  // namespace coagulum
