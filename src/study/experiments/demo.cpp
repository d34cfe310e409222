#include "study/experiments/demo.hpp"

#include <cmath>

#include "core/rng.hpp"
#include "study/build/materials.hpp"
#include "study/experiment/experiment.hpp"

namespace clod {

Scenario demo_scenario(const DemoOptions& o) {
  using study::kSoilSoil, study::kSoilSteel, study::kSteel, study::kStudySoil;
  Scenario sc;
  sc.source_file = "<clod demo>";
  sc.digest = "demo";
  sc.simulation.duration = o.duration;
  sc.simulation.rayleigh_fraction = 0.2;
  sc.simulation.seed = o.seed;
  sc.simulation.max_speed = 2.0;
  sc.output.timeseries_every = o.duration / 200.0;
  sc.output.vtk_every = o.duration / 35.0;

  auto material = [](const study::MaterialValues& m) {
    return MaterialSpec{m.name, m.density, m.poisson, m.young_modulus(), m.shear_modulus, {}};
  };
  sc.materials = {material(kStudySoil), material(kSteel)};
  InteractionSpec ss;
  ss.material_a = 0;
  ss.material_b = 0;
  ss.restitution = kSoilSoil.restitution;
  ss.friction = kSoilSoil.friction;
  ss.rolling_friction = kSoilSoil.rolling_friction;
  // The standard (type A) rolling model makes resting spheres chatter (MODELS.md section 2); the
  // demo wants a bed at rest, so it turns on the optional limiter |tau| <= I |w| / dt.
  ss.rolling_limiter = RollingLimiter::contact;
  InteractionSpec sw = ss;
  sw.material_b = 1;
  sw.restitution = kSoilSteel.restitution;
  sw.friction = kSoilSteel.friction;
  sw.rolling_friction = kSoilSteel.rolling_friction;
  sc.interactions = {ss, sw};
  const double r = 0.002;
  sc.templates = {TemplateSpec{"soil_sphere", 0, {SphereSpec{{0, 0, 0}, r}}, {}}};

  GeometrySpec bin;
  bin.name = "bin";
  bin.shape = BoxSpec{{0, 0, 0}, {0.3, 0.05, 0.1}, true};
  bin.material = 1;
  bin.torque_point = {0.15, 0.025, 0.0};
  sc.geometries = {bin};

  // A loose lattice above the floor with a little random jitter: the spheres fall and settle.
  const double pitch = 2.4 * r;
  const int nx = static_cast<int>((0.3 - 2 * pitch) / pitch),
            ny = static_cast<int>((0.05 - 2 * pitch) / pitch);
  CounterRng rng(o.seed, 1);
  for (int k = 0; k < o.particles; ++k) {
    const int layer = k / (nx * ny), in_layer = k % (nx * ny);
    ParticleSpec p;
    p.template_index = 0;
    p.id = k + 1;
    const int column = in_layer % nx, row = in_layer / nx;  // integer division: the grid row
    p.position = {pitch * (1.5 + column) + 0.2 * r * (rng.uniform() - 0.5),
                  pitch * (1.5 + row) + 0.2 * r * (rng.uniform() - 0.5), 0.01 + pitch * layer};
    p.velocity = {0.0, 0.0, -0.5 * rng.uniform()};
    sc.particles.push_back(p);
  }
  return sc;
}

}  // namespace clod

namespace clod::study {

std::vector<DemoRow> run_demo_study(const std::string& out, bool quiet) {
  // The sizes of tests/validation/test_experiments.py: a 100 x 30 mm bin with 30 g of the
  // study's clumps, a 24 mm straw tube 12 mm long, a 100 mm disk.
  const std::vector<std::string> bed = {
      "bin_length=0.1", "bin_width=0.03",      "fill_length=0.095",      "fill_width=0.025",
      "mass=0.03",      "compaction_time=0.5", "hold_until=0.6",         "settle_time=0.15",
      "lift_time=0.05", "pour_rate=1",         "target_bulk_density=620"};
  const std::vector<std::string> disk = {"disk_diameter=0.1", "hub_diameter=0.02"};
  const std::vector<std::string> tube = {"outer_diameter=0.024", "inner_diameter=0.012",
                                         "length=0.012", "form_at=0.25", "tube_duration=0.3"};
  std::vector<DemoRow> rows;
  for (const std::string profile : {"original", "no1"}) {
    DemoRow row;
    row.design = profile == "original" ? "original" : "no1 at 1000x";
    ExperimentOptions o;
    o.disk.profile = profile;
    o.disk.magnification = 1000.0;
    o.cache = out + "/cache";
    o.quiet = quiet;
    o.name = "soil-cutting";
    o.out = out + "/" + case_name(o);
    o.sets = bed;
    o.sets.insert(o.sets.end(), disk.begin(), disk.end());
    o.sets.insert(o.sets.end(), {"depth=0.008", "start_speed=0.5", "duration=0.12"});
    o.command_line = "clod demo";
    for (const Figure& f : run_experiment(o).headline) {
      row.soil_peak = f.key == "peak_force" ? f.value : row.soil_peak;
      row.soil_mean = f.key == "mean_force" ? f.value : row.soil_mean;
    }
    o.name = "straw-cutting";
    o.out = out + "/" + case_name(o);
    o.sets = tube;
    o.sets.insert(o.sets.end(), disk.begin(), disk.end());
    o.sets.insert(o.sets.end(), {"speed=0.5", "duration=0.3"});
    for (const Figure& f : run_experiment(o).headline) {
      row.straw_broken = f.key == "broken_percent" ? f.value : row.straw_broken;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace clod::study
