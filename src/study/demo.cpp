#include "study/demo.hpp"

#include <cmath>

#include "core/rng.hpp"

namespace clod {

Scenario demo_scenario(const DemoOptions& o) {
  Scenario sc;
  sc.source_file = "<clod demo>";
  sc.digest = "demo";
  sc.simulation.duration = o.duration;
  sc.simulation.rayleigh_fraction = 0.2;
  sc.simulation.seed = o.seed;
  sc.simulation.max_speed = 2.0;
  sc.output.timeseries_every = o.duration / 200.0;
  sc.output.vtk_every = o.duration / 35.0;

  MaterialSpec soil{"soil", 1300.0, 0.37, 2.0 * 1.0e8 * 1.37, 1.0e8, {}};
  MaterialSpec steel{"steel", 7850.0, 0.3, 2.0 * 7.9e10 * 1.3, 7.9e10, {}};
  sc.materials = {soil, steel};
  InteractionSpec ss;
  ss.material_a = 0;
  ss.material_b = 0;
  ss.restitution = 0.336;
  ss.friction = 0.212;
  ss.rolling_friction = 0.417;
  // The standard (type A) rolling model makes resting spheres chatter (MODELS.md section 2); the
  // demo wants a bed at rest, so it turns on the optional limiter |tau| <= I |w| / dt.
  ss.rolling_limiter = true;
  InteractionSpec sw = ss;
  sw.material_b = 1;
  sw.restitution = 0.112;
  sw.friction = 0.252;
  sw.rolling_friction = 0.157;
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
