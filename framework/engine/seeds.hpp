#pragma once
// Seed aggregates and the checks of a given configuration (MODEL.md §10):
// cluster shapes, their overlap-free insertion into a box, and the test that
// a set of particle centres is a state a scene may start from. Generic over
// the dimension D (2 or 3) through Box<D> and CellGrid<D>; the 2D engine uses
// D = 2.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "framework/api/box.hpp"

namespace coagulum {

// Compact: grown on the closest packing of the dimension (triangular lattice
// in 2D, face-centred cubic in 3D), each new particle at the free site with
// the most bonded neighbours, ties to the one nearest the cluster's centre,
// then to the lowest lattice coordinates (a triplet is a triangle, four a
// rhombus in 2D and a tetrahedron in 3D, seven a hexagon in 2D). Chain: a
// straight row. Neighbours on the lattice or in the row sit at the bond
// distance; every other pair of the cluster is at least sqrt(2) times it apart.
enum class SeedShape { compact, chain };

// `count` aggregates of `size` particles (size >= 2) of one shape.
struct SeedGroup {
  std::size_t size = 2;
  SeedShape shape = SeedShape::compact;
  std::size_t count = 0;
};

// The centres of a cluster of n particles in its own frame, bonded neighbours
// `bond` apart (centre to centre), centred on their mean.
template <int D>
std::vector<std::array<double, D>> seed_shape(std::size_t n, SeedShape shape, double bond);

// Seed aggregates placed in a box.
template <int D>
struct SeedPlacement {
  std::vector<std::array<double, D>> centres;                  // cluster after cluster
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds;  // pairs at the bond distance
  std::vector<std::size_t> cluster_begin;  // first centre of each cluster, then centres.size()
};

// Places the groups, largest clusters first, each cluster turned at random
// (uniformly over the rotations) and put at a uniformly random place; a
// cluster is kept only when every particle of it lies at least
// radius + min_gap from every wall and no particle of it comes closer than
// 2 radius + min_gap (centre to centre) to a particle of another cluster.
// Periodic coordinates are wrapped into the box. Throws Error, saying how
// many clusters of how many were placed, when a cluster finds no place in
// `attempts_per_cluster` tries.
template <int D>
SeedPlacement<D> place_seeds(const Box<D>& box, double radius, double min_gap, double bond,
                             const std::vector<SeedGroup>& groups, std::uint64_t seed,
                             std::uint64_t attempts_per_cluster = 100000);

// The rule a given configuration must meet to start a scene.
struct StartRule {
  double radius = 0;
  double min_gap = 0;  // least surface gap between particles and from a wall
  // Pairs closer than min_gap are accepted when their surface gap h lies in
  // [contact_lo, contact_hi) (the contact branch: bonded deliberately); an
  // empty window accepts none.
  double contact_lo = 0, contact_hi = 0;
};

// Why the centres p (D arrays of n coordinates) cannot start a scene in the
// box (empty when they can): a coordinate that is not finite, a centre outside
// the box or closer to a wall than radius + min_gap, or a pair closer than the
// rule allows. Names the particles by their index.
template <int D>
std::string start_problem(const Box<D>& box, const std::array<const double*, D>& p, std::size_t n,
                          const StartRule& rule);

}  // namespace coagulum
