#pragma once
// Output files: the H5MD trajectory (trajectory.h5) and the checkpoint
// (checkpoint.h5), both HDF5. The trajectory layout is a contract that scripts
// and other programs (MDAnalysis) rely on; docs/output.md describes it in full:
//
//   /h5md                      attrs version = [1, 1]
//     author                   attr name
//     creator                  attrs name = "coagulum", version
//     modules/units            attrs version = [1, 0], system = "SI" (every value in SI units)
//   /particles/all/box         attrs dimension = 3, boundary = [periodic|none, none, none]
//                              (2D), [periodic|none, none, periodic|none] (3D);
//                              with Lees-Edwards images (lees_edwards_3d) also
//                              lees_edwards_axes int32 [2] = [gradient, flow] = [1, 0]
//                              and lees_edwards_period float64 = H (the gradient's period)
//     edges                    step, time, value float64 [T, 3, 3]: the box vectors as rows,
//                              diag(L, L/2, 2 R_p) in a 2D shear cell, diag(L, H, W) in a
//                              3D one (absent in free space)
//   /particles/all/position    step int64 [T], time float64 [T], value float64 [T, N, 3]
//                              (x, and z in 3D, wrapped into [0, L) when periodic; z = 0 in 2D)
//   /particles/all/velocity    step, time, value float64 [T, N, 3] (v_z = 0 in 2D)
//   /particles/all/angular_velocity  step, time, value float64 [T, N, 3]
//                              ((omega_x, omega_y, omega) in 3D, (0, 0, omega) in 2D)
//   /particles/all/aggregate   step, time, value int32 [T, N] (component id per particle)
//   /observables/{n_p, n_p2, n_aggregates, largest_aggregate}
//                              step, time, value int64 [T]
//   /observables/lees_edwards_offset  step, time, value float64 [T]: with Lees-Edwards
//                              images only, one per particle frame (its step and time):
//                              the offset Delta (m) along the flow axis of the image one
//                              period up the gradient axis (at y + H: x + Delta)
//   /parameters                scenario_yaml (the resolved scenario), version (strings);
//                              committed int64 [2]: how many observable samples and
//                              particle frames are complete on disk (files of
//                              earlier versions: attrs samples, frames);
//                              attrs run_id (string): the run that wrote the file,
//                              format_version = 2, model_dimension = 2 or 3
//
// Format 1 (files without /parameters@format_version) stored 2-component
// vectors ([T, N, 2]), a 2-dimensional box with a fixed edges dataset [L, L/2]
// and no angular velocities. Both formats read; a reopened file is continued
// in its own format (and its own model dimension).
//
// Every series is an extensible chunked dataset, appended sample by sample; the
// file is flushed after each sample and only then are the counts in
// /parameters raised, so a writer killed at any moment leaves a file that reads
// back up to its last complete sample (the reader takes the smaller of the
// counts and the dataset extents). The file is written in SWMR mode: readers
// may open it while it is written (TrajectoryReader does so always).
//
// The checkpoint of a 2D run is of checkpoint format 2 (state/x, y, vx, vy,
// omega); that of a 3D run of format 3, which adds the attribute dimension = 3
// and state/z, vz, omega_x, omega_y (a program that knows only format 2
// refuses it rather than dropping the third dimension).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/analysis/analysis.hpp"
#include "framework/api/state.hpp"
#include "framework/engine/scene.hpp"

namespace coagulum {

struct TrajectoryHeader {
  std::size_t particles = 0;
  // The model's dimension: 2 (discs in the plane z = 0) or 3 (spheres); the
  // states appended must have it.
  int dimension = 2;
  bool periodic_x = false;  // shear cell: periodic in x, walls in y
  bool periodic_z = false;  // 3D shear cell: periodic in z too
  double Lx = 0, Ly = 0;    // box edges, written when periodic_x or periodic_z
  // The box's z edge, written with the others: in a 2D run 2 R_p, the
  // thickness of the slab that the discs (as spheres of radius R_p about
  // z = 0) fill, not a period; in 3D the period W of a periodic z.
  double Lz = 0;
  // Lees-Edwards images (a sheared 3D box, Box3::with_shear): across the
  // faces normal to axis shear_gradient (of period shear_period) the images
  // are offset along axis shear_flow by the offset each frame is given.
  // shear_gradient < 0: no images (nothing of them is written).
  int shear_gradient = -1, shear_flow = -1;
  double shear_period = 0;
  std::string scenario_yaml;
  std::string author = "unknown";
  std::string run_id;  // written as /parameters@run_id when not empty
};

class TrajectoryWriter {
 public:
  // Creates `path`, replacing any file there. Throws an Error naming the file
  // and the reason when it cannot be created.
  TrajectoryWriter(const std::string& path, const TrajectoryHeader& header);
  // Reopens an existing trajectory for appending, after cutting every series
  // back to its first `samples` observable samples and `frames` particle
  // frames. Throws when the file holds fewer. A non-empty scenario_yaml
  // replaces the stored one (a resumed run may have moved run.t_end).
  static std::unique_ptr<TrajectoryWriter> reopen(const std::string& path, std::size_t samples,
                                                  std::size_t frames,
                                                  const std::string& scenario_yaml = {});
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  // One particle frame: positions, velocities, spins, component ids
  // (labels.size() == N); the state's dimension must be the file's. A file
  // with Lees-Edwards images takes the frame's image offset (m) with it, and
  // only such a file takes one.
  void append_frame(std::int64_t step, double t, const State& s, const std::vector<int>& labels,
                    std::optional<double> shear_offset = std::nullopt);
  // One sample of the observables.
  void append_observables(std::int64_t step, double t, const ClusterStats& c);
  // Makes everything appended so far durable: flushes, then records the counts.
  void commit();
  // Closes the file; throws on failure. A writer that failed once refuses
  // further writes and is closed quietly by the destructor.
  void close();

  std::size_t samples() const { return samples_; }
  std::size_t frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  TrajectoryWriter(std::string path, std::unique_ptr<Impl> impl);
  template <class F>
  void guarded(const char* what, F&& f);
  std::string path_;
  std::unique_ptr<Impl> impl_;
  std::size_t samples_ = 0, frames_ = 0;                  // committed
  std::size_t pending_samples_ = 0, pending_frames_ = 0;  // appended
  bool failed_ = false;
};

class TrajectoryReader {
 public:
  explicit TrajectoryReader(const std::string& path);
  ~TrajectoryReader();
  TrajectoryReader(const TrajectoryReader&) = delete;
  TrajectoryReader& operator=(const TrajectoryReader&) = delete;

  std::size_t particles() const { return particles_; }
  // /parameters@format_version (2 now); 1 for a file without it (2-component
  // vectors, a 2-dimensional box).
  int format_version() const { return format_version_; }
  // The model's dimension (/parameters@model_dimension; 2 in files of format 1).
  int model_dimension() const { return model_dimension_; }
  bool three_d() const { return model_dimension_ == 3; }
  std::size_t frames() const { return frames_; }    // particle frames readable
  std::size_t samples() const { return samples_; }  // observable samples readable
  bool periodic_x() const { return periodic_x_; }
  bool periodic_z() const { return periodic_z_; }  // 3D shear cell
  // The box's edges (0 where the file has none): in 2D L, L/2 and the slab
  // 2 R_p (Lz is 0 in files of format 1), in 3D L, H and W.
  double Lx() const { return Lx_; }
  double Ly() const { return Ly_; }
  double Lz() const { return Lz_; }
  std::string scenario_yaml() const;
  std::string version() const;
  std::string creator_version() const;
  std::string run_id() const;  // empty when the file has none

  std::vector<std::int64_t> frame_steps() const;
  std::vector<double> frame_times() const;
  // Lees-Edwards images (/particles/all/box@lees_edwards_axes): the gradient
  // and flow axes (1 and 0: y and x; -1 without images) and the gradient's
  // period H.
  bool lees_edwards() const { return shear_gradient_ >= 0; }
  int shear_gradient() const { return shear_gradient_; }
  int shear_flow() const { return shear_flow_; }
  double shear_period() const { return shear_period_; }
  // The image offset of every frame (/observables/lees_edwards_offset/value,
  // m): the image one period up the gradient axis is displaced by it along
  // the flow axis. Throws an Error naming the file and the dataset when the
  // file has no offsets.
  std::vector<double> lees_edwards_offsets() const;
  void positions(std::size_t frame, Eigen::ArrayXd& x, Eigen::ArrayXd& y) const;
  void velocities(std::size_t frame, Eigen::ArrayXd& vx, Eigen::ArrayXd& vy) const;
  // With the z components: real in 3D, 0 in a 2D file (also of format 1).
  void positions(std::size_t frame, Eigen::ArrayXd& x, Eigen::ArrayXd& y, Eigen::ArrayXd& z) const;
  void velocities(std::size_t frame, Eigen::ArrayXd& vx, Eigen::ArrayXd& vy,
                  Eigen::ArrayXd& vz) const;
  // Whether the frames hold angular velocities (files of format 1 do not).
  bool has_spins() const { return has_spins_; }
  // The spins of a frame: the z component of each angular velocity (2D).
  void spins(std::size_t frame, Eigen::ArrayXd& omega) const;
  // Every component of the angular velocities (omega_x, omega_y 0 in 2D).
  void spins(std::size_t frame, Eigen::ArrayXd& omega_x, Eigen::ArrayXd& omega_y,
             Eigen::ArrayXd& omega) const;
  // A frame as a state of the file's dimension: positions (as stored:
  // wrapped), velocities, spins (0 where the file has none) and the frame's time.
  State state(std::size_t frame) const;
  std::vector<int> aggregates(std::size_t frame) const;

  std::vector<std::int64_t> observable_steps() const;
  std::vector<double> observable_times() const;
  // name: n_p, n_p2, n_aggregates or largest_aggregate.
  std::vector<std::int64_t> observable(const std::string& name) const;

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
  std::size_t particles_ = 0, frames_ = 0, samples_ = 0;
  int format_version_ = 1, model_dimension_ = 2;
  bool periodic_x_ = false, periodic_z_ = false, has_spins_ = false;
  double Lx_ = 0, Ly_ = 0, Lz_ = 0;
  int shear_gradient_ = -1, shear_flow_ = -1;
  double shear_period_ = 0;
};

// Everything a run needs to continue exactly where it stopped.
struct Checkpoint {
  std::string run_id;  // that of the trajectory it continues; empty in older files
  std::string scenario_yaml;
  std::string integrator_kind;
  int threads = 1;          // OpenMP threads of the run that wrote it
  std::size_t samples = 0;  // observable samples written (the next sample's index)
  std::size_t frames = 0;   // particle frames written
  std::uint64_t steps = 0;  // accepted integrator steps
  std::uint64_t rhs_evaluations = 0;
  double wall_s = 0;  // wall time spent so far
  State state;        // positions unwrapped; 2D or 3D (state.dim)
  std::vector<Contact> contacts;
  std::vector<double> history;
  std::vector<double> integrator_state;
  std::vector<SeriesPoint> series;  // every sample so far
};

// Writes `path` atomically: a temporary file beside it, synced, then renamed.
void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);

}  // namespace coagulum
