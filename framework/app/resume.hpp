#pragma once
// Whether --resume may continue the run in a directory: its checkpoint, its
// trajectory and the scenario must be of one run.
#include <filesystem>

namespace coagulum {

struct Checkpoint;
struct Scenario;

// The checkpoint at ckpt_path, read and checked against the trajectory at
// traj_path (the same run id, the same stored scenario, as many particles) and
// against sc, which may differ from the stored scenario only in run.t_end
// (run.strain_end), run.stop, run.checkpoint_every, run.trajectory_every and
// the analysis section. Throws
// Error naming what is unreadable or differs.
Checkpoint resume_checkpoint(const Scenario& sc, const std::filesystem::path& ckpt_path,
                             const std::filesystem::path& traj_path);

}  // namespace coagulum
