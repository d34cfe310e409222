#include "neighbor/neighbor_audit.hpp"

#include <algorithm>

namespace clod {
namespace {

bool listed_pair(const SpherePairs& pairs, std::size_t i, std::size_t j) {
  const auto first = pairs.j.begin() + pairs.begin[i];
  const auto last = pairs.j.begin() + pairs.begin[i + 1];
  return std::binary_search(first, last, static_cast<std::int32_t>(j));  // j increases
}

bool listed_triangle(const WallPairs& walls, std::size_t s, std::int32_t mesh, std::int32_t t) {
  for (std::int32_t e = walls.mesh_begin[s]; e < walls.mesh_begin[s + 1]; ++e) {
    if (walls.mesh_index[static_cast<std::size_t>(e)] != mesh) {
      continue;
    }
    const auto first = walls.candidates.begin() + walls.tri_begin[static_cast<std::size_t>(e)];
    const auto last = walls.candidates.begin() + walls.tri_begin[static_cast<std::size_t>(e) + 1];
    return std::find(first, last, t) != last;
  }
  return false;
}

}  // namespace

NeighborAudit audit_lists(const SphereStore& spheres, const SpherePairs& pairs,
                          const WallPairs& walls, const std::vector<Primitive>& primitives,
                          const std::vector<MeshWall>& meshes, const RangeTable& ranges) {
  NeighborAudit a;
  const std::size_t n = spheres.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = spheres.position[i];
    const double ri = spheres.radius[i];
    const std::int32_t mi = spheres.material[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      if (spheres.body[j] == spheres.body[i]) {
        continue;
      }
      const double reach = ri + spheres.radius[j] + ranges(mi, spheres.material[j]);
      if (norm2(xi - spheres.position[j]) < reach * reach) {
        ++a.touching_pairs;
        a.missed_pairs += listed_pair(pairs, i, j) ? 0 : 1;
      }
    }
    for (std::size_t w = 0; w < primitives.size(); ++w) {
      const Primitive& p = primitives[w];
      const double reach = ri + ranges(mi, p.material);
      const WallDistance d = wall_distance(p, xi, reach);
      if (!p.active || !d.found || d.gap >= reach) {
        continue;
      }
      ++a.touching_walls;
      const auto first = walls.primitive.begin() + walls.begin[i];
      const auto last = walls.primitive.begin() + walls.begin[i + 1];
      a.missed_walls += std::find(first, last, static_cast<std::int32_t>(w)) != last ? 0 : 1;
    }
    MeshHit hit;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      if (!meshes[m].active) {
        continue;
      }
      const double reach = ri + ranges(mi, meshes[m].material);
      const auto triangles = static_cast<std::int32_t>(meshes[m].triangles.size());
      for (std::int32_t t = 0; t < triangles; ++t) {
        if (mesh_hit(meshes[m], t, xi, reach, hit)) {
          ++a.touching_triangles;
          a.missed_triangles += listed_triangle(walls, i, static_cast<std::int32_t>(m), t) ? 0 : 1;
        }
      }
    }
  }
  return a;
}

}  // namespace clod
