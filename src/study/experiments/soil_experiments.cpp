// soil-bin, soil-cutting and soil-seeding (STUDY.md section 5, docs/experiments.md).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "geometry/stl.hpp"
#include "study/build/disk.hpp"
#include "study/build/soil.hpp"
#include "study/experiment/experiment_context.hpp"
#include "study/experiments/cuts.hpp"

namespace clod::study {
namespace fs = std::filesystem;
/// The prepared bed of this replicate: cached by the digest of its scenario.
StageResult prepare_soil_bed(Context& c, bool last) {
  const YAML::Node tree = soil_bin_scenario(c.keys, c.seed());
  StageOptions so = c.stage("soil-bin", last);
  const Params& p = c.keys;
  StageResult bed = cached_stage(c.cache, "soil-bin", tree, so,
                                 [&p](const Simulation& sim) { return measure_bed(sim, p); });
  const double rho = bed.measures["bulk_density"], target = p["target_bulk_density"];
  if (!p.given("plate_height") && std::abs(rho - target) > 0.02 * target) {
    c.warn(
        fmt::format("the bed rests at {:.4g} kg/m^3, {:+.1f} % off its target {:.4g} kg/m^3 "
                    "(pressed to {:.4g} kg/m^3 under the plate; press_bulk_density sets the "
                    "press: docs/experiments.md, \"The soil model\")",
                    rho, 100.0 * (rho - target) / target, target,
                    static_cast<double>(bed.measures["density_under_plate"])));
  }
  return bed;
}

namespace {

void run_soil_bin(Context& c) {
  const StageResult bed = prepare_soil_bed(c, true);
  copy_results(bed.dir, c.out);
  c.prepared("bed", bed);
  const auto& m = bed.measures;
  c.figure("bed_height", m["bed_height"], "m", m["bed_height_measure"]);
  c.figure("bulk_density", m["bulk_density"], "kg/m^3", "mass / (bin floor area x bed height)");
  c.figure("density_under_plate", m["density_under_plate"], "kg/m^3",
           "mass / (bin floor area x the plate's lowest height)");
  c.figure("particles", m["particles"], "-", "clumps in the bed");
  c.figure("mass", m["mass"], "kg", "mass of the bed");
  c.figure("kinetic_energy", m["kinetic_energy"], "J", "at the end");
  c.figure("floor_load_ratio", m["floor_load_ratio"], "-", "floor load / weight");
  c.figure("bin_load_ratio", m["bin_load_ratio"], "-", "(floor + walls) vertical load / weight");
}

/// Where the disk runs through the bed (cuts.hpp), checked against the bin.
DiskPath soil_path(const Context& c, double surface, double radius, bool seeding) {
  const Params& p = c.keys;
  const double depth = p["depth"];
  const double size = particle_size(p);
  if (depth > surface - size) {
    option_error("--set depth",
                 fmt::format("{:.4g} m reaches within one particle ({:.3g} m) of the floor: the "
                             "bed is {:.4g} m high",
                             depth, size, surface));
  }
  DiskPath d;
  const double zc = surface - depth + radius;
  const double gap = p["start_gap"];
  if (seeding) {
    d.direction = {1, 0, 0};
    d.decelerating = false;
    d.start_speed = p["travel_speed"];
    d.rpm = p["rpm"];
    d.start_center = {-gap - half_chord(radius, depth), 0.5 * p["bin_width"], zc};
    d.travel = p["cut_length"] - d.start_center.x;
    d.duration = d.travel / d.start_speed;
    d.window_start = -d.start_center.x / d.start_speed;
    d.window_end = d.duration;
  } else {
    const double a = p["entry_angle"] * std::numbers::pi / 180.0;
    d.direction = {std::cos(a), 0, -std::sin(a)};
    d.start_speed = p["start_speed"];
    d.duration = p["duration"];
    d.travel = 0.5 * d.start_speed * d.duration;
    const double start_depth = depth - d.travel * std::sin(a);
    const double x0 = -gap - (start_depth > 0 ? half_chord(radius, start_depth) : 0.0);
    d.start_center = {x0, 0.5 * p["bin_width"], zc + d.travel * std::sin(a)};
    // The lowest point passes x = 0 after s_in of travel: s(t) = v0 (t - t^2 / 2T).
    const double s_in = -x0 / std::max(1e-12, std::cos(a));
    const double q = 1.0 - 2.0 * s_in / (d.start_speed * d.duration);
    d.window_start = q > 0 ? d.duration * (1.0 - std::sqrt(q)) : 0.5 * d.duration;
    d.window_end = d.duration;
  }
  const Vec3 end = d.center(d.duration);
  const double lead = end.x + half_chord(radius, depth);
  if (lead > p["bin_length"] - 2.0 * size) {
    option_error(seeding ? "--set cut_length" : "--set start_speed",
                 fmt::format("the disk's leading edge would end at x = {:.4g} m, within two "
                             "particles of the bin's far wall ({:.4g} m): shorten the travel",
                             lead, p["bin_length"]));
  }
  return d;
}

YAML::Node disk_geometry(const DiskPath& d, const std::string& stl) {
  YAML::Node g;
  g["mesh"]["file"] = stl;
  g["mesh"]["translate"] = vec(d.start_center);
  g["material"] = "steel";
  g["torque_point"] = vec(d.start_center);
  YAML::Node tr;
  if (d.decelerating) {
    YAML::Node prof(YAML::NodeType::Sequence);
    prof.push_back(vec({0.0, d.start_speed * d.direction.x, d.start_speed * d.direction.y,
                        d.start_speed * d.direction.z}));
    prof.push_back(vec({d.duration, 0.0, 0.0, 0.0}));
    tr["translate"]["profile"] = prof;
  } else {
    tr["translate"]["velocity"] = vec(d.start_speed * d.direction);
  }
  g["motion"].push_back(tr);
  if (d.rpm != 0.0) {
    YAML::Node rot;
    rot["rotate"]["axis"] = vec({0, 1, 0});
    rot["rotate"]["center"] = vec(d.start_center);
    rot["rotate"]["rpm"] = num(d.rpm);
    g["motion"].push_back(rot);
  }
  return g;
}

/// The cut's scenario: the bed's bodies (both templates), the bin, the opener.
YAML::Node soil_cut_scenario(const Context& c, const std::string& bed_state, const DiskPath& d,
                             const std::string& stl) {
  const Params& p = c.keys;
  YAML::Node root = soil_model(p, c.seed());
  root["simulation"]["duration"] = num(d.duration);
  root["simulation"]["max_speed"] =
      num(std::max(1.0, d.start_speed + std::abs(d.rpm) * std::numbers::pi / 30.0 * 0.2));
  add_bed(root, bed_state);
  add_bin(root, p);
  root["geometries"]["opener"] = disk_geometry(d, stl);
  root["output"]["timeseries_every"] = num(p["timeseries_every"]);
  root["output"]["vtk_every"] = num(p["cut_vtk_every"]);
  return root;
}

void write_stl_file(const Disk& disk, const std::string& path) {
  write_stl(disk.mesh, path, StlFormat::binary, "opener " + disk.name);
}

void check_cut(Context& c, bool seeding) {
  soil_bin_defaults(c.keys);
  check_soil_bin(c.keys);
  check_disk_choice(c.options.disk);
  if (seeding && c.keys["rpm"] == 0.0 && !c.keys.given("rpm")) {
    option_error("--speed", fmt::format("{:g} km/h is not one of the study's speeds (1, 3, 5): "
                                        "give --set rpm=...",
                                        c.options.speed_kmh));
  }
  // The depth against the bed the plate makes (the measured bed is checked again later).
  const double nominal = nominal_bed_height(c.keys);
  if (c.keys["depth"] > nominal - particle_size(c.keys)) {
    option_error("--set depth",
                 fmt::format("{:.4g} m reaches within one particle ({:.3g} m) of the floor: the "
                             "bed is about {:.4g} m high",
                             c.keys["depth"], particle_size(c.keys), nominal));
  }
}

void run_cut(Context& c, bool seeding) {
  const Disk disk = make_disk(c.options.disk, c.keys);
  const StageResult bed = prepare_soil_bed(c, false);
  c.prepared("bed", bed);
  const double surface = bed.measures["bed_height"];
  const DiskPath d = soil_path(c, surface, disk.radius, seeding);
  // Validate against a copy of the opener in the cache first: nothing goes into the results
  // folder before the whole scenario has passed.
  const std::string probe =
      (fs::path(c.cache) / fmt::format("opener-probe{}.stl", ::getpid())).string();
  write_stl_file(disk, probe);
  const std::string bed_from_cache = relative_to(final_checkpoint(bed), c.cache);
  (void)resolve_scenario(soil_cut_scenario(c, bed_from_cache, d, fs::path(probe).filename()),
                         c.run_overrides, (fs::path(c.cache) / "probe.yaml").string());
  fs::remove(probe);
  fs::create_directories(c.out);
  write_stl_file(disk, c.out + "/opener.stl");
  const YAML::Node tree =
      soil_cut_scenario(c, relative_to(final_checkpoint(bed), c.out), d, "opener.stl");
  const StageResult cut = run_stage(c.out, tree, c.stage(c.options.name, true));
  c.json["opener"] = {{"name", disk.name},
                      {"triangles", disk.triangles},
                      {"radius", disk.radius},
                      {"repeats", disk.repeats},
                      {"tooth_depth", disk.tooth_depth}};
  const double touch = c.keys["start_gap"] / d.start_speed;
  c.json["path"] = {{"start_center", {d.start_center.x, d.start_center.y, d.start_center.z}},
                    {"direction", {d.direction.x, d.direction.y, d.direction.z}},
                    {"travel", d.travel},
                    {"duration", d.duration},
                    {"touch_time", touch},
                    {"window", {d.window_start, d.window_end}},
                    {"window_meaning",
                     "the disk's lowest point is inside the bed at full depth (it passed the bin's "
                     "entry wall x = 0) until the end of the travel"}};
  std::ifstream in(c.out + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& g = summary["geometries"]["opener"];
  const WindowMeans w = window_means(c.out + "/timeseries.csv", "opener", d.window_start,
                                     d.window_end, d.direction, touch);
  c.figure("peak_force", g["peak_force"], "N", "peak |F| on the opener over every step");
  c.figure("peak_time", g["peak_time"], "s", "time of the peak");
  c.figure("peak_fx", g["peak_force_vector"][0], "N", "x (travel) component at the peak");
  c.figure("peak_fy", g["peak_force_vector"][1], "N", "y (axle) component at the peak");
  c.figure("peak_fz", g["peak_force_vector"][2], "N", "z (vertical) component at the peak");
  c.figure("mean_force", w.force, "N", "mean |F| over the window's timeseries rows");
  c.figure("mean_draft", w.draft, "N", "mean resistance along the travel (-F . d) in the window");
  c.figure("mean_vertical", w.vertical, "N", "mean vertical force Fz (up +) in the window");
  c.figure("mean_axle_torque", w.torque, "N m", "mean torque about the axle (y) in the window");
  c.figure("force_before_touch", w.max_force_before, "N",
           "largest |F| of the rows before the leading edge reaches the bed (0 expected)");
  c.json["window_rows"] = w.rows;
  c.json["cut_wall_seconds"] = cut.wall_seconds;
}

std::vector<ParamDef> soil_keys(const ExperimentOptions& o, bool cut, bool seeding) {
  std::vector<ParamDef> k = soil_bin_keys();
  if (cut) {
    for (ParamDef& d : disk_keys()) {
      k.push_back(d);
    }
    // 20 mm: below the 36 mm bed that 0.55 kg makes at 1028 kg/m^3 with three particles to
    // spare above the floor (the paper's 50 mm is deeper than that bed).
    for (ParamDef& d : cut_keys(seeding, 0.3, seeding ? o.speed_kmh / 3.6 : 1.0, 0.020, 0.12)) {
      if (d.key == "rpm") {
        d.value = study_rpm(o.speed_kmh);
      }
      k.push_back(d);
    }
  }
  return k;
}

/// soil-cutting and soil-seeding: ranked by the peak force (the paper's reading); the costs
/// (docs/sweep.md) are the medians of the core study's 12 cuts and 12 seeding runs at 5 km/h
/// (full size, one thread, the bed made beforehand: 140 and 86 s, 2026-12-24).
const OpenerPair kSoilCuts{Prepared::soil_bed,   140.0,       86.0,       0,
                           {"peak_force", true}, "Figure 12", "Figure 13"};

}  // namespace

std::vector<ExperimentDef> soil_experiments() {
  std::vector<ExperimentDef> e;
  e.push_back({"soil-bin",
               "the study's soil bed: pour, compact, lift the plate, settle",
               [](const ExperimentOptions& o) { return soil_keys(o, false, false); },
               [](Context& c) {
                 soil_bin_defaults(c.keys);
                 check_soil_bin(c.keys);
               },
               run_soil_bin,
               {.wall_seconds = 2610.0}});
  e.push_back({"soil-cutting", "the opener enters the bed without rotation, slowing to rest",
               [](const ExperimentOptions& o) { return soil_keys(o, true, false); },
               [](Context& c) { check_cut(c, false); }, [](Context& c) { run_cut(c, false); },
               opener_traits(kSoilCuts, false)});
  e.push_back({"soil-seeding", "the opener rolls through the bed at --speed 1|3|5 km/h",
               [](const ExperimentOptions& o) { return soil_keys(o, true, true); },
               [](Context& c) { check_cut(c, true); }, [](Context& c) { run_cut(c, true); },
               opener_traits(kSoilCuts, true)});
  return e;
}

}  // namespace clod::study
