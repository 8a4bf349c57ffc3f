#include "framework/engine/team.hpp"

#include <strings.h>

#include <chrono>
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

// How long a worker spins for the next task before it sleeps: far longer
// than the serial work between the passes of a step, far shorter than what
// a thread left spinning through output or analysis would notice. None
// under OMP_WAIT_POLICY=passive, as OpenMP's own threads would not spin.
std::chrono::microseconds spin_time() {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  if (policy && strcasecmp(policy, "passive") == 0) return std::chrono::microseconds(0);
  return std::chrono::microseconds(200);
}

}  // namespace

Team::Team(int size)
    : size_(size < 1 ? 1 : size),
      spin_(spin_time()),
      slots_(new Slot[static_cast<std::size_t>(size_)]) {
  workers_.reserve(static_cast<std::size_t>(size_ - 1));
  for (int k = 1; k < size_; ++k) workers_.emplace_back([this, k] { work(k); });
}

Team::~Team() {
  stop_ = true;
  go_.fetch_add(1, std::memory_order_seq_cst);
  go_.notify_all();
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
  const std::uint32_t g = go_.load(std::memory_order_relaxed) + 1;
  // seq_cst store, seq_cst load: a worker that counted itself asleep after
  // this load sees the new generation in its wait (work()).
  go_.store(g, std::memory_order_seq_cst);
  if (sleepers_.load(std::memory_order_seq_cst) > 0) go_.notify_all();
  try {
    task.call(task.fn, 0);
  } catch (...) {
    failed(std::current_exception());
  }
  for (int k = 1; k < size_; ++k)
    while (slots_[static_cast<std::size_t>(k)].done.load(std::memory_order_acquire) != g) pause();
  running_ = false;
  if (error_) std::rethrow_exception(error_);
}

void Team::work(int k) {
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t g;
    auto since = std::chrono::steady_clock::now();
    unsigned spins = 0;
    while ((g = go_.load(std::memory_order_acquire)) == seen) {
      pause();
      if (++spins % 256 != 0 || std::chrono::steady_clock::now() - since < spin_) continue;
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      go_.wait(seen, std::memory_order_seq_cst);
      sleepers_.fetch_sub(1, std::memory_order_relaxed);
      since = std::chrono::steady_clock::now();
    }
    seen = g;
    if (stop_) return;
    try {
      task_.call(task_.fn, k);
    } catch (...) {
      failed(std::current_exception());
    }
    slots_[static_cast<std::size_t>(k)].done.store(g, std::memory_order_release);
  }
}

void Team::barrier() {
  if (size_ == 1) return;
  const std::uint32_t gen = passed_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
    arrived_.store(0, std::memory_order_relaxed);
    passed_.store(gen + 1, std::memory_order_release);
    return;
  }
  while (passed_.load(std::memory_order_acquire) == gen) pause();
}

}  // namespace coagulum
