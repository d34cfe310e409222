#include "model/specimen.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/shapes.hpp"
#include "model/scenario.hpp"

namespace clod {

const BondSpec* self_bond(const Scenario& sc, int material) {
  for (const InteractionSpec& i : sc.interactions) {
    if (i.material_a == material && i.material_b == material && i.bond) {
      return &*i.bond;
    }
  }
  return nullptr;
}

TubePlan plan_tube(const TubeSpecimenSpec& spec, const Scenario& sc) {
  TubePlan p;
  p.axis = normalized(-1.0 * sc.simulation.gravity);
  const TemplateSpec& t = sc.templates[static_cast<std::size_t>(spec.template_index)];
  const double r = t.spheres.front().radius;
  p.particle_radius = r;
  const double ro = 0.5 * spec.outer_diameter, ri = 0.5 * spec.inner_diameter;
  const double tube = std::numbers::pi * (ro * ro - ri * ri) * spec.length;
  const double particle = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  p.count = std::llround(spec.packing * tube / particle);
  // The region holds the particles at the fill fraction; the press starts just above it.
  p.fill_height = spec.length * spec.packing / kTubeFillFraction + 2.0 * r;
  p.press_start = p.fill_height + r;
  p.press_arrival = (p.press_start - spec.length) / spec.press_speed;
  const BondSpec* bond = self_bond(sc, t.material);
  p.press_lift = 0.5 * (p.press_arrival + (bond != nullptr ? bond->form_at : p.press_arrival));
  return p;
}

void expand_tube(const TubeSpecimenSpec& spec, Scenario& sc) {
  const TubePlan p = plan_tube(spec, sc);
  const double r = p.particle_radius;
  const double ro = 0.5 * spec.outer_diameter, ri = 0.5 * spec.inner_diameter;
  // The mould and the core reach above the press's start, so nothing leaves over their ends.
  const double wall_length = p.press_start + 2.0 * r;
  const Vec3 wall_center = spec.base + 0.5 * wall_length * p.axis;
  auto add = [&](const std::string& suffix, ShapeSpec shape, Vec3 torque_point) -> GeometrySpec& {
    GeometrySpec& g = sc.geometries.emplace_back();
    g.name = spec.name + "_" + suffix;
    g.shape = std::move(shape);
    g.material = spec.material;
    g.torque_point = torque_point;
    g.where = spec.where;
    return g;
  };
  add("floor", PlaneSpec{spec.base, p.axis}, spec.base);
  add("mould", CylinderSpec{wall_center, p.axis, ro, wall_length, false}, wall_center);
  // release_at < 0: when the particles' own bonds form (never, without a bond).
  const BondSpec* bond =
      self_bond(sc, sc.templates[static_cast<std::size_t>(spec.template_index)].material);
  const double release = spec.release_at >= 0.0 ? spec.release_at
                         : bond != nullptr      ? bond->form_at
                                                : std::numeric_limits<double>::infinity();
  add("core", CylinderSpec{wall_center, p.axis, ri, wall_length, true}, wall_center).active_until =
      release;
  // The press: a disk a little wider than the mould, facing the particles, that comes down and
  // stops at the tube's length.
  const Vec3 press_center = spec.base + p.press_start * p.axis;
  MeshSpec press;
  press.mesh = make_disk(press_center, -1.0 * p.axis, ro + 2.0 * r, 48);
  GeometrySpec& g = add("press", std::move(press), press_center);
  // Down at press_speed to the length; hold for a quarter of the time left before the bonds
  // form; then up by one particle diameter over the next quarter, slowly, so that the pack
  // unloads quasi-statically (a press that vanished at once would let the pack's stored
  // elastic energy throw particles out of the mould); then it is removed.
  const double quarter = 0.25 * (p.press_lift - p.press_arrival) * 2.0;
  Translation down;
  down.velocity = -spec.press_speed * p.axis;
  down.end = p.press_arrival;
  g.motion.translations.push_back(down);
  Translation up;
  up.velocity = (2.0 * r / quarter) * p.axis;
  up.start = p.press_arrival + quarter;
  up.end = p.press_lift;
  g.motion.translations.push_back(up);
  g.active_until = p.press_lift;
  // The factory's region: the annulus's height at the fill fraction (a virtual cylinder; the
  // core keeps the particles out of the cavity).
  GeometrySpec& fill =
      add("fill",
          CylinderSpec{spec.base + 0.5 * p.fill_height * p.axis, p.axis, ro, p.fill_height, false},
          spec.base);
  fill.is_virtual = true;
  fill.material = -1;
  FactorySpec& f = sc.factories.emplace_back();
  f.name = spec.name;
  f.region = static_cast<int>(sc.geometries.size()) - 1;
  f.templates = {spec.template_index};
  f.fractions = {1.0};
  f.count = p.count;
  f.max_attempts = spec.max_attempts;
  f.where = spec.where;
}

}  // namespace clod
