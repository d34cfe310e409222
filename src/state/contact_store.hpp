#pragma once
// Candidate contacts from the neighbour list, with their history, struct of arrays.
// Sphere-sphere pairs are grouped by their first sphere i (CSR), j > i; the forces on i are summed
// while the pairs of i are evaluated, those on j are stored per pair and gathered afterwards
// through the j-side index, in a fixed order: the same bits for any thread count.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace clod {

/// What a pair leaves for its second sphere: zero while the pair is not in contact.
struct PairLoad {
  Vec3 force;   ///< N, on j
  Vec3 torque;  ///< N m, on j about its centre
};

struct SpherePairs {
  std::vector<std::int32_t> begin;    ///< CSR over spheres i: pairs [begin[i], begin[i+1])
  std::vector<std::int32_t> j;        ///< second sphere
  std::vector<std::uint8_t> active;   ///< in contact at the last evaluation
  std::vector<Vec3> tangential;       ///< m, Hertz-Mindlin tangential spring xi (history)
  /// Force and torque on j (zero where not active), stored in j-side order: the loads on sphere
  /// j are load_j[j_begin[j] .. j_begin[j+1]), so their sum streams through memory.
  std::vector<PairLoad> load_j;
  std::vector<std::int32_t> j_begin;  ///< CSR over spheres j: j_pairs[j_begin[j] .. j_begin[j+1])
  std::vector<std::int32_t> j_pairs;  ///< pair indices with this sphere second, increasing
  std::vector<std::int32_t> j_slot;   ///< per pair: its position in j_pairs (and in load_j)

  std::size_t size() const { return j.size(); }
};

struct WallPairs {
  std::vector<std::int32_t> begin;      ///< CSR over spheres
  std::vector<std::int32_t> primitive;  ///< wall primitive index
  std::vector<std::uint8_t> active;
  std::vector<Vec3> tangential;  ///< m, history
  std::vector<Vec3> force;       ///< N, force the particle exerts on the wall (where active)
  std::vector<Vec3> point;       ///< m, contact point (where active)

  std::size_t size() const { return primitive.size(); }
};

}  // namespace clod
