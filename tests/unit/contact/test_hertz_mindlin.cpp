#include "contact/hertz_mindlin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace clod {
namespace {

constexpr double kPi = std::numbers::pi;

/// A soil-like pair: E* = 1e8 Pa, G* = 4e7 Pa, R* = 2.5 mm, m* = 1 g.
HertzMindlinParams params(double restitution, double friction) {
  HertzMindlinParams p;
  p.e_star = 1.0e8;
  p.g_star = 4.0e7;
  p.damping = hertz_mindlin_damping(restitution);
  p.tangential_ratio = std::sqrt(4.0 * p.g_star / p.e_star);
  p.friction = friction;
  return p;
}

ContactKinematics kinematics(const Vec3& normal, double overlap, const Vec3& velocity) {
  return {normal, overlap, 2.5e-3, 1.0e-3, velocity};
}

double elastic_normal(const HertzMindlinParams& p, double r_eff, double overlap) {
  return 4.0 / 3.0 * p.e_star * std::sqrt(r_eff) * std::pow(overlap, 1.5);
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(HertzMindlin, NormalForceAtRestIsHertz) {
  const HertzMindlinParams p = params(0.5, 0.3);
  const Vec3 n = normalized(Vec3{0.2, -0.5, 1.0});
  for (double overlap : {1e-9, 1e-7, 1e-5, 2e-4}) {
    SCOPED_TRACE(overlap);
    Vec3 xi;
    const ContactForce f = hertz_mindlin(p, kinematics(n, overlap, {}), 1e-6, xi);
    const double expected = elastic_normal(p, 2.5e-3, overlap);
    EXPECT_NEAR(f.normal_elastic, expected, 1e-12 * expected);
    expect_vec_near(f.force, expected * n, 1e-12 * expected);
    EXPECT_EQ(xi, Vec3{});  // no tangential motion, no spring
  }
}

TEST(HertzMindlin, DampingFactorFromRestitution) {
  for (double e : {0.01, 0.1, 0.336, 0.5, 0.9, 0.999}) {
    SCOPED_TRACE(e);
    const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi);
    EXPECT_LT(beta, 0.0);
    EXPECT_NEAR(hertz_mindlin_damping(e), -2.0 * std::sqrt(5.0 / 6.0) * beta, 1e-15);
  }
  // Independent values (computed by hand): e = 0.5 -> beta = -0.2154537...
  EXPECT_NEAR(hertz_mindlin_damping(0.5), 2.0 * std::sqrt(5.0 / 6.0) * 0.21545376, 1e-8);
  EXPECT_EQ(hertz_mindlin_damping(1.0), 0.0);
  EXPECT_GT(hertz_mindlin_damping(0.1), hertz_mindlin_damping(0.5));
}

TEST(HertzMindlin, NormalDampingOpposesNormalVelocity) {
  const HertzMindlinParams p = params(0.3, 0.3);
  const Vec3 n{0, 0, 1};
  const double overlap = 1e-5;
  const double fe = elastic_normal(p, 2.5e-3, overlap);
  const double s_n = 2.0 * p.e_star * std::sqrt(2.5e-3 * overlap);
  for (double vn : {-2.0, -0.1, 0.1, 2.0}) {
    SCOPED_TRACE(vn);
    Vec3 xi;
    const ContactForce f = hertz_mindlin(p, kinematics(n, overlap, vn * n), 1e-6, xi);
    const double expected = fe - p.damping * std::sqrt(s_n * 1.0e-3) * vn;
    EXPECT_NEAR(f.force.z, expected, 1e-12 * std::fabs(expected));
    EXPECT_NEAR(f.normal_elastic, fe, 1e-12 * fe);
    // Approaching (vn < 0): the damping pushes apart; separating: it pulls together.
    EXPECT_GT((f.force.z - fe) * -vn, 0.0);
  }
}

TEST(HertzMindlin, TangentialSpringAccumulatesTangentialDisplacement) {
  const HertzMindlinParams p = params(0.5, 1e6);  // friction large: never slides
  const Vec3 n{0, 0, 1};
  const Vec3 vt{0.01, -0.02, 0.0};
  const Vec3 v = vt + Vec3{0, 0, -0.05};  // the normal part must not enter the spring
  const double dt = 1e-6, overlap = 1e-5;
  Vec3 xi;
  ContactForce f;
  for (int k = 1; k <= 5; ++k) {
    f = hertz_mindlin(p, kinematics(n, overlap, v), dt, xi);
    expect_vec_near(xi, vt * (k * dt), 1e-20);
  }
  const double root = std::sqrt(2.5e-3 * overlap);
  const double s_t = 8.0 * p.g_star * root;
  const double s_n = 2.0 * p.e_star * root;
  // F_t = -S_t xi - 2 sqrt(5/6) beta sqrt(S_t m*) v_t, with the EDEM damping on the tangent.
  const Vec3 ft_expected = -s_t * xi - (p.damping * std::sqrt(s_t * 1e-3)) * vt;
  const Vec3 ft = f.force - dot(f.force, n) * n;
  expect_vec_near(ft, ft_expected, 1e-12 * norm(ft_expected));
  EXPECT_NEAR(dot(f.force, n),
              elastic_normal(p, 2.5e-3, overlap) + p.damping * std::sqrt(s_n * 1e-3) * 0.05, 1e-9);
  // history_dt = 0 (set-up evaluation) leaves the spring where it is.
  const Vec3 before = xi;
  hertz_mindlin(p, kinematics(n, overlap, v), 0.0, xi);
  expect_vec_near(xi, before, 1e-22);
}

TEST(HertzMindlin, SpringIsRotatedIntoTheNewTangentPlaneKeepingItsLength) {
  const HertzMindlinParams p = params(0.5, 1e6);
  for (double theta : {1e-3, 0.1, 0.7, 1.4}) {
    SCOPED_TRACE(theta);
    Vec3 xi{2e-7, 0, 0};  // built up while n was +z
    const Vec3 n{std::sin(theta), 0.0, std::cos(theta)};
    hertz_mindlin(p, kinematics(n, 1e-5, {}), 1e-6, xi);
    EXPECT_NEAR(dot(xi, n), 0.0, 1e-22);
    EXPECT_NEAR(norm(xi), 2e-7, 1e-21);
    expect_vec_near(xi, Vec3{std::cos(theta), 0.0, -std::sin(theta)} * 2e-7, 1e-21);
  }
  // A spring along the new normal has no tangential part left: it is dropped.
  Vec3 xi{0, 0, 3e-7};
  hertz_mindlin(p, kinematics({0, 0, 1}, 1e-5, {}), 1e-6, xi);
  EXPECT_EQ(xi, Vec3{});
}

TEST(HertzMindlin, CoulombCapInSlidingResetsTheSpringWithoutDamping) {
  const double mu = 0.3;
  const HertzMindlinParams p = params(0.2, mu);
  const Vec3 n{0, 0, 1};
  const double overlap = 1e-5, dt = 1e-5;
  const double fe = elastic_normal(p, 2.5e-3, overlap);
  const double s_t = 8.0 * p.g_star * std::sqrt(2.5e-3 * overlap);
  const Vec3 dir = normalized(Vec3{1.0, 2.0, 0.0});
  // Fast tangential motion plus an approach: the cap is on the *elastic* normal force.
  for (double speed : {1.0, 10.0}) {
    SCOPED_TRACE(speed);
    Vec3 xi;
    const ContactForce f = hertz_mindlin(p, kinematics(n, overlap, speed * dir - 0.5 * n), dt, xi);
    ASSERT_GT(s_t * speed * dt, mu * fe);  // the elastic trial is beyond the cone
    const Vec3 ft = f.force - dot(f.force, n) * n;
    EXPECT_NEAR(norm(ft), mu * fe, 1e-12 * mu * fe);
    // No tangential damping: the force is exactly on the cone, opposite the slip, for any speed.
    expect_vec_near(ft, -mu * fe * dir, 1e-12 * mu * fe);
    expect_vec_near(xi, ft * (-1.0 / s_t), 1e-12 * norm(xi));
    EXPECT_NEAR(norm(xi) * s_t, mu * fe, 1e-12 * mu * fe);
  }
  // After the reset a reversal of the slip unloads the spring elastically (no sticking at the cap).
  Vec3 xi;
  hertz_mindlin(p, kinematics(n, overlap, 10.0 * dir), dt, xi);
  const Vec3 xi_cap = xi;
  const ContactForce back = hertz_mindlin(p, kinematics(n, overlap, -1e-3 * dir), dt, xi);
  expect_vec_near(xi, xi_cap - 1e-3 * dt * dir, 1e-20);
  const Vec3 ft = back.force - dot(back.force, n) * n;
  EXPECT_LT(norm(ft), mu * fe);
}

TEST(HertzMindlin, ClampTensionForbidsAttraction) {
  HertzMindlinParams p = params(0.1, 0.3);
  const Vec3 n{0, 0, 1};
  const Vec3 separating = 5.0 * n;  // fast separation at a small overlap: damping wins
  Vec3 xi;
  const ContactForce free = hertz_mindlin(p, kinematics(n, 1e-8, separating), 1e-6, xi);
  EXPECT_LT(free.force.z, 0.0);
  p.clamp_tension = true;
  xi = {};
  const ContactForce clamped = hertz_mindlin(p, kinematics(n, 1e-8, separating), 1e-6, xi);
  EXPECT_EQ(clamped.force.z, 0.0);
  EXPECT_GT(clamped.normal_elastic, 0.0);
  // The clamp leaves a compressive force alone.
  xi = {};
  const ContactForce pushing = hertz_mindlin(p, kinematics(n, 1e-5, -1.0 * n), 1e-6, xi);
  p.clamp_tension = false;
  xi = {};
  EXPECT_EQ(pushing.force.z, hertz_mindlin(p, kinematics(n, 1e-5, -1.0 * n), 1e-6, xi).force.z);
}

TEST(HertzMindlin, NormalEnergyIsTheIntegralOfTheElasticForce) {
  const HertzMindlinParams p = params(0.5, 0.3);
  const double r_eff = 2.5e-3, delta = 3e-5;
  // Composite Simpson on F_ne(s) over [0, delta], written with s = delta u^2 so that the
  // integrand 2 delta u F_ne(delta u^2) is smooth (a polynomial in u).
  const int m = 2000;
  auto g = [&](double u) { return 2.0 * delta * u * elastic_normal(p, r_eff, delta * u * u); };
  double sum = g(0.0) + g(1.0);
  for (int k = 1; k < m; ++k) sum += (k % 2 ? 4.0 : 2.0) * g(static_cast<double>(k) / m);
  const double integral = sum / (3.0 * m);
  const double energy = hertz_normal_energy(p.e_star, r_eff, delta);
  EXPECT_NEAR(energy, integral, 1e-10 * integral);
  // And its derivative is the force law the contact uses.
  const double h = 1e-4 * delta;
  Vec3 xi;
  const double fe = hertz_mindlin(p, kinematics({0, 0, 1}, delta, {}), 0.0, xi).normal_elastic;
  const double dedd = (hertz_normal_energy(p.e_star, r_eff, delta + h) -
                       hertz_normal_energy(p.e_star, r_eff, delta - h)) /
                      (2.0 * h);
  EXPECT_NEAR(dedd, fe, 1e-7 * fe);
}

/// Two spheres meeting head-on, integrated in the test with RK4 on the overlap, the law giving
/// the force: the rebound speed over the impact speed.
double achieved_restitution(double e, bool clamp, double impact_speed) {
  HertzMindlinParams p = params(e, 0.0);
  p.clamp_tension = clamp;
  const double m_eff = 1e-3, r_eff = 2.5e-3;
  const Vec3 n{0, 0, 1};
  auto accel = [&](double overlap, double vn) {
    if (overlap <= 0.0) return 0.0;
    Vec3 xi;
    const ContactForce f = hertz_mindlin(p, {n, overlap, r_eff, m_eff, vn * n}, 0.0, xi);
    return f.force.z / m_eff;  // d(v_i - v_j)/dt = F (1/m_i + 1/m_j)
  };
  const double t_contact =
      2.87 * std::pow(m_eff * m_eff / (r_eff * p.e_star * p.e_star * impact_speed), 0.2);
  const double h = t_contact / 20000.0;
  double overlap = 0.0, vn = -impact_speed;  // d(overlap)/dt = -v_n
  for (int step = 0; step < 1000000; ++step) {
    const double k1x = -vn, k1v = accel(overlap, vn);
    const double k2x = -(vn + 0.5 * h * k1v),
                 k2v = accel(overlap + 0.5 * h * k1x, vn + 0.5 * h * k1v);
    const double k3x = -(vn + 0.5 * h * k2v),
                 k3v = accel(overlap + 0.5 * h * k2x, vn + 0.5 * h * k2v);
    const double k4x = -(vn + h * k3v), k4v = accel(overlap + h * k3x, vn + h * k3v);
    overlap += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    vn += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (step > 0 && overlap <= 0.0) return vn / impact_speed;
  }
  return -1.0;
}

TEST(HertzMindlin, HeadOnImpactReproducesTheRestitution) {
  for (double e : {0.1, 0.5, 0.9}) {
    for (double speed : {0.1, 3.0}) {
      SCOPED_TRACE(testing::Message() << "e = " << e << ", v = " << speed);
      EXPECT_NEAR(achieved_restitution(e, false, speed), e, 1e-3);
    }
  }
}

TEST(HertzMindlin, ClampTensionRaisesTheAchievedRestitution) {
  // MODELS.md section 1: with the clamp, e_in 0.5 gives 0.550.
  EXPECT_NEAR(achieved_restitution(0.5, true, 1.0), 0.550, 1e-3);
}

}  // namespace
}  // namespace clod
