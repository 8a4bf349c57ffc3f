#pragma once
// `mpirun -np K coagulum sweep ...`: the runs of a sweep handed out across MPI
// ranks. Linked into the `coagulum` executable only; the core knows nothing of
// MPI.
#include <string>
#include <vector>

#include "framework/app/sweep.hpp"

namespace coagulum {

// True when this process was started by mpirun (Open MPI, MPICH/Hydra, PMIx).
bool launched_by_mpirun();

// Initialises MPI, runs the sweep with rank 0 handing out runs on request (and
// running some itself), finalises MPI. Each rank runs its runs with
// OMP_NUM_THREADS threads or, without it, its share of the cores. Returns the
// exit code of the sweep (the same on every rank).
int run_sweep_mpi(const std::string& file, const std::vector<std::string>& sets,
                  const SweepOptions& opt, bool verbose, bool quiet);

}  // namespace coagulum
