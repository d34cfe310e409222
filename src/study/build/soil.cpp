#include "study/build/soil.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/simulation.hpp"
#include "study/build/stage.hpp"

namespace clod::study {

namespace {
constexpr double kSoilDensity = kStudySoil.density;  ///< kg/m^3, particle density
constexpr double kMaxSolidFraction = 0.7405;         ///< the densest packing of equal spheres
constexpr double kPaperBulkDensity = 1028.0;         ///< kg/m^3, STUDY.md section 3
/// kg/m^3: where the plate presses the EEPA soil so that it keeps the paper's 1028 once the plate
/// has left (compress in the 50 mm cylinder, plasticity ratio 0.95, rolling_limiter 2: pressed to
/// 1150, kept 1030.5; docs/experiments.md, "The soil model").
constexpr double kEepaPressDensity = 1150.0;
}  // namespace

std::vector<ParamDef> soil_clump_keys() {
  // clang-format off
  return {
    {"long_fraction", 0.5, "-", "number fraction of 2-sphere clumps (the rest 3-sphere)", 0, 1, true},
    {"scale_mean", 0.98, "-", "size factor, truncated normal: mean", 0.01, 100},
    {"scale_std", 0.379, "-", "size factor: standard deviation", 0, 100},
    {"scale_min", 0.827, "-", "size factor: lower cap", 0.01, 100},
    {"scale_max", 1.25, "-", "size factor: upper cap", 0.01, 100},
  };
  // clang-format on
}

std::vector<ParamDef> soil_contact_keys() {
  // clang-format off
  return {
    {"soil_model", 0, "-", "soil-soil contact: jkr (Hertz-Mindlin with JKR, the paper) or eepa (Edinburgh elasto-plastic adhesion, docs/contact-models.md)", 0, 1, true, {"jkr", "eepa"}},
    {"plasticity_ratio", 0.95, "-", "EEPA lambda_p = 1 - k1/k2 (soil_model: eepa)", 0, 0.99, true},
    {"pull_off_force", 0, "N", "EEPA constant pull-off force f0 (soil_model: eepa)", 0, 1, true},
    {"eepa_surface_energy", 0.74, "J/m^2", "EEPA surface energy of the adhesive branch (soil_model: eepa; the paper's JKR value)", 0, 1e3, true},
    {"slope_exponent", 1.5, "-", "EEPA slope exponent n (soil_model: eepa)", 1, 2, true},
    {"soil_shear_modulus", 1e8, "Pa", "shear modulus of the soil particles (the paper's 1e8, for both soil models: the EEPA bed's cone index against field soils' in docs/experiments.md; EEPA's k1 = 4/3 E* sqrt(R*) and the soil-steel Hertz contact follow it)", 1e4, 1e11, true},
  };
  // clang-format on
}

bool eepa_soil(const Params& p) { return p.word("soil_model") == "eepa"; }

void apply_soil_contact(YAML::Node& root, const Params& p) {
  root["materials"][kStudySoil.name]["shear_modulus"] = num(p["soil_shear_modulus"]);
  if (!eepa_soil(p)) {
    return;
  }
  // interactions[0] is soil-soil (soil_model): EEPA in place of JKR; soil-steel stays Hertz.
  YAML::Node ss = root["interactions"][0];
  ss.remove("cohesion");
  ss["normal_model"] = "eepa";
  ss["eepa"]["plasticity_ratio"] = num(p["plasticity_ratio"]);
  ss["eepa"]["slope_exponent"] = num(p["slope_exponent"]);
  ss["eepa"]["pull_off_force"] = num(p["pull_off_force"]);
  ss["eepa"]["surface_energy"] = num(p["eepa_surface_energy"]);
}

std::vector<ParamDef> soil_bin_keys() {
  // clang-format off
  std::vector<ParamDef> k = {
    {"bin_length", 0.300, "m", "inside length of the bin (x)", 0.01, 10},
    {"bin_width", 0.050, "m", "inside width of the bin (y)", 0.01, 10},
    {"fill_length", 0.295, "m", "factory rectangle along x", 0.001, 10},
    {"fill_width", 0.045, "m", "factory rectangle along y", 0.001, 10},
    {"fill_height", 0.095, "m", "height of the factory rectangle above the floor", 0.001, 10, true},
    {"mass", 0.55, "kg", "soil poured", 1e-6, 1e3},
    {"pour_rate", 1.1, "kg/s", "factory rate (0.55 kg in 0.5 s)", 1e-6, 1e6, true},
    {"pour_speed", 2.0, "m/s", "downward speed of the poured particles", 0, 100},
  };
  const std::vector<ParamDef> rest = {
    {"surface_energy", 0.74, "J/m^2", "JKR surface energy soil-soil", 0, 1e3},
    {"rolling_limiter", 1, "0/1/2", "standard rolling torque capped: 0 never, 1 per contact at I|w|/dt, 2 per body, sticking (docs/experiments.md; soil_model eepa: 2 by default)", 0, 2, true},
    {"plate_start", 0.200, "m", "height of the plate's lower face at t = 0", 0.001, 10, true},
    {"plate_thickness", 0.010, "m", "plate thickness", 0.0001, 1},
    {"plate_gap", 0.0025, "m", "gap between the plate and each wall (295 x 45 mm in 300 x 50)", 0, 1},
    {"compaction_time", 1.6, "s", "the plate moves down at a constant speed for this time", 1e-3, 100},
    {"hold_until", 3.0, "s", "the plate holds its lowest height until this time", 1e-3, 100},
    {"lift_speed", 1.0, "m/s", "the plate leaves upwards at this speed", 1e-3, 100, true},
    {"lift_time", 0.1, "s", "then it is removed", 1e-4, 10, true},
    {"settle_time", 0.4, "s", "the bed settles after the plate is gone", 0, 100, true},
    {"target_bulk_density", 650, "kg/m^3", "the bulk density the bed is made for: the plate's lowest height fills the bin at it unless press_bulk_density is given (soil_model eepa: 1028 by default, the paper's)", 1, 1e5},
    {"press_bulk_density", 0, "kg/m^3", "the plate's lowest height fills the bin at this density; 0: target_bulk_density (soil_model eepa: 1150 by default, so that the bed keeps 1028 after the plate has left)", 0, 1e5},
    {"plate_height", 0, "m", "the plate's lowest height above the floor; 0: from press_bulk_density", 0, 10},
    {"rayleigh_fraction", 0.2, "-", "time step as a fraction of the Rayleigh step (soil_model eepa: 0.05 x sqrt((1 - plasticity_ratio) / 0.2), 0.025 at its default ratio 0.95)", 0.001, 1},
    {"column_size", 0.010, "m", "column width of the bed-height measure", 0.001, 1, true},
    {"vtk_every", 0.1, "s", "VTK frames of the bed's making (0: none)", 0, 100},
  };
  // clang-format on
  const std::vector<ParamDef> clumps = soil_clump_keys();
  k.insert(k.end(), clumps.begin(), clumps.end());
  k.insert(k.end(), rest.begin(), rest.end());
  const std::vector<ParamDef> contact = soil_contact_keys();
  k.insert(k.end(), contact.begin(), contact.end());
  return k;
}

double particle_size(const Params& p) {
  // The 2-sphere clump: centres 1 mm apart, radius 2 mm (STUDY.md section 3).
  return 0.005 * p["scale_max"];
}

double press_bulk_density(const Params& p) {
  return p["press_bulk_density"] > 0.0 ? p["press_bulk_density"] : p["target_bulk_density"];
}

namespace {
/// The height at which the bin's mass fills it at `density`, or the plate_height given.
double height_at(const Params& p, double density) {
  if (p["plate_height"] > 0.0) {
    return p["plate_height"];
  }
  return p["mass"] / (density * p["bin_length"] * p["bin_width"]);
}
}  // namespace

double plate_height(const Params& p) { return height_at(p, press_bulk_density(p)); }

double nominal_bed_height(const Params& p) { return height_at(p, p["target_bulk_density"]); }

void soil_model_defaults(Params& p) {
  // The EEPA soil pressed to the paper's density holds overlaps of half a radius on its reloading
  // branch, 1 / (1 - lambda_p) times stiffer than Hertz's loading branch: at 0.2 of the Rayleigh
  // step such a bed gains energy (it boils, then blows up), at 0.09 it still does; at 0.05 (with
  // lambda_p 0.8) it comes to rest, and the density it keeps is the same at 0.025 and 0.0125
  // (docs/experiments.md, "The soil model"). A contact's period goes with sqrt(1 - lambda_p), so
  // the step does too. The step check (dt x omega_max) does not depend on the modulus: a contact's
  // stiffness and the Rayleigh step scale with it alike.
  if (eepa_soil(p)) {
    p.set_default("rayleigh_fraction",
                  kEepaRayleighFraction * std::sqrt((1.0 - p["plasticity_ratio"]) / 0.2));
    // The per-contact cap I|w|/dt grows as the step shrinks, and type A without it chatters:
    // either way the pressed bed's plate pressure changes with the step (87, 108, 117 kPa at 0.05,
    // 0.025, 0.0125 of the Rayleigh step). The per-body stick-slip law does not (139.7 and 139.6
    // kPa at 0.05 and 0.025): docs/experiments.md, "The soil model".
    p.set_default("rolling_limiter", 2);
  }
}

void soil_bin_defaults(Params& p) {
  soil_model_defaults(p);
  // The elasto-plastic soil keeps most of what the plate presses, so its bed can be the paper's:
  // pressed a little deeper, for the tenth it gives back (its contacts with the steel are
  // elastic, and its friction lets it dilate).
  if (eepa_soil(p)) {
    p.set_default("target_bulk_density", kPaperBulkDensity);
    p.set_default("press_bulk_density", kEepaPressDensity);
  }
}

void check_soil_bin(const Params& p) {
  // No packing of equal spheres is denser than 0.7405 (Kepler; Hales 2005), and these clumps'
  // random packings stay well below it: a denser target would press the elastic (JKR) bed for the
  // whole run and spring back, which is a wrong input, not a result. EEPA's contacts keep a
  // plastic overlap, so its solid fraction (counted from the particles' volumes) may pass it.
  if (!eepa_soil(p) && !p.given("plate_height") &&
      press_bulk_density(p) > kMaxSolidFraction * kSoilDensity) {
    option_error(
        p.given("press_bulk_density") ? "--set press_bulk_density" : "--set target_bulk_density",
        fmt::format("{:.4g} kg/m^3 is a solid fraction of {:.2f} for particles of {:.4g} "
                    "kg/m^3, above any packing of spheres ({:.2f}); the study's measured "
                    "1028 cannot be held at rest by the elastic soil (--set "
                    "soil_model=eepa keeps it: docs/experiments.md)",
                    press_bulk_density(p), press_bulk_density(p) / kSoilDensity, kSoilDensity,
                    kMaxSolidFraction));
  }
  if (p["fill_length"] > p["bin_length"] || p["fill_width"] > p["bin_width"]) {
    option_error("--set fill_length", "the factory rectangle must fit in the bin");
  }
  if (p["scale_min"] > p["scale_mean"] || p["scale_max"] < p["scale_mean"]) {
    option_error("--set scale_min", "the caps must bracket the mean size factor");
  }
  if (2.0 * p["plate_gap"] >= std::min(p["bin_length"], p["bin_width"])) {
    option_error("--set plate_gap", "leaves no plate");
  }
  const double h = plate_height(p);
  if (h < 2.0 * particle_size(p)) {
    option_error(p.given("plate_height")         ? "--set plate_height"
                 : p.given("press_bulk_density") ? "--set press_bulk_density"
                                                 : "--set target_bulk_density",
                 fmt::format("the plate would come down to {:.4g} m, within two particles of the "
                             "floor",
                             h));
  }
  if (h >= p["plate_start"] || p["fill_height"] >= p["plate_start"]) {
    option_error("--set plate_start", "the plate must start above the factory and the bed");
  }
  if (p["hold_until"] < p["compaction_time"]) {
    option_error("--set hold_until", "is before the compaction ends (compaction_time)");
  }
  // The pour must be over, and its last particle below the factory, before the plate passes it.
  const double speed = (p["plate_start"] - h) / p["compaction_time"];
  const double plate_at_fill = (p["plate_start"] - p["fill_height"] - p["plate_thickness"]) / speed;
  const double pour_end = p["mass"] / p["pour_rate"];
  if (pour_end + 0.05 >= plate_at_fill) {
    option_error("--set pour_rate",
                 fmt::format("the pour ends at {:.3g} s, but the plate passes the factory at "
                             "{:.3g} s: raise pour_rate (or plate_start)",
                             pour_end, plate_at_fill));
  }
}

int rolling_limiter_key(const Params& p) {
  const double v = p["rolling_limiter"];
  if (v != 0.0 && v != 1.0 && v != 2.0) {
    option_error("--set rolling_limiter",
                 fmt::format("{} is not 0 (none), 1 (per contact) or 2 (per body)", v));
  }
  return static_cast<int>(v);
}

YAML::Node soil_model(const Params& p, std::uint64_t seed) {
  SoilModelValues v;
  v.surface_energy = p["surface_energy"];
  v.rolling_limiter = rolling_limiter_key(p);
  v.rayleigh_fraction = p["rayleigh_fraction"];
  v.max_speed = std::max(3.0, p["pour_speed"] + 1.0);
  YAML::Node root = soil_model(v, seed);
  apply_soil_contact(root, p);
  return root;
}

YAML::Node soil_model(const SoilModelValues& v, std::uint64_t seed) {
  YAML::Node root;
  YAML::Node sim;
  sim["time_step"]["rayleigh_fraction"] = num(v.rayleigh_fraction);
  sim["gravity"] = vec({0, 0, -9.81});
  sim["seed"] = seed;
  sim["max_speed"] = num(v.max_speed);
  root["simulation"] = sim;
  // STUDY.md section 3; the steel of the bin, the plate and the opener (45 steel).
  add_material(root, kStudySoil);
  add_material(root, kSteel);
  const char* const limiter = v.rolling_limiter == 2   ? "body"
                              : v.rolling_limiter == 1 ? "contact"
                                                       : "none";
  YAML::Node ss = interaction(kStudySoil, kStudySoil, kSoilSoil);
  ss["rolling_model"] = "standard";
  ss["rolling_limiter"] = limiter;
  ss["cohesion"]["model"] = "jkr";
  ss["cohesion"]["surface_energy"] = num(v.surface_energy);
  YAML::Node sw = interaction(kStudySoil, kSteel, kSoilSteel);
  sw["rolling_model"] = "standard";
  sw["rolling_limiter"] = limiter;
  root["interactions"].push_back(ss);
  root["interactions"].push_back(sw);
  auto sphere = [](double x, double y) {
    YAML::Node s;
    s["center"] = vec({x, y, 0.0});
    s["radius"] = num(0.002);
    s.SetStyle(YAML::EmitterStyle::Flow);
    return s;
  };
  root["templates"]["long2"]["material"] = "soil";
  root["templates"]["long2"]["spheres"].push_back(sphere(0.0005, 0));
  root["templates"]["long2"]["spheres"].push_back(sphere(-0.0005, 0));
  root["templates"]["triple3"]["material"] = "soil";
  root["templates"]["triple3"]["spheres"].push_back(sphere(0, 0));
  root["templates"]["triple3"]["spheres"].push_back(sphere(-0.00071, 0.00041));
  root["templates"]["triple3"]["spheres"].push_back(sphere(-0.00071, -0.00041));
  return root;
}

namespace {

YAML::Node plane(const Vec3& point, const Vec3& normal) {
  YAML::Node g;
  g["plane"]["point"] = vec(point);
  g["plane"]["normal"] = vec(normal);
  g["material"] = "steel";
  return g;
}

}  // namespace

void add_bed(YAML::Node& root, const std::string& bed_checkpoint) {
  // The bed's state with its contacts, not its final.csv: the contacts at rest keep their
  // tangential springs (with the bin's walls too), and their overlaps are not new ones.
  YAML::Node src;
  src["checkpoint"] = bed_checkpoint;
  root["particles"].push_back(src);
}

/// The bin as five planes, so that the floor's load is a column of its own (the walls carry part
/// of the weight by friction).

void add_bin(YAML::Node& root, const Params& p) {
  const double l = p["bin_length"], w = p["bin_width"];
  root["geometries"]["bin_floor"] = plane({0, 0, 0}, {0, 0, 1});
  root["geometries"]["bin_x0"] = plane({0, 0, 0}, {1, 0, 0});
  root["geometries"]["bin_x1"] = plane({l, 0, 0}, {-1, 0, 0});
  root["geometries"]["bin_y0"] = plane({0, 0, 0}, {0, 1, 0});
  root["geometries"]["bin_y1"] = plane({0, w, 0}, {0, -1, 0});
}

YAML::Node soil_bin_scenario(const Params& p, std::uint64_t seed) {
  check_soil_bin(p);
  YAML::Node root = soil_model(p, seed);
  const double l = p["bin_length"], w = p["bin_width"];
  const double h = plate_height(p);
  const double t_end = p["hold_until"] + p["lift_time"] + p["settle_time"];
  root["simulation"]["duration"] = num(t_end);
  add_bin(root, p);
  YAML::Node fill;
  fill["rectangle"]["center"] = vec({0.5 * l, 0.5 * w, p["fill_height"]});
  fill["rectangle"]["size"] = vec({p["fill_length"], p["fill_width"]});
  fill["rectangle"]["normal"] = vec({0, 0, -1});
  fill["virtual"] = true;
  root["geometries"]["fill"] = fill;
  const double gap = p["plate_gap"], z0 = p["plate_start"];
  YAML::Node plate;
  plate["box"]["min"] = vec({gap, gap, z0});
  plate["box"]["max"] = vec({l - gap, w - gap, z0 + p["plate_thickness"]});
  plate["as_mesh"] = true;
  plate["material"] = "steel";
  YAML::Node down, up;
  down["translate"]["velocity"] = vec({0, 0, -(z0 - h) / p["compaction_time"]});
  down["start"] = num(0);
  down["end"] = num(p["compaction_time"]);
  up["translate"]["velocity"] = vec({0, 0, p["lift_speed"]});
  up["start"] = num(p["hold_until"]);
  root["geometries"]["plate"] = plate;
  root["geometries"]["plate"]["motion"].push_back(down);
  root["geometries"]["plate"]["motion"].push_back(up);
  root["geometries"]["plate"]["active_until"] = num(p["hold_until"] + p["lift_time"]);
  YAML::Node f;
  f["name"] = "pour";
  f["region"] = "fill";
  f["templates"]["long2"] = num(p["long_fraction"]);
  f["templates"]["triple3"] = num(1.0 - p["long_fraction"]);
  f["total_mass"] = num(p["mass"]);
  f["rate"] = num(p["pour_rate"]);
  f["velocity"] = vec({0, 0, -p["pour_speed"]});
  f["size"]["distribution"] = "normal";
  f["size"]["mean"] = num(p["scale_mean"]);
  f["size"]["std"] = num(p["scale_std"]);
  f["size"]["min"] = num(p["scale_min"]);
  f["size"]["max"] = num(p["scale_max"]);
  root["factories"].push_back(f);
  root["output"]["timeseries_every"] = num(0.01);
  root["output"]["vtk_every"] = num(p["vtk_every"]);
  root["output"]["final_checkpoint"] = true;  // what the experiments on this bed start from
  return root;
}

nlohmann::ordered_json measure_bed(const Simulation& sim, const Params& p) {
  const BodyStore& b = sim.bodies();
  const SphereStore& s = sim.spheres();
  const double l = p["bin_length"], w = p["bin_width"], c = p["column_size"];
  // Bed height: the floor is cut into columns of about column_size; in each, the top of the
  // highest sphere (z + r) whose centre lies in it; the bed height is the median over the columns
  // (robust to a few particles on top or a dip at a wall).
  const int nx = std::max(1, static_cast<int>(std::lround(l / c)));
  const int ny = std::max(1, static_cast<int>(std::lround(w / c)));
  std::vector<double> top(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0.0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3& x = s.position[k];
    const int i = std::clamp(static_cast<int>(x.x / l * nx), 0, nx - 1);
    const int j = std::clamp(static_cast<int>(x.y / w * ny), 0, ny - 1);
    double& t = top[static_cast<std::size_t>(i) * static_cast<std::size_t>(ny) +
                    static_cast<std::size_t>(j)];
    t = std::max(t, x.z + s.radius[k]);
  }
  std::vector<double> sorted = top;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double height = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  double mass = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    mass += b.mass[k];
  }
  const double g = std::abs(sim.scenario().simulation.gravity.z);
  const double weight = mass * g;
  double floor = 0.0, bin = 0.0;
  const auto& geos = sim.scenario().geometries;
  for (std::size_t k = 0; k < geos.size(); ++k) {
    if (geos[k].name.rfind("bin_", 0) == 0) {
      bin -= sim.loads()[k].force.z;
      if (geos[k].name == "bin_floor") {
        floor -= sim.loads()[k].force.z;
      }
    }
  }
  nlohmann::ordered_json j;
  j["particles"] = b.size();
  j["spheres"] = s.size();
  j["mass"] = mass;
  j["bed_height"] = height;
  j["bed_height_measure"] = fmt::format(
      "median over {} x {} columns of the top of the highest sphere (z + r) in each", nx, ny);
  j["bulk_density"] = height > 0 ? mass / (l * w * height) : 0.0;
  j["bed_top"] = n > 0 ? sorted.back() : 0.0;  // the highest sphere: where a tool may start
  j["plate_height"] = plate_height(p);
  j["density_under_plate"] = mass / (l * w * plate_height(p));
  j["target_bulk_density"] = p["target_bulk_density"];
  j["press_bulk_density"] = press_bulk_density(p);
  j["kinetic_energy"] = sim.kinetic_energy();
  j["weight"] = weight;
  j["floor_load"] = floor;
  j["bin_load"] = bin;
  j["floor_load_ratio"] = weight > 0 ? floor / weight : 0.0;
  j["bin_load_ratio"] = weight > 0 ? bin / weight : 0.0;
  j["max_overlap"] = sim.max_overlap();
  return j;
}

}  // namespace clod::study
