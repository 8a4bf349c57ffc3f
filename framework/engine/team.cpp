#include "framework/engine/team.hpp"

#include <sched.h>
#include <strings.h>

#include <cstdlib>

#include "framework/api/error.hpp"

namespace coagulum {
namespace {

void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// How long an idle worker spins for the next task before it sleeps: far
// longer than the serial work between the passes of a step, far shorter
// than what a thread left spinning through output or analysis would
// notice. None under OMP_WAIT_POLICY=passive, as OpenMP's own threads
// would not spin.
std::chrono::microseconds idle_spin() {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  if (policy && strcasecmp(policy, "passive") == 0) return std::chrono::microseconds(0);
  return std::chrono::microseconds(200);
}

// A wait pauses this many times before it sleeps: a few tens of
// microseconds, beyond the imbalance of a pass. With more threads than the
// cores the process may use, a handful: the thread waited for may need
// this very core.
constexpr unsigned kPauses = 1024, kThrottledPauses = 16;

// The cores this process may run on.
int usable_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1 << 20;
  return CPU_COUNT(&set);
}

}  // namespace

void Team::Signal::raise(std::uint32_t v) {
  // seq_cst store, seq_cst load: a waiter that counted itself asleep after
  // this load sees the new value in its wait (wait_until).
  value.store(v, std::memory_order_seq_cst);
  if (sleepers.load(std::memory_order_seq_cst) > 0) value.notify_all();
}

template <class Pred>
std::uint32_t Team::Signal::wait_until(Pred&& pred, unsigned pauses,
                                       std::chrono::microseconds spin) {
  std::chrono::steady_clock::time_point since;
  for (unsigned k = 1;; ++k) {
    const std::uint32_t v = value.load(std::memory_order_acquire);
    if (pred(v)) return v;
    pause();
    if (k < pauses || (k - pauses) % 256 != 0) continue;
    if (k == pauses) since = std::chrono::steady_clock::now();
    if (std::chrono::steady_clock::now() - since < spin) continue;
    sleepers.fetch_add(1, std::memory_order_seq_cst);
    value.wait(v, std::memory_order_seq_cst);  // until it differs from v
    sleepers.fetch_sub(1, std::memory_order_relaxed);
    k = pauses - 1;  // woken for nothing: the timed spin again, then sleep
  }
}

Team::Team(int size)
    : size_(size < 1 ? 1 : size),
      throttled_(size_ > usable_cores()),
      pauses_(throttled_ ? kThrottledPauses : kPauses),
      idle_spin_(throttled_ ? std::chrono::microseconds(0) : idle_spin()),
      done_(new Signal[static_cast<std::size_t>(size_)]) {
  workers_.reserve(static_cast<std::size_t>(size_ - 1));
  for (int k = 1; k < size_; ++k) workers_.emplace_back([this, k] { work(k); });
}

Team::~Team() {
  stop_ = true;
  go_.raise(go_.value.load(std::memory_order_relaxed) + 1);
  for (std::thread& t : workers_) t.join();
}

void Team::failed(std::exception_ptr e) {
  const std::lock_guard<std::mutex> lock(error_mutex_);
  if (!error_) error_ = e;
}

void Team::run_task(Task task) {
  if (running_) throw Error("Team::run: called from within a task of the same team");
  running_ = true;
  task_ = task;
  error_ = nullptr;
  const std::uint32_t g = go_.value.load(std::memory_order_relaxed) + 1;
  go_.raise(g);
  try {
    task.call(task.fn, 0);
  } catch (...) {
    failed(std::current_exception());
  }
  for (int k = 1; k < size_; ++k)
    done_[static_cast<std::size_t>(k)].wait_until([g](std::uint32_t v) { return v == g; }, pauses_,
                                                  std::chrono::microseconds(0));
  running_ = false;
  if (error_) std::rethrow_exception(error_);
}

void Team::work(int k) {
  std::uint32_t seen = 0;
  for (;;) {
    seen = go_.wait_until([seen](std::uint32_t v) { return v != seen; }, pauses_, idle_spin_);
    if (stop_) return;
    try {
      task_.call(task_.fn, k);
    } catch (...) {
      failed(std::current_exception());
    }
    done_[static_cast<std::size_t>(k)].raise(seen);
  }
}

void Team::barrier() {
  if (size_ == 1) return;
  const std::uint32_t gen = passed_.value.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
    arrived_.store(0, std::memory_order_relaxed);
    passed_.raise(gen + 1);
    return;
  }
  passed_.wait_until([gen](std::uint32_t v) { return v != gen; }, pauses_,
                     std::chrono::microseconds(0));
}

}  // namespace coagulum
