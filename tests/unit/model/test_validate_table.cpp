// model/validate, one case per check: a valid scenario built in C++ (no YAML) is spoilt in one
// key, and the first problem must name that key's path (the YAML edge maps it to file:line,
// tests/unit/io/test_validate_edge.cpp).
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "model/specimen.hpp"
#include "model/validate.hpp"

namespace clod {
namespace {

/// Two materials, the whole interaction table (the pair soil-steel bonded), one template, a
/// floor, a virtual box and a factory filling it: every check of validate has something to spoil.
Scenario valid_scenario() {
  Scenario sc;
  sc.simulation.duration = 0.01;
  sc.materials = {MaterialSpec{"soil", 1300, 0.37, 2.74e8, 1e8, {}},
                  MaterialSpec{"steel", 7850, 0.3, 2.054e11, 7.9e10, {}}};
  InteractionSpec ss, sw;
  sw.material_b = 1;
  sw.bond = BondSpec{1e9, 1e9, 1e6, 1e6, 0.0, 1.0, 0.0, 0.0, true};
  sc.interactions = {ss, sw};
  sc.templates = {TemplateSpec{"ball", 0, {SphereSpec{{0, 0, 0}, 0.002}}, {}}};
  sc.particles = {ParticleSpec{}};
  GeometrySpec floor;
  floor.name = "floor";
  floor.shape = PlaneSpec{};
  floor.material = 1;
  GeometrySpec fill;
  fill.name = "fill";
  fill.shape = BoxSpec{{0, 0, 0}, {0.1, 0.1, 0.1}, false};
  fill.is_virtual = true;
  sc.geometries = {floor, fill};
  FactorySpec f;
  f.name = "fill";
  f.region = 1;
  f.templates = {0};
  f.fractions = {1.0};
  f.count = 10;
  sc.factories = {f};
  return sc;
}

struct Case {
  const char* key;  ///< the key path the first problem must name
  std::function<void(Scenario&)> spoil;
};

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Case> cases() {
  return {
      // interactions
      {"interactions.1.pair", [](Scenario& s) { s.interactions[1].material_b = 5; }},
      {"interactions.1.pair", [](Scenario& s) { s.interactions[1].material_b = 0; }},
      {"interactions.0.restitution", [](Scenario& s) { s.interactions[0].restitution = 0.0; }},
      {"interactions.0.restitution", [](Scenario& s) { s.interactions[0].restitution = 1.01; }},
      {"interactions.0.friction", [](Scenario& s) { s.interactions[0].friction = -0.1; }},
      {"interactions.0.rolling_friction",
       [](Scenario& s) { s.interactions[0].rolling_friction = kNaN; }},
      {"interactions.0.rolling_damping",
       [](Scenario& s) { s.interactions[0].rolling_damping = -0.3; }},
      {"interactions.0.cohesion.surface_energy",
       [](Scenario& s) { s.interactions[0].surface_energy = -1.0; }},
      {"interactions.1.bond.normal_stiffness",
       [](Scenario& s) { s.interactions[1].bond->normal_stiffness = 0.0; }},
      {"interactions.1.bond.shear_stiffness",
       [](Scenario& s) { s.interactions[1].bond->shear_stiffness = -1.0; }},
      {"interactions.1.bond.critical_normal_stress",
       [](Scenario& s) { s.interactions[1].bond->critical_normal_stress = 0.0; }},
      {"interactions.1.bond.critical_shear_stress",
       [](Scenario& s) { s.interactions[1].bond->critical_shear_stress = kNaN; }},
      {"interactions.1.bond.radius", [](Scenario& s) { s.interactions[1].bond->radius = -1e-3; }},
      {"interactions.1.bond.radius_scale",
       [](Scenario& s) { s.interactions[1].bond->radius_scale = 0.0; }},
      {"interactions.1.bond.contact_radius",
       [](Scenario& s) { s.interactions[1].bond->contact_radius = -1e-3; }},
      {"interactions.1.bond.form_at", [](Scenario& s) { s.interactions[1].bond->form_at = -1.0; }},
      {"interactions.0.eepa.plasticity_ratio",
       [](Scenario& s) {
         s.interactions[0].normal_model = NormalModel::eepa;
         s.interactions[0].eepa.plasticity_ratio = 1.0;
       }},
      {"interactions.0.eepa.slope_exponent",
       [](Scenario& s) {
         s.interactions[0].normal_model = NormalModel::eepa;
         s.interactions[0].eepa.slope_exponent = 0.5;
       }},
      {"interactions.0.eepa.adhesion_exponent",
       [](Scenario& s) {
         s.interactions[0].normal_model = NormalModel::eepa;
         s.interactions[0].eepa.adhesion_exponent = 3.5;
       }},
      {"interactions.0.eepa.pull_off_force",
       [](Scenario& s) {
         s.interactions[0].normal_model = NormalModel::eepa;
         s.interactions[0].eepa.pull_off_force = -1.0;
       }},
      {"interactions.0.eepa.surface_energy",
       [](Scenario& s) {
         s.interactions[0].normal_model = NormalModel::eepa;
         s.interactions[0].eepa.surface_energy = -1.0;
       }},
      {"interactions.0.eepa.tangential_stiffness_multiplier",
       [](Scenario& s) {
         s.interactions[0].normal_model = NormalModel::eepa;
         s.interactions[0].eepa.tangential_stiffness_multiplier = 0.0;
       }},
      {"interactions.0.cohesion",
       [](Scenario& s) {
         s.interactions[0].normal_model = NormalModel::eepa;
         s.interactions[0].cohesion = CohesionModel::jkr;
       }},
      {"interactions", [](Scenario& s) { s.interactions.pop_back(); }},
      // simulation, materials, templates, particles
      {"simulation.duration", [](Scenario& s) { s.simulation.duration = 0.0; }},
      {"materials.soil.density", [](Scenario& s) { s.materials[0].density = -1.0; }},
      {"materials.soil.poisson", [](Scenario& s) { s.materials[0].poisson = 0.5; }},
      {"materials.soil.shear_modulus", [](Scenario& s) { s.materials[0].shear_modulus = 0.0; }},
      {"materials.soil.youngs_modulus",
       [](Scenario& s) {
         s.materials[0].youngs_modulus = -1.0;
         s.materials[0].shear_modulus = -0.4;
       }},
      {"templates.ball.material", [](Scenario& s) { s.templates[0].material = 2; }},
      {"templates.ball.spheres", [](Scenario& s) { s.templates[0].spheres.clear(); }},
      {"templates.ball.spheres.0.radius",
       [](Scenario& s) { s.templates[0].spheres[0].radius = 0; }},
      {"templates.ball.spheres",
       [](Scenario& s) {
         s.templates[0].spheres[0].radius = 1e-200;  // valid alone; its mass underflows to 0
       }},
      {"particles", [](Scenario& s) { s.particles[0].template_index = 1; }},
      {"particles", [](Scenario& s) { s.particles[0].scale = 0.0; }},
      // simulation and output: 0 is "derived" for the step, skin and max_speed
      {"simulation.time_step", [](Scenario& s) { s.simulation.time_step = -1e-6; }},
      {"simulation.time_step.rayleigh_fraction",
       [](Scenario& s) { s.simulation.rayleigh_fraction = 0.0; }},
      {"simulation.skin", [](Scenario& s) { s.simulation.skin = -1e-4; }},
      {"simulation.parallel_min", [](Scenario& s) { s.simulation.parallel_min = 0; }},
      {"simulation.max_speed", [](Scenario& s) { s.simulation.max_speed = kNaN; }},
      {"simulation.overlap_warning", [](Scenario& s) { s.simulation.overlap_warning = 1.5; }},
      {"simulation.overlap_warning", [](Scenario& s) { s.simulation.overlap_warning = 0.0; }},
      {"output.timeseries_every", [](Scenario& s) { s.output.timeseries_every = -1.0; }},
      {"output.vtk_every", [](Scenario& s) { s.output.vtk_every = -1.0; }},
      {"output.checkpoint_every", [](Scenario& s) { s.output.checkpoint_every = -1.0; }},
      {"output.checkpoint_keep", [](Scenario& s) { s.output.checkpoint_keep = 0; }},
      {"output.checkpoint_keep", [](Scenario& s) { s.output.checkpoint_keep = 1001; }},
      // geometries
      {"geometries.floor.material", [](Scenario& s) { s.geometries[0].material = -1; }},
      {"geometries.floor.plane.normal",
       [](Scenario& s) {
         s.geometries[0].shape = PlaneSpec{{0, 0, 0}, {0, 0, 2}};
       }},
      {"geometries.fill.box.max",
       [](Scenario& s) {
         s.geometries[1].shape = BoxSpec{{0, 0, 0}, {0.1, 0.1, 0.0}, false};
       }},
      {"geometries.floor.cylinder.axis",
       [](Scenario& s) {
         s.geometries[0].shape = CylinderSpec{{0, 0, 0}, {0, 0, 0}, 0.1, 0.1};
       }},
      {"geometries.floor.cylinder.radius",
       [](Scenario& s) {
         s.geometries[0].shape = CylinderSpec{{0, 0, 0}, {0, 0, 1}, 0.0, 0.1};
       }},
      {"geometries.floor.cylinder.length",
       [](Scenario& s) {
         s.geometries[0].shape = CylinderSpec{{0, 0, 0}, {0, 0, 1}, 0.1, -1.0};
       }},
      {"geometries.floor.rectangle.normal",
       [](Scenario& s) {
         s.geometries[0].shape = RectangleSpec{{0, 0, 0}, 1, 1, {0, 0, 0}};
       }},
      {"geometries.floor.rectangle.size",
       [](Scenario& s) {
         s.geometries[0].shape = RectangleSpec{{0, 0, 0}, 1, 0, {0, 0, 1}};
       }},
      {"geometries.floor.active_from", [](Scenario& s) { s.geometries[0].active_from = -1.0; }},
      {"geometries.floor.active_until",
       [](Scenario& s) {
         s.geometries[0].active_from = 1.0;
         s.geometries[0].active_until = 1.0;
       }},
      // factories
      {"factories.1.name",
       [](Scenario& s) {
         s.factories.push_back(s.factories[0]);
         s.factories[1].name = "fill";
       }},
      {"factories.0.region", [](Scenario& s) { s.factories[0].region = 7; }},
      {"factories.0.region", [](Scenario& s) { s.factories[0].region = 0; }},  // a plane
      {"factories.0.region",
       [](Scenario& s) {
         s.geometries[1].shape = CylinderSpec{{0, 0, 0}, {0, 0, 1}, 0.1, 0.0};
       }},
      {"factories.0.region",
       [](Scenario& s) {
         s.geometries[1].shape = CylinderSpec{{0, 0, 0}, {0, 0, 1}, 0.1, 0.1, true};
       }},
      {"factories.0.region", [](Scenario& s) { s.geometries[1].shape = MeshSpec{}; }},
      {"factories.0.templates", [](Scenario& s) { s.factories[0].templates = {3}; }},
      {"factories.0.templates.ball", [](Scenario& s) { s.factories[0].fractions = {-1.0}; }},
      {"factories.0.templates", [](Scenario& s) { s.factories[0].fractions = {0.5}; }},
      {"factories.0.templates",
       [](Scenario& s) {
         s.factories[0].templates.clear();
         s.factories[0].fractions.clear();
       }},
      {"factories.0.total_mass", [](Scenario& s) { s.factories[0].total_mass = -1.0; }},
      {"factories.0.count", [](Scenario& s) { s.factories[0].count = -1; }},
      {"factories.0", [](Scenario& s) { s.factories[0].count = 0; }},
      {"factories.0.rate", [](Scenario& s) { s.factories[0].mass_rate = -1.0; }},
      {"factories.0.count_rate", [](Scenario& s) { s.factories[0].count_rate = -1.0; }},
      {"factories.0.count_rate",
       [](Scenario& s) {
         s.factories[0].mass_rate = 1.0;
         s.factories[0].count_rate = 1.0;
       }},
      {"factories.0.start", [](Scenario& s) { s.factories[0].start = -1.0; }},
      {"factories.0.velocity_spread",
       [](Scenario& s) {
         s.factories[0].velocity_spread = {0, -1, 0};
       }},
      {"factories.0.max_attempts", [](Scenario& s) { s.factories[0].max_attempts = 0; }},
      {"factories.0.size.value", [](Scenario& s) { s.factories[0].size.value = 0.0; }},
      {"factories.0.size.min",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::uniform, 1, 1, 0, 0.0, 1.2, false};
       }},
      {"factories.0.size.min",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::uniform, 1, 1, 0, 1.3, 1.2, false};
       }},
      {"factories.0.size.mean",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::normal, 1, 0.0, 0.1, 0.8, 1.2, false};
       }},
      {"factories.0.size.std",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::normal, 1, 1.0, -0.1, 0.8, 1.2, false};
       }},
      {"factories.0.size.min",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::normal, 1, 1.0, 0.1, 0.0, 1.2, false};
       }},
      {"factories.0.size.min",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::normal, 1, 1.0, 0.01, 1.5, 1.6, false};
       }},
      {"factories.0.size.min",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::lognormal, 1, 1.0, 0.1, -1.0, 0.0, false};
       }},
      {"factories.0.size.max",
       [](Scenario& s) {
         s.factories[0].size = {SizeDistribution::lognormal, 1, 1.0, 0.1, 0.0, -1.0, false};
       }},
  };
}

/// The study's tube (outer 60 mm, inner 40 mm, length 50 mm) of the template "ball" (r = 2 mm)
/// bonded by the soil-soil pair at 0.5 s, with walls of steel.
TubeSpecimenSpec valid_tube(Scenario& sc) {
  sc.interactions[0].bond = BondSpec{1e9, 1e9, 1e6, 1e6, 0.0, 1.0, 0.0, 0.5, true};
  TubeSpecimenSpec t;
  t.name = "tube";
  t.template_index = 0;
  t.material = 1;
  return t;
}

struct TubeCase {
  const char* key;
  std::function<void(Scenario&, TubeSpecimenSpec&)> spoil;
};

std::vector<TubeCase> tube_cases() {
  using T = TubeSpecimenSpec;
  return {
      {"specimens.0.template", [](Scenario&, T& t) { t.template_index = 4; }},
      {"specimens.0.material", [](Scenario&, T& t) { t.material = -1; }},
      {"specimens.0.tube.outer_diameter", [](Scenario&, T& t) { t.outer_diameter = 0.0; }},
      {"specimens.0.tube.inner_diameter", [](Scenario&, T& t) { t.inner_diameter = -1.0; }},
      {"specimens.0.tube.length", [](Scenario&, T& t) { t.length = kNaN; }},
      {"specimens.0.template",
       [](Scenario& s, T&) { s.templates[0].spheres.push_back(s.templates[0].spheres[0]); }},
      {"specimens.0.tube.inner_diameter", [](Scenario&, T& t) { t.inner_diameter = 0.07; }},
      {"specimens.0.tube.inner_diameter", [](Scenario&, T& t) { t.inner_diameter = 0.059; }},
      {"specimens.0.tube.length", [](Scenario&, T& t) { t.length = 0.001; }},
      {"specimens.0.packing", [](Scenario&, T& t) { t.packing = 0.75; }},
      {"specimens.0.press_speed", [](Scenario&, T& t) { t.press_speed = 0.0; }},
      {"specimens.0.max_attempts", [](Scenario&, T& t) { t.max_attempts = 0; }},
      {"specimens.0", [](Scenario& s, T&) { s.simulation.gravity = {}; }},
      {"specimens.0.template", [](Scenario& s, T&) { s.interactions[0].bond.reset(); }},
      {"specimens.0.release_at", [](Scenario&, T& t) { t.release_at = 0.4; }},
      {"specimens.0", [](Scenario&, T& t) { t.press_speed = 0.01; }},  // arrives after 0.5 s
      {"specimens.0", [](Scenario& s, T&) { s.geometries[1].name = "tube_core"; }},
      {"specimens.0", [](Scenario& s, T&) { s.factories[0].name = "tube"; }},
  };
}

TEST(ValidateTable, TheBaseScenarioIsValid) {
  const auto problems = validate(valid_scenario());
  EXPECT_TRUE(problems.empty()) << problems.front().key << ": " << problems.front().message;
}

TEST(ValidateTable, EachCheckNamesItsKeyPath) {
  for (const Case& c : cases()) {
    Scenario sc = valid_scenario();
    c.spoil(sc);
    const auto problems = validate(sc);
    ASSERT_FALSE(problems.empty()) << "no problem for " << c.key;
    EXPECT_EQ(problems.front().key, c.key) << problems.front().message;
    EXPECT_FALSE(problems.front().message.empty()) << c.key;
  }
}

TEST(ValidateTable, TheBaseTubeIsValid) {
  Scenario sc = valid_scenario();
  const TubeSpecimenSpec t = valid_tube(sc);
  const auto problems = validate_tube(t, sc, "specimens.0");
  EXPECT_TRUE(problems.empty()) << problems.front().key << ": " << problems.front().message;
}

TEST(ValidateTable, EachTubeCheckNamesItsKeyPath) {
  for (const TubeCase& c : tube_cases()) {
    Scenario sc = valid_scenario();
    TubeSpecimenSpec t = valid_tube(sc);
    c.spoil(sc, t);
    const auto problems = validate_tube(t, sc, "specimens.0");
    ASSERT_FALSE(problems.empty()) << "no problem for " << c.key;
    EXPECT_EQ(problems.front().key, c.key) << problems.front().message;
  }
}

}  // namespace
}  // namespace clod
