// model/validate: a scenario built in C++ gets the checks of a file, by key path
// (tests/unit/io/test_validate_edge.cpp: read from YAML, the path maps to the file and line).
#include "model/validate.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

namespace clod {
namespace {

Scenario two_materials() {
  Scenario sc;
  sc.simulation.duration = 0.01;
  sc.materials = {MaterialSpec{"soil", 1300, 0.37, 2.74e8, 1e8, {}},
                  MaterialSpec{"steel", 7850, 0.3, 2.054e11, 7.9e10, {}}};
  InteractionSpec ss;
  sc.interactions = {ss};
  sc.templates = {TemplateSpec{"ball", 0, {SphereSpec{{0, 0, 0}, 0.002}}, {}}};
  GeometrySpec floor;
  floor.name = "floor";
  floor.shape = PlaneSpec{};
  floor.material = 1;
  sc.geometries = {floor};
  return sc;
}

TEST(Validate, MissingPairOfABuiltScenarioIsNamed) {
  const auto problems = validate(two_materials());
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].key, "interactions");
  EXPECT_NE(problems[0].message.find("[soil, steel]"), std::string::npos) << problems[0].message;
}

TEST(Validate, RangesByKeyPath) {
  Scenario sc = two_materials();
  InteractionSpec sw;
  sw.material_b = 1;
  sw.restitution = 1.5;
  sw.friction = -0.1;
  sc.interactions.push_back(sw);
  sc.materials[1].density = 0.0;
  sc.templates[0].spheres[0].radius = -1.0;
  const auto problems = validate(sc);
  std::vector<std::string> keys;
  for (const Problem& p : problems) {
    keys.push_back(p.key);
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"materials.steel.density", "interactions.1.restitution",
                                            "interactions.1.friction",
                                            "templates.ball.spheres.0.radius"}));
  EXPECT_THROW(require_valid(sc), InputError);
}

TEST(Validate, AValidScenarioHasNoProblems) {
  Scenario sc = two_materials();
  InteractionSpec sw;
  sw.material_b = 1;
  sc.interactions.push_back(sw);
  EXPECT_TRUE(validate(sc).empty());
}

}  // namespace
}  // namespace clod
