#include "geometry/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace clod {
namespace {

void expect_rel(const Vec3& got, const Vec3& want, double rel) {
  const double scale = std::max(norm(want), 1e-300);
  EXPECT_LE(norm(got - want), rel * scale) << "got " << got.x << " " << got.y << " " << got.z
                                           << " want " << want.x << " " << want.y << " " << want.z;
}

// A disk that translates along x at 0.5 m/s from t = 0.1 s, decelerates linearly to rest between
// 0.3 s and 0.5 s, and turns at 46 rpm about y through its centre (0, 0, 0.2) from t = 0.05 s.
// Closed form of a rim point: centre c(t) = c0 + (X(t), 0, 0) with
//   X = 0.5 (t - 0.1) for t in [0.1, 0.3], 0.1 + 0.5 (t - 0.3) - 1.25 (t - 0.3)^2 on [0.3, 0.5],
//   0.15 after; angle = w (t - 0.05); p = c + R_y(angle) (p0 - c0).
TEST(Kinematics, DeceleratingRotatingDiskMatchesClosedForm) {
  Kinematics k;
  Translation tr;
  tr.profile = {{0.3, {0.5, 0, 0}}, {0.5, {0, 0, 0}}};
  tr.start = 0.1;
  k.translations.push_back(tr);
  Rotation rot;
  rot.axis = {0, 1, 0};
  rot.center = {0, 0, 0.2};
  rot.omega = 46.0 * 2.0 * std::numbers::pi / 60.0;
  rot.start = 0.05;
  k.rotation = rot;
  const Vec3 c0{0, 0, 0.2}, p0{0.15, 0.01, 0.2};
  for (double t : {0.0, 0.04, 0.07, 0.1, 0.2, 0.3, 0.37, 0.45, 0.5, 0.8, 2.0}) {
    double x = 0.0, vx = 0.0;
    if (t >= 0.1 && t <= 0.3) {  // the window includes its start
      x = 0.5 * (t - 0.1);
      vx = 0.5;
    } else if (t > 0.3 && t <= 0.5) {
      const double s = t - 0.3;
      x = 0.1 + 0.5 * s - 1.25 * s * s;
      vx = 0.5 - 2.5 * s;
    } else if (t > 0.5) {
      x = 0.15;
    }
    const double a = t > 0.05 ? rot.omega * (t - 0.05) : 0.0;
    const double w = t >= 0.05 ? rot.omega : 0.0;
    // R_y(a) applied to r = p0 - c0 = (0.15, 0.01, 0): (0.15 cos a, 0.01, -0.15 sin a).
    const Vec3 r{0.15 * std::cos(a), 0.01, -0.15 * std::sin(a)};
    const Vec3 want_x = c0 + Vec3{x, 0, 0} + r;
    const Vec3 want_v = Vec3{vx, 0, 0} + cross(Vec3{0, w, 0}, r);
    SCOPED_TRACE(t);
    expect_rel(k.position(p0, t), want_x, 1e-12);
    expect_rel(k.point_velocity(p0, t), want_v, 1e-12);
    expect_rel(k.center(t), c0 + Vec3{x, 0, 0}, 1e-12);
  }
}

TEST(Kinematics, ConstantVelocityWindow) {
  Kinematics k;
  Translation tr;
  tr.velocity = {0, 0, -0.01};
  tr.start = 0.2;
  tr.end = 0.7;
  k.translations.push_back(tr);
  EXPECT_EQ(k.displacement(0.1), Vec3{});
  EXPECT_NEAR(k.displacement(0.45).z, -0.0025, 1e-17);
  EXPECT_NEAR(k.displacement(3.0).z, -0.005, 1e-17);
  EXPECT_EQ(k.translation_velocity(0.1), Vec3{});
  EXPECT_EQ(k.translation_velocity(0.5), Vec3(0, 0, -0.01));
  EXPECT_EQ(k.translation_velocity(0.8), Vec3{});
  EXPECT_FALSE(Kinematics{}.moves());
}

TEST(Kinematics, ProfileIsIntegratedExactlyAcrossBreakpoints) {
  Translation tr;
  tr.profile = {{0.0, {1, 0, 0}}, {1.0, {3, 0, 0}}, {2.0, {-1, 0, 0}}};
  // Integral of the piecewise-linear velocity from 0 to 1.5: 2 + (3 + 1) / 2 * 0.5 = 3.
  EXPECT_NEAR(tr.displacement(1.5).x, 3.0, 1e-15);
  EXPECT_NEAR(tr.displacement(3.0).x, 2.0 + 1.0 - 1.0, 1e-15);  // held at -1 after t = 2
  EXPECT_NEAR(tr.velocity_at(0.25).x, 1.5, 1e-15);
}

}  // namespace
}  // namespace clod
