// shear: the soil lab's direct shear box (docs/experiments.md "shear"). The soil is poured into a
// square box and settles (a cached bed). For each normal stress a stage: the box is split at
// `split_height` into a fixed lower half and an upper ring (four mesh walls) above it; a steel
// platen (a clump of spheres) lies on the bed under a constant load (its weight plus an external
// force: the normal stress times the box's area), the bed consolidates, then the ring moves along
// x at `shear_speed` by `shear_distance`. The shear stress is the ring's x load over the area; its
// peak and its mean over the last fifth of the travel (residual) are fitted against the normal
// stress by least squares, tau = c + sigma tan(phi) (Mohr-Coulomb), with Student-t confidence
// intervals for c and phi (stats/distributions).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "core/csv.hpp"
#include "engine/simulation.hpp"
#include "io/timeseries_csv.hpp"
#include "stats/distributions.hpp"
#include "study/build/lab_soil.hpp"
#include "study/build/soil.hpp"
#include "study/experiment/experiment_context.hpp"

namespace clod::study {
namespace fs = std::filesystem;
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMaxStresses = 5;

std::vector<ParamDef> shear_keys() {
  std::vector<ParamDef> k = lab_soil_keys();
  // clang-format off
  const std::vector<ParamDef> own = {
    {"box_side", 0.06, "m", "inside side of the square box", 0.01, 10},
    {"split_height", 0.02, "m", "height of the lower half (the shear plane)", 0.002, 10},
    {"mass", 0.09, "kg", "soil poured", 1e-5, 100},
    {"fill_height", 0.15, "m", "top of the pour region (random placement fills about 0.22 of it)", 0.01, 10, true},
    {"settle_time", 0.4, "s", "the poured soil settles for this time (the bed stage)", 0.01, 100, true},
    {"stresses", 3, "-", "how many normal stresses (the first stress_1 .. stress_N)", 3, kMaxStresses},
    {"stress_1", 2000, "Pa", "normal stress of the first stage", 1, 1e8},
    {"stress_2", 4000, "Pa", "normal stress of the second stage", 1, 1e8},
    {"stress_3", 8000, "Pa", "normal stress of the third stage", 1, 1e8},
    {"stress_4", 12000, "Pa", "normal stress of the fourth stage", 1, 1e8},
    {"stress_5", 16000, "Pa", "normal stress of the fifth stage", 1, 1e8},
    {"consolidation_time", 0.1, "s", "under the load before the ring moves", 0, 100, true},
    {"shear_speed", 0.02, "m/s", "speed of the upper ring", 1e-5, 10, true},
    {"shear_distance", 0.006, "m", "travel of the upper ring", 1e-4, 1},
    {"platen_radius", 0.003, "m", "radius of the platen's spheres", 1e-4, 1, true},
    {"timeseries_every", 0.002, "s", "rows of timeseries.csv (and of shear_N.csv)", 1e-6, 10},
  };
  // clang-format on
  k.insert(k.end(), own.begin(), own.end());
  return k;
}

double box_area(const Params& p) { return p["box_side"] * p["box_side"]; }

YAML::Node plane(const Vec3& point, const Vec3& normal) {
  YAML::Node g;
  g["plane"]["point"] = vec(point);
  g["plane"]["normal"] = vec(normal);
  g["material"] = "steel";
  return g;
}

/// A vertical rectangle of the box's walls: side `k` (0 x = 0, 1 x = L, 2 y = 0, 3 y = L),
/// spanning z0..z1, shifted along x by `dx`.
YAML::Node wall(const Params& p, int k, double z0, double z1, double dx, double extra) {
  const double l = p["box_side"];
  YAML::Node g;
  const double zc = 0.5 * (z0 + z1), h = z1 - z0;
  if (k < 2) {
    g["rectangle"]["center"] = vec({(k == 0 ? 0.0 : l) + dx, 0.5 * l, zc});
    g["rectangle"]["size"] = vec({l, h});
    g["rectangle"]["normal"] = vec({k == 0 ? 1.0 : -1.0, 0, 0});
  } else {
    g["rectangle"]["center"] = vec({0.5 * l + dx + 0.5 * extra, k == 2 ? 0.0 : l, zc});
    g["rectangle"]["size"] = vec({l + extra, h});
    g["rectangle"]["normal"] = vec({0, k == 2 ? 1.0 : -1.0, 0});
  }
  g["material"] = "steel";
  return g;
}

YAML::Node bed_scenario(const Context& c) {
  const Params& p = c.keys;
  const double l = p["box_side"];
  YAML::Node root = lab_soil_model(p, c.seed(), 3.0);
  root["simulation"]["duration"] = num(p["settle_time"]);
  root["geometries"]["floor"] = plane({0, 0, 0}, {0, 0, 1});
  root["geometries"]["x0"] = plane({0, 0, 0}, {1, 0, 0});
  root["geometries"]["x1"] = plane({l, 0, 0}, {-1, 0, 0});
  root["geometries"]["y0"] = plane({0, 0, 0}, {0, 1, 0});
  root["geometries"]["y1"] = plane({0, l, 0}, {0, -1, 0});
  YAML::Node fill;
  fill["box"]["min"] = vec({0.001, 0.001, 0.002});
  fill["box"]["max"] = vec({l - 0.001, l - 0.001, p["fill_height"]});
  fill["virtual"] = true;
  root["geometries"]["fill"] = fill;
  root["factories"].push_back(lab_soil_factory(p, "fill", p["mass"]));
  root["output"]["timeseries_every"] = num(0.01);
  root["output"]["final_checkpoint"] = true;  // what the test on this bed starts from
  return root;
}

/// The platen: a square grid of spheres just inside the ring, one clump, above the highest
/// particle. It is made of the soil's material (a steel one would set the Rayleigh step of the
/// whole run: 17 times shorter), so it meets the soil by the soil-soil law and the ring as soil.
void add_platen(YAML::Node& root, const Params& p, double top, double stress) {
  const double l = p["box_side"], r = p["platen_radius"];
  const int n = std::max(2, static_cast<int>(std::floor((l - 2.5 * r) / (1.6 * r))) + 1);
  const double pitch = (l - 2.5 * r) / (n - 1);
  YAML::Node t;
  t["material"] = "soil";
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      YAML::Node s;
      s["center"] = vec({(i - 0.5 * (n - 1)) * pitch, (j - 0.5 * (n - 1)) * pitch, 0.0});
      s["radius"] = num(r);
      s.SetStyle(YAML::EmitterStyle::Flow);
      t["spheres"].push_back(s);
    }
  }
  root["templates"]["platen"] = t;
  // The normal stress is this force plus the platen's weight over the area: the stage reads the
  // platen's mass (the union of its spheres, as the engine integrates it) from final.csv.
  YAML::Node body;
  body["template"] = "platen";
  body["position"] = vec({0.5 * l, 0.5 * l, top + r + 0.0005});
  body["external_force"] = vec({0, 0, -stress * box_area(p)});
  root["particles"].push_back(body);
}

YAML::Node shear_scenario(const Context& c, const std::string& bed_checkpoint, double bed_top,
                          double stress) {
  const Params& p = c.keys;
  const double l = p["box_side"], zs = p["split_height"];
  const double v = p["shear_speed"], t0 = p["consolidation_time"];
  const double t_end = t0 + p["shear_distance"] / v;
  const double top = bed_top + 4.0 * p["platen_radius"] + 0.01;
  YAML::Node root = lab_soil_model(p, c.seed(), std::max(1.0, v));
  root["simulation"]["duration"] = num(t_end);
  add_lab_bed(root, bed_checkpoint);
  root["geometries"]["floor"] = plane({0, 0, 0}, {0, 0, 1});
  const char* names[4] = {"x0", "x1", "y0", "y1"};
  const double run = p["shear_distance"];
  for (int k = 0; k < 4; ++k) {
    root["geometries"][std::string("lower_") + names[k]] =
        wall(p, k, 0.0, zs, 0.0, k < 2 ? 0 : run);
    YAML::Node ring = wall(p, k, zs, top, 0.0, 0.0);
    ring["as_mesh"] = true;
    YAML::Node m;
    m["translate"]["velocity"] = vec({v, 0, 0});
    m["start"] = num(t0);
    ring["motion"].push_back(m);
    root["geometries"][std::string("ring_") + names[k]] = ring;
  }
  // A shelf under the ring's overhang beyond the lower box (x > L), at the shear plane.
  YAML::Node shelf;
  shelf["rectangle"]["center"] = vec({l + 0.5 * run + 0.001, 0.5 * l, zs});
  shelf["rectangle"]["size"] = vec({run + 0.002, l});
  shelf["rectangle"]["normal"] = vec({0, 0, 1});
  shelf["material"] = "steel";
  root["geometries"]["shelf"] = shelf;
  add_platen(root, p, bed_top, stress);
  root["output"]["timeseries_every"] = num(p["timeseries_every"]);
  return root;
}

struct Shear {
  double peak = 0.0, residual = 0.0;
  std::vector<double> travel, stress;
};

Shear read_shear(const std::string& timeseries, const Params& p) {
  const TimeseriesTable t = read_timeseries(timeseries);
  if (t.header.empty()) {
    throw std::runtime_error(timeseries + ": empty");
  }
  std::vector<std::size_t> ring;
  for (std::size_t k = 0; k < t.header.size(); ++k) {
    const std::string& h = t.header[k];
    if (h.rfind("ring_", 0) == 0 && h.size() > 3 && h.substr(h.size() - 3) == ".fx") {
      ring.push_back(k);
    }
  }
  if (ring.size() != 4) {
    throw std::runtime_error(timeseries + ": no ring_*.fx columns");
  }
  const std::size_t ct = t.column("time");
  Shear s;
  const double t0 = p["consolidation_time"], v = p["shear_speed"];
  for (const auto& r : t.rows) {
    if (r[ct] < t0) {
      continue;
    }
    double fx = 0.0;
    for (const std::size_t k : ring) {
      fx += r[k];
    }
    s.travel.push_back(v * (r[ct] - t0));
    s.stress.push_back(-fx / box_area(p));  // the soil resists the ring: its load is along -x
  }
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < s.travel.size(); ++k) {
    s.peak = std::max(s.peak, s.stress[k]);
    if (s.travel[k] >= 0.8 * p["shear_distance"]) {
      sum += s.stress[k];
      ++n;
    }
  }
  s.residual = n > 0 ? sum / n : std::nan("");
  return s;
}

/// The mass of the body of template `platen` in a final.csv (kg).
double platen_mass(const std::string& final_csv) {
  std::ifstream in(final_csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  std::size_t ct = header.size(), cm = header.size();
  for (std::size_t k = 0; k < header.size(); ++k) {
    ct = header[k] == "template" ? k : ct;
    cm = header[k] == "mass" ? k : cm;
  }
  while (std::getline(in, line)) {
    const std::vector<std::string> r = split_csv_line(line);
    if (ct < r.size() && cm < r.size() && r[ct] == "platen") {
      return std::stod(r[cm]);
    }
  }
  throw std::runtime_error(final_csv + ": no platen");
}

/// Least squares tau = c + sigma tan(phi) with 95 % Student-t intervals (n - 2 degrees of freedom).
struct MohrCoulomb {
  double c = 0, c_lo = 0, c_hi = 0, phi = 0, phi_lo = 0, phi_hi = 0, r2 = 0;
};

MohrCoulomb fit(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k] / n;
    my += y[k] / n;
  }
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  const double b = sxy / sxx, a = my - b * mx;
  const double sse = std::max(0.0, syy - b * sxy);
  const double s2 = sse / (n - 2.0);
  const double se_b = std::sqrt(s2 / sxx), se_a = std::sqrt(s2 * (1.0 / n + mx * mx / sxx));
  const double t = stats::student_t_quantile(0.975, n - 2.0);
  MohrCoulomb m;
  m.c = a;
  m.c_lo = a - t * se_a;
  m.c_hi = a + t * se_a;
  m.phi = std::atan(b) / kDeg;
  m.phi_lo = std::atan(b - t * se_b) / kDeg;
  m.phi_hi = std::atan(b + t * se_b) / kDeg;
  m.r2 = syy > 0 ? 1.0 - sse / syy : 1.0;
  return m;
}

void check_shear(Context& c) {
  soil_model_defaults(c.keys);
  const Params& p = c.keys;
  check_lab_soil(p);
  if (p["split_height"] < 2.0 * lab_particle_size(p)) {
    option_error("--set split_height", "the lower half must hold at least two particles");
  }
  if (p["shear_distance"] > 0.3 * p["box_side"]) {
    option_error("--set shear_distance", "more than 0.3 of the box's side");
  }
  for (int k = 2; k <= static_cast<int>(p["stresses"]); ++k) {
    if (!(p[fmt::format("stress_{}", k)] > p[fmt::format("stress_{}", k - 1)])) {
      option_error(fmt::format("--set stress_{}", k), "the normal stresses must increase");
    }
  }
}

void run_shear(Context& c) {
  const Params& p = c.keys;
  const double half = 0.5 * p["box_side"];
  // The square bed measured about its centre, within 0.8 of the half side.
  const Measure measure = [&p, half](const Simulation& sim) {
    return measure_lab_bed(sim, half, {half, half}, box_area(p));
  };
  const StageResult bed =
      cached_stage(c.cache, "shear-bed", bed_scenario(c), c.stage("bed", false), measure);
  c.prepared("bed", bed);
  const double surface = bed.measures["bed_height"];
  if (surface < p["split_height"] + 2.0 * lab_particle_size(p)) {
    option_error("--set mass", fmt::format("the bed is {:.4g} m high: the upper half holds less "
                                           "than two particles; pour more",
                                           surface));
  }
  fs::create_directories(c.out);
  std::vector<double> sigma, peak, residual;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (int k = 1; k <= static_cast<int>(p["stresses"]); ++k) {
    const double s = p[fmt::format("stress_{}", k)];
    const std::string dir = (fs::path(c.out) / fmt::format("stress_{}", k)).string();
    fs::create_directories(dir);
    const YAML::Node root =
        shear_scenario(c, relative_to(final_checkpoint(bed), dir), bed.measures["bed_top"], s);
    run_stage(dir, root, c.stage(fmt::format("shear {}", k), true));
    const Shear r = read_shear(dir + "/timeseries.csv", p);
    const double load = s + platen_mass(dir + "/final.csv") * 9.81 / box_area(p);
    std::ofstream f(dir + "/shear.csv");
    f << "travel,shear_stress\n";
    for (std::size_t q = 0; q < r.travel.size(); ++q) {
      f << fmt::format("{:.9g},{:.9g}\n", r.travel[q], r.stress[q]);
    }
    sigma.push_back(load);
    peak.push_back(r.peak);
    residual.push_back(r.residual);
    stages.push_back({{"normal_stress", load},
                      {"external_stress", s},
                      {"peak", r.peak},
                      {"residual", r.residual},
                      {"folder", dir}});
  }
  const MohrCoulomb mp = fit(sigma, peak), mr = fit(sigma, residual);
  c.figure("cohesion", mp.c, "Pa", "Mohr-Coulomb fit of the peak shear stresses: intercept c");
  c.figure("cohesion_ci_low", mp.c_lo, "Pa", "95 % interval of c (Student t, n - 2 dof)");
  c.figure("cohesion_ci_high", mp.c_hi, "Pa", "95 % interval of c");
  c.figure("friction_angle", mp.phi, "deg", "Mohr-Coulomb fit of the peaks: atan(slope)");
  c.figure("friction_angle_ci_low", mp.phi_lo, "deg", "95 % interval of phi");
  c.figure("friction_angle_ci_high", mp.phi_hi, "deg", "95 % interval of phi");
  c.figure("residual_cohesion", mr.c, "Pa", "the fit of the residual shear stresses: c");
  c.figure("residual_friction_angle", mr.phi, "deg", "the fit of the residual stresses: phi");
  for (std::size_t k = 0; k < sigma.size(); ++k) {
    c.figure(fmt::format("peak_{}", k + 1), peak[k], "Pa",
             fmt::format("peak shear stress at {:g} Pa", sigma[k]));
  }
  c.json["shear"] = {{"stages", stages},
                     {"fit_peak_r2", mp.r2},
                     {"fit_residual_r2", mr.r2},
                     {"bed_surface", surface}};
}

}  // namespace

ExperimentDef shear_experiment() {
  return {"shear",
          "direct shear box at several normal stresses: peak and residual shear stress, "
          "Mohr-Coulomb c and phi with confidence intervals",
          [](const ExperimentOptions&) { return shear_keys(); },
          check_shear,
          run_shear,
          {}};
}

}  // namespace clod::study
