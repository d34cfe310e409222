#pragma once
// Scenarios built in C++ for the engine tests (no YAML): one material "glass" unless told,
// one-sphere templates, explicit particles.
#include <cstdint>
#include <random>
#include <string>

#include "../thread_count.hpp"
#include "model/scenario.hpp"

namespace clod::test {

inline MaterialSpec make_material(const std::string& name, double density, double youngs,
                                  double poisson) {
  MaterialSpec m;
  m.name = name;
  m.density = density;
  m.poisson = poisson;
  m.youngs_modulus = youngs;
  m.shear_modulus = youngs / (2.0 * (1.0 + poisson));
  return m;
}

/// A scenario with one material (index 0) meeting itself, and no particles yet.
inline Scenario one_material(double restitution, double friction, double rolling_friction = 0.0,
                             double youngs = 1.0e7, double density = 2500.0, double poisson = 0.3) {
  Scenario sc;
  sc.source_file = "test.yaml";
  sc.simulation.duration = 1.0;
  sc.simulation.gravity = {0, 0, -9.81};
  sc.materials.push_back(make_material("glass", density, youngs, poisson));
  InteractionSpec row;
  row.material_a = 0;
  row.material_b = 0;
  row.restitution = restitution;
  row.friction = friction;
  row.rolling_friction = rolling_friction;
  sc.interactions.push_back(row);
  return sc;
}

/// Adds a one-sphere template of `radius` made of material 0; returns its index.
inline int add_ball(Scenario& sc, double radius, const std::string& name = "ball") {
  TemplateSpec t;
  t.name = name;
  t.material = 0;
  t.spheres.push_back({Vec3{}, radius});
  sc.templates.push_back(t);
  return static_cast<int>(sc.templates.size()) - 1;
}

inline void add_particle(Scenario& sc, int template_index, const Vec3& x, const Vec3& v = {},
                         const Vec3& w = {}, std::int64_t id = -1) {
  ParticleSpec p;
  p.template_index = template_index;
  p.id = id;
  p.position = x;
  p.velocity = v;
  p.angular_velocity = w;
  sc.particles.push_back(p);
}

inline void add_geometry(Scenario& sc, const std::string& name, const ShapeSpec& shape,
                         const Vec3& torque_point = {}) {
  GeometrySpec g;
  g.name = name;
  g.shape = shape;
  g.material = 0;
  g.torque_point = torque_point;
  sc.geometries.push_back(g);
}

/// nx x ny x nz spheres of template `ball` (radius 5 mm) 9.5 mm apart, so every sphere is in
/// contact, each spinning at a random rate up to `spin` rad/s about each axis (from `seed`), in a
/// box around them.
inline void add_spinning_pack(Scenario& sc, int ball, int nx, int ny, int nz, double spin,
                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> rate(-spin, spin);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      for (int k = 0; k < nz; ++k) {
        add_particle(sc, ball, {0.006 + 0.0095 * i, 0.006 + 0.0095 * j, 0.006 + 0.0095 * k}, {},
                     {rate(rng), rate(rng), rate(rng)});
      }
    }
  }
  BoxSpec box;
  box.min = {0, 0, 0};
  box.max = {0.01 * nx, 0.01 * ny + 0.01, 0.01 * nz + 0.01};
  add_geometry(sc, "box", box);
}

}  // namespace clod::test
