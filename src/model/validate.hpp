#pragma once
// The checks of a scenario as a model, whoever built it (a YAML file, `clod experiment`, a test,
// `clod demo`): each problem names its dotted key path ("materials.soil.density",
// "interactions.1.restitution"); the YAML edge maps the path to the file and line it came from
// (Scenario::where). The readers keep only what is about the text: types, unknown and required
// keys, names, and an explicit 0 where the model's 0 means "derived" (io/*_yaml.cpp).
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace clod {

struct Problem {
  std::string key;      ///< dotted key path
  std::string message;  ///< what is wrong and, where it helps, what to write instead
};

/// Every problem found, in the order of the sections (simulation, materials, interactions,
/// templates, geometries, factories, output, then the scenario as a whole).
std::vector<Problem> validate(const Scenario& sc);

struct TubeSpecimenSpec;
/// The checks of a straw tube before model/specimen's expand_tube, by key path under `key`
/// ("specimens.0"): its sizes against its particle, its bond and the press's timing (which the
/// sizes must be valid to compute), and the names its parts would take.
std::vector<Problem> validate_tube(const TubeSpecimenSpec& spec, const Scenario& sc,
                                   const std::string& key);
/// This machine's physical memory (bytes), 0 when unknown.
double physical_memory_bytes();

/// Throws the first problem as an InputError at sc.where(key).
void require_valid(const Scenario& sc);
/// The same for a list of problems found on `sc` (by validate_tube, say).
void require_none(const std::vector<Problem>& problems, const Scenario& sc);

/// The problems of each value on its own (ranges, and references between sections), without the
/// checks of the scenario as a whole (the interaction table's coverage, magnitudes, memory).
std::vector<Problem> validate_values(const Scenario& sc);
/// For a reader that builds on the values it has read so far (a specimen on its template's
/// radius): throws the first problem of validate_values as an InputError at sc.where(key).
void require_valid_values(const Scenario& sc);

}  // namespace clod
