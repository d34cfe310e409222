#pragma once
// The `geometries` section of a scenario: analytic walls, triangle meshes (STL files and
// generated shapes), their motion and the mesh checks. Used by io/scenario_yaml.cpp.
#include "io/yaml_reader.hpp"
#include "model/scenario.hpp"

namespace clod {

/// The index of the material named by `v`; fails with a suggestion when there is none.
int material_index(const Scenario& sc, const YamlValue& v);

/// Reads every geometry into sc.geometries (STL paths relative to sc.source_file).
void parse_geometries(const YamlValue& v, Scenario& sc);

}  // namespace clod
