#pragma once
// scenario.yaml -> Scenario: parse and validate (DESIGN.md "Scenario file"). Every problem is an
// InputError naming the file, the line and the dotted key; warnings are returned, not printed.
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace clod {

struct ScenarioLoad {
  Scenario scenario;
  std::vector<std::string> warnings;
};

/// Reads `file`, applies the `--set` overrides in order, validates.
ScenarioLoad load_scenario(const std::string& file, const std::vector<std::string>& overrides = {});
/// The same from YAML text (`name` is used in messages and for relative paths).
ScenarioLoad load_scenario_text(const std::string& text, const std::string& name,
                                const std::vector<std::string>& overrides = {});

}  // namespace clod
