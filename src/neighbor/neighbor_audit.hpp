#pragma once
// A check of the lists against every pair by brute force (tests, and debugging a suspected
// missed contact): O(spheres^2 + spheres * triangles), never part of a step.
#include <cstddef>
#include <vector>

#include "geometry/mesh_wall.hpp"
#include "geometry/primitives.hpp"
#include "neighbor/neighbor_list.hpp"
#include "state/contact_store.hpp"
#include "state/stores.hpp"

namespace clod {

/// The touching pairs (a contact's reach: the radii plus the pair's range) that the lists miss.
struct NeighborAudit {
  std::size_t touching_pairs = 0;      ///< sphere pairs of different bodies within reach
  std::size_t missed_pairs = 0;        ///< of those, not in SpherePairs
  std::size_t touching_walls = 0;      ///< (sphere, active primitive) within reach
  std::size_t missed_walls = 0;        ///< of those, not among the sphere's primitives
  std::size_t touching_triangles = 0;  ///< (sphere, triangle of an active mesh) within reach
  std::size_t missed_triangles = 0;    ///< of those, not among the sphere's candidates
  std::size_t missed() const { return missed_pairs + missed_walls + missed_triangles; }
};

NeighborAudit audit_lists(const SphereStore& spheres, const SpherePairs& pairs,
                          const WallPairs& walls, const std::vector<Primitive>& primitives,
                          const std::vector<MeshWall>& meshes, const RangeTable& ranges);

}  // namespace clod
