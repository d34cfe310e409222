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

/// One key per line, so that each case knows the line its key is on.
const char* const kBase =
    "simulation:\n"                                                              // 1
    "  duration: 0.01\n"                                                         // 2
    "  skin: 1.0e-4\n"                                                           // 3
    "materials:\n"                                                               // 4
    "  soil: {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}\n"             // 5
    "interactions:\n"                                                            // 6
    "  - pair: [soil, soil]\n"                                                   // 7
    "    restitution: 0.5\n"                                                     // 8
    "    rolling_damping: 0.3\n"                                                 // 9
    "    cohesion: {model: jkr, surface_energy: 0.1}\n"                          // 10
    "    bond: {normal_stiffness: 1.0e9, shear_stiffness: 1.0e9,\n"              // 11
    "           critical_normal_stress: 1.0e6, critical_shear_stress: 1.0e6}\n"  // 12
    "templates:\n"                                                               // 13
    "  ball: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.002}]}\n"  // 14
    "geometries:\n"                                                              // 15
    "  fill: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}, virtual: true}\n"     // 16
    "factories:\n"                                                               // 17
    "  - name: fill\n"                                                           // 18
    "    region: fill\n"                                                         // 19
    "    templates: {ball: 1}\n"                                                 // 20
    "    count: 10\n"                                                            // 21
    "    start: 0\n"                                                             // 22
    "output: {timeseries_every: 0.001}\n";                                       // 23

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(Validate, ChecksOfEachFamilyGiveTheFileAndLine) {
  struct Case {
    const char* from;
    const char* to;
    const char* key;
    int line;
  };
  const Case cases[] = {
      {"rolling_damping: 0.3", "rolling_damping: -0.3", "interactions.0.rolling_damping", 9},
      {"surface_energy: 0.1", "surface_energy: -0.1", "interactions.0.cohesion.surface_energy", 10},
      {"critical_shear_stress: 1.0e6", "critical_shear_stress: -1.0e6",
       "interactions.0.bond.critical_shear_stress", 12},
      {"radius: 0.002", "radius: -0.002", "templates.ball.spheres.0.radius", 14},
      {"skin: 1.0e-4", "skin: -1.0e-4", "simulation.skin", 3},
      {"start: 0", "start: -1", "factories.0.start", 22},
      {"templates: {ball: 1}", "templates: {ball: 0.5}", "factories.0.templates", 20},
      {"timeseries_every: 0.001", "timeseries_every: -1", "output.timeseries_every", 23},
  };
  ASSERT_NO_THROW(load_scenario_text(kBase, "s.yaml"));
  for (const Case& c : cases) {
    try {
      load_scenario_text(replace(kBase, c.from, c.to), "s.yaml");
      ADD_FAILURE() << "no error for " << c.key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key);
      EXPECT_EQ(e.where().file, "s.yaml") << c.key;
      EXPECT_EQ(e.where().line, c.line) << c.key;
    }
  }
}

}  // namespace
}  // namespace clod
