// The trajectory reader on a file of arbitrary bytes: everything the public
// API offers, for the first frames and the last.
#include <Eigen/Core>
#include <algorithm>

#include "framework/api/error.hpp"
#include "framework/io/h5md.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace coagulum::fuzz {

int trajectory(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_file("trajectory.h5", data, size);
  try {
    const TrajectoryReader r(path);
    (void)r.periodic_x();
    (void)r.Lx();
    (void)r.Ly();
    (void)r.scenario_yaml();
    (void)r.version();
    (void)r.creator_version();
    (void)r.frame_steps();
    (void)r.frame_times();
    (void)r.observable_steps();
    (void)r.observable_times();
    for (const char* name : {"n_p", "n_p2", "n_aggregates", "largest_aggregate"})
      (void)r.observable(name);
    Eigen::ArrayXd a, b;
    // A mutated extent may claim any number of frames.
    const std::size_t n = r.frames();
    for (std::size_t k = 0; k < n; k = k < 3 ? k + 1 : std::max(k + 1, n - 1)) {
      r.positions(k, a, b);
      r.velocities(k, a, b);
      (void)r.aggregates(k);
    }
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace coagulum::fuzz
