#pragma once
// Random dense placement of equal spheres in a 3D box (MODEL.md §8): up to
// phi = 0.5 and beyond, where random sequential addition stops near 0.38.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/api/box.hpp"

namespace coagulum {
// n sphere centres of radius R in `box`, every periodic axis filled and every
// walled axis keeping the centres R + min_gap inside its walls, no two
// surfaces closer than min_gap (at the box's nearest images). Random and
// reproducible from seed. Throws Error, with the volume fraction asked for and
// the one reached, when the box cannot take them. Open axes are refused.
// The first fixed.size() of the n are `fixed` (wrapped into the box), held
// where they are: the others are placed around them, min_gap clear of each,
// while pairs of two fixed spheres are not checked (seed aggregates, bonded
// closer than min_gap) and their wall distances are the caller's.
std::vector<std::array<double, 3>> pack_spheres(const Box3& box, std::size_t n, double R,
                                                double min_gap, std::uint64_t seed,
                                                std::vector<std::array<double, 3>> fixed = {});
}  // namespace coagulum
