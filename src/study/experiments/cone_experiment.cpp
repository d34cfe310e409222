// cone: the ASABE S313.3 cone penetrometer pushed into the prepared soil bed of soil-bin
// (STUDY.md section 3, docs/calibration.md). The cone (30 degree tip, 12.83 mm base; the large
// cone 20.27 mm by keys) on its shaft moves down at 30 mm/s in the middle of the bin; the force
// the particles exert on the cone and the cone index (that force over the base area) are
// written against the tip's depth below the bed's surface (cone.csv, cone.svg).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "io/timeseries_csv.hpp"
#include "study/build/soil.hpp"
#include "study/chart/svg_chart.hpp"
#include "study/experiment/experiment_context.hpp"

namespace clod::study {
namespace fs = std::filesystem;
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<ParamDef> cone_keys() {
  std::vector<ParamDef> k = soil_bin_keys();
  // clang-format off
  const std::vector<ParamDef> own = {
    {"cone_diameter", 0.01283, "m", "cone base (ASABE S313.3: 12.83 mm small, 20.27 mm large)", 0.001, 1},
    {"cone_angle", 30, "deg", "included angle of the tip", 5, 170},
    {"shaft_diameter", 0.00953, "m", "driving shaft (ASABE: 9.53 mm with the small cone, 15.88 mm with the large)", 0.0005, 1},
    {"speed", 0.030, "m/s", "penetration speed", 1e-4, 10},
    {"max_depth", 0.020, "m", "the tip's deepest point below the bed's surface", 0.001, 10, true},
    {"start_gap", 0.003, "m", "the tip above the bed's highest sphere at t = 0", 0, 1, true},
    {"cone_x", 0, "m", "x of the cone's axis (0: the middle of the bin)", 0, 10, true},
    {"timeseries_every", 0.002, "s", "rows of timeseries.csv (and of cone.csv)", 1e-6, 10},
    {"cut_vtk_every", 0, "s", "VTK frames of the penetration (0: none)", 0, 100},
  };
  // clang-format on
  k.insert(k.end(), own.begin(), own.end());
  return k;
}

double cone_length(const Params& p) {
  return 0.5 * p["cone_diameter"] / std::tan(0.5 * p["cone_angle"] * kDeg);
}

void check_depth(const Params& p, double surface) {
  const double size = particle_size(p);
  if (p["max_depth"] > surface - 2.0 * size) {
    option_error("--set max_depth",
                 fmt::format("{:.4g} m reaches within two particles ({:.3g} m) of the floor: the "
                             "bed is {:.4g} m high",
                             p["max_depth"], size, surface));
  }
}

void check_cone(Context& c) {
  soil_bin_defaults(c.keys);
  const Params& p = c.keys;
  check_soil_bin(p);
  if (p["shaft_diameter"] > p["cone_diameter"]) {
    option_error("--set shaft_diameter", "must not exceed cone_diameter");
  }
  if (p["cone_diameter"] > 0.8 * std::min(p["bin_width"], p["bin_length"])) {
    option_error("--set cone_diameter", "the cone does not fit in the bin");
  }
  check_depth(p, nominal_bed_height(p));
}

YAML::Node moving_down(double speed) {
  YAML::Node m;
  m["translate"]["velocity"] = vec({0, 0, -speed});
  return m;
}

/// The cone, the disk that closes its base and the shaft, with the tip at `tip`.
void add_penetrometer(YAML::Node& root, const Params& p, const Vec3& tip) {
  const double rb = 0.5 * p["cone_diameter"], l = cone_length(p);
  YAML::Node cone;
  cone["cone"]["center"] = vec({tip.x, tip.y, tip.z + 0.5 * l});
  cone["cone"]["axis"] = vec({0, 0, 1});
  cone["cone"]["radii"] = vec({0.0, rb});
  cone["cone"]["length"] = num(l);
  cone["cone"]["segments"] = 48;
  YAML::Node base;
  base["disk"]["center"] = vec({tip.x, tip.y, tip.z + l});
  base["disk"]["normal"] = vec({0, 0, 1});
  base["disk"]["radius"] = num(rb);
  base["disk"]["segments"] = 48;
  const double ls = p["max_depth"] + p["start_gap"] + 0.02;
  YAML::Node shaft;
  shaft["cylinder"]["center"] = vec({tip.x, tip.y, tip.z + l + 0.5 * ls});
  shaft["cylinder"]["axis"] = vec({0, 0, 1});
  shaft["cylinder"]["radius"] = num(0.5 * p["shaft_diameter"]);
  shaft["cylinder"]["length"] = num(ls);
  shaft["cylinder"]["segments"] = 32;
  shaft["as_mesh"] = true;
  for (auto [name, g] : {std::pair{"cone", cone}, {"cone_base", base}, {"shaft", shaft}}) {
    g["material"] = "steel";
    g["motion"].push_back(moving_down(p["speed"]));
    root["geometries"][name] = g;
  }
}

struct ConeCurve {
  std::vector<double> depth, force, shaft, index;
};

/// Force against depth from timeseries.csv: the cone is its mantle and its base; the shaft is
/// reported beside it.
ConeCurve read_curve(const std::string& timeseries, double speed, double gap, double area) {
  const TimeseriesTable t = read_timeseries(timeseries);
  if (t.header.empty()) {
    throw std::runtime_error(timeseries + ": empty");
  }
  const std::size_t time = t.column("time"), a = t.column("cone.fz"), b = t.column("cone_base.fz"),
                    s = t.column("shaft.fz");
  ConeCurve c;
  for (const auto& r : t.rows) {
    const double d = speed * r[time] - gap;
    if (d < 0.0) {
      continue;
    }
    const double f = r[a] + r[b];
    c.depth.push_back(d);
    c.force.push_back(f);
    c.shaft.push_back(r[s]);
    c.index.push_back(f / area);
  }
  return c;
}

void write_curve(const ConeCurve& c, const std::string& dir) {
  std::ofstream f(dir + "/cone.csv");
  f << "depth,force,cone_index,shaft_force\n";
  for (std::size_t k = 0; k < c.depth.size(); ++k) {
    f << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g}\n", c.depth[k], c.force[k], c.index[k],
                     c.shaft[k]);
  }
  LineChart chart{"cone", "Cone penetration", "depth of the tip (mm)", "force on the cone (N)", {}};
  Series s{"cone", "cone (mantle + base)", "#1f77b4", "", {}, c.force};
  for (const double d : c.depth) {
    s.x.push_back(1000.0 * d);
  }
  chart.series.push_back(s);
  std::ofstream svg(dir + "/cone.svg");
  svg << render_line_chart(chart) << "\n";
}

/// The penetration's scenario: the bed's bodies (from its checkpoint `bed_state`), the bin, the
/// cone.
YAML::Node cone_scenario(const Context& c, const std::string& bed_state, const Vec3& tip,
                         double surface) {
  const Params& p = c.keys;
  YAML::Node root = soil_model(p, c.seed());
  const double gap = tip.z - surface;
  root["simulation"]["duration"] = num((gap + p["max_depth"]) / p["speed"]);
  root["simulation"]["max_speed"] = num(std::max(1.0, p["speed"]));
  add_bed(root, bed_state);
  add_bin(root, p);
  add_penetrometer(root, p, tip);
  root["output"]["timeseries_every"] = num(p["timeseries_every"]);
  root["output"]["vtk_every"] = num(p["cut_vtk_every"]);
  return root;
}

/// The headline: the peak, the force near the deepest point, the cone indices.
void cone_figures(Context& c, const ConeCurve& curve, double area) {
  const Params& p = c.keys;
  double peak = 0.0, deep = 0.0, sum = 0.0;
  int n_deep = 0, n_full = 0;
  const double dmax = p["max_depth"];
  for (std::size_t k = 0; k < curve.depth.size(); ++k) {
    peak = std::max(peak, curve.force[k]);
    if (curve.depth[k] >= dmax - 0.002) {
      deep += curve.force[k];
      ++n_deep;
    }
    if (curve.depth[k] >= 0.5 * dmax) {
      sum += curve.index[k];
      ++n_full;
    }
  }
  deep = n_deep > 0 ? deep / n_deep : 0.0;
  c.figure("peak_force", peak, "N", "largest force on the cone (mantle + base) over the rows");
  c.figure("force_at_max_depth", deep, "N",
           fmt::format("mean force over the last 2 mm down to {:g} m", dmax));
  c.figure("cone_index_at_max_depth", deep / area, "Pa", "that force over the base area");
  c.figure("mean_cone_index", n_full > 0 ? sum / n_full : std::nan(""), "Pa",
           "mean cone index over the deeper half of the penetration");
}

void run_cone(Context& c) {
  const Params& p = c.keys;
  const StageResult bed = prepare_soil_bed(c, false);
  c.prepared("bed", bed);
  const double surface = bed.measures["bed_height"];
  check_depth(p, surface);
  const double x = p["cone_x"] > 0 ? p["cone_x"] : 0.5 * p["bin_length"];
  // Above the highest sphere, not the (median) surface: a particle standing above the surface
  // would start inside the cone (as in compress's plate_start). The depth stays the depth below
  // the surface.
  const double top = std::max(surface, bed.measures.value("bed_top", surface));
  const Vec3 tip{x, 0.5 * p["bin_width"], top + p["start_gap"]};
  // Validated first with the bed named from the cache: nothing goes into the results folder
  // before the whole scenario has passed (as the cuts do).
  (void)resolve_scenario(
      cone_scenario(c, relative_to(final_checkpoint(bed), c.cache), tip, surface), c.run_overrides,
      (fs::path(c.cache) / "probe.yaml").string());
  fs::create_directories(c.out);
  const YAML::Node root = cone_scenario(c, relative_to(final_checkpoint(bed), c.out), tip, surface);
  run_stage(c.out, root, c.stage("cone", true));
  const double area = std::numbers::pi * 0.25 * p["cone_diameter"] * p["cone_diameter"];
  const ConeCurve curve = read_curve(c.out + "/timeseries.csv", p["speed"], tip.z - surface, area);
  write_curve(curve, c.out);
  cone_figures(c, curve, area);
  c.json["cone"] = {{"length", cone_length(p)}, {"base_area", area}, {"tip", {tip.x, tip.y, tip.z}},
                    {"surface", surface},       {"bed_top", top},    {"rows", curve.depth.size()}};
}

}  // namespace

ExperimentDef cone_experiment() {
  return {"cone",
          "ASABE cone penetrometer into the prepared soil bed: force and cone index",
          [](const ExperimentOptions&) { return cone_keys(); },
          check_cone,
          run_cone,
          {.prepares = Prepared::soil_bed}};
}

}  // namespace clod::study
