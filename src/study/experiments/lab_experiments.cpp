// compress: the soil lab's confined uniaxial compression (oedometer-like) of the study's soil in a
// steel cylinder by a plate (docs/experiments.md "compress"). The soil is poured into the
// cylinder and settles (a cached bed, like the soil bin's); a plate then presses it at a constant
// speed down to the height of `press_density`, holds, and goes back up at the same speed until it
// has left the bed, which settles. Written: compress.csv (time, phase, plate height, pressure,
// density under the plate), compress.svg, experiment.json's figures (the density kept after the
// plate has left, the peak pressure, the springback). With `soil_model: eepa` the soil-soil contact
// is the EEPA model (docs/contact-models.md), so that `clod calibrate` can fit its plasticity ratio
// to a density measured after unloading.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "engine/simulation.hpp"
#include "io/timeseries_csv.hpp"
#include "study/build/calibration_shapes.hpp"
#include "study/build/lab_soil.hpp"
#include "study/build/soil.hpp"
#include "study/chart/svg_chart.hpp"
#include "study/experiment/experiment_context.hpp"

namespace clod::study {
namespace fs = std::filesystem;
namespace {

std::vector<ParamDef> compress_keys() {
  std::vector<ParamDef> k = lab_soil_keys();
  // clang-format off
  const std::vector<ParamDef> own = {
    {"cylinder_diameter", 0.05, "m", "inside diameter of the steel cylinder", 0.01, 10},
    {"mass", 0.06, "kg", "soil poured", 1e-5, 100},
    {"fill_height", 0.11, "m", "top of the pour region above the floor (random placement fills about 0.22 of it)", 0.01, 10, true},
    {"settle_time", 0.4, "s", "the poured soil settles for this time (the bed stage)", 0.01, 100, true},
    {"press_density", 900, "kg/m^3", "the plate comes down to the height at which the mass fills the cylinder at this density", 10, 1e4},
    {"plate_speed", 0.05, "m/s", "speed of the plate, down and up", 1e-4, 10, true},
    {"plate_gap", 0.001, "m", "gap between the plate's rim and the cylinder", 0, 1},
    {"start_gap", 0.002, "m", "the plate above the bed at the start of the press", 0, 1, true},
    {"hold_time", 0.05, "s", "the plate holds its lowest height for this time", 0, 100, true},
    {"after_time", 0.1, "s", "the bed settles this long after the plate has left", 0, 100, true},
    {"timeseries_every", 0.001, "s", "rows of timeseries.csv (and of compress.csv)", 1e-6, 10},
  };
  // clang-format on
  k.insert(k.end(), own.begin(), own.end());
  return k;
}

double area(const Params& p) {
  return std::numbers::pi * 0.25 * p["cylinder_diameter"] * p["cylinder_diameter"];
}

/// The cylinder (analytic, inside) and its floor.
void add_cylinder(YAML::Node& root, const Params& p, double top) {
  const double r = 0.5 * p["cylinder_diameter"];
  YAML::Node floor;
  floor["plane"]["point"] = vec({0, 0, 0});
  floor["plane"]["normal"] = vec({0, 0, 1});
  floor["material"] = "steel";
  root["geometries"]["floor"] = floor;
  YAML::Node wall;
  wall["cylinder"]["center"] = vec({0, 0, 0.5 * top});
  wall["cylinder"]["axis"] = vec({0, 0, 1});
  wall["cylinder"]["radius"] = num(r);
  wall["cylinder"]["length"] = num(top);
  wall["material"] = "steel";
  root["geometries"]["cylinder"] = wall;
}

YAML::Node bed_scenario(const Context& c) {
  const Params& p = c.keys;
  YAML::Node root = lab_soil_model(p, c.seed(), 3.0);
  root["simulation"]["duration"] = num(p["settle_time"]);
  add_cylinder(root, p, p["fill_height"] + 0.01);
  const double r = 0.5 * p["cylinder_diameter"];
  YAML::Node fill;
  fill["cylinder"]["center"] = vec({0, 0, 0.5 * (p["fill_height"] + 0.002)});
  fill["cylinder"]["axis"] = vec({0, 0, 1});
  fill["cylinder"]["radius"] = num(r);
  fill["cylinder"]["length"] = num(p["fill_height"] - 0.002);
  fill["virtual"] = true;
  root["geometries"]["fill"] = fill;
  root["factories"].push_back(lab_soil_factory(p, "fill", p["mass"]));
  root["output"]["timeseries_every"] = num(0.01);
  root["output"]["final_checkpoint"] = true;  // what the test on this bed starts from
  return root;
}

/// Where the plate starts: `start_gap` above the top of the highest sphere, not above the bed's
/// (median) surface: a particle standing above the surface would start inside the plate (an EEPA
/// bed's did, and was shot out at 119 m/s in the third step).
double plate_start(const StageResult& bed, const Params& p) {
  const double surface = bed.measures["bed_height"];
  return std::max(surface, bed.measures.value("bed_top", surface)) + p["start_gap"];
}

/// The press: the bed's bodies, the cylinder, the plate (a mesh disk) from z0 down, hold, up.
YAML::Node press_scenario(const Context& c, const std::string& bed_checkpoint, double z0) {
  const Params& p = c.keys;
  const double v = p["plate_speed"];
  const double h_min = p["mass"] / (p["press_density"] * area(p));
  const double t_down = (z0 - h_min) / v;
  const double t_up = t_down + p["hold_time"];
  const double t_gone = t_up + (z0 - h_min) / v;
  YAML::Node root = lab_soil_model(p, c.seed(), std::max(1.0, v));
  root["simulation"]["duration"] = num(t_gone + p["after_time"]);
  add_lab_bed(root, bed_checkpoint);
  add_cylinder(root, p, z0 + 0.02);
  YAML::Node plate;
  plate["disk"]["center"] = vec({0, 0, z0});
  plate["disk"]["normal"] = vec({0, 0, -1});
  plate["disk"]["radius"] = num(0.5 * p["cylinder_diameter"] - p["plate_gap"]);
  plate["disk"]["segments"] = 48;
  plate["material"] = "steel";
  YAML::Node down, up;
  down["translate"]["velocity"] = vec({0, 0, -v});
  down["start"] = num(0);
  down["end"] = num(t_down);
  up["translate"]["velocity"] = vec({0, 0, v});
  up["start"] = num(t_up);
  plate["motion"].push_back(down);
  plate["motion"].push_back(up);
  plate["active_until"] = num(t_gone);
  root["geometries"]["plate"] = plate;
  root["output"]["timeseries_every"] = num(p["timeseries_every"]);
  return root;
}

struct Curve {
  std::vector<double> time, height, pressure, density;
  std::vector<int> phase;  ///< 0 approach and loading, 1 hold, 2 unloading
};

Curve read_curve(const std::string& timeseries, const Params& p, double z0, double mass) {
  const double v = p["plate_speed"];
  const double h_min = p["mass"] / (p["press_density"] * area(p));
  const double t_down = (z0 - h_min) / v, t_up = t_down + p["hold_time"];
  const double t_gone = t_up + (z0 - h_min) / v;
  const TimeseriesTable t = read_timeseries(timeseries);
  if (t.header.empty()) {
    throw std::runtime_error(timeseries + ": empty");
  }
  const std::size_t ct = t.column("time"), cf = t.column("plate.fz");
  Curve c;
  for (const auto& r : t.rows) {
    const double time = r[ct];
    if (time > t_gone) {
      break;
    }
    const double h =
        time < t_down ? z0 - v * time : (time < t_up ? h_min : h_min + v * (time - t_up));
    c.time.push_back(time);
    c.phase.push_back(time < t_down ? 0 : (time < t_up ? 1 : 2));
    c.height.push_back(h);
    c.pressure.push_back(r[cf] / area(p));
    c.density.push_back(mass / (area(p) * h));
  }
  return c;
}

void write_curve(const Curve& c, const std::string& dir) {
  std::ofstream f(dir + "/compress.csv");
  f << "time,phase,plate_height,pressure,density\n";
  LineChart chart{"compress",
                  "Confined compression",
                  "bulk density under the plate (kg/m^3)",
                  "plate pressure (kPa)",
                  {}};
  Series load{"loading", "loading", "#1f77b4", "", {}, {}};
  Series unload{"unloading", "unloading", "#d62728", "", {}, {}};
  for (std::size_t k = 0; k < c.time.size(); ++k) {
    f << fmt::format("{:.9g},{},{:.9g},{:.9g},{:.9g}\n", c.time[k], c.phase[k], c.height[k],
                     c.pressure[k], c.density[k]);
    Series& s = c.phase[k] == 2 ? unload : load;
    s.x.push_back(c.density[k]);
    s.y.push_back(1e-3 * c.pressure[k]);
  }
  chart.series.push_back(load);
  chart.series.push_back(unload);
  std::ofstream svg(dir + "/compress.svg");
  svg << render_line_chart(chart) << "\n";
}

void check_compress(Context& c) {
  soil_model_defaults(c.keys);
  const Params& p = c.keys;
  check_lab_soil(p);
  const double h_min = p["mass"] / (p["press_density"] * area(p));
  if (h_min < 2.0 * lab_particle_size(p)) {
    option_error("--set press_density",
                 fmt::format("the plate would come down to {:.4g} m, within two particles of the "
                             "floor: pour more soil or press less",
                             h_min));
  }
  if (p["plate_gap"] >= 0.25 * p["cylinder_diameter"]) {
    option_error("--set plate_gap", "leaves no plate");
  }
}

void run_compress(Context& c) {
  const Params& p = c.keys;
  const Measure bed_measure = [&p](const Simulation& sim) {
    return measure_lab_bed(sim, 0.5 * p["cylinder_diameter"], {0.0, 0.0}, area(p));
  };
  const StageResult bed =
      cached_stage(c.cache, "compress-bed", bed_scenario(c), c.stage("bed", false), bed_measure);
  c.prepared("bed", bed);
  const double surface = bed.measures["bed_height"];
  const double mass = bed.measures["mass"];
  const double h_min = p["mass"] / (p["press_density"] * area(p));
  if (surface <= h_min + lab_particle_size(p)) {
    option_error("--set press_density",
                 fmt::format("the settled bed is {:.4g} m high, about the plate's lowest height "
                             "{:.4g} m: press to a higher density",
                             surface, h_min));
  }
  const double z0 = plate_start(bed, p);
  (void)resolve_scenario(press_scenario(c, relative_to(final_checkpoint(bed), c.cache), z0),
                         c.run_overrides, (fs::path(c.cache) / "probe.yaml").string());
  fs::create_directories(c.out);
  const YAML::Node root = press_scenario(c, relative_to(final_checkpoint(bed), c.out), z0);
  const StageResult press = run_stage(c.out, root, c.stage("compress", true), bed_measure);
  const Curve curve = read_curve(c.out + "/timeseries.csv", p, z0, mass);
  write_curve(curve, c.out);
  double peak = 0.0, release = h_min;
  bool released = false;
  for (std::size_t k = 0; k < curve.time.size(); ++k) {
    peak = std::max(peak, curve.pressure[k]);
    if (curve.phase[k] == 2 && !released && curve.pressure[k] <= 0.0) {
      release = curve.height[k];  // the plate has lost the bed: its springback
      released = true;
    }
  }
  const double initial = bed.measures["bulk_density"];
  const double kept = press.measures["bulk_density"];
  c.figure("kept_bulk_density", kept, "kg/m^3",
           "bulk density of the bed after the plate has left and the bed has settled");
  c.figure("initial_bulk_density", initial, "kg/m^3", "the poured, settled bed before the press");
  c.figure("pressed_bulk_density", mass / (area(p) * h_min), "kg/m^3",
           "under the plate at its lowest height");
  c.figure("peak_pressure", peak, "Pa", "largest plate force over the plate's area");
  c.figure("release_density", mass / (area(p) * release), "kg/m^3",
           "under the plate where it stops touching the bed on unloading");
  c.figure("springback", (release - h_min) / h_min, "-",
           "(plate height at release - lowest height) / lowest height");
  c.json["compress"] = {{"area", area(p)},        {"bed_surface", surface},
                        {"plate_start", z0},      {"plate_lowest", h_min},
                        {"released", released},   {"rows", curve.time.size()},
                        {"after", press.measures}};
}

}  // namespace

ExperimentDef compress_experiment() {
  return {"compress",
          "confined uniaxial compression of the soil in a cylinder by a plate: density against "
          "pressure, and the density kept after unloading",
          [](const ExperimentOptions&) { return compress_keys(); },
          check_compress,
          run_compress,
          {}};
}

}  // namespace clod::study
