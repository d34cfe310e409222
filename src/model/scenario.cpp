#include "model/scenario.hpp"

#include <cmath>

namespace clod {

SourceLocation Scenario::where(const std::string& key) const {
  const auto it = locations.find(key);
  if (it != locations.end()) {
    return it->second;
  }
  return SourceLocation{source_file, 0, 0};
}

void rectangle_axes(const RectangleSpec& r, Vec3& u, Vec3& v) {
  const Vec3 n = normalized(r.normal);
  // The world axis least aligned with the normal, made perpendicular to it.
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  const Vec3 e = ax <= ay && ax <= az ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  u = normalized(e - dot(e, n) * n);
  v = cross(n, u);
}

int Scenario::find_material(const std::string& name) const {
  for (std::size_t k = 0; k < materials.size(); ++k) {
    if (materials[k].name == name) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

}  // namespace clod
