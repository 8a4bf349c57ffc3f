#pragma once
// How many particles a domain may hold: what the program can index and what
// this machine's memory takes.
#include <cstddef>
#include <string>

namespace coagulum {

// The particle count n (rounded) a domain's parameters make, checked: at
// least one, at most what 32-bit indices reach, and within the machine's
// memory. `made` names the parameters ("domain.L = ... make"), `formula` how
// n follows from them, `size_keys` the keys that set the domain's size; they
// appear in the errors.
std::size_t checked_particle_count(double n, const std::string& made, const std::string& formula,
                                   const std::string& size_keys);

}  // namespace coagulum
