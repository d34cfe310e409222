// The straw tube specimen (model/specimen.hpp): the plan's numbers against their closed forms for
// the study's tube, and the geometries and factory that the expansion appends. Lengths are checked
// to 1e-12 relative (or 1e-15 m absolute): every number is a few floating-point operations.
#include "model/specimen.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "geometry/trimesh.hpp"
#include "model/scenario.hpp"

namespace clod {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRel = 1e-12;

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

/// The study's tube: straw particles of r = 1 mm bonding with themselves at form_at = 0.5 s,
/// walls of steel; `gravity` decides the axis. One geometry ("bin") is there before the tube, so
/// that the indices the expansion writes are not by chance those of an empty scenario.
Scenario study_scenario(const Vec3& gravity = {0, 0, -9.81}, bool bonded = true) {
  Scenario sc;
  sc.simulation.gravity = gravity;
  sc.materials.resize(2);
  sc.materials[0].name = "straw";
  sc.materials[1].name = "steel";
  InteractionSpec straw;  // straw-straw, bonded
  straw.material_a = 0;
  straw.material_b = 0;
  if (bonded) {
    BondSpec b;
    b.form_at = 0.5;
    straw.bond = b;
  }
  sc.interactions.push_back(straw);
  InteractionSpec wall;  // straw-steel: a bond here is not the straw's own bond
  wall.material_a = 0;
  wall.material_b = 1;
  BondSpec glue;
  glue.form_at = 0.1;
  wall.bond = glue;
  sc.interactions.push_back(wall);
  TemplateSpec t;
  t.name = "straw";
  t.material = 0;
  t.spheres.push_back({Vec3{}, 0.001});
  sc.templates.push_back(t);
  GeometrySpec bin;
  bin.name = "bin";
  bin.shape = PlaneSpec{};
  bin.material = 1;
  sc.geometries.push_back(bin);
  return sc;
}

TubeSpecimenSpec study_tube() {
  TubeSpecimenSpec spec;
  spec.name = "tube";
  spec.outer_diameter = 0.06;
  spec.inner_diameter = 0.04;
  spec.length = 0.05;
  spec.template_index = 0;
  spec.material = 1;
  spec.base = {0.1, -0.2, 0.3};
  spec.packing = 0.55;
  spec.press_speed = 0.25;
  spec.release_at = 0.8;
  spec.max_attempts = 777;
  return spec;
}

const GeometrySpec* find(const Scenario& sc, const std::string& name) {
  for (const GeometrySpec& g : sc.geometries) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

TEST(Specimen, SelfBondIsTheMaterialsBondWithItself) {
  const Scenario sc = study_scenario();
  const BondSpec* b = self_bond(sc, 0);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->form_at, 0.5);
  EXPECT_EQ(self_bond(sc, 1), nullptr);  // steel has a bond with straw only
  EXPECT_EQ(self_bond(study_scenario({0, 0, -9.81}, false), 0), nullptr);
}

// The study's tube: count = round(packing pi (Ro^2 - Ri^2) L / (4/3 pi r^3)) = 10313; fill height
// = L packing / 0.22 + 2 r = 0.127 m; the press starts r above it (0.128 m), reaches the length
// after (0.128 - 0.05) / 0.25 = 0.312 s and is lifted off halfway to form_at, at 0.406 s.
TEST(Specimen, PlanOfTheStudyTube) {
  const TubePlan p = plan_tube(study_tube(), study_scenario());
  const double r = 0.001, ro = 0.03, ri = 0.02, length = 0.05, packing = 0.55;
  EXPECT_EQ(p.particle_radius, r);
  EXPECT_EQ(p.count,
            std::llround(packing * (ro * ro - ri * ri) * length / (4.0 / 3.0 * r * r * r)));
  EXPECT_EQ(p.count, 10313);
  expect_vec_near(p.axis, {0, 0, 1}, 0.0);
  const double fill = length * packing / kTubeFillFraction + 2.0 * r;
  EXPECT_NEAR(p.fill_height, fill, kRel * fill);
  EXPECT_NEAR(p.fill_height, 0.127, kRel);
  EXPECT_NEAR(p.press_start, fill + r, kRel);
  EXPECT_NEAR(p.press_start, 0.128, kRel);
  EXPECT_NEAR(p.press_arrival, (0.128 - length) / 0.25, kRel);
  EXPECT_NEAR(p.press_arrival, 0.312, kRel);
  EXPECT_NEAR(p.press_lift, 0.5 * (0.312 + 0.5), kRel);
  EXPECT_NEAR(p.press_lift, 0.406, kRel);
}

// The tube stands against gravity, whichever way it points; the numbers along the axis do not
// depend on the tilt.
TEST(Specimen, PlanAxisIsAgainstATiltedGravity) {
  const TubePlan upright = plan_tube(study_tube(), study_scenario());
  const TubePlan tilted = plan_tube(study_tube(), study_scenario({3.0, 0.0, -4.0}));
  expect_vec_near(tilted.axis, {-0.6, 0.0, 0.8}, 1e-15);
  EXPECT_NEAR(norm(tilted.axis), 1.0, 1e-15);
  const TubePlan sideways = plan_tube(study_tube(), study_scenario({0.0, 9.81, 0.0}));
  expect_vec_near(sideways.axis, {0.0, -1.0, 0.0}, 0.0);
  EXPECT_EQ(tilted.count, upright.count);
  EXPECT_EQ(tilted.fill_height, upright.fill_height);
  EXPECT_EQ(tilted.press_start, upright.press_start);
  EXPECT_EQ(tilted.press_arrival, upright.press_arrival);
  EXPECT_EQ(tilted.press_lift, upright.press_lift);
}

// Without a bond there is nothing to wait for: the press is lifted off when it arrives.
TEST(Specimen, PlanWithoutBondLiftsThePressOnArrival) {
  const TubePlan p = plan_tube(study_tube(), study_scenario({0, 0, -9.81}, false));
  EXPECT_EQ(p.press_lift, p.press_arrival);
}

/// Checks the five geometries and the factory of the study tube expanded with `gravity`.
void check_expansion(const Vec3& gravity) {
  Scenario sc = study_scenario(gravity);
  const TubeSpecimenSpec spec = study_tube();
  const TubePlan plan = plan_tube(spec, sc);
  expand_tube(spec, sc);
  const Vec3 axis = plan.axis, base = spec.base;
  const double r = 0.001, ro = 0.03, ri = 0.02, length = 0.05;
  const double tol = 1e-15;  // m: positions are sums of a few terms of order 0.1 m

  ASSERT_EQ(sc.geometries.size(), 6u);
  const char* names[] = {"bin", "tube_floor", "tube_mould", "tube_core", "tube_press", "tube_fill"};
  for (std::size_t g = 0; g < 6; ++g) EXPECT_EQ(sc.geometries[g].name, names[g]);
  for (std::size_t g = 1; g < 5; ++g) {
    EXPECT_EQ(sc.geometries[g].material, 1) << names[g];
    EXPECT_FALSE(sc.geometries[g].is_virtual) << names[g];
  }

  // Floor: the plane through the base, facing up the axis, always there.
  const GeometrySpec& floor = sc.geometries[1];
  const auto* plane = std::get_if<PlaneSpec>(&floor.shape);
  ASSERT_NE(plane, nullptr);
  expect_vec_near(plane->point, base, 0.0);
  expect_vec_near(plane->normal, axis, 0.0);
  EXPECT_EQ(floor.active_from, 0.0);
  EXPECT_TRUE(std::isinf(floor.active_until));

  // Mould and core: coaxial cylinders from the base to 2 r above the press's start, the mould
  // the inside of the outer radius (always there), the core a solid rod of the inner radius
  // that goes at release_at.
  const double wall_length = plan.press_start + 2.0 * r;
  const Vec3 wall_center = base + 0.5 * wall_length * axis;
  const GeometrySpec& mould = sc.geometries[2];
  const auto* outer = std::get_if<CylinderSpec>(&mould.shape);
  ASSERT_NE(outer, nullptr);
  EXPECT_FALSE(outer->outside);
  EXPECT_EQ(outer->radius, ro);
  EXPECT_NEAR(outer->length, 0.13, 1e-15);
  expect_vec_near(outer->center, wall_center, tol);
  expect_vec_near(outer->center - 0.5 * outer->length * outer->axis, base, tol);  // stands on it
  expect_vec_near(outer->axis, axis, 0.0);
  EXPECT_EQ(mould.active_from, 0.0);
  EXPECT_TRUE(std::isinf(mould.active_until));
  const GeometrySpec& core = sc.geometries[3];
  const auto* inner = std::get_if<CylinderSpec>(&core.shape);
  ASSERT_NE(inner, nullptr);
  EXPECT_TRUE(inner->outside);
  EXPECT_EQ(inner->radius, ri);
  EXPECT_EQ(inner->length, outer->length);
  expect_vec_near(inner->center, wall_center, tol);
  expect_vec_near(inner->axis, axis, 0.0);
  EXPECT_EQ(core.active_from, 0.0);
  EXPECT_EQ(core.active_until, 0.8);

  // Press: a disk of radius Ro + 2 r facing down the axis at the press's start height, gone at
  // the lift time.
  const GeometrySpec& press = sc.geometries[4];
  const auto* disk = std::get_if<MeshSpec>(&press.shape);
  ASSERT_NE(disk, nullptr);
  const Vec3 press_center = base + plan.press_start * axis;
  ASSERT_FALSE(disk->mesh.triangles.empty());
  double widest = 0.0;
  for (const Vec3& x : disk->mesh.vertices) {
    EXPECT_NEAR(dot(x - press_center, axis), 0.0, tol);
    widest = std::max(widest, norm(x - press_center));
  }
  EXPECT_NEAR(widest, ro + 2.0 * r, 1e-15);
  for (std::size_t t = 0; t < disk->mesh.triangles.size(); ++t) {
    expect_vec_near(triangle_normal(disk->mesh, t), -1.0 * axis, 1e-12);
  }
  expect_vec_near(press.torque_point, press_center, tol);
  EXPECT_EQ(press.active_from, 0.0);
  EXPECT_NEAR(press.active_until, plan.press_lift, 0.0);

  // Its motion (closed form, Kinematics::displacement): down by press_start - L at press_speed
  // until the arrival, held, then up by 2 r until the lift, then still.
  const Kinematics& k = press.motion;
  EXPECT_EQ(k.displacement(0.0), Vec3{});
  const Vec3 arrived = -(plan.press_start - length) * axis;
  expect_vec_near(k.displacement(0.5 * plan.press_arrival), 0.5 * arrived, tol);
  expect_vec_near(k.displacement(plan.press_arrival), arrived, tol);
  expect_vec_near(k.translation_velocity(0.5 * plan.press_arrival), -spec.press_speed * axis,
                  1e-15);
  // The hold: the first half of the time from the arrival to the lift.
  const double hold_end = 0.5 * (plan.press_arrival + plan.press_lift);
  expect_vec_near(k.displacement(hold_end), arrived, tol);
  expect_vec_near(k.translation_velocity(0.5 * (plan.press_arrival + hold_end)), Vec3{}, 0.0);
  // Lifted by one particle diameter at the lift time, and a little less just before it.
  const Vec3 lifted = arrived + 2.0 * r * axis;
  expect_vec_near(k.displacement(plan.press_lift), lifted, tol);
  expect_vec_near(k.displacement(0.5 * (hold_end + plan.press_lift)), arrived + r * axis, tol);
  expect_vec_near(k.displacement(plan.press_lift + 1.0), lifted, tol);
  // The disk's lower face at the arrival is at the tube's length above the base.
  EXPECT_NEAR(dot(k.position(press_center, plan.press_arrival) - base, axis), length, tol);
  expect_vec_near(press.torque_point + k.displacement(plan.press_arrival), base + length * axis,
                  tol);

  // Fill: a virtual cylinder of the outer radius from the base to the fill height.
  const GeometrySpec& fill = sc.geometries[5];
  EXPECT_TRUE(fill.is_virtual);
  EXPECT_EQ(fill.material, -1);
  const auto* region = std::get_if<CylinderSpec>(&fill.shape);
  ASSERT_NE(region, nullptr);
  EXPECT_FALSE(region->outside);
  EXPECT_EQ(region->radius, ro);
  EXPECT_NEAR(region->length, plan.fill_height, 0.0);
  expect_vec_near(region->center - 0.5 * region->length * region->axis, base, tol);
  expect_vec_near(region->center + 0.5 * region->length * region->axis, base + 0.127 * axis, 1e-14);
  expect_vec_near(region->axis, axis, 0.0);

  // One factory of `count` straw particles, at t = 0, in the fill region.
  ASSERT_EQ(sc.factories.size(), 1u);
  const FactorySpec& f = sc.factories[0];
  EXPECT_EQ(f.name, "tube");
  EXPECT_EQ(f.region, 5);
  EXPECT_EQ(sc.geometries[static_cast<std::size_t>(f.region)].name, "tube_fill");
  EXPECT_EQ(f.templates, std::vector<int>{0});
  EXPECT_EQ(f.fractions, std::vector<double>{1.0});
  EXPECT_EQ(f.count, 10313);
  EXPECT_EQ(f.count, plan.count);
  EXPECT_EQ(f.max_attempts, 777);
  EXPECT_EQ(f.start, 0.0);
  EXPECT_FALSE(f.dynamic());
}

TEST(Specimen, ExpansionOfTheStudyTube) { check_expansion({0, 0, -9.81}); }

TEST(Specimen, ExpansionAlongATiltedAxis) { check_expansion({3.0, 0.0, -4.0}); }

// release_at < 0 means the particles' own bond form_at (specimen.hpp); the core then goes when
// the bonds form.
TEST(Specimen, DefaultReleaseIsWhenTheBondsForm) {
  Scenario sc = study_scenario();
  TubeSpecimenSpec spec = study_tube();
  spec.release_at = -1.0;
  expand_tube(spec, sc);
  const GeometrySpec* core = find(sc, "tube_core");
  ASSERT_NE(core, nullptr);
  EXPECT_EQ(core->active_until, 0.5);
}

}  // namespace
}  // namespace clod
