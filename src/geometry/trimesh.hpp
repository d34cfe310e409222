#pragma once
// A general indexed triangle mesh and the topology and quality checks that a wall mesh must pass
// before the engine may use it: an STL from a CAD program or the opener generator is only trusted
// once it is closed, 2-manifold, consistently oriented and free of self-intersections.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace clod {

using Triangle = std::array<std::int32_t, 3>;

/// Vertices and triangles; a triangle lists its vertices counter-clockwise seen from outside
/// (right-hand rule: (b - a) x (c - a) points out of the solid).
struct TriMesh {
  std::vector<Vec3> vertices;  ///< m (or the unit of the file the mesh came from)
  std::vector<Triangle> triangles;
};

/// An undirected edge (lo < hi) and how the triangles use it: `forward` counts the triangles that
/// run it lo -> hi, `backward` those that run it hi -> lo. A closed, consistently oriented
/// 2-manifold has forward == backward == 1 on every edge.
struct EdgeUse {
  std::int32_t lo = 0, hi = 0;
  std::int32_t forward = 0, backward = 0;
  std::int32_t first_triangle = -1;   ///< one triangle that uses the edge
  std::int32_t second_triangle = -1;  ///< another one, or -1
  std::int32_t count() const { return forward + backward; }
};

/// Every undirected edge of the mesh once, sorted by (lo, hi).
std::vector<EdgeUse> edge_map(const TriMesh& mesh);

/// What `check_mesh` found; `closed_manifold()` is the condition a solid wall must meet.
struct MeshReport {
  std::size_t vertices = 0, edges = 0, triangles = 0;
  std::size_t open_edges = 0;         ///< edges used by one triangle only
  std::size_t nonmanifold_edges = 0;  ///< edges used by three or more triangles
  std::size_t misoriented_edges = 0;  ///< edges run the same way by two triangles
  std::size_t degenerate_triangles = 0;
  std::size_t unused_vertices = 0;
  std::size_t nonmanifold_vertices = 0;   ///< vertices whose triangle fan is not one disk/cycle
  std::int64_t euler_characteristic = 0;  ///< V - E + F (2 for a sphere, 0 for a torus)
  double signed_volume = 0.0;             ///< m^3, positive when the normals point outwards
  double area = 0.0;                      ///< m^2
  bool closed_manifold() const {
    return open_edges == 0 && nonmanifold_edges == 0 && misoriented_edges == 0 &&
           degenerate_triangles == 0 && nonmanifold_vertices == 0;
  }
  /// Genus of a closed orientable surface, (2 - chi) / 2; meaningful only if closed_manifold().
  std::int64_t genus() const { return (2 - euler_characteristic) / 2; }
};

/// Topology and size in one pass. A triangle is degenerate if two of its indices coincide or its
/// area is below `area_tolerance` (m^2).
MeshReport check_mesh(const TriMesh& mesh, double area_tolerance = 0.0);

/// Edges used by exactly one triangle (the boundary of an open mesh), as (lo, hi) vertex pairs.
std::vector<std::pair<std::int32_t, std::int32_t>> open_edges(const TriMesh& mesh);

/// Vertices that do not have a single fan of triangles around them (two cones touching at a tip).
std::size_t count_nonmanifold_vertices(const TriMesh& mesh);

/// V - E + F.
std::int64_t euler_characteristic(const TriMesh& mesh);

/// Divergence theorem: V = sum over triangles of a . (b x c) / 6 (m^3). Positive for a closed mesh
/// whose normals point outwards.
double signed_volume(const TriMesh& mesh);

/// Total area (m^2).
double surface_area(const TriMesh& mesh);

/// (b - a) x (c - a): twice the area times the unit normal.
Vec3 triangle_area_vector(const TriMesh& mesh, std::size_t triangle);
inline Vec3 triangle_normal(const TriMesh& mesh, std::size_t triangle) {
  return normalized(triangle_area_vector(mesh, triangle));
}

struct BoundingBox {
  Vec3 min, max;
  bool empty = true;
};
BoundingBox bounding_box(const TriMesh& mesh);

/// Indices of triangles with a repeated vertex index or an area below `area_tolerance` (m^2).
std::vector<std::size_t> degenerate_triangles(const TriMesh& mesh, double area_tolerance = 0.0);

/// Merges vertices closer than `tolerance` (m; 0 merges exact duplicates only), renumbers the
/// triangles, drops triangles that collapse (repeated index) and the vertices no longer used.
/// Returns the number of vertices removed. Vertices are grouped through a hash grid of cell
/// `tolerance`, so the cost is linear; a chain of points each within `tolerance` of the next is
/// merged into its first point (single linkage stops at one step, which is what welding wants).
std::size_t weld_vertices(TriMesh& mesh, double tolerance);

/// Reverses every triangle (swaps outward and inward).
void flip_orientation(TriMesh& mesh);

/// One pair of triangles that intersect other than in the edge or vertex they share.
struct IntersectingPair {
  std::size_t first = 0, second = 0;
};

/// Triangle pairs that intersect improperly: two triangles that share no vertex must not touch at
/// all; two that share a vertex or an edge must meet only there (a fold that lays one triangle
/// onto its neighbour counts). Candidate pairs come from a uniform grid of cell about the mean
/// triangle size, each pair tested once; stops after `max_pairs` (0: no limit).
std::vector<IntersectingPair> self_intersections(const TriMesh& mesh, std::size_t max_pairs = 1);

/// Generalized winding number of a closed mesh around a point: 1 inside, 0 outside (the sum of the
/// signed solid angles of the triangles over 4 pi; Van Oosterom and Strackee, IEEE Trans. Biomed.
/// Eng. 30 (1983) 125). Costs one pass over the triangles.
double winding_number(const TriMesh& mesh, const Vec3& point);

/// One-line summary such as "V 10 E 24 F 16 chi 2, closed 2-manifold, volume 1.0e-3 m^3".
std::string describe(const MeshReport& report);

}  // namespace clod
