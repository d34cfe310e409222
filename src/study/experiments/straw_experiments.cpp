// straw-tube, straw-cutting and straw-seeding (STUDY.md sections 4-5, docs/experiments.md).
//
// The tube is made standing in its mould (model/specimen.hpp, cached per replicate), then laid
// down with its axis along y, centred on y = 0, in a steel cradle, with a solid rod of the inner
// radius in its cavity (the study's "support plate put in the cavity", our reading): the tube's
// inner surface formed against a core of that radius, so the rod carries it where the core held
// it, and the cradle carries its outside. The disk runs along +x in the plane y = 0 and slices
// the tube across its axis, through a slot in the cradle.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "geometry/stl.hpp"
#include "study/build/disk.hpp"
#include "study/experiment/experiment_context.hpp"
#include "study/experiments/cuts.hpp"

namespace clod::study {
namespace fs = std::filesystem;
namespace {

std::vector<ParamDef> tube_keys() {
  // clang-format off
  return {
    {"outer_diameter", 0.060, "m", "tube outside", 0.004, 1, true},
    {"inner_diameter", 0.040, "m", "tube cavity", 0.001, 1, true},
    {"length", 0.050, "m", "tube length", 0.002, 1},
    {"particle_radius", 0.001, "m", "bonded particle radius", 1e-5, 0.1},
    // 1.1 mm, not the study's 1 mm: EDEM's help asks for a contact radius above the physical
    // one, and with 1 mm the laid full-size tube loses 66 % of its bonds before the cut (1.1 mm:
    // 0.08 %); docs/experiments.md.
    {"contact_radius", 0.0011, "m", "bond contact radius (the study's 1 mm: = the particle radius)", 1e-5, 0.1, true},
    {"packing", 0.55, "-", "solid fraction of the tube", 0.05, 0.74, true},
    {"form_at", 0.5, "s", "bonds form (the particles are at rest by then)", 0.01, 100, true},
    {"tube_duration", 0.6, "s", "the tube's making (the core goes at form_at)", 0.02, 100, true},
    {"press_speed", 0.25, "m/s", "the press that gives the tube its length", 1e-3, 100, true},
    {"rayleigh_fraction", 0.2, "-", "time step as a fraction of the Rayleigh step", 0.001, 1},
  };
  // clang-format on
}

YAML::Node straw_model(const Params& p, std::uint64_t seed) {
  YAML::Node root;
  root["simulation"]["time_step"]["rayleigh_fraction"] = num(p["rayleigh_fraction"]);
  root["simulation"]["gravity"] = vec({0, 0, -9.81});
  root["simulation"]["seed"] = seed;
  // The paper's straw is soft (G = 1.7 MPa): Hertz gives two of its 1 mm spheres a quarter radius
  // of overlap at 0.33 N, about what a sphere under the disk's rim carries (0.33 of the radius
  // measured in the demo's cuts, 0.55 in the tube's press at full size). Nothing is wrong there,
  // so the overlap warning is at 0.6 (the stop stays at a full radius).
  root["simulation"]["overlap_warning"] = num(0.6);
  add_material(root, kStraw);
  add_material(root, kSteel);
  YAML::Node ss = interaction(kStraw, kStraw, kStrawStraw);
  YAML::Node b;
  b["normal_stiffness"] = num(9.361e7);
  b["shear_stiffness"] = num(9.845e7);
  b["critical_normal_stress"] = num(1.0e8);
  b["critical_shear_stress"] = num(1.0e8);
  b["radius"] = num(p["particle_radius"]);
  b["contact_radius"] = num(p["contact_radius"]);
  b["form_at"] = num(p["form_at"]);
  ss["bond"] = b;
  YAML::Node sw = interaction(kStraw, kSteel, kStrawSteel);
  root["interactions"].push_back(ss);
  root["interactions"].push_back(sw);
  YAML::Node sphere;
  sphere["center"] = vec({0, 0, 0});
  sphere["radius"] = num(p["particle_radius"]);
  sphere.SetStyle(YAML::EmitterStyle::Flow);
  root["templates"]["straw"]["material"] = "straw";
  root["templates"]["straw"]["spheres"].push_back(sphere);
  return root;
}

void check_tube(const Params& p) {
  if (p["inner_diameter"] >= p["outer_diameter"]) {
    option_error("--set inner_diameter", "must be less than outer_diameter");
  }
  if (p["tube_duration"] <= p["form_at"]) {
    option_error("--set tube_duration", "must be after form_at (the bonds form then)");
  }
}

YAML::Node tube_scenario(const Params& p, std::uint64_t seed) {
  check_tube(p);
  YAML::Node root = straw_model(p, seed);
  root["simulation"]["duration"] = num(p["tube_duration"]);
  YAML::Node s;
  s["name"] = "tube";
  s["tube"]["outer_diameter"] = num(p["outer_diameter"]);
  s["tube"]["inner_diameter"] = num(p["inner_diameter"]);
  s["tube"]["length"] = num(p["length"]);
  s["template"] = "straw";
  s["material"] = "steel";
  s["base"] = vec({0, 0, 0});
  s["packing"] = num(p["packing"]);
  s["press_speed"] = num(p["press_speed"]);
  root["specimens"].push_back(s);
  root["output"]["timeseries_every"] = num(0.01);
  root["output"]["vtk_every"] = num(0.05);
  root["output"]["final_checkpoint"] = true;  // what the cuts start from
  return root;
}

/// The made tube's ends along its axis (z): the lowest and highest sphere surface. The pack
/// springs back a little when the press lifts, so the tube is somewhat longer than `length`.
nlohmann::ordered_json measure_tube(const Simulation& sim) {
  const SphereStore& s = sim.spheres();
  double lo = 0.0, hi = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double a = s.position[k].z - s.radius[k], b = s.position[k].z + s.radius[k];
    lo = k == 0 ? a : std::min(lo, a);
    hi = k == 0 ? b : std::max(hi, b);
  }
  nlohmann::ordered_json j;
  j["end_low"] = lo;
  j["end_high"] = hi;
  return j;
}

/// Adds to m a part of a pipe's wall along y (two-sided), radius r about the axis (x = 0,
/// z = za), y in [y0, y1], from angle a0 to a1 (rad, measured from straight down, towards +x).
void add_pipe_part(TriMesh& m, double r, double za, double y0, double y1, double a0, double a1) {
  const auto first = static_cast<std::int32_t>(m.vertices.size());
  const int n = std::max(4, static_cast<int>(std::ceil((a1 - a0) / (std::numbers::pi / 48))));
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    for (double y : {y0, y1}) {
      m.vertices.push_back({r * std::sin(a), y, za - r * std::cos(a)});
    }
  }
  for (int k = 0; k < n; ++k) {
    const std::int32_t v = first + 2 * k;
    m.triangles.push_back({v, v + 2, v + 1});
    m.triangles.push_back({v + 1, v + 2, v + 3});
  }
}

/// The slot's width at the disk's plane y = 0: the disk's thickness and the clearance on either
/// side.
double slot_width(const Params& p) { return p["disk_thickness"] + 2.0 * p["slot_clearance"]; }

StageResult prepare_tube(Context& c, bool last) {
  return cached_stage(c.cache, "straw-tube", tube_scenario(c.keys, c.seed()),
                      c.stage("straw-tube", last), measure_tube);
}

/// The disk's run past the lying tube (the tube's axis at height z_a, along y).
struct StrawPath {
  DiskPath disk;
  double touch = 0.0;  ///< s, the disk's circle first reaches the tube's outside
  double clear = 0.0;  ///< s, the disk's circle is stop_margin past the tube's outside
  /// The cut ends by the quiet rule (straw-cutting's stop_rule quiet); seeding ends by its path,
  /// when the disk is clear of the tube again.
  bool quiet = false;
};

StrawPath straw_path(const Params& p, double radius, bool seeding) {
  const double ro = 0.5 * p["outer_diameter"];
  const double za = ro + 0.0001;
  const double zc = p["cut_height"] + radius;
  const double dz = zc - za;
  const double clear = radius + ro + p["start_gap"];
  StrawPath s;
  DiskPath& d = s.disk;
  d.direction = {1, 0, 0};
  d.decelerating = false;
  d.start_speed = seeding ? p["travel_speed"] : p["speed"];
  d.rpm = seeding ? p["rpm"] : 0.0;
  const double x0 = -std::sqrt(clear * clear - dz * dz);
  d.start_center = {x0, 0.0, zc};
  const double xt = -std::sqrt((radius + ro) * (radius + ro) - dz * dz);
  s.touch = p["settle_time"] + (xt - x0) / d.start_speed;
  // Seeding runs until the disk is clear of the tube again; cutting for `duration` (3 s).
  d.duration = seeding ? p["settle_time"] + 2.0 * (-x0) / d.start_speed : p["duration"];
  if (p["duration"] > 0.0) {
    d.duration = p["duration"];
  }
  d.travel = d.start_speed * (d.duration - p["settle_time"]);
  d.window_start = s.touch;
  d.window_end = d.duration;
  if (!seeding) {
    const double gone = radius + ro + p["stop_margin"];
    s.clear = p["settle_time"] + (std::sqrt(gone * gone - dz * dz) - x0) / d.start_speed;
    // A duration that ends before the disk is clear leaves the rule nothing to do: the cut runs
    // it whole (experiment.json's `end` says what ended it).
    s.quiet = p.word("stop_rule") == "quiet" && s.clear < d.duration;
  }
  return s;
}

/// The meshes of the cut written as PREFIXopener.stl, PREFIXcradle.stl, PREFIXmould_top.stl.
void write_meshes(const Context& c, const Disk& disk, const std::string& dir,
                  const std::string& prefix) {
  const Params& p = c.keys;
  const double ro = 0.5 * p["outer_diameter"], za = ro + 0.0001, l = p["length"] + 0.02;
  const double a = p["cradle_angle"] * std::numbers::pi / 180.0;
  const fs::path d(dir);
  write_stl(disk.mesh, (d / (prefix + "opener.stl")).string(), StlFormat::binary,
            "opener " + disk.name);
  const double r = ro + p["relax_gap"];
  // The cradle in two halves with the slot between them, where the disk passes
  // (straw_cut_scenario).
  TriMesh cradle;
  const double w = 0.5 * slot_width(p);
  add_pipe_part(cradle, r, za, -0.5 * l, -w, -a, a);
  add_pipe_part(cradle, r, za, w, 0.5 * l, -a, a);
  write_stl(cradle, (d / (prefix + "cradle.stl")).string(), StlFormat::binary, "cradle");
  TriMesh top;
  add_pipe_part(top, r, za, -0.5 * l, 0.5 * l, a, 2.0 * std::numbers::pi - a);
  write_stl(top, (d / (prefix + "mould_top.stl")).string(), StlFormat::binary, "mould top");
}

YAML::Node straw_cut_scenario(const Context& c, const std::string& tube_state,
                              const nlohmann::ordered_json& tube, const StrawPath& s,
                              const std::string& prefix) {
  const Params& p = c.keys;
  YAML::Node root = straw_model(p, c.seed());
  const DiskPath& d = s.disk;
  root["simulation"]["duration"] = num(d.duration);
  root["simulation"]["max_speed"] =
      num(std::max(1.0, d.start_speed + std::abs(d.rpm) * std::numbers::pi / 30.0 * 0.2));
  if (s.quiet) {
    // The cut is over once the disk is clear of the tube and nothing breaks or flies any more
    // (docs/experiments.md, "When a straw cut ends"); `duration` stays the longest it may run.
    YAML::Node q;
    q["after"] = num(s.clear);
    q["quiet_for"] = num(p["quiet_time"]);
    if (p["quiet_speed"] > 0.0) {
      q["speed"] = num(p["quiet_speed"]);
    }
    root["simulation"]["stop_when_quiet"] = q;
  }
  const double ro = 0.5 * p["outer_diameter"], ri = 0.5 * p["inner_diameter"];
  const double za = ro + 0.0001;
  // The bonds form again once the tube lies in its mould (relay_at): bonds formed standing
  // tear when the load turns from along the axis to across it (with the study's contact radius a
  // bond ends as soon as its spheres part); then the mould goes and the rod and ground carry it.
  root["interactions"][0]["bond"]["form_at"] = num(p["relay_at"]);
  // The made tube's state with its contacts, laid down centred on y = 0 between its held ends
  // (which are where the tube ends, not at +-length/2: a plane inside the tube's end would start
  // the run with spheres pressed into it by most of their radius).
  const double end_low = tube["end_low"], end_high = tube["end_high"];
  const double half = 0.5 * (end_high - end_low);
  YAML::Node src;
  src["checkpoint"] = tube_state;
  src["rotate"] = vec({90, 0, 0});  // the axis (z) turns to -y
  src["translate"] = vec({0, 0.5 * (end_low + end_high), za});
  root["particles"].push_back(src);
  // The ground is the slot's floor, slot_depth below the cradle's bottom: the disk's rim goes
  // through the whole tube down to the cradle's bottom (cut_height 0), and steel under it there
  // (the cradle or the ground) crushed the lowest spheres between the two (overlaps of a quarter
  // to a whole radius, fragments thrown at tens of m/s); in the field the soil under the straw
  // gives way.
  YAML::Node ground;
  ground["plane"]["point"] = vec({0, 0, -p["slot_depth"]});
  ground["plane"]["normal"] = vec({0, 0, 1});
  ground["material"] = "steel";
  root["geometries"]["ground"] = ground;
  YAML::Node rod;
  rod["cylinder"]["center"] = vec({0, 0, za});
  rod["cylinder"]["axis"] = vec({0, 1, 0});
  rod["cylinder"]["radius"] = num(ri - p["relax_gap"]);
  rod["cylinder"]["length"] = num(p["length"] + 0.02);
  rod["cylinder"]["side"] = "outside";
  rod["material"] = "steel";
  // The rod holds the tube until the disk reaches it, then goes: the disk passes where the rod
  // is, and a sphere on the rod in the disk's way would be crushed between the two (overlaps of a
  // quarter radius, and in one demo-size replicate of four a blow-up at a full radius).
  rod["active_until"] = num(s.touch);
  root["geometries"]["support"] = rod;
  // The cradle (the ground's groove under the straw, our reading) holds the lower part of the
  // tube for good; the rest of the mould goes after the bonds formed.
  YAML::Node cradle;
  cradle["mesh"]["file"] = prefix + "cradle.stl";
  // The cradle and the mould's top are parts of a pipe's wall (add_pipe_part): open surfaces by
  // design, whose edges are not defects.
  cradle["mesh"]["open"] = true;
  cradle["material"] = "steel";
  root["geometries"]["cradle"] = cradle;
  YAML::Node top;
  top["mesh"]["file"] = prefix + "mould_top.stl";
  top["mesh"]["open"] = true;
  top["material"] = "steel";
  top["active_until"] = num(p["relay_at"] + p["mould_hold"]);
  root["geometries"]["mould"] = top;
  // The tube is a piece of a longer stalk: its ends stay held, as they were when it was made.
  for (const char* end : {"end0", "end1"}) {
    const double sgn = end[3] == '0' ? -1.0 : 1.0;
    YAML::Node e;
    e["plane"]["point"] = vec({0, sgn * half, 0});
    e["plane"]["normal"] = vec({0, -sgn, 0});
    e["material"] = "steel";
    root["geometries"][std::string("stalk_") + end] = e;
  }
  YAML::Node g;
  g["mesh"]["file"] = prefix + "opener.stl";
  g["mesh"]["translate"] = vec(d.start_center);
  g["material"] = "steel";
  g["torque_point"] = vec(d.start_center);
  YAML::Node tr;
  tr["translate"]["velocity"] = vec(d.start_speed * d.direction);
  tr["start"] = num(p["settle_time"]);
  g["motion"].push_back(tr);
  if (d.rpm != 0.0) {
    YAML::Node rot;
    rot["rotate"]["axis"] = vec({0, 1, 0});
    rot["rotate"]["center"] = vec(d.start_center);
    rot["rotate"]["rpm"] = num(d.rpm);
    rot["start"] = num(p["settle_time"]);
    g["motion"].push_back(rot);
  }
  root["geometries"]["opener"] = g;
  root["output"]["timeseries_every"] = num(p["timeseries_every"]);
  root["output"]["vtk_every"] = num(p["cut_vtk_every"]);
  return root;
}

std::vector<ParamDef> straw_keys(const ExperimentOptions& o, bool cut, bool seeding) {
  std::vector<ParamDef> k = tube_keys();
  if (!cut) {
    return k;
  }
  for (ParamDef& d : disk_keys()) {
    k.push_back(d);
  }
  k.push_back({"cut_height", 0.0, "m",
               "height of the disk's lowest point above the cradle's bottom", 0, 1, true});
  k.push_back({"slot_clearance", 0.001, "m",
               "the cradle has a slot at the disk's plane: the disk's thickness and this on either "
               "side",
               0, 0.1, true});
  k.push_back(
      {"slot_depth", 0.005, "m", "the slot's floor (the ground) is this far below", 0, 1, true});
  k.push_back({"start_gap", 0.005, "m", "the disk starts this far from the tube", 0, 1, true});
  k.push_back({"cradle_angle", 90.0, "deg",
               "the cradle under the laid tube reaches this far up from the bottom", 1, 179, true});
  k.push_back({"relax_gap", 0.0001, "m",
               "the laid mould and rod leave this gap, so that the pack relaxes before it bonds", 0,
               0.01, true});
  k.push_back({"relay_at", 0.02, "s", "the laid tube's bonds form (in its mould)", 1e-4, 10, true});
  k.push_back({"mould_hold", 0.01, "s", "then the mould is removed after this time", 0, 10, true});
  k.push_back(
      {"settle_time", 0.06, "s", "the laid tube settles before the disk moves", 0, 10, true});
  if (seeding) {
    k.push_back(
        {"travel_speed", o.speed_kmh / 3.6, "m/s", "forward speed (from --speed)", 1e-4, 100});
    k.push_back({"rpm", study_rpm(o.speed_kmh), "1/min", "rotation, rolling sense (from --speed)",
                 -1e4, 1e4});
    k.push_back(
        {"duration", 0.0, "s", "0: until the disk is clear of the tube again", 0, 1e3, true});
  } else {
    k.push_back({"speed", 0.2, "m/s", "cutting speed", 1e-4, 100});
    k.push_back({"duration", 3.0, "s", "the longest simulated time (the paper's 3 s)", 1e-4, 1e3});
    // clang-format off
    k.push_back({"stop_rule", 0, "-", "quiet: the cut ends once the disk is clear of the tube and nothing changes any more; fixed: it runs the whole duration", 0, 1, true, {"quiet", "fixed"}});
    // clang-format on
    k.push_back({"stop_margin", 0.005, "m",
                 "the disk is clear when its circle is this far past the tube's outside", 0, 1,
                 true});
    k.push_back({"quiet_time", 0.1, "s", "the cut ends when no bond has broken for this long", 1e-4,
                 100, true});
    k.push_back({"quiet_speed", 0.0, "m/s",
                 "and every body is slower than this (0: not checked: chips ride with the disk)", 0,
                 100, true});
  }
  k.push_back({"timeseries_every", 0.001, "s", "timeseries rows", 1e-6, 10});
  k.push_back({"cut_vtk_every", 0.0, "s", "VTK frames of the cut (0: none)", 0, 100});
  return k;
}

void run_tube(Context& c) {
  const StageResult tube = prepare_tube(c, true);
  copy_results(tube.dir, c.out);
  c.prepared("tube", tube);
  std::ifstream in(tube.dir + "/summary.json");
  const auto s = nlohmann::json::parse(in);
  c.figure("bonds_formed", s["bonds"]["formed"], "-", "bonds of the tube");
  c.figure("bonds_intact", s["bonds"]["intact"], "-", "intact at the end of the making");
}

void run_straw_cut(Context& c, bool seeding) {
  const Disk disk = make_disk(c.options.disk, c.keys);
  const StageResult tube = prepare_tube(c, false);
  c.prepared("tube", tube);
  const StrawPath s = straw_path(c.keys, disk.radius, seeding);
  // Validate with the meshes in the cache first: nothing goes into the results folder before
  // the whole scenario has passed.
  const std::string probe = fmt::format("probe{}-", ::getpid());
  write_meshes(c, disk, c.cache, probe);
  const std::string state = final_checkpoint(tube);
  (void)resolve_scenario(
      straw_cut_scenario(c, relative_to(state, c.cache), tube.measures, s, probe), c.run_overrides,
      (fs::path(c.cache) / "probe.yaml").string());
  for (const char* f : {"opener.stl", "cradle.stl", "mould_top.stl"}) {
    fs::remove(fs::path(c.cache) / (probe + f));
  }
  fs::create_directories(c.out);
  write_meshes(c, disk, c.out, "");
  const StageResult cut =
      run_stage(c.out, straw_cut_scenario(c, relative_to(state, c.out), tube.measures, s, ""),
                c.stage(c.options.name, true));
  const Breakage b = read_breakage(c.out + "/timeseries.csv", s.touch);
  std::ifstream in(c.out + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& bonds = summary["bonds"];
  const double during = b.intact_at_touch - b.intact_end;
  c.figure("bonds_intact_at_touch", b.intact_at_touch, "-",
           "intact bonds at the last timeseries row before the disk reaches the tube");
  c.figure("bonds_broken_before_touch", b.broken_before, "-",
           "broken while the laid tube settled (not counted below)");
  c.figure("bonds_broken_cut", during, "-", "broken from the touch to the end");
  c.figure("broken_percent", broken_share(b.intact_at_touch, b.intact_end), "%",
           "bonds broken by the cut / bonds intact at the touch");
  c.figure("broken_separation", bonds["broken_separation"], "-",
           "all run: contact spheres parted (MODELS.md section 4)");
  c.figure("broken_tension", bonds["broken_tension"], "-", "all run: normal stress criterion");
  c.figure("broken_shear", bonds["broken_shear"], "-", "all run: shear stress criterion");
  c.figure("peak_force", summary["geometries"]["opener"]["peak_force"], "N",
           "peak |F| on the opener");
  c.json["touch_time"] = s.touch;
  c.json["touch_row_time"] = b.row_time;
  c.json["breakage_curve"] = b.curve;
  c.json["opener"] = {{"name", disk.name}, {"triangles", disk.triangles}, {"radius", disk.radius}};
  c.json["path"] = {
      {"start_center", {s.disk.start_center.x, s.disk.start_center.y, s.disk.start_center.z}},
      {"speed", s.disk.start_speed},
      {"rpm", s.disk.rpm},
      {"duration", s.disk.duration}};
  std::ifstream run(c.out + "/run.json");
  const auto r = nlohmann::json::parse(run);
  c.json["end"] = {{"stop_rule", seeding ? "path" : c.keys.word("stop_rule")},
                   {"clear_time", s.quiet ? nlohmann::json(s.clear) : nlohmann::json(nullptr)},
                   {"ended_by", r["ended_by"]},
                   {"simulated_time", r["simulated_time"]}};
  c.figure("simulated_time", r["simulated_time"], "s",
           "the cut's end: the quiet rule, the disk clear of the tube (seeding), or duration");
  c.json["cut_wall_seconds"] = cut.wall_seconds;
}

void check_straw_cut(Context& c, bool seeding) {
  check_tube(c.keys);
  check_disk_choice(c.options.disk);
  if (seeding && c.keys["rpm"] == 0.0 && !c.keys.given("rpm")) {
    option_error("--speed", fmt::format("{:g} km/h is not one of the study's speeds (1, 3, 5): "
                                        "give --set rpm=...",
                                        c.options.speed_kmh));
  }
  if (c.keys["cut_height"] >= c.keys["outer_diameter"]) {
    option_error("--set cut_height", "the disk would pass above the tube");
  }
  if (slot_width(c.keys) >= c.keys["length"]) {
    option_error("--set slot_clearance",
                 fmt::format("the slot ({:g} m with the disk's thickness) leaves no cradle under "
                             "the {:g} m tube",
                             slot_width(c.keys), c.keys["length"]));
  }
}

/// straw-cutting and straw-seeding: an opener through the laid tube, its designs ranked by the
/// bonds broken (the paper's reading); the costs (docs/sweep.md), measured at full size on one
/// thread (clod 4d59840, 2026-12-24, the tube made beforehand): No. 1 1000x's cut 412 s (ended
/// quiet at 1.59 s), the plain disk's seeding run at 5 km/h 107 s.
const OpenerPair kStrawCuts{Prepared::straw_tube,     412.0,       107.0,      2,
                            {"broken_percent", true}, "Figure 14", "Figure 15"};

}  // namespace

std::vector<ExperimentDef> straw_experiments() {
  std::vector<ExperimentDef> e;
  e.push_back({"straw-tube",
               "the bonded straw tube specimen (made standing in its mould)",
               [](const ExperimentOptions& o) { return straw_keys(o, false, false); },
               [](Context& c) { check_tube(c.keys); },
               run_tube,
               {.wall_seconds = 90.0}});
  e.push_back({"straw-cutting", "the opener cuts the laid tube at 0.2 m/s without rotation",
               [](const ExperimentOptions& o) { return straw_keys(o, true, false); },
               [](Context& c) { check_straw_cut(c, false); },
               [](Context& c) { run_straw_cut(c, false); }, opener_traits(kStrawCuts, false)});
  e.push_back({"straw-seeding", "the opener rolls through the laid tube at --speed 1|3|5 km/h",
               [](const ExperimentOptions& o) { return straw_keys(o, true, true); },
               [](Context& c) { check_straw_cut(c, true); },
               [](Context& c) { run_straw_cut(c, true); }, opener_traits(kStrawCuts, true)});
  return e;
}

}  // namespace clod::study
