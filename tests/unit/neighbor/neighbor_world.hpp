#pragma once
// The neighbour tests' world: bodies and spheres with every store array filled as the engine
// does, the lists built into it, and the fixture that restores the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "neighbor/neighbor_list.hpp"

namespace clod::test {

/// Bodies of one or more spheres, every store array filled as the engine does.
class World {
 public:
  /// Adds a body; its spheres are given in world coordinates.
  void add_body(std::int64_t id, const std::vector<Vec3>& centres, const std::vector<double>& radii,
                int material = 0) {
    if (bodies.sphere_begin.empty()) bodies.sphere_begin.push_back(0);
    Vec3 com;
    for (const Vec3& c : centres) com += c;
    com = com / static_cast<double>(centres.size());
    const auto b = static_cast<std::int32_t>(bodies.size());
    bodies.position.push_back(com);
    bodies.velocity.emplace_back();
    bodies.angular_velocity.emplace_back();
    bodies.angular_momentum.emplace_back();
    bodies.force.emplace_back();
    bodies.torque.emplace_back();
    bodies.orientation.emplace_back();
    bodies.inv_mass.push_back(1.0);
    bodies.inv_inertia.push_back({1, 1, 1});
    bodies.mass.push_back(1.0);
    bodies.inertia.push_back({1, 1, 1});
    bodies.scale.push_back(1.0);
    bodies.template_index.push_back(0);
    bodies.id.push_back(id);
    for (std::size_t k = 0; k < centres.size(); ++k) {
      spheres.position.push_back(centres[k]);
      spheres.offset.push_back(centres[k] - com);
      spheres.local_offset.push_back(centres[k] - com);
      spheres.radius.push_back(radii[k]);
      spheres.body.push_back(b);
      spheres.material.push_back(material);
      spheres.key.push_back(sphere_key(id, static_cast<int>(k)));
      spheres.force.emplace_back();
      spheres.torque.emplace_back();
    }
    bodies.sphere_begin.push_back(static_cast<std::int32_t>(spheres.size()));
  }
  void add_sphere(std::int64_t id, const Vec3& x, double r, int material = 0) {
    add_body(id, {x}, {r}, material);
  }
  /// Moves sphere s (and its body) by d.
  void move(std::size_t s, const Vec3& d) {
    spheres.position[s] += d;
    bodies.position[static_cast<std::size_t>(spheres.body[s])] += d;
  }
  std::size_t index_of_key(std::uint64_t key) const {
    return static_cast<std::size_t>(std::find(spheres.key.begin(), spheres.key.end(), key) -
                                    spheres.key.begin());
  }
  /// Pair index of (i, j) with i < j, or -1.
  std::int32_t find_pair(std::size_t i, std::size_t j) const {
    for (std::int32_t p = pairs.begin[i]; p < pairs.begin[i + 1]; ++p) {
      if (static_cast<std::size_t>(pairs.j[static_cast<std::size_t>(p)]) == j) return p;
    }
    return -1;
  }

  BodyStore bodies;
  SphereStore spheres;
  SpherePairs pairs;
  WallPairs walls;
};

/// Materials' extra reach: `cross_range` between material 0 and 1, nothing else.
inline RangeTable ranges(int materials, double cross_range) {
  RangeTable t;
  t.count = materials;
  t.range.assign(static_cast<std::size_t>(materials * materials), 0.0);
  if (materials > 1) {
    t.range[1] = cross_range;
    t.range[static_cast<std::size_t>(materials)] = cross_range;
  }
  return t;
}

class NeighborListTest : public ::testing::Test {
 protected:
  void SetUp() override { saved_threads_ = omp_get_max_threads(); }
  void TearDown() override { omp_set_num_threads(saved_threads_); }

 private:
  int saved_threads_ = 1;
};

/// The plane z = 0, normal +z, of geometry 0.
inline Primitive plane_z0() {
  Primitive p;
  p.kind = PrimitiveKind::plane;
  p.origin = {0, 0, 0};
  p.normal = {0, 0, 1};
  p.geometry = 0;
  return p;
}

}  // namespace clod::test
