#pragma once
// The bodies of a scenario: the `particles`, `factories` and `specimens` sections (templates,
// materials and geometries already read). Used by io/scenario_yaml.cpp.
#include "io/yaml_reader.hpp"
#include "model/scenario.hpp"

namespace clod {

/// One source or a list of them: placed templates, or a particle CSV with its bond CSV; ids unique.
void parse_particles(const YamlValue& v, Scenario& sc);
/// Every factory into sc.factories.
void parse_factories(const YamlValue& v, Scenario& sc);
/// Every specimen (the straw tube, ...) into sc.specimens.
void parse_specimens(const YamlValue& v, Scenario& sc);

}  // namespace clod
