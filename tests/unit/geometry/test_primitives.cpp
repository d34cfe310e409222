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

/// A solid rod of radius 0.5 along the tilted unit axis (0, 0.6, 0.8) through (1, 2, 3).
Primitive rod(double half_length) {
  Primitive p;
  p.kind = PrimitiveKind::rod;
  p.origin = {1, 2, 3};
  p.normal = {0.0, 0.6, 0.8};
  p.radius = 0.5;
  p.half_length = half_length;
  return p;
}

/// The unit radial direction perpendicular to rod()'s axis used by the rod tests.
const Vec3 kRodRadial{1.0, 0.0, 0.0};
/// A second radial direction, perpendicular to the first and to the axis.
const Vec3 kRodRadial2{0.0, 0.8, -0.6};

// The rod is the outside of the mantle: for a centre at distance rho from the axis, the gap is
// rho - R and the normal points radially outward, away from the axis (closed form; the round-off
// of the projections is ~1e-16 m here, tolerance 1e-14 m).
TEST(WallDistance, RodOutsideOfTheMantle) {
  const Primitive p = rod(1.0);
  const Vec3 axis = p.normal;
  const WallDistance d = wall_distance(p, p.origin + 0.7 * kRodRadial + 0.4 * axis, 0.5);
  ASSERT_TRUE(d.found);
  EXPECT_NEAR(d.gap, 0.2, 1e-14);
  expect_vec_near(d.normal, kRodRadial, 1e-14);
  // A diagonal radial direction, below the centre along the axis.
  const Vec3 radial = 0.3 * kRodRadial - 0.4 * kRodRadial2;  // |radial| = 0.5
  const Vec3 x = p.origin + 2.0 * radial - 0.9 * axis;       // rho = 1.0
  const WallDistance dd = wall_distance(p, x, 0.1);
  ASSERT_TRUE(dd.found);
  EXPECT_NEAR(dd.gap, 0.5, 1e-14);
  expect_vec_near(dd.normal, radial / 0.5, 1e-14);
  // Far outside: still found (like a plane seen from the front), the gap is the distance.
  const WallDistance far = wall_distance(p, p.origin + 10.0 * kRodRadial2, 0.1);
  ASSERT_TRUE(far.found);
  EXPECT_NEAR(far.gap, 9.5, 1e-13);
  expect_vec_near(far.normal, kRodRadial2, 1e-14);
  // Inside the mantle within the reach: found, negative gap (the sphere has entered the rod),
  // still pushed outward.
  const WallDistance in = wall_distance(p, p.origin - 0.45 * kRodRadial2, 0.1);
  ASSERT_TRUE(in.found);
  EXPECT_NEAR(in.gap, -0.05, 1e-14);
  expect_vec_near(in.normal, -1.0 * kRodRadial2, 1e-14);
}

TEST(WallDistance, RodEndsAxisAndDeepInside) {
  const Primitive finite = rod(1.0);
  const Vec3 axis = finite.normal;
  // Beyond either end: no contact with the mantle.
  EXPECT_FALSE(wall_distance(finite, finite.origin + 0.6 * kRodRadial + 1.01 * axis, 0.5).found);
  EXPECT_FALSE(wall_distance(finite, finite.origin + 0.6 * kRodRadial - 1.01 * axis, 0.5).found);
  EXPECT_TRUE(wall_distance(finite, finite.origin + 0.6 * kRodRadial + 0.99 * axis, 0.5).found);
  EXPECT_TRUE(wall_distance(finite, finite.origin + 0.6 * kRodRadial - 0.99 * axis, 0.5).found);
  // Deeper inside than the reach: nothing (else an overlap of the rod's radius would push).
  EXPECT_FALSE(wall_distance(finite, finite.origin + 0.3 * kRodRadial, 0.1).found);  // 0.2 deep
  EXPECT_TRUE(wall_distance(finite, finite.origin + 0.3 * kRodRadial, 0.25).found);
  // On the axis no direction is defined (an axis along z, so that the point is exactly on it).
  Primitive upright = finite;
  upright.normal = {0, 0, 1};
  EXPECT_FALSE(wall_distance(upright, upright.origin + Vec3{0, 0, 0.2}, 1.0).found);
  EXPECT_TRUE(wall_distance(upright, upright.origin + Vec3{0, 1e-3, 0.2}, 1.0).found);
  // Infinite rod: found far along the axis.
  const Primitive infinite = rod(0.0);
  const WallDistance far =
      wall_distance(infinite, infinite.origin + 0.55 * kRodRadial + 1e3 * axis, 0.5);
  ASSERT_TRUE(far.found);
  EXPECT_NEAR(far.gap, 0.05, 1e-12);  // 1e3 m along the axis: round-off ~1e-13 m
  expect_vec_near(far.normal, kRodRadial, 1e-12);
}

// Factory rule for a rod: a sphere of radius r may not lie inside it or touch it; clear of it
// means rho - R > r, or beyond an end by more than r (|z| > half_length + r).
TEST(BlocksPlacement, Rod) {
  const Primitive p = rod(1.0);
  const Vec3 axis = p.normal;
  const double r = 0.1;
  auto at = [&](double rho, double z) { return p.origin + rho * kRodRadial2 + z * axis; };
  EXPECT_TRUE(blocks_placement(p, at(0.0, 0.0), r));      // on the axis
  EXPECT_TRUE(blocks_placement(p, at(0.3, 0.5), r));      // inside
  EXPECT_TRUE(blocks_placement(p, at(0.55, -0.9), r));    // overlapping the mantle
  EXPECT_TRUE(blocks_placement(p, at(0.599, 0.0), r));    // just touching (rho - R < r)
  EXPECT_FALSE(blocks_placement(p, at(0.601, 0.0), r));   // just clear (rho - R > r)
  EXPECT_FALSE(blocks_placement(p, at(5.0, 0.3), r));     // far outside
  EXPECT_TRUE(blocks_placement(p, at(0.3, 1.05), r));     // above the end, within r of it
  EXPECT_FALSE(blocks_placement(p, at(0.3, 1.101), r));   // beyond the end by more than r
  EXPECT_FALSE(blocks_placement(p, at(0.0, -1.101), r));  // below the other end, on the axis
  // An infinite rod blocks its whole inside.
  const Primitive infinite = rod(0.0);
  EXPECT_TRUE(blocks_placement(infinite, infinite.origin + 1e3 * axis, r));
  EXPECT_FALSE(blocks_placement(infinite, infinite.origin + 0.65 * kRodRadial + 1e3 * axis, r));
}

// Plane: a sphere is blocked when its centre is less than r in front of the plane (touching it,
// or behind it, however far); unchanged by the rod.
TEST(BlocksPlacement, PlaneBlocksTouchingAndBehind) {
  const Vec3 n = normalized(Vec3{0, 1, 1});
  const Primitive p = plane({0, 0, 1}, n);
  const Vec3 o{3.0, 0.0, 1.0};  // on the plane
  const double r = 0.1;
  EXPECT_FALSE(blocks_placement(p, o + 0.101 * n, r));
  EXPECT_TRUE(blocks_placement(p, o + 0.099 * n, r));
  EXPECT_TRUE(blocks_placement(p, o, r));
  EXPECT_TRUE(blocks_placement(p, o - 0.05 * n, r));
  EXPECT_TRUE(blocks_placement(p, o - 100.0 * n, r));  // far behind: still blocked
}

// Cylinder (inside of the mantle): blocked when within r of the mantle or through it; inside and
// clear (R - rho > r) not blocked; beyond the ends, on the axis and far outside nothing is
// found, so nothing blocks (the rule before the rod existed).
TEST(BlocksPlacement, CylinderBlocksNearTheMantle) {
  const Primitive p = cylinder(1.0);
  const double r = 0.1;
  EXPECT_FALSE(blocks_placement(p, p.origin + Vec3{0.3, 0.0, 0.5}, r));    // R - rho = 0.2
  EXPECT_FALSE(blocks_placement(p, p.origin + Vec3{0.0, 0.399, 0.0}, r));  // clear by 1e-3
  EXPECT_TRUE(blocks_placement(p, p.origin + Vec3{0.0, 0.401, 0.0}, r));   // touching
  EXPECT_TRUE(blocks_placement(p, p.origin + Vec3{0.0, 0.55, -0.5}, r));   // through the mantle
  EXPECT_FALSE(blocks_placement(p, p.origin + Vec3{0.0, 0.45, 1.01}, r));  // beyond the end
  EXPECT_FALSE(blocks_placement(p, p.origin + Vec3{0.0, 0.0, 0.3}, r));    // on the axis
  EXPECT_FALSE(blocks_placement(p, p.origin + Vec3{0.0, 3.0, 0.0}, r));    // far outside
}

// A rectangle (box face) blocks a sphere within r of it on either side, edges included.
TEST(BlocksPlacement, RectangleBlocksWithinTheRadius) {
  const Primitive p = rectangle();
  const double r = 0.1;
  EXPECT_FALSE(blocks_placement(p, {0.3, 0.2, 0.101}, r));
  EXPECT_TRUE(blocks_placement(p, {0.3, 0.2, 0.099}, r));
  EXPECT_TRUE(blocks_placement(p, {0.3, 0.2, -0.099}, r));
  EXPECT_TRUE(blocks_placement(p, {1.05, 0.2, 0.05}, r));  // beside the edge, within r
  EXPECT_FALSE(blocks_placement(p, {1.2, 0.2, 0.0}, r));
}

}  // namespace
}  // namespace clod
