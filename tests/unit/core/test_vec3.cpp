#include "core/vec3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

namespace clod {
namespace {

// The hot loops rely on Vec3 being a plain value: trivially copyable and three doubles wide.
static_assert(std::is_trivially_copyable_v<Vec3>);
static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(dot(Vec3{1, 2, 3}, Vec3{4, 5, 6}) == 32.0);
static_assert(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}) == Vec3{0, 0, 1});

TEST(Vec3, ArithmeticIsComponentWise) {
  const Vec3 a{1.5, -2.0, 3.25}, b{-0.5, 4.0, 1.0};
  EXPECT_EQ(a + b, Vec3(1.0, 2.0, 4.25));
  EXPECT_EQ(a - b, Vec3(2.0, -6.0, 2.25));
  EXPECT_EQ(-a, Vec3(-1.5, 2.0, -3.25));
  EXPECT_EQ(a * 2.0, Vec3(3.0, -4.0, 6.5));
  EXPECT_EQ(2.0 * a, a * 2.0);
  EXPECT_EQ(a / 2.0, Vec3(0.75, -1.0, 1.625));
  EXPECT_EQ(cmul(a, b), Vec3(-0.75, -8.0, 3.25));
  Vec3 c = a;
  c += b;
  EXPECT_EQ(c, a + b);
  c -= b;
  EXPECT_EQ(c, a);
  c *= -1.0;
  EXPECT_EQ(c, -a);
}

TEST(Vec3, CrossIsRightHandedAndOrthogonal) {
  const Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
  EXPECT_EQ(cross(ex, ey), ez);
  EXPECT_EQ(cross(ey, ez), ex);
  EXPECT_EQ(cross(ez, ex), ey);
  EXPECT_EQ(cross(ey, ex), -ez);
  const Vec3 a{0.3, -1.7, 2.2}, b{-4.1, 0.6, 0.9};
  const Vec3 c = cross(a, b);
  EXPECT_NEAR(dot(c, a), 0.0, 1e-14);
  EXPECT_NEAR(dot(c, b), 0.0, 1e-14);
  // |a x b|^2 = |a|^2 |b|^2 - (a.b)^2 (Lagrange's identity).
  EXPECT_NEAR(norm2(c), norm2(a) * norm2(b) - dot(a, b) * dot(a, b), 1e-12);
}

TEST(Vec3, NormAndNormalized) {
  EXPECT_DOUBLE_EQ(norm(Vec3{3, 4, 12}), 13.0);
  EXPECT_DOUBLE_EQ(norm2(Vec3{3, 4, 12}), 169.0);
  const Vec3 u = normalized(Vec3{1e-150, -2e-150, 2e-150});
  EXPECT_NEAR(norm(u), 1.0, 1e-15);
  EXPECT_NEAR(u.y, -2.0 / 3.0, 1e-15);
  // The zero vector has no direction: normalized() gives zero, not NaN.
  EXPECT_EQ(normalized(Vec3{}), Vec3{});
}

}  // namespace
}  // namespace clod
