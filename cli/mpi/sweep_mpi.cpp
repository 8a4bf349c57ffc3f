// The MPI distribution of a sweep. Rank 0 reads what earlier launches
// finished, then a dispatcher thread hands out the next run to whichever rank
// asks (a rank asks when it starts and each time it finishes a run, sending
// that run's record along) while rank 0's main thread runs runs too; rank 0
// alone writes results.csv, after every finished run. The dispatcher polls
// (MPI_Iprobe, then a short sleep) so that it does not take a core from the
// runs.
#include "cli/mpi/sweep_mpi.hpp"

#include <fmt/format.h>
#include <mpi.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "framework/api/error.hpp"

namespace coagulum {

namespace {

constexpr int kTagRequest = 1;  // rank -> 0: "give me work", with the last run's record
constexpr int kTagWork = 2;     // 0 -> rank: the run index, or -1: no more

// Threads per rank: OMP_NUM_THREADS when given, else the cores this rank may
// use, shared with the other ranks on the node.
int choose_threads(int local_ranks) {
#ifdef _OPENMP
  if (const char* e = std::getenv("OMP_NUM_THREADS"); e && *e) return omp_get_max_threads();
  const int procs = omp_get_num_procs();  // the cores of this process's affinity mask
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n = std::max(1, std::min(procs, hw / std::max(1, local_ranks)));
  omp_set_num_threads(n);
  return n;
#else
  (void)local_ranks;
  return 1;
#endif
}

// "INDEX\n" + the record's YAML.
std::string report(long long index, const SweepRecord& r) {
  return fmt::format("{}\n{}", index, record_yaml(r));
}

void dispatch(Sweep& sweep, int size) {
  int active = size - 1;
  while (active > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string buf(static_cast<std::size_t>(n), '\0');
    MPI_Recv(buf.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (n > 0) {
      const auto nl = buf.find('\n');
      const long long index = std::stoll(buf.substr(0, nl));
      const SweepRecord r = parse_record(buf.substr(nl + 1));
      if (r.status == SweepStatus::stopped)
        sweep.stop();
      else
        sweep.record(static_cast<std::size_t>(index), r, fmt::format("rank {}", st.MPI_SOURCE));
    }
    long long next = -1;
    if (const auto i = sweep.take()) next = static_cast<long long>(*i);
    MPI_Send(&next, 1, MPI_LONG_LONG, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    if (next < 0) --active;
  }
}

void work(Sweep& sweep) {
  std::string last;  // nothing to report on the first request
  for (;;) {
    MPI_Send(last.data(), static_cast<int>(last.size()), MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
    long long index = -1;
    MPI_Recv(&index, 1, MPI_LONG_LONG, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    last = report(index, sweep.execute(static_cast<std::size_t>(index)));
  }
}

}  // namespace

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (const char* e = std::getenv(v); e && *e) return true;
  return false;
}

int run_sweep_mpi(const std::string& file, const std::vector<std::string>& sets,
                  const SweepOptions& opt, bool verbose, bool quiet) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided);
  int rank = 0, size = 1, local = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &local);
  MPI_Comm_free(&node);
  spdlog::set_pattern(fmt::format("[r{}] %^[%l]%$ %v", rank));
  auto log = std::make_shared<spdlog::logger>("sweep", spdlog::default_logger()->sinks().begin(),
                                              spdlog::default_logger()->sinks().end());
  log->set_level(quiet ? spdlog::level::err : verbose ? spdlog::level::debug : spdlog::level::info);
  log->flush_on(spdlog::level::info);

  if (size > 1 && provided < MPI_THREAD_SERIALIZED) {
    if (rank == 0)
      log->error("the MPI library gives thread level {}; the sweep needs MPI_THREAD_SERIALIZED",
                 provided);
    MPI_Finalize();
    return 1;
  }
  const int threads = choose_threads(local);

  std::unique_ptr<Sweep> sweep;
  int ok = 1;
  try {
    sweep = std::make_unique<Sweep>(load_sweep(file, sets), opt, log);
  } catch (const std::exception& e) {
    if (rank == 0) log->error("{}", e.what());
    ok = 0;
  }
  int all_ok = 0;
  MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!all_ok) {
    MPI_Finalize();
    return 1;
  }
  log->info("rank {} of {} on {} thread{}", rank, size, threads, threads == 1 ? "" : "s");

  int code = 0;
  if (rank == 0) {
    try {
      sweep->scan();
    } catch (const std::exception& e) {
      log->error("{}", e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    std::thread dispatcher([&] {
      try {
        dispatch(*sweep, size);
      } catch (const std::exception& e) {
        log->error("the dispatcher failed: {}", e.what());
        MPI_Abort(MPI_COMM_WORLD, 1);
      }
    });
    while (const auto i = sweep->take()) {
      const SweepRecord r = sweep->execute(*i);
      if (r.status == SweepStatus::stopped) {
        sweep->stop();
        break;
      }
      sweep->record(*i, r, "rank 0");
    }
    dispatcher.join();
    try {
      sweep->write_results();
    } catch (const std::exception& e) {
      log->error("{}", e.what());
    }
    sweep->log_summary();
    code = sweep->exit_code();
  } else {
    work(*sweep);
  }
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return code;
}

}  // namespace coagulum
