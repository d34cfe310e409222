#pragma once
// Pieces shared by the calibration experiments (drop, incline, repose, cone; docs/calibration.md):
// the study's soil model with the keys that change it, the bodies they test and the plate.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "study/build/params.hpp"

namespace clod::study {

/// surface_energy, rolling_limiter and rayleigh_fraction: the keys of the soil model.
std::vector<ParamDef> calibration_model_keys();

/// The study's soil model (soil.hpp) from those keys; `max_speed` (m/s) for the Hertz check.
YAML::Node calibration_model(const Params& p, std::uint64_t seed, double max_speed);

struct Shape {
  std::string name;     ///< template name
  double lowest = 0.0;  ///< m, centre of mass above the body's lowest point (identity orientation)
};

/// Adds the template of `shape` (0 a sphere of `radius`, 1 the study's 2-sphere clump, 2 the
/// 3-sphere clump, 3 a block of 2 x 2 spheres of `radius`): the clumps scaled so their spheres
/// have `radius`, lying in the xy plane (their templates are already in their principal frame).
Shape add_shape(YAML::Node& root, int shape, double radius);

/// A steel or soil plate `plate` through `point` with normal +z: the analytic plane when `size`
/// is 0, else a square mesh of side `size` (which may move).
void add_plate(YAML::Node& root, const std::string& material, const Vec3& point, double size);

}  // namespace clod::study
