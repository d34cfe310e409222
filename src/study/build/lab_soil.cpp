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
  // clang-format off
  const std::vector<ParamDef> own = {
    {"eepa", 0, "0/1", "soil-soil contact: 0 Hertz-Mindlin with JKR (the paper), 1 EEPA (docs/contact-models.md)", 0, 1, true},
    {"plasticity_ratio", 0.8, "-", "EEPA lambda_p = 1 - k1/k2 (eepa: 1)", 0, 0.99, true},
    {"pull_off_force", 0, "N", "EEPA constant pull-off force f0 (eepa: 1)", 0, 1, true},
    {"eepa_surface_energy", 0, "J/m^2", "EEPA surface energy of the adhesive branch (eepa: 1)", 0, 1e3, true},
    {"slope_exponent", 1.5, "-", "EEPA slope exponent n (eepa: 1)", 1, 2, true},
  };
  // clang-format on
  k.insert(k.end(), own.begin(), own.end());
  return k;
}

YAML::Node lab_soil_model(const Params& p, std::uint64_t seed, double max_speed) {
  YAML::Node root = calibration_model(p, seed, max_speed);
  if (p["eepa"] != 0.0 && p["eepa"] != 1.0) {
    option_error("--set eepa", fmt::format("{} is not 0 (JKR) or 1 (EEPA)", p["eepa"]));
  }
  if (p["eepa"] == 1.0) {
    // interactions[0] is soil-soil (soil_model): EEPA in place of JKR; soil-steel stays Hertz.
    YAML::Node ss = root["interactions"][0];
    ss.remove("cohesion");
    ss["normal_model"] = "eepa";
    ss["eepa"]["plasticity_ratio"] = num(p["plasticity_ratio"]);
    ss["eepa"]["slope_exponent"] = num(p["slope_exponent"]);
    ss["eepa"]["pull_off_force"] = num(p["pull_off_force"]);
    ss["eepa"]["surface_energy"] = num(p["eepa_surface_energy"]);
  }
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
