// The thread team the parallel passes run on (framework/engine/team.hpp):
// every thread takes its task once, the caller being thread 0; a barrier
// holds every thread until all have reached it, round after round; a worker
// asleep after a long pause wakes for the next task; an exception in any
// thread reaches the caller and leaves the team usable; a barrier outside a
// task of its team is refused.
#include <doctest/doctest.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/engine/team.hpp"

using namespace coagulum;

TEST_CASE("team: each thread runs the task once and thread 0 is the caller") {
  for (const int size : {1, 2, 3, 4}) {
    CAPTURE(size);
    Team team(size);
    REQUIRE(team.size() == size);
    for (int round = 0; round < 1000; ++round) {
      std::vector<int> calls(static_cast<std::size_t>(size), 0);
      std::vector<std::thread::id> ids(static_cast<std::size_t>(size));
      team.run([&](int k) {
        ++calls[static_cast<std::size_t>(k)];
        ids[static_cast<std::size_t>(k)] = std::this_thread::get_id();
      });
      for (int k = 0; k < size; ++k) REQUIRE(calls[static_cast<std::size_t>(k)] == 1);
      REQUIRE(ids[0] == std::this_thread::get_id());
      for (int k = 1; k < size; ++k) REQUIRE(ids[static_cast<std::size_t>(k)] != ids[0]);
    }
  }
}

TEST_CASE("team: after a barrier every thread sees what all wrote before it") {
  // Each round every thread writes its slot, meets the others, reads every
  // slot, and meets them again before the next round overwrites them: a
  // barrier that let one thread through early shows as a stale value. Also
  // with the process held to one core, where the waits sleep almost at once
  // (more threads than usable cores).
  cpu_set_t all;
  REQUIRE(sched_getaffinity(0, sizeof all, &all) == 0);
  for (const bool one_core : {false, true})
    for (const int size : {2, 3}) {
      CAPTURE(one_core);
      CAPTURE(size);
      if (one_core) {
        cpu_set_t one;
        CPU_ZERO(&one);
        int first = 0;
        while (!CPU_ISSET(first, &all)) ++first;
        CPU_SET(first, &one);
        REQUIRE(sched_setaffinity(0, sizeof one, &one) == 0);
      }
      Team team(size);
      constexpr int kRounds = 2000;
      std::vector<long> slot(static_cast<std::size_t>(size), -1);
      std::atomic<long> wrong{0};
      team.run([&](int k) {
        for (long r = 0; r < kRounds; ++r) {
          slot[static_cast<std::size_t>(k)] = r * size + k;
          team.barrier();
          for (int q = 0; q < size; ++q)
            if (slot[static_cast<std::size_t>(q)] != r * size + q) ++wrong;
          team.barrier();
        }
      });
      CHECK(wrong.load() == 0);
      REQUIRE(sched_setaffinity(0, sizeof all, &all) == 0);
    }
}

TEST_CASE("team: a worker asleep after a long pause takes the next task") {
  Team team(2);
  for (int round = 0; round < 5; ++round) {
    // Far beyond the spin before a worker sleeps.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    int calls = 0;
    team.run([&](int k) {
      if (k == 1) ++calls;
    });
    CHECK(calls == 1);
  }
}

TEST_CASE("team: an exception in any thread reaches the caller and the team goes on") {
  Team team(2);
  for (const int thrower : {0, 1}) {
    CAPTURE(thrower);
    std::atomic<int> finished{0};
    CHECK_THROWS_WITH_AS(team.run([&](int k) {
      if (k == thrower) throw std::runtime_error("thread failed");
      ++finished;
    }),
                         "thread failed", std::runtime_error);
    CHECK(finished.load() == 1);  // the other thread's task was not cut short
    std::atomic<int> both{0};
    team.run([&](int) { ++both; });
    CHECK(both.load() == 2);
  }
}

TEST_CASE("team: a task that runs the same team again is refused") {
  Team team(2);
  bool refused = false;
  team.run([&](int k) {
    if (k != 0) return;
    try {
      team.run([](int) {});
    } catch (const Error&) {
      refused = true;
    }
  });
  CHECK(refused);
}

TEST_CASE("team: a barrier outside a task of the team is refused") {
  Team team(2), other(2);
  CHECK_THROWS_AS(team.barrier(), Error);
  // Within a task of another team: refused on every thread, the others not held.
  std::atomic<int> refused{0};
  other.run([&](int) {
    try {
      team.barrier();
    } catch (const Error&) {
      ++refused;
    }
  });
  CHECK(refused.load() == 2);
  // A single thread has nothing to wait for.
  Team one(1);
  CHECK_NOTHROW(one.barrier());
}
