// The YAML edge of model/validate: a problem's key path maps to the file and line it came from.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/scenario_yaml.hpp"

namespace clod {
namespace {

TEST(Validate, TheYamlEdgeMapsTheKeyToItsLine) {
  const std::string text =
      "simulation: {duration: 0.01}\n"
      "materials:\n"
      "  soil: {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}\n"
      "interactions:\n"
      "  - {pair: [soil, soil], restitution: 2}\n"
      "templates:\n"
      "  ball: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.002}]}\n";
  try {
    load_scenario_text(text, "s.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "interactions.0.restitution");
    EXPECT_EQ(e.where().file, "s.yaml");
    EXPECT_EQ(e.where().line, 5);
    EXPECT_EQ(e.message(), "must lie in (0, 1]");
  }
}

}  // namespace
}  // namespace clod
