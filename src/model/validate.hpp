#pragma once
// The checks of a scenario as a model, whoever built it (a YAML file, `clod experiment`, a test,
// `clod demo`): each problem names its dotted key path ("materials.soil.density",
// "interactions.1.restitution"); the YAML edge maps the path to the file and line it came from
// (Scenario::where). The reader keeps only what is about the text: types, unknown keys, syntax.
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace clod {

struct Problem {
  std::string key;      ///< dotted key path
  std::string message;  ///< what is wrong and, where it helps, what to write instead
};

/// Every problem found, in the order of the sections (simulation, materials, interactions,
/// templates, the interaction table as a whole).
std::vector<Problem> validate(const Scenario& sc);
/// This machine's physical memory (bytes), 0 when unknown.
double physical_memory_bytes();

/// Throws the first problem as an InputError at sc.where(key).
void require_valid(const Scenario& sc);

}  // namespace clod
