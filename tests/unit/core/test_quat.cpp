#include "core/quat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace clod {
namespace {

double quat_norm(const Quat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }

/// The exponential map written the textbook way: (cos(a/2), sin(a/2) axis).
Quat reference_rotation(const Vec3& axis_unit, double angle) {
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), axis_unit.x * s, axis_unit.y * s, axis_unit.z * s};
}

void expect_quat_near(const Quat& a, const Quat& b, double tol) {
  EXPECT_NEAR(a.w, b.w, tol);
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Quat, IdentityAndConjugate) {
  const Quat id;
  const Vec3 v{0.3, -1.2, 2.0};
  EXPECT_EQ(rotate(id, v), v);
  const Quat q = normalized(Quat{0.8, 0.1, -0.5, 0.3});
  const Quat p = q * conj(q);
  expect_quat_near(p, id, 1e-15);
  expect_quat_near(q * id, q, 0.0);
  expect_quat_near(id * q, q, 0.0);
}

TEST(Quat, RotateMatchesRodriguesAndInverseUndoesIt) {
  const Vec3 axis = normalized(Vec3{1.0, -2.0, 0.5});
  const double angle = 1.1;
  const Quat q = reference_rotation(axis, angle);
  const Vec3 v{0.7, 0.2, -1.4};
  // Rodrigues: v cos a + (k x v) sin a + k (k.v) (1 - cos a).
  const Vec3 expected = v * std::cos(angle) + cross(axis, v) * std::sin(angle) +
                        axis * (dot(axis, v) * (1.0 - std::cos(angle)));
  const Vec3 r = rotate(q, v);
  EXPECT_NEAR(r.x, expected.x, 1e-15);
  EXPECT_NEAR(r.y, expected.y, 1e-15);
  EXPECT_NEAR(r.z, expected.z, 1e-15);
  const Vec3 back = rotate_inverse(q, r);
  EXPECT_NEAR(back.x, v.x, 1e-15);
  EXPECT_NEAR(back.y, v.y, 1e-15);
  EXPECT_NEAR(back.z, v.z, 1e-15);
  // Product order: (a * b) rotates by b first, then a.
  const Quat a = reference_rotation({0, 0, 1}, 0.5 * std::numbers::pi);
  const Quat b = reference_rotation({1, 0, 0}, 0.5 * std::numbers::pi);
  const Vec3 ab = rotate(a * b, Vec3{0, 1, 0});  // b: y -> z; a leaves z alone
  EXPECT_NEAR(ab.x, 0.0, 1e-15);
  EXPECT_NEAR(ab.y, 0.0, 1e-15);
  EXPECT_NEAR(ab.z, 1.0, 1e-15);
}

// The small-angle branch (|phi| < 1e-2) uses a Taylor series; both branches must agree with
// cos/sin to round-off, in particular on either side of the switch.
TEST(Quat, FromRotationVectorMatchesSinCosForSmallAngles) {
  const Vec3 axis = normalized(Vec3{0.3, -0.4, 0.866});
  for (double angle : {0.0, 1e-12, 1e-8, 1e-5, 1e-3, 5e-3, 9.999e-3, 1e-2, 1.0001e-2, 2e-2}) {
    SCOPED_TRACE(angle);
    const Quat q = from_rotation_vector(axis * angle);
    expect_quat_near(q, reference_rotation(axis, angle), 2e-16);
    EXPECT_NEAR(quat_norm(q), 1.0, 2e-16);
  }
}

TEST(Quat, FromRotationVectorMatchesSinCosForLargeAngles) {
  const Vec3 axis = normalized(Vec3{-1.0, 2.0, 0.25});
  const double pi = std::numbers::pi;
  for (double angle : {0.1, 0.5, 1.0, 0.5 * pi, pi, 1.5 * pi, 2.0 * pi, 10.0, 100.0}) {
    SCOPED_TRACE(angle);
    const Quat q = from_rotation_vector(axis * angle);
    expect_quat_near(q, reference_rotation(axis, angle), 1e-14);
    EXPECT_NEAR(quat_norm(q), 1.0, 1e-15);
  }
  // A half turn about z maps x to -x.
  const Vec3 r = rotate(from_rotation_vector({0, 0, pi}), Vec3{1, 0, 0});
  EXPECT_NEAR(r.x, -1.0, 1e-15);
  EXPECT_NEAR(r.y, 0.0, 1e-15);
}

TEST(Quat, RotationsAboutOneAxisCompose) {
  const Vec3 axis = normalized(Vec3{0.2, 0.9, -0.4});
  // Small steps add up to a large rotation: what the integrator does every step.
  Quat q;
  const int steps = 10000;
  const double total = 3.0;
  for (int k = 0; k < steps; ++k) q = from_rotation_vector(axis * (total / steps)) * q;
  expect_quat_near(q, reference_rotation(axis, total), 1e-12);
  EXPECT_NEAR(quat_norm(q), 1.0, 1e-12);
}

TEST(Quat, NormalizedHasUnitLength) {
  const Quat q = normalized(Quat{2.0, -1.0, 0.5, 3.0});
  EXPECT_NEAR(quat_norm(q), 1.0, 1e-15);
  EXPECT_GT(q.w, 0.0);
  EXPECT_NEAR(q.x / q.w, -0.5, 1e-15);
}

}  // namespace
}  // namespace clod
