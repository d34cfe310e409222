#include "geometry/triangle_intersection.hpp"

#include <gtest/gtest.h>

namespace clod {
namespace {

TEST(TriangleIntersection, SegmentThroughTriangle) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_TRUE(segment_touches_triangle({0.2, 0.2, -1}, {0.2, 0.2, 1}, a, b, c));
  EXPECT_FALSE(segment_touches_triangle({0.8, 0.8, -1}, {0.8, 0.8, 1}, a, b, c));
  EXPECT_FALSE(segment_touches_triangle({0.2, 0.2, 0.1}, {0.2, 0.2, 1}, a, b, c));
  EXPECT_TRUE(segment_touches_triangle({0.2, 0.2, 0.0}, {0.2, 0.2, 1}, a, b, c));  // endpoint on it
  EXPECT_TRUE(segment_touches_triangle({0.5, 0.5, -1}, {0.5, 0.5, 1}, a, b, c));   // through edge
  // In the plane: crossing an edge, lying inside, lying outside.
  EXPECT_TRUE(segment_touches_triangle({-1, 0.2, 0}, {2, 0.2, 0}, a, b, c));
  EXPECT_TRUE(segment_touches_triangle({0.1, 0.1, 0}, {0.2, 0.1, 0}, a, b, c));
  EXPECT_FALSE(segment_touches_triangle({1, 1, 0}, {2, 1, 0}, a, b, c));
}

TEST(TriangleIntersection, TrianglePairs) {
  const Vec3 a0{0, 0, 0}, a1{1, 0, 0}, a2{0, 1, 0};
  // Piercing, separated, touching at a point, coplanar overlapping, coplanar apart.
  EXPECT_TRUE(triangles_touch(a0, a1, a2, {0.2, 0.2, -1}, {0.3, 0.2, 1}, {0.2, 0.3, 1}));
  EXPECT_FALSE(triangles_touch(a0, a1, a2, {0, 0, 0.1}, {1, 0, 0.1}, {0, 1, 0.1}));
  EXPECT_TRUE(triangles_touch(a0, a1, a2, {0.25, 0.25, 0}, {0.3, 0.3, 1}, {0.2, 0.4, 1}));
  EXPECT_TRUE(triangles_touch(a0, a1, a2, {0.2, 0.2, 0}, {2, 0.2, 0}, {0.2, 2, 0}));
  EXPECT_FALSE(triangles_touch(a0, a1, a2, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}));
  // Two triangles whose planes cross but whose crossing lines miss each other.
  EXPECT_FALSE(triangles_touch(a0, a1, a2, {2, 2, -1}, {3, 2, 1}, {2, 3, 1}));
}

TEST(TriangleIntersection, SharedVertexAndSharedEdge) {
  const Vec3 v{0, 0, 0};
  // A fan in the plane: disjoint sectors do not overlap, nested sectors do.
  EXPECT_FALSE(triangles_overlap_at_vertex(v, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}));
  EXPECT_TRUE(triangles_overlap_at_vertex(v, {1, 0, 0}, {0, 1, 0}, {1, 0.2, 0}, {1, 0.5, 0}));
  // Out of the plane: a triangle standing on the vertex, then one passing through the first.
  EXPECT_FALSE(triangles_overlap_at_vertex(v, {1, 0, 0}, {0, 1, 0}, {-1, 0, 1}, {0, -1, 1}));
  EXPECT_TRUE(triangles_overlap_at_vertex(v, {1, 0, 0}, {0, 1, 0}, {0.4, 0.4, -1}, {0.4, 0.4, 1}));
  // Shared edge: flat on opposite sides, folded onto the same side, bent.
  const Vec3 p{0, 0, 0}, q{1, 0, 0};
  EXPECT_FALSE(triangles_fold_at_edge(p, q, {0.5, 1, 0}, {0.5, -1, 0}));
  EXPECT_TRUE(triangles_fold_at_edge(p, q, {0.5, 1, 0}, {0.3, 2, 0}));
  EXPECT_FALSE(triangles_fold_at_edge(p, q, {0.5, 1, 0}, {0.5, 1, 0.01}));
}

}  // namespace
}  // namespace clod
