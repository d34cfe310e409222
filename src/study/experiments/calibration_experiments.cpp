// drop and incline: the calibration experiments of single bodies (STUDY.md section 3,
// docs/calibration.md). Each tells which bulk behaviour a set of pair coefficients gives: the
// rebound of a particle dropped on a plate (restitution), the tilt at which a block on a plate
// starts to slide (static friction).
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "engine/simulation.hpp"
#include "study/build/calibration_shapes.hpp"
#include "study/experiment/experiment_context.hpp"

namespace clod::study {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// ---- drop ------------------------------------------------------------------------------------

std::vector<ParamDef> drop_keys() {
  // clang-format off
  std::vector<ParamDef> k = {
    {"drop_height", 0.1, "m", "the body's lowest point above the plate at release", 1e-4, 10, true},
    {"shape", 0, "0/1/2/3", "0 a sphere, 1 the 2-sphere clump, 2 the 3-sphere clump, 3 the block", 0, 3},
    {"particle_radius", 0.002, "m", "radius of the sphere (and of the block's spheres)", 1e-5, 1},
    {"plate", 0, "0/1", "the plate's material: 0 steel (soil-steel pair), 1 soil (soil-soil pair)", 0, 1},
  };
  // clang-format on
  for (ParamDef& d : calibration_model_keys()) {
    // A tenth of the usual step: the soil-steel contact lasts about 20 usual steps, and with its
    // strong damping (e = 0.112) the rebound then comes out 17 % low (0.093); at 0.02 it is
    // within 1 % (docs/calibration.md).
    if (d.key == "rayleigh_fraction") {
      d.value = 0.02;
      d.ours = true;
    }
    k.push_back(d);
  }
  return k;
}

/// The drop, followed step by step: the centre's height at release and at the first touch, and
/// the apex the first rebound will reach, from the first step out of contact (free flight: the
/// apex is z + vz^2 / 2g exactly).
struct DropWatch {
  double g = 9.81;
  double z_release = 0.0, z_touch = 0.0, apex = 0.0;
  double v_in = 0.0, v_out = 0.0, t_touch = 0.0, t_leave = 0.0;
  double v_before = 0.0;  ///< vertical velocity at the end of the previous step
  int phase = 0;          ///< 0 falling, 1 in contact, 2 rebounded

  void operator()(const Simulation& sim) {
    const Vec3& x = sim.bodies().position[0];
    const Vec3& v = sim.bodies().velocity[0];
    const bool touching = sim.contact_count() > 0;
    if (phase == 0 && touching) {
      // The first contact's overlap measured back to where the body first touched; the speed
      // of the step before, as the first contact step has already been damped.
      z_touch = x.z + sim.max_overlap();
      v_in = -v_before;
      t_touch = sim.time();
      phase = 1;
    } else if (phase == 1 && !touching) {
      apex = x.z + v.z * v.z / (2.0 * g);
      v_out = v.z;
      t_leave = sim.time();
      phase = 2;
    }
    v_before = v.z;
  }
};

void run_drop(Context& c) {
  const Params& p = c.keys;
  YAML::Node root = calibration_model(p, c.seed(), 1.5 * std::sqrt(2 * 9.81 * p["drop_height"]));
  const Shape shape = add_shape(root, static_cast<int>(p["shape"]), p["particle_radius"]);
  const double fall = std::sqrt(2.0 * p["drop_height"] / 9.81);
  // The first touch and the contact after it: a contact lasts well under 0.01 s here.
  root["simulation"]["duration"] = num(1.2 * fall + 0.02);
  YAML::Node body;
  body["template"] = shape.name;
  body["position"] = vec({0, 0, p["drop_height"] + shape.lowest});
  root["particles"].push_back(body);
  add_plate(root, p["plate"] > 0.5 ? "soil" : "steel", {0, 0, 0}, 0.0);
  root["output"]["timeseries_every"] = num(1e-3);
  auto watch = std::make_shared<DropWatch>();
  StageOptions so = c.stage("drop", true);
  so.watch = [watch](const Simulation& sim) { (*watch)(sim); };
  run_stage(c.out, root, so);
  const DropWatch& w = *watch;
  const double z0 = p["drop_height"] + shape.lowest;
  double e = 0.0;
  if (w.phase == 2 && w.apex > w.z_touch) {
    e = std::sqrt((w.apex - w.z_touch) / (z0 - w.z_touch));
  } else {
    c.warn(w.phase == 0 ? "the body never reached the plate"
                        : "the body did not leave the plate (it stuck): restitution 0");
  }
  c.figure("restitution", e, "-", "sqrt(rebound height / drop height) of the centre of mass");
  c.figure("rebound_height", w.phase == 2 ? w.apex - w.z_touch : 0.0, "m",
           "apex of the first rebound above the height of the first touch");
  c.figure("velocity_ratio", w.v_in > 0 ? w.v_out / w.v_in : 0.0, "-",
           "vertical speed after / before the contact");
  c.figure("impact_speed", w.v_in, "m/s", "at the first touch");
  c.figure("contact_time", w.phase == 2 ? w.t_leave - w.t_touch : 0.0, "s", "first contact");
}

// ---- incline ---------------------------------------------------------------------------------

std::vector<ParamDef> incline_keys() {
  // clang-format off
  std::vector<ParamDef> k = {
    {"shape", 3, "1/3", "3 the block (2 x 2 spheres), 1 the 2-sphere clump along the slope", 1, 3},
    {"particle_radius", 0.002, "m", "radius of the block's spheres", 1e-5, 1},
    {"plate", 0, "0/1", "the plate's material: 0 steel (soil-steel pair), 1 soil (soil-soil pair)", 0, 1},
    {"plate_size", 0.1, "m", "side of the square plate", 0.005, 10},
    {"settle_time", 0.05, "s", "the body settles on the level plate", 0, 10, true},
    {"tilt_rate", 20, "deg/s", "the plate tilts at this rate about the y axis through the body", 1e-3, 1e3, true},
    {"max_angle", 40, "deg", "the tilt stops (the run ends) here", 0.1, 89},
    {"slip_distance", 0.0005, "m", "the body has slid once it moved this far along the plate", 1e-7, 1, true},
    {"onset_distance", 2e-6, "m", "and it began to slide when it had moved this far (above the contacts' elastic creep)", 1e-9, 1, true},
  };
  // clang-format on
  for (ParamDef& d : calibration_model_keys()) {
    k.push_back(d);
  }
  return k;
}

/// The body's position in the plate's frame, step by step: the tilt when it began to slide
/// (moved onset_distance) and when it had slid (slip_distance). Sliding starts with zero
/// acceleration at tan(angle) = friction and grows as the plate tilts on, so the distance grows
/// as the cube of the time since the onset: a small onset distance is what finds the angle.
struct InclineWatch {
  int plate = 0;  ///< geometry index
  double slip_distance = 0.0, onset_distance = 0.0;
  double start_u = 0.0;
  bool started = false, began = false, slid = false;
  double onset_angle = 0.0, angle = 0.0, time = 0.0, last_angle = 0.0;

  void operator()(const Simulation& sim) {
    const Kinematics& k = sim.scenario().geometries[static_cast<std::size_t>(plate)].motion;
    const double t = sim.time();
    const Vec3 c = k.center(t);
    const Vec3 ex = k.position(k.center(0.0) + Vec3{1, 0, 0}, t) - c;
    last_angle = std::atan2(-ex.z, ex.x) / kDeg;
    const double u = dot(sim.bodies().position[0] - c, ex);
    if (!started) {
      // Measured from where the body rests when the tilt begins.
      if (last_angle > 0.0) {
        started = true;
      }
      start_u = u;
      return;
    }
    if (!began && std::abs(u - start_u) > onset_distance) {
      began = true;
      onset_angle = last_angle;
    }
    if (!slid && std::abs(u - start_u) > slip_distance) {
      slid = true;
      angle = last_angle;
      time = t;
    }
  }
};

double pair_friction(const Simulation& sim, const std::string& a, const std::string& b) {
  const Scenario& s = sim.scenario();
  const int i = s.find_material(a), j = s.find_material(b);
  for (const InteractionSpec& r : s.interactions) {
    if ((r.material_a == i && r.material_b == j) || (r.material_a == j && r.material_b == i)) {
      return r.friction;
    }
  }
  return std::nan("");
}

void check_incline(Context& c) {
  if (c.keys["shape"] == 2 || c.keys["shape"] == 0) {
    // The 3-sphere clump does not rest flat here (it tips at once) and a sphere rolls.
    option_error("--set shape", "the incline takes the block (3) or the 2-sphere clump (1)");
  }
  if (c.keys["onset_distance"] >= c.keys["slip_distance"]) {
    option_error("--set onset_distance", "must be less than slip_distance");
  }
}

void run_incline(Context& c) {
  const Params& p = c.keys;
  const double rate = p["tilt_rate"] * kDeg;
  YAML::Node root = calibration_model(p, c.seed(), 1.0);
  const Shape shape = add_shape(root, static_cast<int>(p["shape"]), p["particle_radius"]);
  root["simulation"]["duration"] = num(p["settle_time"] + p["max_angle"] * kDeg / rate);
  YAML::Node body;
  body["template"] = shape.name;
  body["position"] = vec({0, 0, shape.lowest});
  root["particles"].push_back(body);
  const std::string material = p["plate"] > 0.5 ? "soil" : "steel";
  add_plate(root, material, {0, 0, 0}, p["plate_size"]);
  YAML::Node tilt;
  tilt["rotate"]["axis"] = vec({0, 1, 0});
  tilt["rotate"]["center"] = vec({0, 0, 0});
  tilt["rotate"]["angular_velocity"] = num(rate);
  tilt["start"] = num(p["settle_time"]);
  root["geometries"]["plate"]["motion"].push_back(tilt);
  root["output"]["timeseries_every"] = num(0.01);
  auto watch = std::make_shared<InclineWatch>();
  watch->slip_distance = p["slip_distance"];
  watch->onset_distance = p["onset_distance"];
  StageOptions so = c.stage("incline", true);
  double friction = std::nan("");
  so.watch = [watch, &friction, material](const Simulation& sim) {
    if (sim.step_count() == 1) {
      friction = pair_friction(sim, "soil", material);
    }
    (*watch)(sim);
  };
  run_stage(c.out, root, so);
  const InclineWatch& w = *watch;
  if (!w.slid) {
    c.warn(
        fmt::format("the body did not slide up to {:g} degrees (raise max_angle)", w.last_angle));
  }
  const double nan = std::nan("");
  c.figure("slide_angle", w.slid ? w.onset_angle : nan, "deg",
           fmt::format("tilt at which the body began to slide (had moved {:g} m along the plate)",
                       p["onset_distance"]));
  c.figure("slip_angle", w.slid ? w.angle : nan, "deg",
           fmt::format("tilt at which it had slid {:g} m", p["slip_distance"]));
  c.figure("friction_from_angle", w.slid ? std::tan(w.onset_angle * kDeg) : nan, "-",
           "tan(slide_angle): the static friction the test measures");
  c.figure("atan_friction", std::atan(friction) / kDeg, "deg",
           fmt::format("atan of the pair's friction coefficient ({:g}): the Coulomb prediction",
                       friction));
  c.figure("slide_time", w.slid ? w.time : std::nan(""), "s", "when it slid");
}

}  // namespace

std::vector<ExperimentDef> single_body_experiments() {
  std::vector<ExperimentDef> e;
  e.push_back({"drop",
               "a particle dropped on a plate: restitution from the rebound height",
               [](const ExperimentOptions&) { return drop_keys(); },
               [](Context&) {},
               run_drop,
               {}});
  e.push_back({"incline",
               "a block on a plate tilted slowly: the angle at which it slides",
               [](const ExperimentOptions&) { return incline_keys(); },
               check_incline,
               run_incline,
               {}});
  return e;
}

}  // namespace clod::study
