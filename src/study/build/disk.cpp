#include "study/build/disk.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "geometry/stl.hpp"
#include "opener/disk_opener.hpp"
#include "opener/profile.hpp"

namespace clod::study {

std::vector<ParamDef> disk_keys() {
  // clang-format off
  return {
    {"disk_diameter", 0.3556, "m", "nominal outer diameter (14 in, from rpm and travel speed)", 0.01, 10, true},
    {"disk_thickness", 0.004, "m", "disk thickness", 1e-4, 0.1, true},
    {"bevel_width", 0.010, "m", "radial width of the single bevel", 0, 1, true},
    {"edge_thickness", 0.0005, "m", "thickness left at the rim", 1e-5, 0.1, true},
    {"hub_diameter", 0.050, "m", "hub hole", 0.001, 1},
    {"mesh_resolution", 0.001, "m", "longest rim edge of the mesh", 1e-5, 0.1},
    {"mesh_face_size", 0.010, "m", "element size of the faces away from the rim", 1e-4, 1},
  };
  // clang-format on
}

double half_chord(double r, double depth) {
  const double d = std::clamp(depth, 0.0, r);
  return std::sqrt(std::max(0.0, r * r - (r - d) * (r - d)));
}

void check_disk_choice(const DiskChoice& c) {
  if (!c.stl.empty()) {
    if (!std::filesystem::exists(c.stl)) {
      throw InputError(SourceLocation{"command line", 0, 0}, "--opener",
                       fmt::format("no such file '{}'", c.stl));
    }
    return;
  }
  if (!(c.magnification > 0.0) || !std::isfinite(c.magnification)) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--magnification",
                     fmt::format("must be > 0, got {}", c.magnification));
  }
  if (!opener::is_builtin_profile(c.profile) && !std::filesystem::exists(c.profile)) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--profile",
                     fmt::format("unknown profile '{}' (built in: original, no1, no2, no3; or a "
                                 "profile CSV file)",
                                 c.profile));
  }
}

Disk make_disk(const DiskChoice& c, const Params& p) {
  check_disk_choice(c);
  Disk d;
  if (!c.stl.empty()) {
    d.mesh = read_stl(c.stl);
    d.name = c.stl;
  } else {
    const opener::Profile prof = opener::is_builtin_profile(c.profile)
                                     ? opener::builtin_profile(c.profile)
                                     : opener::read_profile_csv(c.profile);
    opener::DiskParams dp;
    dp.diameter = p["disk_diameter"];
    dp.thickness = p["disk_thickness"];
    dp.bevel_width = p["bevel_width"];
    dp.edge_thickness = p["edge_thickness"];
    dp.hub_diameter = p["hub_diameter"];
    dp.resolution = p["mesh_resolution"];
    dp.face_size = p["mesh_face_size"];
    dp.magnification = c.magnification;
    const opener::DiskOpener o = opener::build_disk_opener(prof, dp);
    d.mesh = o.mesh;
    d.repeats = o.repeats;
    d.tooth_depth = o.tooth_depth;
    d.name = fmt::format("{} at {:g}x", prof.name, c.magnification);
  }
  for (const Vec3& v : d.mesh.vertices) {
    d.radius = std::max(d.radius, std::hypot(v.x, v.z));
  }
  d.triangles = d.mesh.triangles.size();
  return d;
}

}  // namespace clod::study
