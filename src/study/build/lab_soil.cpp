#include "study/build/lab_soil.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/simulation.hpp"
#include "study/build/calibration_shapes.hpp"
#include "study/build/soil.hpp"
#include "study/build/stage.hpp"

namespace clod::study {

std::vector<ParamDef> lab_soil_keys() {
  std::vector<ParamDef> k = calibration_model_keys();
  const std::vector<ParamDef> clumps = soil_clump_keys();
  k.insert(k.end(), clumps.begin(), clumps.end());
  const std::vector<ParamDef> own = soil_contact_keys();
  k.insert(k.end(), own.begin(), own.end());
  return k;
}

YAML::Node lab_soil_model(const Params& p, std::uint64_t seed, double max_speed) {
  YAML::Node root = calibration_model(p, seed, max_speed);
  apply_soil_contact(root, p);
  return root;
}

YAML::Node lab_soil_factory(const Params& p, const std::string& region, double mass) {
  YAML::Node f;
  f["name"] = "pour";
  f["region"] = region;
  f["templates"]["long2"] = num(p["long_fraction"]);
  f["templates"]["triple3"] = num(1.0 - p["long_fraction"]);
  f["total_mass"] = num(mass);
  f["velocity"] = vec({0, 0, 0});
  f["size"]["distribution"] = "normal";
  f["size"]["mean"] = num(p["scale_mean"]);
  f["size"]["std"] = num(p["scale_std"]);
  f["size"]["min"] = num(p["scale_min"]);
  f["size"]["max"] = num(p["scale_max"]);
  f["max_attempts"] = 200;
  return f;
}

void add_lab_bed(YAML::Node& root, const std::string& bed_checkpoint) {
  add_bed(root, bed_checkpoint);
}

double lab_particle_size(const Params& p) { return 0.005 * p["scale_max"]; }

void check_lab_soil(const Params& p) {
  if (p["scale_min"] > p["scale_mean"] || p["scale_max"] < p["scale_mean"]) {
    option_error("--set scale_min", "the caps must bracket the mean size factor");
  }
  (void)rolling_limiter_key(p);
}

nlohmann::ordered_json measure_lab_bed(const Simulation& sim, double radius,
                                       std::pair<double, double> centre, double area) {
  const BodyStore& b = sim.bodies();
  const SphereStore& s = sim.spheres();
  constexpr double kColumn = 0.010;
  std::map<std::pair<int, int>, double> top;
  double highest = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3& x = s.position[k];
    highest = std::max(highest, x.z + s.radius[k]);
    if (std::hypot(x.x - centre.first, x.y - centre.second) > 0.8 * radius) {
      continue;
    }
    const auto key = std::pair{static_cast<int>(std::floor(x.x / kColumn)),
                               static_cast<int>(std::floor(x.y / kColumn))};
    double& t = top[key];
    t = std::max(t, x.z + s.radius[k]);
  }
  std::vector<double> sorted;
  for (const auto& [key, t] : top) {
    sorted.push_back(t);
  }
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double height =
      n == 0 ? 0.0 : (n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]));
  double mass = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    mass += b.mass[k];
  }
  nlohmann::ordered_json j;
  j["particles"] = b.size();
  j["mass"] = mass;
  j["bed_height"] = height;
  j["bed_height_measure"] = fmt::format(
      "median over {} columns of {:g} mm inside 0.8 of the radius of the top of the highest "
      "sphere (z + r) in each",
      n, 1000 * kColumn);
  j["bulk_density"] = height > 0 ? mass / (area * height) : 0.0;
  j["bed_top"] = highest;
  j["kinetic_energy"] = sim.kinetic_energy();
  return j;
}

}  // namespace clod::study
