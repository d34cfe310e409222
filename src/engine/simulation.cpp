#include "engine/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/rolling.hpp"
#include "core/multiversion.hpp"
#include "core/parallel.hpp"
#include "core/reduce.hpp"
#include "engine/bond_forces.hpp"
#include "engine/clump_drift.hpp"
#include "engine/contact_forces.hpp"
#include "engine/stage_timer.hpp"

namespace clod {
namespace {

double default_skin(const Scenario& sc) {
  if (sc.simulation.skin > 0.0) {
    return sc.simulation.skin;
  }
  double r_min = 0.0;
  for (const TemplateSpec& t : sc.templates) {
    for (const SphereSpec& s : t.spheres) {
      r_min = r_min > 0.0 ? std::min(r_min, s.radius) : s.radius;
    }
  }
  return r_min > 0.0 ? 0.2 * r_min : 1e-3;  // a tenth of the smallest diameter
}

std::vector<TemplateMass> template_masses_of(const Scenario& sc) {
  std::vector<TemplateMass> out;
  for (const TemplateSpec& t : sc.templates) {
    out.push_back(template_mass(t.spheres));
  }
  return out;
}

/// Every factory's plan; a region that cannot hold the smallest planned particle is an input error.
std::vector<FactoryPlan> plans_of(const Scenario& sc, const std::vector<TemplateMass>& masses) {
  std::vector<FactoryPlan> plans;
  for (std::size_t f = 0; f < sc.factories.size(); ++f) {
    plans.push_back(plan_factory(sc, masses, static_cast<int>(f)));
    const FactorySpec& spec = sc.factories[f];
    const GeometrySpec& region = sc.geometries[static_cast<std::size_t>(spec.region)];
    const double capacity = region_capacity(region.shape);
    double smallest = std::numeric_limits<double>::infinity();
    for (const PlannedParticle& p : plans.back().particles) {
      smallest = std::min(
          smallest, masses[static_cast<std::size_t>(p.template_index)].bounding_radius * p.scale);
    }
    if (std::isfinite(smallest) && smallest > capacity) {
      const std::string key = fmt::format("factories.{}.region", f);
      throw InputError(sc.where(key), key,
                       fmt::format("region '{}' cannot hold one particle: the smallest needs a "
                                   "bounding radius of {:.4g} m, the region allows {:.4g} m",
                                   region.name, smallest, capacity));
    }
  }
  return plans;
}

ScaleRange scale_range_of(const Scenario& sc, const std::vector<FactoryPlan>& plans) {
  ScaleRange r;
  r.smallest_scale.assign(sc.templates.size(), std::numeric_limits<double>::infinity());
  for (const ParticleSpec& p : sc.particles) {
    double& s = r.smallest_scale[static_cast<std::size_t>(p.template_index)];
    s = std::min(s, p.scale);
  }
  for (std::size_t f = 0; f < plans.size(); ++f) {
    const FactorySpec& spec = sc.factories[f];
    r.speed = std::max(r.speed, norm(spec.velocity) + norm(spec.velocity_spread));
    for (const PlannedParticle& p : plans[f].particles) {
      double& s = r.smallest_scale[static_cast<std::size_t>(p.template_index)];
      s = std::min(s, p.scale);
    }
  }
  for (double& s : r.smallest_scale) {
    if (!std::isfinite(s)) {
      s = 1.0;  // a template nothing uses counts at scale 1
    }
  }
  return r;
}

}  // namespace

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::integrate:
      return "integrate";
    case Stage::neighbor:
      return "neighbor";
    case Stage::contacts:
      return "contacts";
    case Stage::bonds:
      return "bonds";
    case Stage::bodies:
      return "bodies";
    case Stage::loads:
      return "loads";
    case Stage::count:
      break;
  }
  return "?";
}

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario),
      template_mass_(template_masses_of(scenario)),
      plans_(plans_of(scenario, template_mass_)),
      time_report_(choose_time_step(scenario, scale_range_of(scenario, plans_))),
      dt_(time_report_.time_step),
      laws_(PairTable::build(scenario)),
      neighbors_(default_skin(scenario), scenario.simulation.parallel_min),
      heavy_min_(scenario.simulation.parallel_min),
      light_min_(scenario.simulation.parallel_min * kLightLoopFactor) {
  check_step_counts(scenario_, dt_);
  warnings_ = time_report_.warnings;
  ranges_.count = laws_.material_count();
  ranges_.range.resize(static_cast<std::size_t>(ranges_.count) *
                       static_cast<std::size_t>(ranges_.count));
  for (int a = 0; a < ranges_.count; ++a) {
    for (int b = 0; b < ranges_.count; ++b) {
      ranges_.range[static_cast<std::size_t>(a) * static_cast<std::size_t>(ranges_.count) +
                    static_cast<std::size_t>(b)] = laws_(a, b).range;
      ranges_.cohesive = ranges_.cohesive || laws_(a, b).cohesive;
      body_rolling_limit_ = body_rolling_limit_ || laws_(a, b).rolling.body_limiter;
    }
  }
  bond_table_ = BondTable::build(scenario);
  bonds_due_.assign(bond_table_.laws().size(), 0);
  for (std::size_t k = 0; k < bond_table_.laws().size(); ++k) {
    // Each unordered pair once: the law stored at (a, b) with a <= b.
    const int a = static_cast<int>(k) / bond_table_.material_count();
    const int b = static_cast<int>(k) % bond_table_.material_count();
    bonds_due_[k] = bond_table_.laws()[k].defined && a <= b ? 1 : 0;
  }
  setup_bodies();
  setup_geometries();
  build_step_context();
  update_activity(0.0);
  factory_state_.resize(scenario_.factories.size());
  for (std::size_t f = 0; f < scenario_.factories.size(); ++f) {
    FactoryReport& r = factory_reports_.emplace_back();
    r.name = scenario_.factories[f].name;
    r.planned = static_cast<std::int64_t>(plans_[f].particles.size());
    r.planned_mass = plans_[f].mass;
    r.max_attempts = scenario_.factories[f].max_attempts;
  }
  run_factories(false);
  update_spheres();
  rebuild_neighbors();
  restore_saved_contacts();
  load_bonds();
  form_due_bonds(0.0);

  warn_start_overlaps();
  recompute_contacts();  // the forces at t = 0 for the first half kick
  speed_limit_ = kSpeedFactor * reference_speed();
}

void Simulation::resolve_special_bodies() {
  if (special_.empty()) {
    return;
  }
  std::vector<std::pair<std::int64_t, std::int32_t>> by_id(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    by_id[k] = {bodies_.id[k], static_cast<std::int32_t>(k)};
  }
  std::sort(by_id.begin(), by_id.end());
  for (SpecialBody& sb : special_) {
    sb.local = std::lower_bound(by_id.begin(), by_id.end(),
                                std::pair<std::int64_t, std::int32_t>{sb.id, -1})
                   ->second;
  }
}

void Simulation::hold_angular_momentum(std::size_t k) {
  // The clump path integrates the angular momentum: keep it consistent with the prescribed spin.
  if (single_spheres_) {
    return;
  }
  const Quat& q = bodies_.orientation[k];
  bodies_.angular_momentum[k] =
      rotate(q, cmul(bodies_.inertia[k], rotate_inverse(q, bodies_.angular_velocity[k])));
}

void Simulation::form_due_bonds(double at_time) {
  bool formed = false;
  for (std::size_t k = 0; k < bonds_due_.size(); ++k) {
    if (!bonds_due_[k] || bond_table_.laws()[k].form_at > at_time) {
      continue;
    }
    bonds_due_[k] = 0;
    form_bonds(bonds_, spheres_, bond_table_, static_cast<int>(k));
    formed = true;
  }
  if (formed) {
    index_bonds(bonds_, spheres_);
  }
}

void Simulation::load_bonds() {
  if (scenario_.bonds.empty()) {
    return;
  }
  std::vector<std::pair<std::uint64_t, std::int32_t>> by_key(spheres_.size());
  for (std::size_t s = 0; s < spheres_.size(); ++s) {
    by_key[s] = {spheres_.key[s], static_cast<std::int32_t>(s)};
  }
  std::sort(by_key.begin(), by_key.end());
  auto local = [&](std::int64_t id, int component, const BondRecord& r) {
    const std::uint64_t key = sphere_key(id, component);
    const auto it = std::lower_bound(by_key.begin(), by_key.end(),
                                     std::pair<std::uint64_t, std::int32_t>{key, -1});
    if (it == by_key.end() || it->first != key) {
      throw InputError(r.where, "id_i", fmt::format("body {} has no sphere {}", id, component));
    }
    return it->second;
  };
  for (const BondRecord& r : scenario_.bonds) {
    const std::int32_t i = local(r.id_i, r.sphere_i, r), j = local(r.id_j, r.sphere_j, r);
    const int a = spheres_.material[static_cast<std::size_t>(i)];
    const int b = spheres_.material[static_cast<std::size_t>(j)];
    const int law = bond_table_.index(std::min(a, b), std::max(a, b));
    bonds_due_[static_cast<std::size_t>(law)] = 0;  // loading is this pair's formation
    bonds_.key_i.push_back(sphere_key(r.id_i, r.sphere_i));
    bonds_.key_j.push_back(sphere_key(r.id_j, r.sphere_j));
    bonds_.i.push_back(i);
    bonds_.j.push_back(j);
    bonds_.law.push_back(law);
    bonds_.radius.push_back(r.radius);
    bonds_.fn.push_back(r.fn);
    bonds_.ft.push_back(r.ft);
    bonds_.mn.push_back(r.mn);
    bonds_.mt.push_back(r.mt);
    bonds_.normal.push_back(r.normal);
    bonds_.end.push_back(static_cast<std::uint8_t>(BondEnd::intact));
    bonds_.sigma.push_back(0.0);
  }
  index_bonds(bonds_, spheres_);
}

BondCounts Simulation::bond_counts() const { return count_bonds(bonds_); }

void Simulation::rebuild_neighbors() {
  neighbors_.build(bodies_, spheres_, pairs_, walls_, primitives_, ranges_, /*reorder=*/true,
                   meshes_);
  build_mesh_time_ = mesh_time_;
  update_spheres();  // the reorder renumbered the spheres: refresh their packed copies
  if (bonds_.size() > 0) {
    index_bonds(bonds_, spheres_);
  }
  resolve_special_bodies();
}

bool Simulation::update_activity(double t) {
  bool changed = false;
  auto active_at = [&](std::int32_t g) {
    const GeometrySpec& spec = scenario_.geometries[static_cast<std::size_t>(g)];
    return spec.active_from <= t && t < spec.active_until;
  };
  for (Primitive& p : primitives_) {
    const bool a = active_at(p.geometry);
    changed = changed || a != p.active;
    p.active = a;
  }
  for (MeshWall& m : meshes_) {
    const bool a = active_at(m.geometry);
    changed = changed || a != m.active;
    m.active = a;
  }
  return changed;
}

void Simulation::move_meshes(double t) {
  mesh_time_ = t;
  for (MeshWall& m : meshes_) {
    m.move_to(t);
  }
}

double Simulation::mesh_travel() const {
  double d = 0.0;
  for (const MeshWall& m : meshes_) {
    d = std::max(d, m.travel(build_mesh_time_, mesh_time_));
  }
  return d;
}

Vec3 Simulation::torque_point(int geometry) const {
  const GeometrySpec& spec = scenario_.geometries[static_cast<std::size_t>(geometry)];
  return spec.torque_point + spec.motion.displacement(mesh_time_);
}

void Simulation::build_step_context() {
  ForceStage& stage = context_.force;
  stage.bodies = &bodies_;
  stage.spheres = &spheres_;
  stage.pairs = &pairs_;
  stage.walls = &walls_;
  stage.primitives = &primitives_;
  stage.primitive_velocity = &primitive_velocity_;
  stage.meshes = &meshes_;
  stage.laws = &laws_;
  stage.dt = dt_;
  stage.body_rolling_limit = body_rolling_limit_;
  stage.scratch = &batches_;
  stage.claims = &claims_;
  stage.parallel_min = heavy_min_;
}

void Simulation::compute_contacts(double history_dt, double bond_dt) {
  summary_valid_ = false;  // the contacts change
  ForceStage stage = context_.force;
  stage.history_dt = history_dt;
  stage.single_spheres = single_spheres_;  // a factory's clumps may end it
  {
    StageTimer t(stage_seconds_, Stage::contacts);
    evaluate_contacts(stage);
  }
  if (bonds_.size() > 0) {
    StageTimer t(stage_seconds_, Stage::bonds);
    evaluate_bonds(bonds_, spheres_, bond_table_, bond_dt, heavy_min_);
  }
}

void Simulation::recompute_contacts() {
  // The forces at t = 0 for the first half kick: each spring as if it had loaded for one step
  // (so that a contact sliding from the start is on its Coulomb cone), then the springs are put
  // back so that the first step loads them from the start.
  const std::vector<Vec3> springs = pairs_.tangential, wall_springs = walls_.tangential;
  const std::vector<Vec3> rolling = pairs_.rolling, wall_rolling = walls_.rolling;
  compute_contacts(dt_, 0.0);
  pairs_.tangential = springs;
  walls_.tangential = wall_springs;
  pairs_.rolling = rolling;
  walls_.rolling = wall_rolling;
  reduce_to_bodies(spheres_, bodies_, single_spheres_, light_min_);
  add_external_loads();
  limit_body_rolling();
  accumulate_loads();
}

void Simulation::accumulate_loads() {
  for (GeometryLoad& l : loads_) {
    l = GeometryLoad{};
  }
  // Serial and in wall-pair order: the sums have the same bits for any thread count.
  std::vector<Vec3>& centre = load_points_;
  centre.resize(loads_.size());
  for (std::size_t g = 0; g < loads_.size(); ++g) {
    centre[g] = torque_point(static_cast<int>(g));
  }
  const std::size_t n = walls_.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!walls_.active[k]) {
      continue;
    }
    const auto g = static_cast<std::size_t>(walls_.geometry[k]);
    GeometryLoad& l = loads_[g];
    l.force += walls_.force[k];
    l.torque += cross(walls_.point[k] - centre[g], walls_.force[k]);
  }
  for (std::size_t g = 0; g < loads_.size(); ++g) {
    const double f = norm(loads_[g].force);
    LoadStats& s = load_stats_[g];
    if (f > s.peak) {
      s.peak = f;
      s.peak_time = time_;
      s.peak_load = loads_[g];
    }
    if (f > 0.0) {
      s.sum += f;
      ++s.active_steps;
    }
  }
}

}  // namespace clod
