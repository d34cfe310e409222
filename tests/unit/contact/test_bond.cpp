#include "contact/bond.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace clod {
namespace {

constexpr double kPi = std::numbers::pi;

BondParams straw() {
  BondParams p;
  p.normal_stiffness = 9.361e7;
  p.shear_stiffness = 9.845e7;
  p.critical_normal_stress = 1.0e8;
  p.critical_shear_stress = 1.0e8;
  return p;
}

BondKinematics at_rest() {
  BondKinematics k;
  k.normal = {1, 0, 0};
  k.lever_i = k.lever_j = 1.0e-3;
  return k;
}

TEST(BondSection, AreaAndMoments) {
  const BondSection s = bond_section(2.0e-3);
  EXPECT_DOUBLE_EQ(s.area, kPi * 4.0e-6);
  EXPECT_DOUBLE_EQ(s.inertia, kPi * 16.0e-12 / 4.0);
  EXPECT_DOUBLE_EQ(s.polar, 2.0 * s.inertia);
  BondParams p = straw();
  p.radius_scale = 0.5;
  EXPECT_DOUBLE_EQ(bond_radius(p, 1.0e-3, 3.0e-3), 0.5e-3);  // scale x min(R_i, R_j)
  p.radius = 0.8e-3;
  EXPECT_DOUBLE_EQ(bond_radius(p, 1.0e-3, 3.0e-3), 0.8e-3);  // absolute wins
}

TEST(FollowBond, KeepsLengthAndTangency) {
  const Vec3 from = normalized(Vec3{1, 0.2, -0.1});
  const Vec3 to = normalized(Vec3{0.9, 0.35, 0.05});
  Vec3 v = cross(from, Vec3{0, 0, 1});  // in the plane normal to `from`
  v = v * (3.0 / norm(v));
  for (double twist : {0.0, 0.01, -0.3}) {
    const Vec3 r = follow_bond(v, from, to, twist);
    EXPECT_NEAR(norm(r), 3.0, 1e-14);
    EXPECT_NEAR(dot(r, to), 0.0, 1e-14);
  }
  // No change of axis and no twist: the vector is unchanged; a twist of pi/2 turns it about `to`.
  EXPECT_NEAR(norm(follow_bond(v, from, from, 0.0) - v), 0.0, 1e-15);
  const Vec3 q = follow_bond(v, from, from, kPi / 2);
  EXPECT_NEAR(dot(q, v), 0.0, 1e-13);
  EXPECT_NEAR(norm(q - cross(from, v)), 0.0, 1e-13);
}

TEST(BondUpdate, AxialIncrementsAreLinear) {
  const BondParams p = straw();
  const BondSection s = bond_section(1.0e-3);
  BondKinematics k = at_rest();
  k.vi = {1.0e-3, 0, 0};  // i moves away from j along the normal: tension
  BondLoads loads;
  loads.normal = k.normal;
  const double dt = 1.0e-6;
  BondResult r;
  for (int n = 0; n < 1000; ++n) r = bond_update(p, s, k, dt, loads);
  const double stretch = 1.0e-3 * dt * 1000;
  EXPECT_NEAR(loads.fn, -p.normal_stiffness * s.area * stretch,
              1e-12 * p.normal_stiffness * s.area * stretch);
  EXPECT_NEAR(r.force.x, loads.fn, 1e-18);
  EXPECT_NEAR(r.sigma, p.normal_stiffness * stretch, 1e-9 * p.normal_stiffness * stretch);
  EXPECT_EQ(bond_breakage(p, r), BondEnd::intact);
  EXPECT_DOUBLE_EQ(r.tau, 0.0);
}

TEST(BondUpdate, BendingMomentIsSnITheta) {
  // Opposite spins about z: pure bending, no motion of the contact point, no shear.
  const BondParams p = straw();
  const BondSection s = bond_section(1.0e-3);
  BondKinematics k = at_rest();
  k.wi = {0, 0, 0.5};
  k.wj = {0, 0, -0.5};
  BondLoads loads;
  loads.normal = k.normal;
  const double dt = 1.0e-6;
  BondResult r;
  for (int n = 0; n < 2000; ++n) r = bond_update(p, s, k, dt, loads);
  const double theta = 1.0 * dt * 2000;  // relative rotation
  EXPECT_NEAR(loads.mt.z, -p.normal_stiffness * s.inertia * theta, 1e-12);
  EXPECT_NEAR(norm(loads.ft), 0.0, 1e-20);
  EXPECT_NEAR(r.torque_i.z, loads.mt.z, 1e-18);
  EXPECT_NEAR(r.torque_j.z, -loads.mt.z, 1e-18);
  EXPECT_NEAR(r.sigma, p.normal_stiffness * theta * s.radius, 1e-6);
}

TEST(BondUpdate, TwistAndShearWithRotationTerm) {
  const BondParams p = straw();
  const BondSection s = bond_section(1.0e-3);
  // Twist: opposite spins about the axis.
  BondKinematics k = at_rest();
  k.wi = {0.5, 0, 0};
  k.wj = {-0.5, 0, 0};
  BondLoads loads;
  loads.normal = k.normal;
  bond_update(p, s, k, 1.0e-6, loads);
  EXPECT_NEAR(loads.mn, -p.shear_stiffness * s.polar * 1.0e-6, 1e-20);
  // Both spinning the same way about z: the contact point of i moves by -w x (a n) = -a w e_y,
  // that of j by +c w e_y; the relative tangential velocity is -(a + c) w e_y: shear.
  k = at_rest();
  k.wi = k.wj = {0, 0, 1.0};
  loads = BondLoads{};
  loads.normal = k.normal;
  bond_update(p, s, k, 1.0e-6, loads);
  EXPECT_NEAR(loads.ft.y, p.shear_stiffness * s.area * 2.0e-3 * 1.0e-6, 1e-15);
  EXPECT_NEAR(norm(loads.mt), 0.0, 1e-20);
}

TEST(BondUpdate, RigidRotationCarriesTheStoredLoads) {
  // A loaded bond whose pair turns rigidly: the stored shear force turns with it, its length kept.
  const BondParams p = straw();
  const BondSection s = bond_section(1.0e-3);
  BondLoads loads;
  loads.normal = {1, 0, 0};
  loads.ft = {0, 0.01, 0};
  BondKinematics k = at_rest();
  const double angle = 1.0e-3;
  k.normal = {std::cos(angle), std::sin(angle), 0};
  bond_update(p, s, k, 0.0, loads);
  EXPECT_NEAR(norm(loads.ft), 0.01, 1e-15);
  EXPECT_NEAR(dot(loads.ft, k.normal), 0.0, 1e-15);
  EXPECT_NEAR(loads.ft.x, -0.01 * std::sin(angle), 1e-15);
}

TEST(BondBreakage, CriteriaAndCompression) {
  BondParams p = straw();
  p.critical_normal_stress = 1.0e4;
  p.critical_shear_stress = 2.0e4;
  BondResult r;
  r.sigma = 0.99e4;
  EXPECT_EQ(bond_breakage(p, r), BondEnd::intact);
  r.sigma = 1.0e4;
  EXPECT_EQ(bond_breakage(p, r), BondEnd::tension);
  r.sigma = -1.0e9;  // deep compression never breaks in tension
  EXPECT_EQ(bond_breakage(p, r), BondEnd::intact);
  r.tau = 2.0e4;
  EXPECT_EQ(bond_breakage(p, r), BondEnd::shear);
}

TEST(BondReport, StiffnessesAndStep) {
  const BondParams p = straw();
  const BondReport rep = bond_report(p, 1.0e-3, 470.0);
  EXPECT_NEAR(rep.k_n, 9.361e7 * kPi * 1e-6, 1e-9);
  EXPECT_NEAR(rep.k_b, 9.361e7 * kPi * 1e-12 / 4, 1e-15);
  EXPECT_NEAR(rep.tensile_force, 1.0e8 * kPi * 1e-6, 1e-6);
  // Shear with rotation dominates for these values: 2 / sqrt(7 k_t / m).
  const double m = 470.0 * 4.0 / 3.0 * kPi * 1e-9;
  EXPECT_NEAR(rep.critical_step, 2.0 / std::sqrt(7.0 * rep.k_t / m), 1e-12);
}

}  // namespace
}  // namespace clod
