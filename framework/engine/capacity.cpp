#include "framework/engine/capacity.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <limits>

#include "framework/api/error.hpp"

namespace coagulum {
namespace {

// Particles are indexed by 32 bits (neighbour list, contacts, aggregates).
constexpr double kMaxParticles = 4294967295.0;
// Memory a run takes per particle, roughly: the peak resident size grows by
// about 280 bytes a particle with verlet and 920 with adams (the state,
// forces, neighbour list, contacts, cell grids; the solver's copies of the
// state), measured from 1e5 to 4e5 particles on 2 threads; each further
// thread adds a 24-byte copy of the forces.
constexpr double kBytesPerParticle = 2048;

double physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page)
                               : std::numeric_limits<double>::infinity();
}

std::string bytes_text(double b) {
  const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int k = 0;
  for (; k < 6 && b >= 1024; ++k) b /= 1024;
  return fmt::format("{:.3g} {}", b, unit[k]);
}

}  // namespace

std::size_t checked_particle_count(double n, const std::string& made, const std::string& formula,
                                   const std::string& size_keys) {
  if (!(n <= kMaxParticles))
    throw Error(fmt::format("{} {:.3g} particles ({}), more than the {:.0f} the program can index",
                            made, n, formula, kMaxParticles));
  const auto count = static_cast<std::size_t>(std::llround(n));
  if (count == 0)
    throw Error(
        fmt::format("{} {:.3g} particles ({}), which rounds to none; raise domain.phi or {}", made,
                    n, formula, size_keys));
  const double need = static_cast<double>(count) * kBytesPerParticle, have = physical_memory();
  if (need > have)
    throw Error(fmt::format(
        "{} {} particles, which need about {} of memory (about {} each), "
        "more than this machine's {}",
        made, count, bytes_text(need), bytes_text(kBytesPerParticle), bytes_text(have)));
  return count;
}

}  // namespace coagulum
