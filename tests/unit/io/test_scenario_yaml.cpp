#include "io/scenario_yaml.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

namespace clod {
namespace {

namespace fs = std::filesystem;

/// A valid scenario using every section; block style so that every key has its own line.
const char* kScenario = R"(simulation:
  duration: 0.02
  time_step: {rayleigh_fraction: 0.15}
  gravity: [0, 0, -9.8]
  seed: 42
  skin: 2.0e-4
  max_speed: 3.5
  parallel_min: 512
materials:
  soil: {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}
  steel: {density: 7800, poisson: 0.3, youngs_modulus: 2.0e11}
interactions:
  - pair: [soil, soil]
    restitution: 0.336
    friction: 0.212
    rolling_friction: 0.417
  - pair: [steel, soil]
    restitution: 0.4
    friction: 0.5
    rolling_friction: 0.1
    rolling_model: none
    clamp_tension: true
    rolling_limiter: true
templates:
  ball: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.002}]}
  pebble: {material: soil, spheres: [{radius: 0.003}]}
particles:
  - {template: ball, position: [0.01, 0.02, 0.03], velocity: [1, 0, 0], angular_velocity: [0, 0, 5], id: 7}
  - {template: pebble, position: [0.05, 0.02, 0.03]}
geometries:
  floor: {plane: {point: [0, 0, 0.001], normal: [0, 0, 2]}, material: steel}
  bin:
    box: {min: [0, 0, 0], max: [0.3, 0.05, 0.1], open_top: true}
    material: steel
    torque_point: [0.1, 0, 0]
  drum: {cylinder: {center: [0, 0, 0.5], axis: [3, 0, 4], radius: 0.2, length: 0.4}, material: steel}
  lid: {plane: {point: [0, 0, 0.1], normal: [0, 0, -1]}, virtual: true}
output: {timeseries_every: 1.0e-3, vtk_every: 5.0e-3}
)";

/// kScenario with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string s = kScenario;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture text not found: " << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

InputError load_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario_text(text, "scenario.yaml", overrides);
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected an InputError, got: " << e.what();
    return InputError({}, "", "");
  }
  ADD_FAILURE() << "the scenario was accepted";
  return InputError({}, "", "");
}

TEST(ScenarioYaml, FullScenarioParses) {
  const Scenario sc = load_scenario_text(kScenario, "dir/scenario.yaml").scenario;
  EXPECT_EQ(sc.source_file, "dir/scenario.yaml");
  EXPECT_EQ(sc.digest.size(), 16u);
  // simulation
  EXPECT_EQ(sc.simulation.duration, 0.02);
  EXPECT_EQ(sc.simulation.time_step, 0.0);
  EXPECT_EQ(sc.simulation.rayleigh_fraction, 0.15);
  EXPECT_EQ(sc.simulation.gravity, Vec3(0, 0, -9.8));
  EXPECT_EQ(sc.simulation.seed, 42u);
  EXPECT_EQ(sc.simulation.skin, 2.0e-4);
  EXPECT_EQ(sc.simulation.max_speed, 3.5);
  EXPECT_EQ(sc.simulation.parallel_min, 512);
  EXPECT_TRUE(sc.simulation.sphere_orientation);  // the default
  EXPECT_FALSE(
      load_scenario_text(edited("skin: 2.0e-4", "skin: 2.0e-4\n  sphere_orientation: false"),
                         "scenario.yaml")
          .scenario.simulation.sphere_orientation);
  // materials, in file order
  ASSERT_EQ(sc.materials.size(), 2u);
  EXPECT_EQ(sc.materials[0].name, "soil");
  EXPECT_EQ(sc.materials[0].density, 1300.0);
  EXPECT_EQ(sc.materials[0].poisson, 0.37);
  EXPECT_EQ(sc.materials[0].shear_modulus, 1.0e8);
  EXPECT_NEAR(sc.materials[0].youngs_modulus, 2.0 * 1.0e8 * 1.37, 1e-6);  // E = 2 G (1 + nu)
  EXPECT_EQ(sc.materials[1].name, "steel");
  EXPECT_EQ(sc.materials[1].youngs_modulus, 2.0e11);
  EXPECT_NEAR(sc.materials[1].shear_modulus, 2.0e11 / 2.6, 1e-3);
  EXPECT_EQ(sc.materials[1].where.line, line_of(kScenario, "steel: {density"));
  EXPECT_EQ(sc.find_material("steel"), 1);
  EXPECT_EQ(sc.find_material("glass"), -1);
  // interactions
  ASSERT_EQ(sc.interactions.size(), 2u);
  const InteractionSpec& ss = sc.interactions[0];
  EXPECT_EQ(ss.material_a, 0);
  EXPECT_EQ(ss.material_b, 0);
  EXPECT_EQ(ss.restitution, 0.336);
  EXPECT_EQ(ss.friction, 0.212);
  EXPECT_EQ(ss.rolling_friction, 0.417);
  EXPECT_EQ(ss.rolling_model, RollingModel::standard);  // the default
  EXPECT_FALSE(ss.clamp_tension);
  EXPECT_EQ(ss.rolling_limiter, RollingLimiter::none);
  const InteractionSpec& st = sc.interactions[1];
  EXPECT_EQ(st.material_a, 1);
  EXPECT_EQ(st.material_b, 0);
  EXPECT_EQ(st.restitution, 0.4);
  EXPECT_EQ(st.rolling_model, RollingModel::none);
  EXPECT_TRUE(st.clamp_tension);
  EXPECT_EQ(st.rolling_limiter, RollingLimiter::contact);
  // templates
  ASSERT_EQ(sc.templates.size(), 2u);
  EXPECT_EQ(sc.templates[0].name, "ball");
  EXPECT_EQ(sc.templates[0].material, 0);
  ASSERT_EQ(sc.templates[0].spheres.size(), 1u);
  EXPECT_EQ(sc.templates[0].spheres[0].radius, 0.002);
  EXPECT_EQ(sc.templates[1].spheres[0].center, Vec3{});
  EXPECT_EQ(sc.templates[1].spheres[0].radius, 0.003);
  // particles
  ASSERT_EQ(sc.particles.size(), 2u);
  EXPECT_EQ(sc.particles[0].template_index, 0);
  EXPECT_EQ(sc.particles[0].id, 7);
  EXPECT_EQ(sc.particles[0].position, Vec3(0.01, 0.02, 0.03));
  EXPECT_EQ(sc.particles[0].velocity, Vec3(1, 0, 0));
  EXPECT_EQ(sc.particles[0].angular_velocity, Vec3(0, 0, 5));
  EXPECT_EQ(sc.particles[1].template_index, 1);
  EXPECT_EQ(sc.particles[1].id, -1);
  EXPECT_EQ(sc.particles[1].velocity, Vec3{});
  // geometries
  ASSERT_EQ(sc.geometries.size(), 4u);
  const GeometrySpec& floor = sc.geometries[0];
  EXPECT_EQ(floor.name, "floor");
  EXPECT_EQ(floor.material, 1);
  EXPECT_FALSE(floor.is_virtual);
  ASSERT_TRUE(std::holds_alternative<PlaneSpec>(floor.shape));
  EXPECT_EQ(std::get<PlaneSpec>(floor.shape).normal, Vec3(0, 0, 1));  // normalised
  EXPECT_EQ(std::get<PlaneSpec>(floor.shape).point, Vec3(0, 0, 0.001));
  EXPECT_EQ(floor.torque_point, Vec3(0, 0, 0.001));  // default: the plane's point
  const GeometrySpec& bin = sc.geometries[1];
  ASSERT_TRUE(std::holds_alternative<BoxSpec>(bin.shape));
  EXPECT_EQ(std::get<BoxSpec>(bin.shape).min, Vec3(0, 0, 0));
  EXPECT_EQ(std::get<BoxSpec>(bin.shape).max, Vec3(0.3, 0.05, 0.1));
  EXPECT_TRUE(std::get<BoxSpec>(bin.shape).open_top);
  EXPECT_EQ(bin.torque_point, Vec3(0.1, 0, 0));
  const GeometrySpec& drum = sc.geometries[2];
  ASSERT_TRUE(std::holds_alternative<CylinderSpec>(drum.shape));
  const CylinderSpec& cyl = std::get<CylinderSpec>(drum.shape);
  EXPECT_NEAR(cyl.axis.x, 0.6, 1e-15);
  EXPECT_NEAR(cyl.axis.z, 0.8, 1e-15);
  EXPECT_EQ(cyl.radius, 0.2);
  EXPECT_EQ(cyl.length, 0.4);
  EXPECT_EQ(cyl.center, Vec3(0, 0, 0.5));
  EXPECT_EQ(drum.torque_point, cyl.center);
  const GeometrySpec& lid = sc.geometries[3];
  EXPECT_TRUE(lid.is_virtual);
  EXPECT_EQ(lid.material, -1);
  // output
  EXPECT_EQ(sc.output.timeseries_every, 1.0e-3);
  EXPECT_EQ(sc.output.vtk_every, 5.0e-3);
  EXPECT_EQ(sc.output.checkpoint_every, 0.0);
  // where each key stood
  EXPECT_EQ(sc.where("simulation.duration").line, 2);
  EXPECT_EQ(sc.where("simulation.duration").file, "dir/scenario.yaml");
  EXPECT_EQ(sc.where("interactions.1.restitution").line, line_of(kScenario, "restitution: 0.4"));
}

TEST(ScenarioYaml, DigestFollowsTheOverrides) {
  const std::string a = load_scenario_text(kScenario, "s.yaml").scenario.digest;
  EXPECT_EQ(load_scenario_text(kScenario, "other.yaml").scenario.digest, a);
  const ScenarioLoad b = load_scenario_text(kScenario, "s.yaml", {"simulation.duration=0.5"});
  EXPECT_NE(b.scenario.digest, a);
  EXPECT_EQ(b.scenario.simulation.duration, 0.5);
  EXPECT_EQ(b.scenario.where("simulation.duration").file, "--set simulation.duration");
  const ScenarioLoad c = load_scenario_text(kScenario, "s.yaml", {"interactions.1.friction=0.25"});
  EXPECT_EQ(c.scenario.interactions[1].friction, 0.25);
}

TEST(ScenarioYaml, ShearAndYoungsModulusConvert) {
  const std::string g = edited("soil: {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}",
                               "soil: {density: 1300, poisson: 0.25, shear_modulus: 4.0e7}");
  const Scenario a = load_scenario_text(g, "s.yaml").scenario;
  EXPECT_NEAR(a.materials[0].youngs_modulus, 1.0e8, 1e-6);
  const std::string e = edited("soil: {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}",
                               "soil: {density: 1300, poisson: 0.25, youngs_modulus: 1.0e8}");
  const Scenario b = load_scenario_text(e, "s.yaml").scenario;
  EXPECT_NEAR(b.materials[0].shear_modulus, 4.0e7, 1e-6);
  const InputError both =
      load_error(edited("shear_modulus: 1.0e8}", "shear_modulus: 1.0e8, youngs_modulus: 2.7e8}"));
  EXPECT_EQ(both.key(), "materials.soil.shear_modulus");
  const InputError none = load_error(edited(", shear_modulus: 1.0e8}", "}"));
  EXPECT_EQ(none.key(), "materials.soil");
}

struct BadCase {
  const char* what;
  std::string text;
  std::string key;
  std::vector<std::string> message_has;
};

TEST(ScenarioYaml, EveryValidationErrorNamesTheKey) {
  const std::vector<BadCase> cases = {
      {"missing pair",
       edited("  - pair: [steel, soil]", "  - pair: [steel, steel]"),
       "interactions",
       {"soil", "steel", "no interaction"}},
      {"negative density",
       edited("density: 1300", "density: -1300"),
       "materials.soil.density",
       {"> 0"}},
      {"zero density", edited("density: 7800", "density: 0"), "materials.steel.density", {"> 0"}},
      {"poisson 0.5",
       edited("poisson: 0.37", "poisson: 0.5"),
       "materials.soil.poisson",
       {"(-1, 0.5)"}},
      {"zero radius",
       edited("radius: 0.002", "radius: 0"),
       "templates.ball.spheres.0.radius",
       {"> 0"}},
      {"negative radius",
       edited("radius: 0.003", "radius: -0.003"),
       "templates.pebble.spheres.0.radius",
       {"> 0"}},
      {"duplicate pair",
       edited("templates:", "  - {pair: [soil, steel], restitution: 0.5}\ntemplates:"),
       "interactions.2.pair",
       {"twice"}},
      {"geometry without material",
       edited("floor: {plane: {point: [0, 0, 0.001], normal: [0, 0, 2]}, material: steel}",
              "floor: {plane: {point: [0, 0, 0.001], normal: [0, 0, 2]}}"),
       "geometries.floor",
       {"material"}},
      {"box min = max",
       edited("max: [0.3, 0.05, 0.1]", "max: [0.0, 0.05, 0.1]"),
       "geometries.bin.box.max",
       {"exceed"}},
      {"box min > max",
       edited("max: [0.3, 0.05, 0.1]", "max: [0.3, 0.05, -0.1]"),
       "geometries.bin.box.max",
       {"exceed"}},
      {"restitution 0",
       edited("restitution: 0.336", "restitution: 0"),
       "interactions.0.restitution",
       {"(0, 1]"}},
      {"restitution above 1",
       edited("restitution: 0.4", "restitution: 1.2"),
       "interactions.1.restitution",
       {"(0, 1]"}},
      {"negative friction",
       edited("friction: 0.212", "friction: -0.1"),
       "interactions.0.friction",
       {">= 0"}},
      {"unknown material",
       edited("pair: [soil, soil]", "pair: [soil, soyl]"),
       "interactions.0.pair.1",
       {"soyl", "did you mean 'soil'"}},
      {"unknown template",
       edited("template: pebble", "template: peble"),
       "particles.1.template",
       {"did you mean 'pebble'"}},
      {"misspelt key",
       edited("    friction: 0.5\n", "    frictoin: 0.5\n"),
       "interactions.1.frictoin",
       {"did you mean 'friction'"}},
      {"zero duration", edited("duration: 0.02", "duration: 0"), "simulation.duration", {"> 0"}},
      {"zero cylinder radius",
       edited("radius: 0.2", "radius: 0"),
       "geometries.drum.cylinder.radius",
       {"> 0"}},
      {"zero normal",
       edited("normal: [0, 0, 2]", "normal: [0, 0, 0]"),
       "geometries.floor.plane.normal",
       {"zero"}},
      {"two shapes",
       edited("lid: {plane:", "lid: {box: {min: [0, 0, 0], max: [1, 1, 1]}, plane:"),
       "geometries.lid",
       {"exactly one shape"}},
      {"unknown rolling model",
       edited("rolling_model: none", "rolling_model: standart"),
       "interactions.1.rolling_model",
       {"did you mean 'standard'"}},
      {"not a number", edited("seed: 42", "seed: forty-two"), "simulation.seed", {"number"}},
      {"parallel_min 0",
       edited("parallel_min: 512", "parallel_min: 0"),
       "simulation.parallel_min",
       {">= 1"}},
      {"negative skin", edited("skin: 2.0e-4", "skin: -2.0e-4"), "simulation.skin", {"> 0"}},
      {"overlap warning above the stop",
       edited("skin: 2.0e-4", "skin: 2.0e-4\n  overlap_warning: 1.5"),
       "simulation.overlap_warning",
       {"(0, 1]"}},
      {"sphere orientation not a bool",
       edited("skin: 2.0e-4", "skin: 2.0e-4\n  sphere_orientation: 3"),
       "simulation.sphere_orientation",
       {"true or false"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    const InputError e = load_error(c.text);
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_EQ(e.where().file, "scenario.yaml");
    for (const std::string& part : c.message_has) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
    }
  }
}

TEST(ScenarioYaml, ErrorsPointAtTheLine) {
  const std::string text = edited("poisson: 0.3,", "poisson: 0.7,");
  EXPECT_EQ(load_error(text).where().line, line_of(text, "steel: {density"));
  const std::string typo = edited("    friction: 0.5\n", "    frictoin: 0.5\n");
  EXPECT_EQ(load_error(typo).where().line, line_of(typo, "frictoin"));
  // An error in an override points at the override.
  const InputError e = load_error(kScenario, {"simulation.duration=-1"});
  EXPECT_EQ(e.key(), "simulation.duration");
  EXPECT_EQ(e.where().file, "--set simulation.duration");
}

TEST(ScenarioYaml, ParticlesFromACsvFileNextToTheScenario) {
  const fs::path dir = fs::path(testing::TempDir()) / "clod_scenario_csv";
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "bed.csv");
    csv << "id,x,y,z\n3,0.01,0.01,0.01\n4,0.02,0.01,0.01\n";
  }
  const std::string text = edited("  - {template: pebble, position: [0.05, 0.02, 0.03]}",
                                  "  - {file: bed.csv, template: pebble}");
  const Scenario sc = load_scenario_text(text, (dir / "scenario.yaml").string()).scenario;
  ASSERT_EQ(sc.particles.size(), 3u);
  EXPECT_EQ(sc.particles[1].id, 3);
  EXPECT_EQ(sc.particles[2].template_index, 1);
  EXPECT_EQ(sc.particles[2].position, Vec3(0.02, 0.01, 0.01));
  // A missing file is reported at the key that names it.
  const InputError e = load_error(edited("  - {template: pebble, position: [0.05, 0.02, 0.03]}",
                                         "  - {file: no_such.csv, template: pebble}"));
  EXPECT_EQ(e.key(), "particles.1.file");
  EXPECT_EQ(e.where().line, line_of(kScenario, "template: pebble, position"));
  fs::remove_all(dir);
}

// Regression test (the bug is fixed): particle ids are not checked for uniqueness
// (scenario_yaml.cpp, parse_particle_source and read_particle_csv). The id is the body's stable
// global id: contact history is keyed by it (sphere_key) and final.csv is sorted by it, so two
// bodies with one id share their history keys.
TEST(ScenarioYaml, DuplicateParticleIdsAreAnInputError) {
  const std::string text = edited("  - {template: pebble, position: [0.05, 0.02, 0.03]}",
                                  "  - {template: pebble, position: [0.05, 0.02, 0.03], id: 7}");
  const InputError e = load_error(text);
  EXPECT_EQ(e.key(), "particles.1.id");
  EXPECT_NE(std::string(e.what()).find("7"), std::string::npos) << e.what();
}

TEST(ScenarioYaml, MissingFileIsAnInputError) {
  try {
    load_scenario("/nonexistent/dir/scenario.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/dir/scenario.yaml");
  }
}

}  // namespace
}  // namespace clod

namespace clod {
namespace {

TEST(ScenarioYaml, MeshGeometriesAndMotion) {
  const std::string text = edited(
      "  lid: {plane: {point: [0, 0, 0.1], normal: [0, 0, -1]}, virtual: true}",
      "  lid: {plane: {point: [0, 0, 0.1], normal: [0, 0, -1]}, virtual: true}\n"
      "  plate: {rectangle: {center: [0.1, 0.02, 0.2], size: [0.2, 0.04], divisions: [4, 2]},\n"
      "          as_mesh: true, material: steel,\n"
      "          motion: [{translate: {velocity: [0, 0, -0.1]}, start: 0.5, end: 1.0},\n"
      "                   {translate: {profile: [[1.0, 0.2, 0, 0], [1.5, 0, 0, 0]]}},\n"
      "                   {rotate: {axis: [0, 2, 0], center: [0.1, 0.02, 0.3], rpm: 60}}]}\n"
      "  wheel: {disk: {center: [0, 0, 1], normal: [1, 0, 0], radius: 0.1, segments: 10}, "
      "material: steel}\n"
      "  funnel: {cone: {center: [0, 0, 1], radii: [0.01, 0.05], length: 0.1, segments: 20}, "
      "material: steel}\n"
      "  box2: {box: {min: [0, 0, 0], max: [1, 1, 1], divisions: 2}, as_mesh: true, material: "
      "steel}");
  const Scenario sc = load_scenario_text(text, "s.yaml").scenario;
  ASSERT_EQ(sc.geometries.size(), 8u);
  const GeometrySpec& plate = sc.geometries[4];
  ASSERT_TRUE(std::holds_alternative<MeshSpec>(plate.shape));
  EXPECT_EQ(std::get<MeshSpec>(plate.shape).mesh.triangles.size(), 16u);
  ASSERT_EQ(plate.motion.translations.size(), 2u);
  EXPECT_EQ(plate.motion.translations[0].start, 0.5);
  EXPECT_EQ(plate.motion.translations[1].profile.size(), 2u);
  ASSERT_TRUE(plate.motion.rotation.has_value());
  EXPECT_NEAR(plate.motion.rotation->omega, 2.0 * M_PI, 1e-15);
  EXPECT_EQ(plate.motion.rotation->axis, Vec3(0, 1, 0));
  EXPECT_EQ(plate.torque_point, Vec3(0.1, 0.02, 0.3));  // the rotation centre
  EXPECT_EQ(std::get<MeshSpec>(sc.geometries[5].shape).mesh.triangles.size(), 10u);
  EXPECT_EQ(std::get<MeshSpec>(sc.geometries[6].shape).mesh.triangles.size(), 40u);
  const TriMesh& box = std::get<MeshSpec>(sc.geometries[7].shape).mesh;
  EXPECT_EQ(box.triangles.size(), 48u);
  EXPECT_TRUE(check_mesh(box).closed_manifold());
}

TEST(ScenarioYaml, MeshErrorsNameTheKey) {
  const std::string lid = "  lid: {plane: {point: [0, 0, 0.1], normal: [0, 0, -1]}, virtual: true}";
  struct Case {
    std::string replacement, key, says;
  };
  const std::vector<Case> cases = {
      {"  lid: {mesh: {file: missing.stl}, virtual: true}", "geometries.lid.mesh.file",
       "cannot open"},
      {"  lid: {plane: {normal: [0, 0, 1]}, as_mesh: true, virtual: true}", "geometries.lid.plane",
       "finite size"},
      {"  lid: {disk: {radius: 1}, as_mesh: true, virtual: true}", "geometries.lid.as_mesh",
       "applies to plane"},
      {"  lid: {disk: {radius: 1}, virtual: true, motion: [{translate: {velocity: [1, 0, 0], "
       "profile: [[0, 1, 0, 0]]}}]}",
       "geometries.lid.motion.0.translate", "exactly one of velocity"},
      {"  lid: {disk: {radius: 1}, virtual: true, motion: [{translate: {profile: [[1, 1, 0, 0], "
       "[0.5, 0, 0, 0]]}}]}",
       "geometries.lid.motion.0.translate.profile.1", "increase"},
      {"  lid: {disk: {radius: 1}, virtual: true, motion: [{translate: {velocity: [1, 0, 0]}, "
       "start: 2, end: 1}]}",
       "geometries.lid.motion.0.end", "> start"},
      {"  lid: {cone: {radii: [0, 0], length: 1}, virtual: true}", "geometries.lid.cone.radii",
       "not both 0"},
  };
  for (const Case& c : cases) {
    const InputError e = load_error(edited(lid, c.replacement));
    EXPECT_EQ(e.key(), c.key) << c.replacement << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clod

namespace clod {
namespace {

TEST(ScenarioYaml, StlMeshIsPlacedWeldedAndChecked) {
  const fs::path dir = fs::temp_directory_path() / "clod_mesh_yaml_test";
  fs::create_directories(dir);
  // Two triangles of a unit square whose shared corners differ by 1e-13 (welded), and one
  // triangle with three collinear corners (degenerate, removed).
  std::ofstream(dir / "square.stl")
      << "solid s\n"
         "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
         "vertex 1 1 0\nendloop\nendfacet\n"
         "facet normal 0 0 1\nouter loop\nvertex 1e-13 0 0\n"
         "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
         "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.5 0 0\n"
         "vertex 1 0 0\nendloop\nendfacet\nendsolid s\n";
  const std::string text = edited(
      "  lid: {plane: {point: [0, 0, 0.1], normal: [0, 0, -1]}, virtual: true}",
      "  lid: {mesh: {file: square.stl, scale: 0.1, rotate: [0, 0, 90], translate: [1, 2, 3]},\n"
      "        material: steel}");
  std::ofstream((dir / "s.yaml").string()) << text;
  const Scenario sc = load_scenario((dir / "s.yaml").string()).scenario;
  const GeometrySpec& g = sc.geometries.back();
  const TriMesh& m = std::get<MeshSpec>(g.shape).mesh;
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);
  // Scaled by 0.1, turned 90 degrees about z, moved by (1, 2, 3): (1, 0, 0) -> (1, 2.1, 3).
  bool found = false;
  for (const Vec3& p : m.vertices) found = found || norm(p - Vec3(1, 2.1, 3)) < 1e-15;
  EXPECT_TRUE(found);
  EXPECT_NEAR(norm(g.torque_point - Vec3(0.95, 2.05, 3)), 0.0, 1e-15);  // the surface centroid
  ASSERT_EQ(g.notes.size(), 1u);
  EXPECT_NE(g.notes[0].find("1 vertices welded"), std::string::npos) << g.notes[0];
  EXPECT_NE(g.notes[0].find("1 degenerate triangles removed"), std::string::npos) << g.notes[0];
  EXPECT_NE(g.notes[0].find("4 open edges"), std::string::npos) << g.notes[0];
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod
