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

// The team and index of the task this thread runs (barrier()).
thread_local const Team* tl_team = nullptr;
thread_local int tl_index = 0;

// Runs task k of team t with the thread's team and index set for barrier(),
// restored after it (a task may run another team's tasks).
template <class Call>
void as_thread(const Team* t, int k, Call&& call) {
  const Team* const team = tl_team;
  const int index = tl_index;
  tl_team = t;
  tl_index = k;
  try {
    call();
  } catch (...) {
    tl_team = team;
    tl_index = index;
    throw;
  }
  tl_team = team;
  tl_index = index;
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
      own_(new Own[static_cast<std::size_t>(size_)]) {
  workers_.reserve(static_cast<std::size_t>(size_ - 1));
  for (int k = 1; k < size_; ++k) workers_.emplace_back([this, k] { work(k); });
}

Team::~Team() {
  go_.stop = true;
  go_.signal.raise(go_.signal.value.load(std::memory_order_relaxed) + 1);
  for (std::thread& t : workers_) t.join();
}

void Team::failed(std::exception_ptr e) {
  const std::lock_guard<std::mutex> lock(error_mutex_);
  if (!error_) error_ = e;
}

void Team::run_task(Task task) {
  if (running_) throw Error("Team::run: called from within a task of the same team");
  running_ = true;
  go_.task = task;
  error_ = nullptr;
  const std::uint32_t g = go_.signal.value.load(std::memory_order_relaxed) + 1;
  go_.signal.raise(g);
  try {
    as_thread(this, 0, [&] { task.call(task.fn, 0); });
  } catch (...) {
    failed(std::current_exception());
  }
  for (int k = 1; k < size_; ++k)
    own_[static_cast<std::size_t>(k)].done.wait_until([g](std::uint32_t v) { return v == g; },
                                                      pauses_, std::chrono::microseconds(0));
  running_ = false;
  if (error_) std::rethrow_exception(error_);
}

void Team::work(int k) {
  std::uint32_t seen = 0;
  for (;;) {
    seen =
        go_.signal.wait_until([seen](std::uint32_t v) { return v != seen; }, pauses_, idle_spin_);
    if (go_.stop) return;
    const Task task = go_.task;
    try {
      as_thread(this, k, [&] { task.call(task.fn, k); });
    } catch (...) {
      failed(std::current_exception());
    }
    own_[static_cast<std::size_t>(k)].done.raise(seen);
  }
}

void Team::barrier() {
  if (size_ == 1) return;
  if (tl_team != this) throw Error("Team::barrier: called outside a task of this team");
  Signal& mine = own_[static_cast<std::size_t>(tl_index)].arrived;
  // Every thread passes the same barriers: the counts agree, and another
  // thread may already be at the next (a count ahead, never two).
  const std::uint32_t gen = mine.value.load(std::memory_order_relaxed) + 1;
  mine.raise(gen);
  for (int j = 0; j < size_; ++j) {
    if (j == tl_index) continue;
    own_[static_cast<std::size_t>(j)].arrived.wait_until(
        [gen](std::uint32_t v) { return static_cast<std::int32_t>(v - gen) >= 0; }, pauses_,
        std::chrono::microseconds(0));
  }
}

}  // namespace coagulum
