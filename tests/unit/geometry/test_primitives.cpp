#include "geometry/primitives.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clod {
namespace {

Primitive plane(const Vec3& point, const Vec3& normal) {
  Primitive p;
  p.kind = PrimitiveKind::plane;
  p.origin = point;
  p.normal = normal;
  return p;
}

/// The face z = 0 of [-1, 1] x [-0.5, 0.5], normal +z.
Primitive rectangle() {
  Primitive p;
  p.kind = PrimitiveKind::rectangle;
  p.origin = {0, 0, 0};
  p.normal = {0, 0, 1};
  p.u = {1, 0, 0};
  p.v = {0, 1, 0};
  p.half_u = 1.0;
  p.half_v = 0.5;
  return p;
}

Primitive cylinder(double half_length) {
  Primitive p;
  p.kind = PrimitiveKind::cylinder;
  p.origin = {1, 2, 3};
  p.normal = {0, 0, 1};
  p.radius = 0.5;
  p.half_length = half_length;
  return p;
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(WallDistance, PlaneGapIsTheSignedHeight) {
  const Vec3 n = normalized(Vec3{0, 1, 1});
  const Primitive p = plane({0, 0, 1}, n);
  const Vec3 x = Vec3{3.0, 0.0, 1.0} + 0.25 * n;
  const WallDistance d = wall_distance(p, x, 0.1);
  ASSERT_TRUE(d.found);
  EXPECT_NEAR(d.gap, 0.25, 1e-15);
  expect_vec_near(d.normal, n, 0.0);
  // Behind the plane but within reach: found, negative gap (the sphere has passed into it).
  const WallDistance behind = wall_distance(p, Vec3{3.0, 0.0, 1.0} - 0.05 * n, 0.1);
  ASSERT_TRUE(behind.found);
  EXPECT_NEAR(behind.gap, -0.05, 1e-15);
  // Behind by more than the reach: a plane is one-sided, nothing there.
  EXPECT_FALSE(wall_distance(p, Vec3{3.0, 0.0, 1.0} - 0.2 * n, 0.1).found);
}

TEST(WallDistance, RectangleAboveTheFaceIsTwoSided) {
  const Primitive p = rectangle();
  const WallDistance above = wall_distance(p, {0.3, -0.2, 0.4}, 1.0);
  ASSERT_TRUE(above.found);
  EXPECT_NEAR(above.gap, 0.4, 1e-15);
  expect_vec_near(above.normal, {0, 0, 1}, 1e-15);
  const WallDistance below = wall_distance(p, {0.3, -0.2, -0.4}, 1.0);
  ASSERT_TRUE(below.found);
  EXPECT_NEAR(below.gap, 0.4, 1e-15);
  expect_vec_near(below.normal, {0, 0, -1}, 1e-15);
}

TEST(WallDistance, RectangleEdgesAndCorners) {
  const Primitive p = rectangle();
  // Beyond the edge x = 1: the nearest point is on the edge.
  const WallDistance edge = wall_distance(p, {1.3, 0.1, 0.4}, 1.0);
  ASSERT_TRUE(edge.found);
  EXPECT_NEAR(edge.gap, 0.5, 1e-15);
  expect_vec_near(edge.normal, {0.6, 0.0, 0.8}, 1e-15);
  // Beyond the corner (1, 0.5, 0).
  const Vec3 x{1.2, 0.7, 0.1};
  const WallDistance corner = wall_distance(p, x, 1.0);
  ASSERT_TRUE(corner.found);
  const Vec3 d = x - Vec3{1.0, 0.5, 0.0};
  EXPECT_NEAR(corner.gap, norm(d), 1e-15);
  expect_vec_near(corner.normal, d / norm(d), 1e-15);
  // In the plane of the face, beside it: the edge is in-plane.
  const WallDistance side = wall_distance(p, {0.0, 0.9, 0.0}, 1.0);
  ASSERT_TRUE(side.found);
  EXPECT_NEAR(side.gap, 0.4, 1e-15);
  expect_vec_near(side.normal, {0, 1, 0}, 1e-15);
  // On the face itself: zero gap along the face normal.
  const WallDistance on = wall_distance(p, {0.2, 0.1, 0.0}, 1.0);
  ASSERT_TRUE(on.found);
  EXPECT_EQ(on.gap, 0.0);
  expect_vec_near(on.normal, {0, 0, 1}, 0.0);
}

TEST(WallDistance, CylinderInsideOfTheMantle) {
  const Primitive p = cylinder(1.0);
  const Vec3 x = p.origin + Vec3{0.3, 0.0, 0.4};  // radius 0.3 from the axis
  const WallDistance d = wall_distance(p, x, 0.5);
  ASSERT_TRUE(d.found);
  EXPECT_NEAR(d.gap, 0.2, 1e-15);
  expect_vec_near(d.normal, {-1, 0, 0}, 1e-15);  // from the mantle towards the axis
  const Vec3 diag = p.origin + Vec3{0.3, -0.3, -0.9};
  const WallDistance dd = wall_distance(p, diag, 0.5);
  ASSERT_TRUE(dd.found);
  EXPECT_NEAR(dd.gap, 0.5 - std::sqrt(0.18), 1e-15);
  expect_vec_near(dd.normal, normalized(Vec3{-1, 1, 0}), 1e-15);
  // Outside the mantle: negative gap (penetrated).
  const WallDistance out = wall_distance(p, p.origin + Vec3{0, 0.6, 0}, 0.5);
  ASSERT_TRUE(out.found);
  EXPECT_NEAR(out.gap, -0.1, 1e-15);
}

TEST(WallDistance, CylinderEndsAndAxis) {
  const Primitive finite = cylinder(1.0);
  EXPECT_FALSE(wall_distance(finite, finite.origin + Vec3{0.3, 0, 1.01}, 0.5).found);
  EXPECT_FALSE(wall_distance(finite, finite.origin + Vec3{0.3, 0, -1.01}, 0.5).found);
  EXPECT_TRUE(wall_distance(finite, finite.origin + Vec3{0.3, 0, 0.99}, 0.5).found);
  const Primitive infinite = cylinder(0.0);
  const WallDistance far = wall_distance(infinite, infinite.origin + Vec3{0, 0.45, 1e3}, 0.5);
  ASSERT_TRUE(far.found);
  EXPECT_NEAR(far.gap, 0.05, 1e-12);
  // On the axis every direction is equally near: no contact normal is defined.
  EXPECT_FALSE(wall_distance(infinite, infinite.origin + Vec3{0, 0, 0.2}, 0.5).found);
}

// Like a plane seen from behind: a centre outside the mantle by more than the reach is not a
// contact (else the contact loop would apply the Hertz force of an overlap of metres).
TEST(WallDistance, CylinderIgnoresCentresFarOutsideTheMantle) {
  const Primitive p = cylinder(0.0);
  EXPECT_FALSE(wall_distance(p, p.origin + Vec3{0.0, 3.0, 0.0}, 0.1).found);  // 2.5 outside
  EXPECT_TRUE(wall_distance(p, p.origin + Vec3{0.0, 0.55, 0.0}, 0.1).found);  // 0.05 outside
}

}  // namespace
}  // namespace clod
