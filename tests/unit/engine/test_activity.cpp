// Geometry activity windows (GeometrySpec::active_from / active_until): a wall acts only for
// active_from <= t < active_until. Checked on whole simulations against free fall, which the
// velocity Verlet integrator reproduces to round-off (1e-12 relative over ~1000 steps, as in
// Simulation.FreeFallIsExact), and against the weight that a floor carries at rest (1e-3
// relative after 0.3 s of heavily damped settling, as in SphereOnAPlaneSettlesAtTheHertzOverlap).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

#include "engine/simulation.hpp"
#include "geometry/shapes.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

using test::add_ball;
using test::add_geometry;
using test::add_particle;
using test::one_material;

constexpr double kR = 0.01;  // m, sphere radius

double ball_mass(const Scenario& sc) {
  return sc.materials[0].density * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
}

/// x0 + v0 t + g t^2 / 2.
Vec3 free_fall(const Vec3& x0, const Vec3& v0, const Vec3& g, double t) {
  return x0 + v0 * t + g * (0.5 * t * t);
}

void expect_vec_rel(const Vec3& a, const Vec3& b, double rel, double floor) {
  const double scale = std::max(norm(b), floor);
  EXPECT_NEAR(a.x, b.x, rel * scale);
  EXPECT_NEAR(a.y, b.y, rel * scale);
  EXPECT_NEAR(a.z, b.z, rel * scale);
}

/// A sphere resting on geometry 0 (a floor at z = 0, facing +z) whose active_until is `until`:
/// it carries the weight until then, nothing after, and the sphere falls freely from the first
/// step at or after `until` on.
void check_floor_that_goes(Scenario sc, double until) {
  sc.geometries[0].active_until = until;
  Simulation sim(sc);
  const double weight = ball_mass(sc) * 9.81;
  const Vec3 g = sc.simulation.gravity;
  // Up to the last step whose end is before `until`: the floor holds the sphere at rest.
  while (sim.time() + sim.dt() < until) sim.step();
  expect_vec_rel(sim.loads()[0].force, {0, 0, -weight}, 1e-3, 0.0);
  EXPECT_EQ(sim.contact_count(), 1);
  EXPECT_LT(norm(sim.bodies().velocity[0]), 1e-5);
  const std::int64_t loaded_steps = sim.load_stats()[0].active_steps;
  EXPECT_GE(loaded_steps, sim.step_count());  // loaded at every step
  // The step that reaches `until`: the floor is gone for the forces at its end.
  sim.step();
  ASSERT_GE(sim.time(), until);
  EXPECT_EQ(sim.loads()[0].force, Vec3{});
  EXPECT_EQ(sim.loads()[0].torque, Vec3{});
  EXPECT_EQ(sim.contact_count(), 0);
  const double t0 = sim.time();
  const Vec3 x0 = sim.bodies().position[0], v0 = sim.bodies().velocity[0];
  // Released at rest, give or take the half step of gravity between `until` and t0.
  EXPECT_LT(norm(v0), 1e-5 + 9.81 * sim.dt());
  const std::int64_t steps = 600;  // ~0.1 s: the sphere falls ~5 of its radii through the floor
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.step();
    ASSERT_EQ(sim.loads()[0].force, Vec3{}) << "at t = " << sim.time();
  }
  const double t = sim.time() - t0;
  EXPECT_GT(t, 0.05);
  const Vec3 x_expected = free_fall(x0, v0, g, t);
  expect_vec_rel(sim.bodies().position[0], x_expected, 1e-12, 0.0);
  expect_vec_rel(sim.bodies().velocity[0], v0 + g * t, 1e-12, 0.0);
  EXPECT_LT(sim.bodies().position[0].z, -3.0 * kR);  // it went through where the floor was
  // The floor's load statistics stopped with the floor.
  EXPECT_EQ(sim.load_stats()[0].active_steps, loaded_steps);
  EXPECT_LT(sim.load_stats()[0].peak_time, until);
}

TEST(ActivityWindow, PlaneFloorThatGoesLetsTheSphereFallFreely) {
  Scenario sc = one_material(0.05, 0.3);  // heavily damped: at rest after 0.3 s
  add_particle(sc, add_ball(sc, kR), {0.02, -0.01, kR});
  add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  check_floor_that_goes(sc, 0.3);
}

TEST(ActivityWindow, MeshFloorThatGoesLetsTheSphereFallFreely) {
  Scenario sc = one_material(0.05, 0.3);
  add_particle(sc, add_ball(sc, kR), {0.02, -0.01, kR});
  MeshSpec floor;  // 0.2 m x 0.2 m at z = 0, normal u x v = +z
  floor.mesh = make_rectangle({0, 0, 0}, {0.2, 0.2}, {1, 0, 0}, {0, 1, 0}, 2, 2);
  add_geometry(sc, "floor", floor);
  check_floor_that_goes(sc, 0.3);
}

// A floor with active_from = 0.15 s: a sphere released just above it passes through its position
// before then (z = 0 at t = 0.064 s) and keeps falling freely after it (it is then 0.09 m behind
// the one-sided plane, beyond its reach); a sphere dropped from 0.3 m arrives at t = 0.243 s and
// is caught by it.
TEST(ActivityWindow, PlaneThatComesActsOnlyFromThen) {
  Scenario sc = one_material(0.05, 0.3);
  const int ball = add_ball(sc, kR);
  const Vec3 early{0.0, 0.0, 0.02}, late{0.1, 0.0, 0.3};
  add_particle(sc, ball, early, {}, {}, 1);
  add_particle(sc, ball, late, {}, {}, 2);
  add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  const double from = 0.15;
  sc.geometries[0].active_from = from;
  Simulation sim(sc);
  const Vec3 g = sc.simulation.gravity;
  auto body = [&](std::int64_t id) {
    for (std::size_t b = 0; b < sim.bodies().size(); ++b) {
      if (sim.bodies().id[b] == id) return b;
    }
    return sim.bodies().size();
  };
  while (sim.time() < from) {
    sim.step();
    if (sim.time() < from) {
      ASSERT_EQ(sim.loads()[0].force, Vec3{}) << "at t = " << sim.time();
    }
  }
  EXPECT_EQ(sim.load_stats()[0].active_steps, 0);
  const std::size_t a = body(1), b = body(2);
  ASSERT_LT(a, sim.bodies().size());
  ASSERT_LT(b, sim.bodies().size());
  expect_vec_rel(sim.bodies().position[a], free_fall(early, {}, g, sim.time()), 1e-12, 0.0);
  EXPECT_LT(sim.bodies().position[a].z, -8.0 * kR);  // passed the plane's position
  expect_vec_rel(sim.bodies().position[b], free_fall(late, {}, g, sim.time()), 1e-12, 0.0);
  // On to 0.45 s: the late sphere lands, bounces a little (e = 0.05) and rests on the floor.
  while (sim.time() < 0.45) sim.step();
  const Vec3 xa = sim.bodies().position[a], xb = sim.bodies().position[b];
  expect_vec_rel(xa, free_fall(early, {}, g, sim.time()), 1e-12, 0.0);
  EXPECT_GT(xb.z, 0.9 * kR);  // held (the static Hertz overlap is ~1e-5 m here)
  EXPECT_LT(xb.z, 1.1 * kR);
  EXPECT_NEAR(xb.x, late.x, 1e-9);
  const double weight = ball_mass(sc) * 9.81;
  EXPECT_GT(sim.load_stats()[0].peak_time, std::sqrt(2.0 * (late.z - kR) / 9.81) - 0.01);
  EXPECT_GT(sim.load_stats()[0].peak, weight);                      // the impact
  expect_vec_rel(sim.loads()[0].force, {0, 0, -weight}, 0.2, 0.0);  // nearly at rest by now
}

/// A factory of 300 spheres (r = 2 mm) in a cylinder of radius 40 mm around a solid rod of radius
/// 20 mm (the tube's core), the rod active from `rod_from`; returns the number of spheres placed
/// and how many of them lie closer to the axis than R + r (inside or touching the rod).
std::pair<std::int64_t, int> fill_around_a_rod(double rod_from) {
  Scenario sc = one_material(0.5, 0.3);
  sc.simulation.gravity = {0, 0, 0};
  const double r = 0.002, rod_radius = 0.02;
  const int ball = add_ball(sc, r);
  add_geometry(sc, "core", CylinderSpec{{0, 0, 0.05}, {0, 0, 1}, rod_radius, 0.1, true});
  sc.geometries[0].active_from = rod_from;
  add_geometry(sc, "fill", CylinderSpec{{0, 0, 0.05}, {0, 0, 1}, 0.04, 0.08, false});
  sc.geometries[1].is_virtual = true;
  sc.geometries[1].material = -1;
  FactorySpec f;
  f.name = "f";
  f.region = 1;
  f.templates = {ball};
  f.fractions = {1.0};
  f.count = 300;
  sc.factories.push_back(f);
  const Simulation sim(sc);
  int near_axis = 0;
  for (std::size_t b = 0; b < sim.bodies().size(); ++b) {
    const Vec3 x = sim.bodies().position[b];
    if (std::hypot(x.x, x.y) < rod_radius + r) ++near_axis;
  }
  return {sim.factory_reports()[0].placed, near_axis};
}

// The factory rule with a rod (blocks_placement): no sphere inside or touching a rod that is
// there at t = 0; a rod that comes later does not keep the spheres out (the inner disk is ~28 %
// of the region's cross-section, so ~80 of 300 fall there).
TEST(ActivityWindow, FactoryKeepsOutOfARodOnlyWhileItActs) {
  const auto [placed, inside] = fill_around_a_rod(0.0);
  EXPECT_EQ(placed, 300);
  EXPECT_EQ(inside, 0);
  const auto [placed_later, inside_later] = fill_around_a_rod(1.0);
  EXPECT_EQ(placed_later, 300);
  EXPECT_GT(inside_later, 30);
}

}  // namespace
}  // namespace clod
