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
  std::vector<std::int32_t> begin;   ///< CSR over spheres i: pairs [begin[i], begin[i+1])
  std::vector<std::int32_t> j;       ///< second sphere
  std::vector<std::uint8_t> active;  ///< in contact at the last evaluation
  std::vector<Vec3> tangential;      ///< m, Hertz-Mindlin tangential spring xi (history)
  std::vector<Vec3> rolling;         ///< N m, type C rolling spring M_k on i (history)
  std::vector<PairLoad> load_j;      ///< force and torque on j (zero where not active)
  /// m^{1/3}: R*^{1/3} of each pair, set at the list build when some pair is cohesive (JKR's
  /// cut-off and Newton start need it; a cube root per contact and step would cost more than the
  /// rest of the law).
  std::vector<double> cbrt_r_eff;
  std::vector<std::int32_t> j_begin;  ///< CSR over spheres j: j_pairs[j_begin[j] .. j_begin[j+1])
  std::vector<std::int32_t> j_pairs;  ///< pair indices with this sphere second, increasing

  std::size_t size() const { return j.size(); }
};

struct WallPairs {
  std::vector<std::int32_t> begin;      ///< CSR over spheres
  std::vector<std::int32_t> primitive;  ///< wall primitive index
  std::vector<std::uint8_t> active;
  std::vector<Vec3> tangential;  ///< m, history
  std::vector<Vec3> rolling;     ///< N m, type C rolling spring on the particle (history)
  std::vector<Vec3> force;       ///< N, force the particle exerts on the wall (where active)
  std::vector<Vec3> point;       ///< m, contact point (where active)

  std::size_t size() const { return primitive.size(); }
};

}  // namespace clod
