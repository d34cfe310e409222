// repose (the funnel and the cylinder methods) and cone (the ASABE cone penetrometer): the
// calibration experiments of the bulk soil (STUDY.md section 3, docs/calibration.md).
//
// The heap stands on a steel plate at z = 0 around the vertical axis x = y = 0; its angle is
// measured from the particles at the end (study/experiments/heap_angle.hpp).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "engine/simulation.hpp"
#include "study/build/calibration_shapes.hpp"
#include "study/experiment/experiment_context.hpp"
#include "study/experiments/heap_angle.hpp"

namespace clod::study {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<ParamDef> repose_keys() {
  // clang-format off
  std::vector<ParamDef> k = {
    {"method", 0, "0/1", "0 the funnel (STUDY.md section 3), 1 a cylinder lifted from the plate (--method cylinder)", 0, 1},
    {"mass", 0.150, "kg", "soil filled in", 1e-5, 100},
    {"funnel_top_diameter", 0.200, "m", "funnel: top diameter", 0.01, 10},
    {"outlet_diameter", 0.040, "m", "funnel: outlet diameter", 0.005, 10},
    {"funnel_angle", 60, "deg", "funnel wall against the horizontal (sets its height)", 10, 85, true},
    {"outlet_height", 0.050, "m", "the funnel's outlet above the plate", 0.005, 10},
    {"gate_speed", 1.0, "m/s", "the plate closing the outlet is pulled away along +x", 1e-3, 100},
    {"cylinder_diameter", 0.050, "m", "cylinder: inside diameter", 0.005, 10, true},
    {"cylinder_height", 0.100, "m", "cylinder: height", 0.005, 10, true},
    {"lift_speed", 0.05, "m/s", "cylinder: lifted at this speed", 1e-4, 10, true},
    {"fill_rate", 1.0, "kg/s", "the factory pours at this rate", 1e-4, 1e4, true},
    {"fill_speed", 0.5, "m/s", "downward speed of the poured particles", 0, 100, true},
    {"settle_time", 0.3, "s", "after the pour, before the outlet opens (the cylinder lifts)", 0, 100, true},
    {"heap_time", 1.0, "s", "after the outlet opened (the cylinder left): the heap forms and comes to rest", 0.01, 100, true},
    {"long_fraction", 0.5, "-", "number fraction of 2-sphere clumps (the rest 3-sphere)", 0, 1, true},
    {"scale_mean", 0.98, "-", "size factor, truncated normal: mean", 0.01, 100},
    {"scale_std", 0.379, "-", "size factor: standard deviation", 0, 100},
    {"scale_min", 0.827, "-", "size factor: lower cap", 0.01, 100},
    {"scale_max", 1.25, "-", "size factor: upper cap", 0.01, 100},
    {"sectors", 8, "-", "azimuthal sectors of the angle measure", 8, 360},
    {"bin_width", 0.005, "m", "radial bins of the heap's surface", 1e-4, 1, true},
    {"lower_fraction", 0.2, "-", "the flank starts above this fraction of the heap's height (the toe left out)", 0, 0.9, true},
    {"upper_fraction", 0.8, "-", "and ends below this one (the apex left out)", 0.1, 1, true},
    {"section_half_width", 0.01, "m", "half width of the central section (|y| <=) for the left and right slopes", 1e-4, 1, true},
    {"vtk_every", 0, "s", "VTK frames (0: none)", 0, 100},
  };
  // clang-format on
  for (ParamDef& d : calibration_model_keys()) {
    k.push_back(d);
  }
  return k;
}

double funnel_height(const Params& p) {
  return 0.5 * (p["funnel_top_diameter"] - p["outlet_diameter"]) *
         std::tan(p["funnel_angle"] * kDeg);
}

void check_repose(Context& c) {
  const Params& p = c.keys;
  if (p["outlet_diameter"] >= p["funnel_top_diameter"]) {
    option_error("--set outlet_diameter", "must be less than funnel_top_diameter");
  }
  if (p["lower_fraction"] >= p["upper_fraction"]) {
    option_error("--set lower_fraction", "must be below upper_fraction");
  }
  if (p["scale_min"] > p["scale_mean"] || p["scale_max"] < p["scale_mean"]) {
    option_error("--set scale_min", "the caps must bracket the mean size factor");
  }
  const double size = 0.005 * p["scale_max"];
  const double opening = p["method"] > 0.5 ? p["cylinder_diameter"] : p["outlet_diameter"];
  if (opening < 3.0 * size) {
    option_error(p["method"] > 0.5 ? "--set cylinder_diameter" : "--set outlet_diameter",
                 fmt::format("{:.4g} m is under three particles ({:.3g} m each)", opening, size));
  }
}

YAML::Node pour(const Params& p, const std::string& region) {
  YAML::Node f;
  f["name"] = "fill";
  f["region"] = region;
  f["templates"]["long2"] = num(p["long_fraction"]);
  f["templates"]["triple3"] = num(1.0 - p["long_fraction"]);
  f["total_mass"] = num(p["mass"]);
  f["rate"] = num(p["fill_rate"]);
  f["velocity"] = vec({0, 0, -p["fill_speed"]});
  f["size"]["distribution"] = "normal";
  f["size"]["mean"] = num(p["scale_mean"]);
  f["size"]["std"] = num(p["scale_std"]);
  f["size"]["min"] = num(p["scale_min"]);
  f["size"]["max"] = num(p["scale_max"]);
  return f;
}

YAML::Node virtual_cylinder(double radius, double z0, double z1) {
  YAML::Node g;
  g["cylinder"]["center"] = vec({0, 0, 0.5 * (z0 + z1)});
  g["cylinder"]["axis"] = vec({0, 0, 1});
  g["cylinder"]["radius"] = num(radius);
  g["cylinder"]["length"] = num(z1 - z0);
  g["virtual"] = true;
  return g;
}

/// The funnel: a cone mantle from the outlet up, the gate under the outlet, the pour above.
/// Returns the time the gate starts to move.
double add_funnel(YAML::Node& root, const Params& p, double pour_end) {
  const double z0 = p["outlet_height"], h = funnel_height(p);
  const double ro = 0.5 * p["outlet_diameter"], rt = 0.5 * p["funnel_top_diameter"];
  YAML::Node f;
  f["cone"]["center"] = vec({0, 0, z0 + 0.5 * h});
  f["cone"]["axis"] = vec({0, 0, 1});
  f["cone"]["radii"] = vec({ro, rt});
  f["cone"]["length"] = num(h);
  f["cone"]["segments"] = 64;
  f["material"] = "steel";
  root["geometries"]["funnel"] = f;
  const double open = pour_end + p["settle_time"];
  const double side = 2.0 * ro + 0.02;
  YAML::Node g;
  g["plane"]["point"] = vec({0, 0, z0});
  g["plane"]["normal"] = vec({0, 0, 1});
  g["plane"]["size"] = vec({side, side});
  g["as_mesh"] = true;
  g["material"] = "steel";
  YAML::Node away;
  away["translate"]["velocity"] = vec({p["gate_speed"], 0, 0});
  away["start"] = num(open);
  g["motion"].push_back(away);
  g["active_until"] = num(open + side / p["gate_speed"]);
  root["geometries"]["gate"] = g;
  // The pour fills the upper part of the funnel, inside its wall with a particle to spare.
  const double size = 0.005 * p["scale_max"];
  const double r_fill = rt * 0.5 + 0.5 * ro - size;
  root["geometries"]["fill_region"] = virtual_cylinder(r_fill, z0 + h, z0 + h + 0.03);
  return open;
}

/// The cylinder standing on the plate, filled from above, lifted at lift_speed. Returns the
/// time it has left the heap.
double add_cylinder(YAML::Node& root, const Params& p, double pour_end) {
  const double r = 0.5 * p["cylinder_diameter"], h = p["cylinder_height"];
  const double lift = pour_end + p["settle_time"];
  YAML::Node g;
  g["cylinder"]["center"] = vec({0, 0, 0.5 * h + 0.0002});
  g["cylinder"]["axis"] = vec({0, 0, 1});
  g["cylinder"]["radius"] = num(r);
  g["cylinder"]["length"] = num(h);
  g["cylinder"]["segments"] = 64;
  g["as_mesh"] = true;
  g["material"] = "steel";
  YAML::Node up;
  up["translate"]["velocity"] = vec({0, 0, p["lift_speed"]});
  up["start"] = num(lift);
  g["motion"].push_back(up);
  const double gone = lift + h / p["lift_speed"];
  g["active_until"] = num(gone);
  root["geometries"]["cylinder"] = g;
  const double size = 0.005 * p["scale_max"];
  // The pour fills the cylinder's upper 70 %: the particles find room as the first ones fall.
  root["geometries"]["fill_region"] = virtual_cylinder(r - size, 0.3 * h, h);
  return gone;
}

/// The heap's figures from the final state: the particles below the outlet (the funnel's
/// leftovers are not the heap).
nlohmann::ordered_json measure_heap(const Simulation& sim, const Params& p, double top) {
  std::vector<Vec3> centers;
  std::vector<double> radii;
  const SphereStore& s = sim.spheres();
  const BodyStore& b = sim.bodies();
  double heap_mass = 0.0, held = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    (b.position[i].z < top ? heap_mass : held) += b.mass[i];
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.position[k].z < top) {
      centers.push_back(s.position[k]);
      radii.push_back(s.radius[k]);
    }
  }
  HeapAngleOptions o;
  o.sectors = static_cast<int>(p["sectors"]);
  o.bin_width = p["bin_width"];
  o.lower_fraction = p["lower_fraction"];
  o.upper_fraction = p["upper_fraction"];
  o.section_half_width = p["section_half_width"];
  const HeapAngle a = measure_heap_angle(centers, radii, o);
  nlohmann::ordered_json j;
  j["angle"] = a.mean;
  j["angle_sd"] = a.sd;
  j["fitted_sectors"] = a.fitted_sectors;
  j["sector_angles"] = nlohmann::ordered_json::array();
  for (const FlankFit& f : a.sector) {
    j["sector_angles"].push_back(std::isfinite(f.angle) ? nlohmann::ordered_json(f.angle)
                                                        : nlohmann::ordered_json(nullptr));
  }
  j["left_angle"] = a.left.angle;
  j["right_angle"] = a.right.angle;
  j["section_angle"] = a.section_mean;
  j["height"] = a.height;
  j["heap_mass"] = heap_mass;
  j["held_mass"] = held;
  j["kinetic_energy"] = sim.kinetic_energy();
  return j;
}

double finite_or_nan(const nlohmann::ordered_json& v) {
  return v.is_number() ? v.get<double>() : std::nan("");
}

void run_repose(Context& c) {
  const Params& p = c.keys;
  const bool cylinder = p["method"] > 0.5;
  YAML::Node root = calibration_model(p, c.seed(), 3.0);
  add_plate(root, "steel", {0, 0, 0}, 0.0);
  const double pour_end = p["mass"] / p["fill_rate"];
  const double start = cylinder ? add_cylinder(root, p, pour_end) : add_funnel(root, p, pour_end);
  root["factories"].push_back(pour(p, "fill_region"));
  root["simulation"]["duration"] = num(start + p["heap_time"]);
  root["output"]["timeseries_every"] = num(0.01);
  root["output"]["vtk_every"] = num(p["vtk_every"]);
  const double top = cylinder ? 1e9 : p["outlet_height"];
  const StageResult r =
      run_stage(c.out, root, c.stage(c.options.name, true),
                [&p, top](const Simulation& sim) { return measure_heap(sim, p, top); });
  const auto& m = r.measures;
  c.json["heap"] = m;
  c.json["method"] = cylinder ? "cylinder" : "funnel";
  if (!cylinder) {
    c.json["funnel_height"] = funnel_height(p);
  }
  c.figure("angle_of_repose", finite_or_nan(m["angle"]), "deg",
           fmt::format("mean over {} sectors of the flank's fitted slope", p["sectors"]));
  c.figure("angle_sd", finite_or_nan(m["angle_sd"]), "deg", "standard deviation over the sectors");
  c.figure("left_angle", finite_or_nan(m["left_angle"]), "deg", "central section, left (x < 0)");
  c.figure("right_angle", finite_or_nan(m["right_angle"]), "deg", "central section, right");
  c.figure("heap_height", m["height"], "m", "highest point of the heap above the plate");
  c.figure("heap_mass", m["heap_mass"], "kg", cylinder ? "all of the soil" : "below the outlet");
  if (!cylinder) {
    c.figure("held_mass", m["held_mass"], "kg", "left in the funnel");
  }
  c.figure("kinetic_energy", m["kinetic_energy"], "J", "at the end (the heap at rest: near 0)");
  if (m["fitted_sectors"].get<int>() < static_cast<int>(p["sectors"])) {
    c.warn(fmt::format("only {} of {} sectors had a flank to fit", m["fitted_sectors"].get<int>(),
                       p["sectors"]));
  }
  const double poured = m["heap_mass"].get<double>() + m["held_mass"].get<double>();
  if (poured < 0.98 * p["mass"]) {
    c.warn(
        fmt::format("the factory placed {:.4g} of {:.4g} kg (no room in its region: lower "
                    "fill_rate)",
                    poured, p["mass"]));
  }
  if (!cylinder && m["held_mass"].get<double>() > 0.1 * p["mass"]) {
    c.warn(fmt::format("{:.3g} kg of the soil stayed in the funnel (it arched)",
                       m["held_mass"].get<double>()));
  }
}

}  // namespace

std::vector<ExperimentDef> calibration_experiments() {
  std::vector<ExperimentDef> e = single_body_experiments();
  e.push_back({"repose",
               "angle of repose: a heap from a funnel (or a lifted cylinder)",
               [](const ExperimentOptions&) { return repose_keys(); },
               check_repose,
               run_repose,
               {.takes_method = true}});
  e.push_back(cone_experiment());
  return e;
}

}  // namespace clod::study
