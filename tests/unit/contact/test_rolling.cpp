#include "contact/rolling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clod {
namespace {

TEST(Spin, DirectionAndRate) {
  const Spin s = spin_of({0.0, 3.0, -4.0});
  EXPECT_DOUBLE_EQ(s.rate, 5.0);
  EXPECT_DOUBLE_EQ(s.direction.y, 0.6);
  EXPECT_DOUBLE_EQ(s.direction.z, -0.8);
  const Spin none = spin_of({});
  EXPECT_EQ(none.rate, 0.0);
  EXPECT_EQ(none.direction, Vec3{});
}

TEST(RollingStandard, MagnitudeAndDirection) {
  const double mu_r = 0.417, fn = 2.5, lever = 1.9e-3;
  const Vec3 w{1.0, -2.0, 0.5};
  const Vec3 tau = rolling_standard(mu_r, fn, lever, spin_of(w));
  const double expected = mu_r * fn * lever;
  EXPECT_NEAR(norm(tau), expected, 1e-15 * expected);
  // Opposes the body's own spin: tau = -|tau| w / |w|.
  const Vec3 dir = w / norm(w);
  EXPECT_NEAR(tau.x, -expected * dir.x, 1e-15 * expected);
  EXPECT_NEAR(tau.y, -expected * dir.y, 1e-15 * expected);
  EXPECT_NEAR(tau.z, -expected * dir.z, 1e-15 * expected);
  // The magnitude does not depend on how fast the body spins.
  EXPECT_NEAR(norm(rolling_standard(mu_r, fn, lever, spin_of(1e-6 * w))), expected,
              1e-15 * expected);
}

TEST(RollingStandard, ZeroWithoutSpin) {
  EXPECT_EQ(rolling_standard(0.4, 10.0, 1e-3, spin_of({})), Vec3{});
  EXPECT_EQ(rolling_standard(0.4, 10.0, 1e-3, spin_of({}), 1e6, 1e-6), Vec3{});
}

TEST(RollingStandard, LimiterCapsAtTheTorqueThatStopsTheSpinInOneStep) {
  const double mu_r = 0.5, fn = 4.0, lever = 2e-3;  // free torque 4e-3 N m
  const double inertia = 1e-9, dt = 1e-5;
  const Vec3 w{0.0, 0.0, 2.0};
  // I |w| / dt = 1e-9 * 2 / 1e-5 = 2e-4 N m < 4e-3: capped.
  const Vec3 capped = rolling_standard(mu_r, fn, lever, spin_of(w), 1.0 / inertia, dt);
  EXPECT_NEAR(capped.z, -inertia * 2.0 / dt, 1e-15);
  EXPECT_EQ(capped.x, 0.0);
  // A torque below the cap is unchanged.
  const Vec3 fast{0.0, 0.0, 1000.0};  // cap 0.1 N m
  const Vec3 free = rolling_standard(mu_r, fn, lever, spin_of(fast), 1.0 / inertia, dt);
  EXPECT_NEAR(free.z, -mu_r * fn * lever, 1e-15);
  // limit_dt = 0: the limiter is off.
  EXPECT_NEAR(rolling_standard(mu_r, fn, lever, spin_of(w), 1.0 / inertia, 0.0).z,
              -mu_r * fn * lever, 1e-15);
  // The capped torque applied for dt brings |w| exactly to zero (not past it).
  const double w_after = w.z + capped.z / inertia * dt;
  EXPECT_NEAR(w_after, 0.0, 1e-12);
}

}  // namespace
}  // namespace clod

namespace clod {
namespace {

TEST(RollingEpsd, ElasticSpringWithDashpotThenCap) {
  const double mu_r = 0.3, eta = 0.3, k_n = 2.0e4, r = 5e-3, fn = 1.0, i_r = 1e-7, dt = 1e-5;
  const Vec3 n{0, 0, 1};
  const double k_r = 2.25 * k_n * mu_r * mu_r * r * r;
  // Elastic: one step of w_r = (0, 2, 0) (the twist part along n is dropped).
  Vec3 spring;
  const Vec3 w{0, 2, 5};
  const Vec3 t = rolling_epsd(mu_r, eta, k_n, r, fn, i_r, n, w, dt, spring);
  EXPECT_DOUBLE_EQ(spring.y, -k_r * 2.0 * dt);
  EXPECT_EQ(spring.x, 0.0);
  EXPECT_EQ(spring.z, 0.0);
  EXPECT_DOUBLE_EQ(t.y, -k_r * 2.0 * dt - eta * 2.0 * std::sqrt(i_r * k_r) * 2.0);
  // Keep rolling: the spring grows until the cap mu_r R* F_n, then holds there without dashpot.
  Vec3 last;
  for (int k = 0; k < 100000; ++k)
    last = rolling_epsd(mu_r, eta, k_n, r, fn, i_r, n, w, dt, spring);
  EXPECT_DOUBLE_EQ(norm(last), mu_r * r * fn);
  EXPECT_LT(last.y, 0.0);
  EXPECT_DOUBLE_EQ(norm(spring), mu_r * r * fn);
}

TEST(RollingEpsd, SpringTurnsIntoTheNewTangentPlaneKeepingItsLength) {
  Vec3 spring{1e-4, 0, 0};
  const Vec3 n = normalized(Vec3{1, 0, 1});
  rolling_epsd(0.3, 0.0, 1.0, 1e-3, 1e9, 1.0, n, Vec3{}, 1e-5, spring);
  EXPECT_NEAR(dot(spring, n), 0.0, 1e-19);
  EXPECT_DOUBLE_EQ(norm(spring), 1e-4);
}

}  // namespace
}  // namespace clod
