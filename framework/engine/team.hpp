#pragma once
// A team of threads that lasts: the calling thread and size() - 1 workers
// that wait between tasks, spinning for a while (not under
// OMP_WAIT_POLICY=passive) and then asleep. The parallel passes of a step
// fork and join on it for a cache line each way; an OpenMP parallel region
// costs several times that (docs/performance.md), and a step of a few
// thousand particles opens four.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace coagulum {

class Team {
 public:
  explicit Team(int size);
  ~Team();
  Team(const Team&) = delete;
  Team& operator=(const Team&) = delete;

  int size() const { return size_; }

  // fn(k) on thread k of the team for each k in [0, size()), thread 0 the
  // caller; returns when every one has returned. An exception from fn is
  // rethrown here once all have returned (the first met). fn must not throw
  // before a barrier() the other threads wait at. Not from within a task of
  // the same team (Error).
  template <class Fn>
  void run(Fn&& fn) {
    using F = std::remove_reference_t<Fn>;
    run_task(Task{[](void* f, int k) { (*static_cast<F*>(f))(k); }, &fn});
  }
  // Within a task: waits until every thread of the team has reached it.
  // Each thread announces its arrival on its own cache line and waits for
  // the others' (one transfer from the last to arrive to each waiter).
  // Outside a task of this team: Error (with one thread: nothing to wait for).
  void barrier();

 private:
  struct Task {
    void (*call)(void*, int);
    void* fn;
  };
  // A counter one thread raises and others wait on: a wait spins (pause)
  // and then sleeps on a futex, the raise wakes only when a waiter sleeps.
  struct Signal {
    std::atomic<std::uint32_t> value{0};
    std::atomic<int> sleepers{0};
    void raise(std::uint32_t v);
    // Until pred(value); returns the value that satisfied it. Spins
    // `pauses` pauses, and then for `spin` at least, before sleeping.
    template <class Pred>
    std::uint32_t wait_until(Pred&& pred, unsigned pauses, std::chrono::microseconds spin);
  };
  // A thread's own signals, on a cache line of their own: only that
  // thread raises them, `done` at the end of each task and `arrived`
  // at each barrier (its count of barriers passed), the others wait on them.
  struct alignas(64) Own {
    Signal done;
    Signal arrived;
  };
  void run_task(Task task);
  void work(int k);
  void failed(std::exception_ptr e);

  int size_;
  bool throttled_;                       // more threads than usable cores
  unsigned pauses_;                      // how long a wait spins at first
  std::chrono::microseconds idle_spin_;  // and an idle worker's, after that
  // The task of generation go_, on go_'s cache line (its fields written
  // before go_ is raised): a worker woken reads both in one transfer.
  struct alignas(64) Go {
    Signal signal;
    Task task{};
    bool stop = false;
  } go_;
  bool running_ = false;
  std::unique_ptr<Own[]> own_;
  std::mutex error_mutex_;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace coagulum
