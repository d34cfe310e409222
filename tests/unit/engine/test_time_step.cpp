#include "engine/time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "contact/pair_table.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

using test::add_ball;
using test::add_particle;
using test::one_material;

bool any_contains(const std::vector<std::string>& lines, const std::string& text) {
  for (const auto& l : lines) {
    if (l.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(TimeStep, RayleighTimeFormula) {
  // pi R sqrt(rho/G) / (0.1631 nu + 0.8766), evaluated independently.
  EXPECT_NEAR(rayleigh_time(1e-3, 2500.0, 1e8, 0.25), 1.7122728729199037e-05, 1e-19);
  const double t = rayleigh_time(2e-3, 1300.0, 1e8, 0.37);
  EXPECT_NEAR(t, std::numbers::pi * 2e-3 * std::sqrt(1300.0 / 1e8) / (0.1631 * 0.37 + 0.8766),
              1e-15 * t);
  // Linear in R.
  EXPECT_NEAR(rayleigh_time(4e-3, 1300.0, 1e8, 0.37), 2.0 * t, 1e-15 * t);
}

TEST(TimeStep, HertzContactTimeFormula) {
  // 2.87 (m*^2 / (R* E*^2 v))^(1/5), evaluated independently.
  EXPECT_NEAR(hertz_contact_time(1e-6, 5e-4, 1e9, 2.0), 1.1425675794885364e-05, 1e-18);
  // Slower impacts last longer: T ~ v^(-1/5).
  EXPECT_NEAR(hertz_contact_time(1e-6, 5e-4, 1e9, 2.0 / 32.0), 2.0 * 1.1425675794885364e-05, 1e-17);
}

Scenario two_sizes() {
  Scenario sc = one_material(0.5, 0.3);
  add_ball(sc, 5e-3, "big");
  add_ball(sc, 2e-3, "small");  // the Rayleigh step comes from the smallest sphere
  add_particle(sc, 0, {0, 0, 0});
  return sc;
}

TEST(TimeStep, DefaultIsAFractionOfTheRayleighStepOfTheSmallestSphere) {
  Scenario sc = two_sizes();
  const MaterialSpec& m = sc.materials[0];
  const double t_r = rayleigh_time(2e-3, m.density, m.shear_modulus, m.poisson);
  const TimeStepReport rep = choose_time_step(sc);
  EXPECT_NEAR(rep.rayleigh, t_r, 1e-15 * t_r);
  EXPECT_EQ(rep.smallest_radius, 2e-3);
  EXPECT_NEAR(rep.time_step, 0.2 * t_r, 1e-15 * t_r);
  EXPECT_FALSE(any_contains(rep.warnings, "Rayleigh"));
  sc.simulation.rayleigh_fraction = 0.1;
  EXPECT_NEAR(choose_time_step(sc).time_step, 0.1 * t_r, 1e-15 * t_r);
}

TEST(TimeStep, ExplicitStepAboveRayleighIsAnInputError) {
  Scenario sc = two_sizes();
  const double t_r = choose_time_step(sc).rayleigh;
  sc.simulation.time_step = 1.01 * t_r;
  try {
    choose_time_step(sc);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "simulation.time_step");
    EXPECT_NE(std::string(e.what()).find("Rayleigh"), std::string::npos) << e.what();
  }
  sc.simulation.time_step = 0.99 * t_r;  // allowed, with a warning
  EXPECT_NO_THROW(choose_time_step(sc));
}

TEST(TimeStep, WarnsAboveThreeTenthsOfTheRayleighStep) {
  Scenario sc = two_sizes();
  const double t_r = choose_time_step(sc).rayleigh;
  sc.simulation.time_step = 0.35 * t_r;
  const TimeStepReport warned = choose_time_step(sc);
  EXPECT_EQ(warned.time_step, 0.35 * t_r);
  EXPECT_TRUE(any_contains(warned.warnings, "above 0.3"))
      << ::testing::PrintToString(warned.warnings);
  EXPECT_TRUE(any_contains(warned.warnings, "simulation.time_step"));
  sc.simulation.time_step = 0.29 * t_r;
  EXPECT_FALSE(any_contains(choose_time_step(sc).warnings, "above 0.3"));
}

TEST(TimeStep, WarnsWhenFewerThanTenStepsFitInAHertzContact) {
  Scenario sc = two_sizes();
  const MaterialSpec& m = sc.materials[0];
  const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * 8e-9;  // the 2 mm sphere
  const double e_star = effective_youngs(m, m);
  sc.simulation.max_speed = 1.0;
  TimeStepReport rep = choose_time_step(sc);
  EXPECT_EQ(rep.speed, 1.0);
  const double t_h = hertz_contact_time(0.5 * mass, 1e-3, e_star, 1.0);
  EXPECT_NEAR(rep.hertz, t_h, 1e-12 * t_h);
  EXPECT_FALSE(any_contains(rep.warnings, "Hertz"));
  // So fast that a contact lasts less than 10 steps.
  sc.simulation.max_speed = 1e4;
  rep = choose_time_step(sc);
  ASSERT_GT(rep.time_step, 0.1 * rep.hertz);
  EXPECT_TRUE(any_contains(rep.warnings, "Hertz")) << ::testing::PrintToString(rep.warnings);
  // Without max_speed the fastest particle sets the speed.
  sc.simulation.max_speed = 0.0;
  sc.particles[0].velocity = {3.0, 4.0, 0.0};
  EXPECT_EQ(choose_time_step(sc).speed, 5.0);
}

// Regression test (the bug is fixed): choose_time_step computes the Hertz contact time of
// like-material sphere pairs only (time_step.cpp: effective_youngs(m, m), m* = m/2, R* = r/2),
// although its comment promises "the stiffest, lightest pair". A sphere on a stiff wall (R* = r, m*
// = m, E* about twice the soil-soil value against steel) has a shorter contact, so the "fewer than
// 10 steps" warning is computed from a contact time 15 % too long here.
TEST(TimeStep, HertzContactTimeIncludesWallPairs) {
  Scenario sc = one_material(0.5, 0.3, 0.0, 1.0e8);
  add_ball(sc, 2e-3);
  add_particle(sc, 0, {0, 0, 0});
  sc.materials.push_back(test::make_material("steel", 7800.0, 2.0e11, 0.3));
  InteractionSpec wall;
  wall.material_a = 0;
  wall.material_b = 1;
  sc.interactions.push_back(wall);
  test::add_geometry(sc, "floor", PlaneSpec{});
  sc.geometries[0].material = 1;
  sc.simulation.max_speed = 2.0;
  const MaterialSpec& soil = sc.materials[0];
  const double mass = soil.density * 4.0 / 3.0 * std::numbers::pi * 8e-9;
  const double t_wall =
      hertz_contact_time(mass, 2e-3, effective_youngs(soil, sc.materials[1]), 2.0);
  const double t_self = hertz_contact_time(0.5 * mass, 1e-3, effective_youngs(soil, soil), 2.0);
  ASSERT_LT(t_wall, t_self);
  EXPECT_NEAR(choose_time_step(sc).hertz, t_wall, 1e-12 * t_wall);
}

}  // namespace
}  // namespace clod
