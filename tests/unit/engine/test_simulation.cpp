#include "engine/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include "contact/pair_table.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

using test::add_ball;
using test::add_geometry;
using test::add_particle;
using test::one_material;
using test::ThreadCount;

constexpr double kPi = std::numbers::pi;

double sphere_mass(const Scenario& sc, double r) {
  return sc.materials[0].density * 4.0 / 3.0 * kPi * r * r * r;
}

void expect_vec_rel(const Vec3& a, const Vec3& b, double rel, double floor = 0.0) {
  const double scale = std::max(norm(b), floor);
  EXPECT_NEAR(a.x, b.x, rel * scale);
  EXPECT_NEAR(a.y, b.y, rel * scale);
  EXPECT_NEAR(a.z, b.z, rel * scale);
}

TEST(Simulation, FreeFallIsExact) {
  Scenario sc = one_material(0.5, 0.3);
  sc.simulation.time_step = 1e-4;
  const int ball = add_ball(sc, 0.01);
  const Vec3 x0{0.1, -0.2, 3.0}, v0{0.3, -0.2, 1.5}, w0{0.0, 2.0, -1.0};
  add_particle(sc, ball, x0, v0, w0);
  Simulation sim(sc);
  ASSERT_EQ(sim.dt(), 1e-4);
  const int steps = 2000;
  sim.run_steps(steps);
  const double t = steps * 1e-4;
  EXPECT_NEAR(sim.time(), t, 1e-15);
  EXPECT_EQ(sim.step_count(), steps);
  const Vec3 g = sc.simulation.gravity;
  // z = z0 + v0 t - g t^2 / 2 for every component (g = (0, 0, -9.81)).
  const Vec3 x_expected = x0 + v0 * t + g * (0.5 * t * t);
  const Vec3 x = sim.bodies().position[0];
  EXPECT_NEAR(x.x, x_expected.x, 1e-12 * std::fabs(x_expected.x));
  EXPECT_NEAR(x.y, x_expected.y, 1e-12 * std::fabs(x_expected.y));
  EXPECT_NEAR(x.z, x_expected.z, 1e-12 * std::fabs(x_expected.z));
  const Vec3 v = sim.bodies().velocity[0];
  const Vec3 v_expected = v0 + g * t;
  EXPECT_NEAR(v.x, v_expected.x, 1e-12 * std::fabs(v_expected.x));
  EXPECT_NEAR(v.y, v_expected.y, 1e-12 * std::fabs(v_expected.y));
  EXPECT_NEAR(v.z, v_expected.z, 1e-12 * std::fabs(v_expected.z));
  // No torque: the spin is constant and the orientation turns by w t.
  EXPECT_EQ(sim.bodies().angular_velocity[0], w0);
  const Quat q = sim.bodies().orientation[0];
  const Quat q_expected = from_rotation_vector(w0 * t);
  EXPECT_NEAR(q.w, q_expected.w, 1e-12);
  EXPECT_NEAR(q.x, q_expected.x, 1e-12);
  EXPECT_NEAR(q.y, q_expected.y, 1e-12);
  EXPECT_NEAR(q.z, q_expected.z, 1e-12);
  EXPECT_EQ(sim.contact_count(), 0);
}

TEST(Simulation, FreeSpheresTurnByTheirSpinInBlocksSlowAndFast) {
  // 70 free spheres, more than a block of kick_drift_spheres (64), every third turning 0.1 rad
  // a step (|w dt|^2 = 0.01, past the small-rotation series: the exact map) and the others
  // slowly (the block's vectorised series): each ends at exp(w t), within round-off of the steps.
  Scenario sc = one_material(0.5, 0.3);
  sc.simulation.time_step = 1e-4;
  sc.simulation.gravity = {0, 0, 0};
  const int ball = add_ball(sc, 0.01);
  std::vector<Vec3> spins;
  for (int k = 0; k < 70; ++k) {
    const double s = k % 3 == 0 ? 1000.0 : 1.0;
    spins.push_back(Vec3{0.5 * k - 10.0, 300.0, -200.0 + 3.0 * k} * (s / 360.0));
    add_particle(sc, ball, {0.05 * k, 0.0, 0.0}, {}, spins.back());
  }
  Simulation sim(sc);
  ASSERT_EQ(sim.dt(), 1e-4);
  const int steps = 1000;
  sim.run_steps(steps);
  ASSERT_EQ(sim.contact_count(), 0);
  const double t = steps * 1e-4;
  for (std::size_t b = 0; b < 70; ++b) {
    // Body b is sphere k of the scenario, which sits still at x = 0.05 k (the set-up's sort by
    // cell may renumber the bodies).
    const auto k = static_cast<std::size_t>(std::lround(sim.bodies().position[b].x / 0.05));
    ASSERT_LT(k, spins.size());
    ASSERT_EQ(sim.bodies().angular_velocity[b], spins[k]) << "sphere " << k;
    Quat q = sim.bodies().orientation[b];
    const Quat e = from_rotation_vector(spins[k] * t);
    if (q.w * e.w + q.x * e.x + q.y * e.y + q.z * e.z < 0.0) {  // q and -q: the same rotation
      q = {-q.w, -q.x, -q.y, -q.z};
    }
    EXPECT_NEAR(q.w, e.w, 1e-11) << "sphere " << k;
    EXPECT_NEAR(q.x, e.x, 1e-11) << "sphere " << k;
    EXPECT_NEAR(q.y, e.y, 1e-11) << "sphere " << k;
    EXPECT_NEAR(q.z, e.z, 1e-11) << "sphere " << k;
  }
}

TEST(Simulation, SphereOnAPlaneSettlesAtTheHertzOverlap) {
  Scenario sc = one_material(0.05, 0.3);  // heavily damped
  const double r = 0.01;
  const int ball = add_ball(sc, r);
  add_particle(sc, ball, {0.02, -0.01, r});  // touching, at rest
  add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  Simulation sim(sc);
  const double t_end = 0.3;
  sim.run_steps(static_cast<std::int64_t>(t_end / sim.dt()));
  const double m = sphere_mass(sc, r), g = 9.81;
  const double e_star = effective_youngs(sc.materials[0], sc.materials[0]);
  const double delta = std::pow(3.0 * m * g / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  const double overlap = r - sim.bodies().position[0].z;
  EXPECT_NEAR(overlap, delta, 1e-3 * delta);
  EXPECT_NEAR(sim.max_overlap(), delta, 1e-3 * delta);
  EXPECT_LT(norm(sim.bodies().velocity[0]), 1e-5);
  EXPECT_EQ(sim.contact_count(), 1);
  // The floor carries the weight.
  expect_vec_rel(sim.loads()[0].force, Vec3{0, 0, -m * g}, 1e-3);
  EXPECT_NEAR(sim.max_normal_force(), m * g, 1e-3 * m * g);
  // And it holds the elastic energy 8/15 E* sqrt(R) delta^(5/2).
  const double energy = 8.0 / 15.0 * e_star * std::sqrt(r) * std::pow(delta, 2.5);
  EXPECT_NEAR(sim.elastic_energy(), energy, 3e-3 * energy);
  // The step check: one sphere on one spring of tangent stiffness 2 E* sqrt(R delta), where the
  // bound is the sphere's exact frequency.
  const double ratio = sim.dt() * std::sqrt(2.0 * e_star * std::sqrt(r * delta) / m);
  EXPECT_NEAR(sim.step_ratio(), ratio, 1e-3 * ratio);
  EXPECT_EQ(sim.check_step(0.9 * ratio).kind, HealthIssue::Kind::stiff_step);
  EXPECT_EQ(sim.check_step(0.9 * ratio).body_id, sim.bodies().id[0]);
  EXPECT_FALSE(sim.check_step(1.1 * ratio));
}

TEST(Simulation, StepRatioOfTwoPressedSpheresIsTheirFrequency) {
  // Two equal spheres pressed together, no gravity: the normal mode has k / m* = 2 k / m, which
  // is also each body's Gershgorin row (2 k over m): the bound is exact.
  Scenario sc = one_material(0.5, 0.3);
  sc.simulation.gravity = {0, 0, 0};
  const double r = 0.01, delta = 2e-4;
  const int ball = add_ball(sc, r);
  add_particle(sc, ball, {0, 0, 0});
  add_particle(sc, ball, {2.0 * r - delta, 0, 0});
  Simulation sim(sc);
  sim.step();
  const double d = sim.max_overlap();
  ASSERT_NEAR(d, delta, 0.05 * delta);
  const double e_star = effective_youngs(sc.materials[0], sc.materials[0]);
  const double k = 2.0 * e_star * std::sqrt(0.5 * r * d);
  const double ratio = sim.dt() * std::sqrt(2.0 * k / sphere_mass(sc, r));
  EXPECT_NEAR(sim.step_ratio(), ratio, 1e-9 * ratio);
}

/// Two spheres in an oblique collision with spin, no gravity.
Scenario oblique_collision(double restitution, double friction, double rolling_friction) {
  Scenario sc = one_material(restitution, friction, rolling_friction);
  sc.simulation.gravity = {0, 0, 0};
  sc.simulation.time_step = 1e-5;
  const int big = add_ball(sc, 0.01, "big");
  const int small = add_ball(sc, 0.006, "small");
  add_particle(sc, big, {0.0, 0.0, 0.0}, {0.8, 0.1, 0.0}, {0.0, 0.0, 30.0});
  add_particle(sc, small, {0.03, 0.008, 0.001}, {-1.2, 0.0, 0.2}, {10.0, -5.0, 0.0});
  return sc;
}

Vec3 momentum(const Simulation& sim) {
  Vec3 p;
  for (std::size_t b = 0; b < sim.bodies().size(); ++b)
    p += sim.bodies().mass[b] * sim.bodies().velocity[b];
  return p;
}

Vec3 angular_momentum(const Simulation& sim) {
  const BodyStore& b = sim.bodies();
  Vec3 l;
  for (std::size_t k = 0; k < b.size(); ++k) {
    l +=
        cross(b.position[k], b.mass[k] * b.velocity[k]) + cmul(b.inertia[k], b.angular_velocity[k]);
  }
  return l;
}

TEST(Simulation, CollisionConservesMomentum) {
  Simulation sim(oblique_collision(0.4, 0.5, 0.1));
  const Vec3 p0 = momentum(sim);
  double scale = 0.0;
  for (std::size_t b = 0; b < 2; ++b)
    scale += sim.bodies().mass[b] * norm(sim.bodies().velocity[b]);
  std::int64_t contact_steps = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    contact_steps += sim.contact_count();
  }
  ASSERT_GT(contact_steps, 10) << "the spheres were meant to collide";
  EXPECT_EQ(sim.contact_count(), 0) << "and to separate again";
  const Vec3 p1 = momentum(sim);
  EXPECT_NEAR(p1.x, p0.x, 1e-13 * scale);
  EXPECT_NEAR(p1.y, p0.y, 1e-13 * scale);
  EXPECT_NEAR(p1.z, p0.z, 1e-13 * scale);
  // The collision did change the velocities.
  EXPECT_GT(std::fabs(sim.bodies().velocity[0].x - 0.8), 0.1);
}

TEST(Simulation, CollisionWithoutRollingResistanceConservesAngularMomentum) {
  // Contact forces act at one contact point, equal and opposite: L = sum x x m v + I w is
  // conserved (standard rolling resistance is not equal and opposite, so it is off here).
  Simulation sim(oblique_collision(0.4, 0.5, 0.0));
  const Vec3 l0 = angular_momentum(sim);
  double scale = 0.0;
  for (std::size_t b = 0; b < 2; ++b) {
    const BodyStore& s = sim.bodies();
    scale += norm(s.position[b]) * s.mass[b] * norm(s.velocity[b]) +
             norm(cmul(s.inertia[b], s.angular_velocity[b]));
  }
  std::int64_t contact_steps = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    contact_steps += sim.contact_count();
  }
  ASSERT_GT(contact_steps, 10);
  const Vec3 l1 = angular_momentum(sim);
  EXPECT_NEAR(l1.x, l0.x, 1e-10 * scale);
  EXPECT_NEAR(l1.y, l0.y, 1e-10 * scale);
  EXPECT_NEAR(l1.z, l0.z, 1e-10 * scale);
  // Friction did exchange spin.
  EXPECT_GT(std::fabs(sim.bodies().angular_velocity[0].z - 30.0), 0.1);
}

/// Head-on collision of equal spheres along x, no friction, no gravity.
double head_on_restitution(double e) {
  Scenario sc = one_material(e, 0.0);
  sc.simulation.gravity = {0, 0, 0};
  sc.simulation.time_step = 2e-6;  // about 1000 steps per contact
  const int ball = add_ball(sc, 0.01);
  add_particle(sc, ball, {0.0, 0.0, 0.0}, {0.5, 0.0, 0.0});
  add_particle(sc, ball, {0.0202, 0.0, 0.0}, {-0.5, 0.0, 0.0});
  Simulation sim(sc);
  for (int k = 0; k < 20000 && (k < 1000 || sim.contact_count() > 0); ++k) sim.step();
  EXPECT_EQ(sim.contact_count(), 0);
  const double v_rel = sim.bodies().velocity[1].x - sim.bodies().velocity[0].x;
  return v_rel / 1.0;  // (v_j - v_i) after over (v_i - v_j) before
}

TEST(Simulation, HeadOnCollisionGivesTheRestitution) {
  for (double e : {0.2, 0.6, 1.0}) {
    SCOPED_TRACE(e);
    EXPECT_NEAR(head_on_restitution(e), e, 3e-3);
  }
}

/// A sphere resting on a plane at its Hertz overlap, launched along x without spin.
Scenario sliding_sphere(double friction, double v0) {
  Scenario sc = one_material(0.2, friction);
  const double r = 0.01;
  const int ball = add_ball(sc, r);
  const double m = sphere_mass(sc, r);
  const double e_star = effective_youngs(sc.materials[0], sc.materials[0]);
  const double delta = std::pow(3.0 * m * 9.81 / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  add_particle(sc, ball, {0, 0, r - delta}, {v0, 0, 0});
  add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  return sc;
}

TEST(Simulation, SlidingSphereEndsRollingAtFiveSevenths) {
  // Friction decelerates the sliding sphere at mu g and spins it up; rolling starts at
  // v = 5/7 v0, after 2 v0 / (7 mu g) = 0.097 s.
  const double mu = 0.3, v0 = 1.0, r = 0.01;
  Simulation sim(sliding_sphere(mu, v0));
  sim.run_steps(static_cast<std::int64_t>(0.01 / sim.dt()));
  const double t1 = sim.time(), v1 = sim.bodies().velocity[0].x,
               w1 = sim.bodies().angular_velocity[0].y;
  sim.run_steps(static_cast<std::int64_t>(0.04 / sim.dt()));
  const double t2 = sim.time(), v2 = sim.bodies().velocity[0].x,
               w2 = sim.bodies().angular_velocity[0].y;
  EXPECT_NEAR((v1 - v2) / (t2 - t1), mu * 9.81, 1e-3 * mu * 9.81) << "Coulomb deceleration";
  // I dw/dt = mu m g r: dw/dt = 5 mu g / (2 r).
  EXPECT_NEAR((w2 - w1) / (t2 - t1), 2.5 * mu * 9.81 / r, 2e-3 * 2.5 * mu * 9.81 / r);
  sim.run_steps(static_cast<std::int64_t>(0.15 / sim.dt()));
  const Vec3 v = sim.bodies().velocity[0], w = sim.bodies().angular_velocity[0];
  EXPECT_NEAR(v.x, 5.0 / 7.0 * v0, 0.01 * v0);
  EXPECT_NEAR(w.y * r, v.x, 1e-3 * v0) << "rolling without slip";
  EXPECT_NEAR(v.y, 0.0, 1e-9);
}

// The forces of the set-up evaluation drive the first half kick: a contact that slides from the
// start must already be on its Coulomb cone (with the springs at zero, the tangential damping
// alone would be 190 times mu m g here).
TEST(Simulation, FirstStepOfASlidingContactRespectsCoulomb) {
  const double mu = 0.3, v0 = 1.0;
  Simulation sim(sliding_sphere(mu, v0));
  const double m = sim.bodies().mass[0];
  const Vec3 f = sim.bodies().force[0];
  EXPECT_LE(std::hypot(f.x, f.y), mu * f.z * (1.0 + 1e-9)) << "set-up force outside the cone";
  sim.step();
  EXPECT_LE(v0 - sim.bodies().velocity[0].x, mu * 9.81 * sim.dt() * 1.01) << "m = " << m;
}

TEST(Simulation, RollingResistanceDeceleratesARollingSphere) {
  // Rolling on a plane with standard rolling resistance: (m + I/R^2) dv/dt = -mu_r m g,
  // so dv/dt = -5/7 mu_r g.
  const double mu_r = 0.05, r = 0.01, v0 = 0.5;
  Scenario sc = one_material(0.2, 0.5, mu_r);
  const int ball = add_ball(sc, r);
  const double m = sphere_mass(sc, r);
  const double e_star = effective_youngs(sc.materials[0], sc.materials[0]);
  const double delta = std::pow(3.0 * m * 9.81 / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  add_particle(sc, ball, {0, 0, r - delta}, {v0, 0, 0}, {0, v0 / (r - delta), 0});
  add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  Simulation sim(sc);
  sim.run_steps(static_cast<std::int64_t>(0.05 / sim.dt()));
  const double t1 = sim.time(), v1 = sim.bodies().velocity[0].x;
  sim.run_steps(static_cast<std::int64_t>(0.4 / sim.dt()));
  const double t2 = sim.time(), v2 = sim.bodies().velocity[0].x;
  ASSERT_GT(v2, 0.1) << "still rolling";
  const double decel = (v1 - v2) / (t2 - t1);
  EXPECT_NEAR(decel, 5.0 / 7.0 * mu_r * 9.81, 0.02 * 5.0 / 7.0 * mu_r * 9.81);
}

TEST(Simulation, KineticEnergyIncludesRotation) {
  Scenario sc = one_material(0.5, 0.3);
  sc.simulation.gravity = {0, 0, 0};
  const double r = 0.01;
  const int ball = add_ball(sc, r);
  const Vec3 v{0.3, -0.4, 1.2}, w{5.0, -3.0, 7.0};
  add_particle(sc, ball, {0, 0, 0}, v, w);
  sc.particles[0].orientation = normalized(Quat{0.9, 0.1, -0.3, 0.2});
  add_particle(sc, ball, {1, 0, 0}, {}, {0, 0, 100.0});  // spinning in place
  Simulation sim(sc);
  const double m = sphere_mass(sc, r), inertia = 0.4 * m * r * r;
  const double expected = 0.5 * m * norm2(v) + 0.5 * inertia * norm2(w) + 0.5 * inertia * 1e4;
  EXPECT_NEAR(sim.kinetic_energy(), expected, 1e-12 * expected);
  sim.run_steps(100);  // free motion: unchanged
  EXPECT_NEAR(sim.kinetic_energy(), expected, 1e-12 * expected);
}

// A particle's `scale` (a final.csv row of a factory-made body read back) sizes its body: radius
// x s, mass x s^3 (it was once ignored for explicit particles).
TEST(Simulation, ExplicitParticleScaleSizesTheBody) {
  Scenario sc = one_material(0.5, 0.3);
  sc.simulation.gravity = {0, 0, 0};
  const double r = 0.01;
  const int ball = add_ball(sc, r);
  add_particle(sc, ball, {0, 0, 0});
  add_particle(sc, ball, {1, 0, 0});
  sc.particles[1].scale = 0.5;
  const Simulation sim(sc);
  EXPECT_EQ(sim.spheres().radius[0] + sim.spheres().radius[1], 1.5 * r);
  EXPECT_NEAR(sim.bodies().mass[0] + sim.bodies().mass[1], 1.125 * sphere_mass(sc, r),
              1e-15 * sphere_mass(sc, r));
}

/// Spheres in a closed box (with a torque point off-centre), dropped with random velocities.
Scenario spheres_in_a_box(int nx, int ny, int nz, double friction, double rolling_friction,
                          std::int64_t parallel_min = 4096) {
  Scenario sc = one_material(0.4, friction, rolling_friction);
  const double r = 0.005, gap = 0.012;
  const int ball = add_ball(sc, r);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> jitter(-5e-4, 5e-4), speed(-0.5, 0.5);
  std::int64_t id = 1;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      for (int k = 0; k < nz; ++k) {
        const Vec3 x{0.01 + gap * i + jitter(rng), 0.01 + gap * j + jitter(rng),
                     0.01 + gap * k + jitter(rng)};
        add_particle(sc, ball, x, {speed(rng), speed(rng), speed(rng)}, {}, id);
        id += 3;
      }
    }
  }
  BoxSpec box;
  box.min = {0, 0, 0};
  box.max = {0.02 + gap * nx, 0.02 + gap * ny, 0.02 + gap * nz};
  add_geometry(sc, "box", box, {0.01, 0.02, 0.0});
  sc.simulation.parallel_min = parallel_min;
  return sc;
}

TEST(Simulation, BoxLoadsAreMinusTheWallForcesOnTheParticles) {
  Simulation sim(spheres_in_a_box(3, 3, 3, 0.4, 0.1));
  int checked = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    if (k % 50 != 0 || sim.contact_count() == 0) continue;
    // Sphere-sphere forces cancel in the sum, so the particles' total contact force is what the
    // walls exert on them.
    Vec3 total;
    double scale = 0.0;
    for (std::size_t b = 0; b < sim.bodies().size(); ++b) {
      total += sim.bodies().force[b];
      scale += norm(sim.bodies().force[b]);
    }
    const Vec3 load = sim.loads()[0].force;
    EXPECT_NEAR(load.x, -total.x, 1e-12 * scale + 1e-300);
    EXPECT_NEAR(load.y, -total.y, 1e-12 * scale + 1e-300);
    EXPECT_NEAR(load.z, -total.z, 1e-12 * scale + 1e-300);
    // The torque about the torque point from the wall contacts' own points and forces.
    Vec3 torque;
    const WallPairs& w = sim.wall_pairs();
    for (std::size_t c = 0; c < w.size(); ++c) {
      if (w.active[c]) torque += cross(w.point[c] - Vec3{0.01, 0.02, 0.0}, w.force[c]);
    }
    expect_vec_rel(sim.loads()[0].torque, torque, 1e-12, 1e-300);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(Simulation, BoxFloorCarriesTheWeightAtRest) {
  Scenario sc = one_material(0.05, 0.3);
  const double r = 0.01;
  const int ball = add_ball(sc, r);
  add_particle(sc, ball, {0.07, 0.02, r});
  BoxSpec box;
  box.min = {0, 0, 0};
  box.max = {0.1, 0.05, 0.1};
  add_geometry(sc, "box", box, {0.05, 0.025, 0.05});
  Simulation sim(sc);
  sim.run_steps(static_cast<std::int64_t>(0.3 / sim.dt()));
  const double m = sphere_mass(sc, r), w = m * 9.81;
  const GeometryLoad& load = sim.loads()[0];
  expect_vec_rel(load.force, {0, 0, -w}, 1e-3);
  // Arm from (0.05, 0.025, 0.05) to the contact point (0.07, 0.02, ~0): r x F with F = -w z.
  expect_vec_rel(load.torque, {0.005 * w, 0.02 * w, 0.0}, 2e-3);
  EXPECT_NEAR(sim.load_stats()[0].peak, w, 2.0 * w);  // a peak was recorded, of the right order
  EXPECT_GT(sim.load_stats()[0].active_steps, 0);
}

struct Snapshot {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, w;
  std::vector<Quat> q;
  Vec3 load_force, load_torque;
  double kinetic = 0.0;
  std::int64_t builds = 0;
};

Snapshot run_box(int threads, int steps) {
  ThreadCount t(threads);
  // parallel_min = 1: thread teams in every stage, however small the system.
  Simulation sim(spheres_in_a_box(6, 6, 8, 0.4, 0.1, 1));
  sim.run_steps(steps);
  const BodyStore& b = sim.bodies();
  return {b.id,
          b.position,
          b.velocity,
          b.angular_velocity,
          b.orientation,
          sim.loads()[0].force,
          sim.loads()[0].torque,
          sim.kinetic_energy(),
          sim.neighbors().stats().builds};
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Simulation, ContactForcesDoNotDependOnTheSphereOrder) {
  // A dense pack of 2,400 overlapping spheres (spacing 0.9 diameters, random velocities and spins)
  // in a box: the force stage cuts it into many ranges. The same particles listed in reverse order
  // end up in another memory order (ties within a cell go by list position), so the ranges, the
  // pairs' orientation and every summation order differ; and 1 and 2 threads take the ranges in
  // other ways. After a few steps, which cross the ranges' zeroing and direct loads on j every
  // step, each body must agree with its twin to round-off: a lost, doubled or stale load would not.
  auto pack = [](bool reversed) {
    Scenario sc = one_material(0.5, 0.3, 0.1);
    const double r = 0.005;
    const int ball = add_ball(sc, r);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> jitter(-2e-4, 2e-4), speed(-0.2, 0.2), spin(-20, 20);
    std::vector<ParticleSpec> list;
    std::int64_t id = 1;
    for (int i = 0; i < 30; ++i) {
      for (int j = 0; j < 8; ++j) {
        for (int k = 0; k < 10; ++k) {
          const Vec3 x{0.006 + 0.009 * i + jitter(rng), 0.006 + 0.009 * j + jitter(rng),
                       0.006 + 0.009 * k + jitter(rng)};
          add_particle(sc, ball, x, {speed(rng), speed(rng), speed(rng)},
                       {spin(rng), spin(rng), spin(rng)}, id++);
        }
      }
    }
    if (reversed) {
      std::reverse(sc.particles.begin(), sc.particles.end());
    }
    BoxSpec box;
    box.min = {0, 0, 0};
    box.max = {0.28, 0.08, 0.1};
    add_geometry(sc, "box", box);
    sc.simulation.parallel_min = 1;
    return sc;
  };
  auto by_id = [](const Simulation& sim) {
    std::vector<std::pair<std::int64_t, std::array<Vec3, 3>>> out;
    const BodyStore& b = sim.bodies();
    for (std::size_t k = 0; k < b.size(); ++k) {
      out.push_back({b.id[k], {b.position[k], b.velocity[k], b.angular_velocity[k]}});
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& c) { return a.first < c.first; });
    return out;
  };
  std::vector<std::pair<std::int64_t, std::array<Vec3, 3>>> ref;
  for (const auto& [reversed, threads] :
       std::vector<std::pair<bool, int>>{{false, 1}, {true, 1}, {true, 2}, {false, 2}}) {
    SCOPED_TRACE(testing::Message()
                 << (reversed ? "reversed" : "in order") << ", " << threads << " threads");
    ThreadCount t(threads);
    Simulation sim(pack(reversed));
    ASSERT_GT(sim.pairs().range_begin.size(), 6U) << "the pack should make several ranges";
    ASSERT_GT(sim.contact_count(), 5000);
    sim.run_steps(5);
    const auto now = by_id(sim);
    if (ref.empty()) {
      ref = now;
      continue;
    }
    ASSERT_EQ(now.size(), ref.size());
    // Relative to the largest speed and spin (the overlaps push the spheres apart at m/s).
    double worst_v = 0.0, worst_w = 0.0, vmax = 0.0, wmax = 0.0;
    for (std::size_t k = 0; k < now.size(); ++k) {
      ASSERT_EQ(now[k].first, ref[k].first);
      worst_v = std::max(worst_v, norm(now[k].second[1] - ref[k].second[1]));
      worst_w = std::max(worst_w, norm(now[k].second[2] - ref[k].second[2]));
      vmax = std::max(vmax, norm(ref[k].second[1]));
      wmax = std::max(wmax, norm(ref[k].second[2]));
    }
    EXPECT_LT(worst_v, 1e-11 * vmax) << "largest speed " << vmax;
    EXPECT_LT(worst_w, 1e-11 * wmax) << "largest spin " << wmax;
  }
}

TEST(Simulation, SameBitsOnOneAndTwoThreads) {
  // A collision of two bodies: fewer bodies than threads in some stages.
  std::vector<Vec3> first;
  for (int threads : {1, 2}) {
    ThreadCount t(threads);
    Scenario sc = oblique_collision(0.4, 0.5, 0.1);
    sc.simulation.parallel_min = 1;
    Simulation sim(sc);
    sim.run_steps(1000);                                      // the collision is over by then
    const std::size_t big = sim.bodies().id[0] == 1 ? 0 : 1;  // ids are given in order: 1, 2
    EXPECT_NE(sim.bodies().angular_velocity[big].z, 30.0) << "no collision happened";
    if (threads == 1) {
      first = sim.bodies().position;
      first.insert(first.end(), sim.bodies().angular_velocity.begin(),
                   sim.bodies().angular_velocity.end());
    } else {
      std::vector<Vec3> now = sim.bodies().position;
      now.insert(now.end(), sim.bodies().angular_velocity.begin(),
                 sim.bodies().angular_velocity.end());
      EXPECT_TRUE(same_bits(now, first)) << threads << " threads";
    }
  }
  const Snapshot one = run_box(1, 600);
  const Snapshot two = run_box(2, 600);
  ASSERT_GT(one.builds, 2) << "the test should cross neighbour-list rebuilds";
  EXPECT_EQ(one.id, two.id);
  EXPECT_TRUE(same_bits(one.x, two.x));
  EXPECT_TRUE(same_bits(one.v, two.v));
  EXPECT_TRUE(same_bits(one.w, two.w));
  EXPECT_TRUE(same_bits(one.q, two.q));
  EXPECT_EQ(one.load_force, two.load_force);
  EXPECT_EQ(one.load_torque, two.load_torque);
  EXPECT_EQ(one.kinetic, two.kinetic);
  EXPECT_EQ(one.builds, two.builds);
}

}  // namespace
}  // namespace clod
