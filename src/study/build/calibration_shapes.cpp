#include "study/build/calibration_shapes.hpp"

#include <stdexcept>

#include "study/build/soil.hpp"
#include "study/build/stage.hpp"

namespace clod::study {

std::vector<ParamDef> calibration_model_keys() {
  // clang-format off
  return {
    {"surface_energy", 0.74, "J/m^2", "JKR surface energy soil-soil", 0, 1e3},
    {"rolling_limiter", 1, "0/1/2", "standard rolling torque capped: 0 never, 1 per contact at I|w|/dt, 2 per body, sticking (soil_model eepa: 2 by default)", 0, 2, true},
    {"rayleigh_fraction", 0.2, "-", "time step as a fraction of the Rayleigh step", 0.001, 1},
  };
  // clang-format on
}

YAML::Node calibration_model(const Params& p, std::uint64_t seed, double max_speed) {
  SoilModelValues v;
  v.surface_energy = p["surface_energy"];
  v.rolling_limiter = rolling_limiter_key(p);
  v.rayleigh_fraction = p["rayleigh_fraction"];
  v.max_speed = max_speed;
  return soil_model(v, seed);
}

namespace {

YAML::Node sphere_at(double x, double y, double r) {
  YAML::Node s;
  s["center"] = vec({x, y, 0.0});
  s["radius"] = num(r);
  s.SetStyle(YAML::EmitterStyle::Flow);
  return s;
}

}  // namespace

Shape add_shape(YAML::Node& root, int shape, double radius) {
  // The study's clumps have spheres of 2 mm (STUDY.md section 3): scaled to `radius`.
  const double s = radius / 0.002;
  YAML::Node t;
  t["material"] = "soil";
  switch (shape) {
    case 0:
      t["spheres"].push_back(sphere_at(0, 0, radius));
      break;
    case 1:
      t["spheres"].push_back(sphere_at(0.0005 * s, 0, radius));
      t["spheres"].push_back(sphere_at(-0.0005 * s, 0, radius));
      break;
    case 2:
      // Centred on the mean of its centres (the engine puts it on the union's centre of mass);
      // symmetric about y = 0 and z = 0, so its principal axes are x, y, z: it lies flat.
      for (const auto& [x, y] : {std::pair{0.0, 0.0}, {-0.00071, 0.00041}, {-0.00071, -0.00041}}) {
        t["spheres"].push_back(sphere_at((x + 0.00071 * 2.0 / 3.0) * s, y * s, radius));
      }
      break;
    case 3:
      for (const auto& [x, y] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {-1.0, 1.0}, {1.0, 1.0}}) {
        t["spheres"].push_back(sphere_at(x * radius, y * radius, radius));
      }
      break;
    default:
      throw std::invalid_argument("add_shape: no shape " + std::to_string(shape));
  }
  const std::string name = shape == 0 ? "ball" : shape == 3 ? "block" : "clump";
  root["templates"][name] = t;
  return {name, radius};
}

void add_plate(YAML::Node& root, const std::string& material, const Vec3& point, double size) {
  YAML::Node g;
  g["plane"]["point"] = vec(point);
  g["plane"]["normal"] = vec({0, 0, 1});
  if (size > 0.0) {
    g["plane"]["size"] = vec({size, size});
    g["as_mesh"] = true;
  }
  g["material"] = material;
  root["geometries"]["plate"] = g;
}

}  // namespace clod::study
