#include "model/scenario.hpp"

namespace clod {

SourceLocation Scenario::where(const std::string& key) const {
  const auto it = locations.find(key);
  if (it != locations.end()) return it->second;
  return SourceLocation{source_file, 0, 0};
}

int Scenario::find_material(const std::string& name) const {
  for (std::size_t k = 0; k < materials.size(); ++k) {
    if (materials[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace clod
