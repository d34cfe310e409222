#pragma once
// Exact-in-spirit predicates for triangle meshes: does a segment touch a triangle, do two triangles
// touch. Tests are inclusive (touching counts) because a closed wall mesh must never touch itself
// outside the edges and vertices its triangles share. Whether a point lies in a plane is decided
// on its distance, with a tolerance of 1e-12 of the local size (far above double rounding):
// volumes (orient3d) would call thin, nearly coplanar neighbours "touching" long before they do.
#include "core/vec3.hpp"

namespace clod {

/// Six times the signed volume of the tetrahedron (a, b, c, d): positive if d lies on the side of
/// the plane (a, b, c) that (b - a) x (c - a) points away from.
inline double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(a - d, cross(b - d, c - d));
}

/// Whether the closed segment [p, q] and the closed triangle (a, b, c) have a common point.
bool segment_touches_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                              const Vec3& c);

/// Whether two closed triangles have a common point (use for triangles that share no vertex).
bool triangles_touch(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0, const Vec3& b1,
                     const Vec3& b2);

/// Triangles (v, a, b) and (v, c, d) share the vertex v only: whether they meet anywhere else.
bool triangles_overlap_at_vertex(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c,
                                 const Vec3& d);

/// Triangles (p, q, c) and (p, q, d) share the edge pq: whether they overlap (d lies in the
/// plane of the first triangle on the same side of pq as c, a fold).
bool triangles_fold_at_edge(const Vec3& p, const Vec3& q, const Vec3& c, const Vec3& d);

}  // namespace clod
