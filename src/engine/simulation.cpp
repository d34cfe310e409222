#include "engine/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "contact/rolling.hpp"
#include "core/parallel.hpp"
#include "core/reduce.hpp"
#include "engine/bond_forces.hpp"
#include "engine/contact_forces.hpp"

namespace clod {
namespace {

class StageTimer {
 public:
  StageTimer(std::array<double, static_cast<int>(Stage::count)>& acc, Stage s)
      : acc_(acc), s_(s), start_(omp_get_wtime()) {}
  ~StageTimer() { acc_[static_cast<int>(s_)] += omp_get_wtime() - start_; }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  std::array<double, static_cast<int>(Stage::count)>& acc_;
  Stage s_;
  double start_;
};

double default_skin(const Scenario& sc) {
  if (sc.simulation.skin > 0.0) return sc.simulation.skin;
  double r_min = 0.0;
  for (const TemplateSpec& t : sc.templates) {
    for (const SphereSpec& s : t.spheres)
      r_min = r_min > 0.0 ? std::min(r_min, s.radius) : s.radius;
  }
  return r_min > 0.0 ? 0.2 * r_min : 1e-3;  // a tenth of the smallest diameter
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
      time_report_(choose_time_step(scenario)),
      dt_(time_report_.time_step),
      laws_(PairTable::build(scenario)),
      neighbors_(default_skin(scenario), scenario.simulation.parallel_min),
      heavy_min_(scenario.simulation.parallel_min),
      light_min_(scenario.simulation.parallel_min * kLightLoopFactor) {
  warnings_ = time_report_.warnings;
  ranges_.count = laws_.material_count();
  ranges_.range.resize(static_cast<std::size_t>(ranges_.count * ranges_.count));
  for (int a = 0; a < ranges_.count; ++a) {
    for (int b = 0; b < ranges_.count; ++b) {
      ranges_.range[static_cast<std::size_t>(a * ranges_.count + b)] = laws_(a, b).range;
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
  update_spheres();
  rebuild_neighbors();
  form_due_bonds(0.0);

  // Explicitly placed spheres that overlap at the start are probably a mistake: say which.
  std::vector<std::string> overlapping;
  std::size_t count = 0;
  for (std::size_t i = 0; i + 1 < pairs_.begin.size(); ++i) {
    for (std::int32_t p = pairs_.begin[i]; p < pairs_.begin[i + 1]; ++p) {
      const auto j = static_cast<std::size_t>(pairs_.j[static_cast<std::size_t>(p)]);
      const double gap = norm(spheres_.position[i] - spheres_.position[j]) - spheres_.radius[i] -
                         spheres_.radius[j];
      if (gap < 0.0) {
        if (++count <= 5) {
          overlapping.push_back(
              fmt::format("{}-{}", bodies_.id[static_cast<std::size_t>(spheres_.body[i])],
                          bodies_.id[static_cast<std::size_t>(spheres_.body[j])]));
        }
      }
    }
  }
  if (count > 0) {
    std::string list;
    for (const auto& s : overlapping) list += (list.empty() ? "" : ", ") + s;
    warnings_.push_back(
        fmt::format("particles: {} pairs of spheres overlap at the start (ids {}{})", count, list,
                    count > overlapping.size() ? ", ..." : ""));
  }
  // The forces at t = 0 for the first half kick: each spring as if it had loaded for one step
  // (so that a contact sliding from the start is on its Coulomb cone), then the springs are put
  // back so that the first step loads them from the start.
  const std::vector<Vec3> springs = pairs_.tangential, wall_springs = walls_.tangential;
  compute_contacts(dt_, 0.0);
  pairs_.tangential = springs;
  walls_.tangential = wall_springs;
  reduce_to_bodies(spheres_, bodies_, single_spheres_, light_min_);
  add_external_loads();
  accumulate_loads();
}

void Simulation::setup_bodies() {
  const std::size_t n = scenario_.particles.size();
  BodyStore& b = bodies_;
  b.position.reserve(n);
  std::int64_t next_id = 1;
  for (const ParticleSpec& p : scenario_.particles) next_id = std::max(next_id, p.id + 1);
  b.sphere_begin.push_back(0);
  for (const ParticleSpec& p : scenario_.particles) {
    const TemplateSpec& t = scenario_.templates[static_cast<std::size_t>(p.template_index)];
    const MaterialSpec& m = scenario_.materials[static_cast<std::size_t>(t.material)];
    // One-sphere template: the body's centre of mass is the sphere's centre.
    const double r = t.spheres.front().radius;
    const double mass = m.density * 4.0 / 3.0 * M_PI * r * r * r;
    const double inertia = 0.4 * mass * r * r;
    b.position.push_back(p.position);
    b.velocity.push_back(p.velocity);
    b.angular_velocity.push_back(p.angular_velocity);
    b.force.emplace_back();
    b.torque.emplace_back();
    b.orientation.push_back(p.orientation);
    const Spin spin = spin_of(p.angular_velocity);
    b.spin_direction.push_back(spin.direction);
    b.spin_rate.push_back(spin.rate);
    b.mass.push_back(mass);
    b.inv_mass.push_back(1.0 / mass);
    b.inertia.push_back({inertia, inertia, inertia});
    b.inv_inertia.push_back({1.0 / inertia, 1.0 / inertia, 1.0 / inertia});
    b.scale.push_back(1.0);
    b.template_index.push_back(p.template_index);
    const std::int64_t id = p.id >= 0 ? p.id : next_id++;
    b.id.push_back(id);
    for (std::size_t k = 0; k < t.spheres.size(); ++k) {
      spheres_.position.push_back(p.position);
      spheres_.velocity.push_back(p.velocity);
      spheres_.offset.emplace_back();
      spheres_.local_offset.emplace_back();
      spheres_.radius.push_back(t.spheres[k].radius);
      spheres_.body.push_back(static_cast<std::int32_t>(b.id.size() - 1));
      spheres_.material.push_back(t.material);
      spheres_.key.push_back(sphere_key(id, static_cast<int>(k)));
      spheres_.force.emplace_back();
      spheres_.torque.emplace_back();
    }
    b.sphere_begin.push_back(static_cast<std::int32_t>(spheres_.size()));
  }
  single_spheres_ = spheres_.size() == bodies_.size();
  for (std::size_t k = 0; k < scenario_.particles.size(); ++k) {
    const ParticleSpec& p = scenario_.particles[k];
    if (!p.fixed && p.external_force == Vec3{} && p.external_torque == Vec3{}) continue;
    SpecialBody sb;
    sb.id = b.id[k];
    sb.local = static_cast<std::int32_t>(k);
    sb.fixed = p.fixed;
    sb.velocity = p.velocity;
    sb.angular_velocity = p.angular_velocity;
    sb.force = p.external_force;
    sb.torque = p.external_torque;
    special_.push_back(sb);
  }
}

void Simulation::resolve_special_bodies() {
  if (special_.empty()) return;
  std::vector<std::pair<std::int64_t, std::int32_t>> by_id(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    by_id[k] = {bodies_.id[k], static_cast<std::int32_t>(k)};
  std::sort(by_id.begin(), by_id.end());
  for (SpecialBody& sb : special_) {
    sb.local = std::lower_bound(by_id.begin(), by_id.end(),
                                std::pair<std::int64_t, std::int32_t>{sb.id, -1})
                   ->second;
  }
}

void Simulation::hold_fixed_bodies(bool after_drift) {
  for (SpecialBody& sb : special_) {
    if (!sb.fixed) continue;
    const auto k = static_cast<std::size_t>(sb.local);
    if (!after_drift) {
      sb.saved_position = bodies_.position[k];
      sb.saved_orientation = bodies_.orientation[k];
      continue;
    }
    // The prescribed motion, exactly: x + V dt and the rotation by W dt.
    bodies_.position[k] = sb.saved_position + sb.velocity * dt_;
    bodies_.orientation[k] =
        normalized(from_rotation_vector(sb.angular_velocity * dt_) * sb.saved_orientation);
    bodies_.velocity[k] = sb.velocity;
    bodies_.angular_velocity[k] = sb.angular_velocity;
    const Spin spin = spin_of(sb.angular_velocity);
    bodies_.spin_direction[k] = spin.direction;
    bodies_.spin_rate[k] = spin.rate;
  }
}

void Simulation::add_external_loads() {
  for (const SpecialBody& sb : special_) {
    const auto k = static_cast<std::size_t>(sb.local);
    bodies_.force[k] += sb.force;
    bodies_.torque[k] += sb.torque;
  }
}

void Simulation::form_due_bonds(double at_time) {
  bool formed = false;
  for (std::size_t k = 0; k < bonds_due_.size(); ++k) {
    if (!bonds_due_[k] || bond_table_.laws()[k].form_at > at_time) continue;
    bonds_due_[k] = 0;
    form_bonds(bonds_, spheres_, bond_table_, static_cast<int>(k));
    formed = true;
  }
  if (formed) index_bonds(bonds_, spheres_);
}

BondCounts Simulation::bond_counts() const { return count_bonds(bonds_); }

void Simulation::setup_geometries() {
  loads_.assign(scenario_.geometries.size(), GeometryLoad{});
  load_stats_.assign(scenario_.geometries.size(), LoadStats{});
  for (std::size_t g = 0; g < scenario_.geometries.size(); ++g) {
    const GeometrySpec& spec = scenario_.geometries[g];
    if (spec.is_virtual) continue;
    Primitive base;
    base.geometry = static_cast<std::int32_t>(g);
    base.material = spec.material;
    if (const auto* plane = std::get_if<PlaneSpec>(&spec.shape)) {
      Primitive p = base;
      p.kind = PrimitiveKind::plane;
      p.origin = plane->point;
      p.normal = normalized(plane->normal);
      primitives_.push_back(p);
    } else if (const auto* box = std::get_if<BoxSpec>(&spec.shape)) {
      // Faces of the box as rectangles with inward normals.
      const Vec3 c = 0.5 * (box->min + box->max);
      const Vec3 h = 0.5 * (box->max - box->min);
      auto face = [&](Vec3 origin, Vec3 normal, Vec3 u, double hu, Vec3 v, double hv) {
        Primitive p = base;
        p.kind = PrimitiveKind::rectangle;
        p.origin = origin;
        p.normal = normal;
        p.u = u;
        p.v = v;
        p.half_u = hu;
        p.half_v = hv;
        primitives_.push_back(p);
      };
      const Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
      face({c.x, c.y, box->min.z}, ez, ex, h.x, ey, h.y);
      if (!box->open_top) face({c.x, c.y, box->max.z}, -ez, ey, h.y, ex, h.x);
      face({box->min.x, c.y, c.z}, ex, ey, h.y, ez, h.z);
      face({box->max.x, c.y, c.z}, -ex, ez, h.z, ey, h.y);
      face({c.x, box->min.y, c.z}, ey, ez, h.z, ex, h.x);
      face({c.x, box->max.y, c.z}, -ey, ex, h.x, ez, h.z);
    } else if (const auto* cyl = std::get_if<CylinderSpec>(&spec.shape)) {
      Primitive p = base;
      p.kind = PrimitiveKind::cylinder;
      p.origin = cyl->center;
      p.normal = normalized(cyl->axis);
      p.radius = cyl->radius;
      p.half_length = 0.5 * cyl->length;
      primitives_.push_back(p);
    }
  }
  primitive_velocity_.assign(primitives_.size(), Vec3{});
}

void Simulation::kick_drift() {
  const double h = 0.5 * dt_, dt = dt_;
  const Vec3 g = scenario_.simulation.gravity;
  BodyStore& b = bodies_;
  const auto n = static_cast<std::int64_t>(b.size());
  Vec3* __restrict x = b.position.data();
  Vec3* __restrict v = b.velocity.data();
  Vec3* __restrict w = b.angular_velocity.data();
  Quat* __restrict q = b.orientation.data();
  Vec3* __restrict spin_dir = b.spin_direction.data();
  double* __restrict spin_rate = b.spin_rate.data();
  const Vec3* __restrict f = b.force.data();
  const Vec3* __restrict t = b.torque.data();
  const double* __restrict inv_m = b.inv_mass.data();
  const Vec3* __restrict inv_i = b.inv_inertia.data();
  // The exponential map keeps |q| = 1 to round-off; renormalising every 64 steps bounds the drift.
  const bool renormalise = (step_ & 63) == 0;
#pragma omp parallel for schedule(static) if (n >= light_min_)
  for (std::int64_t k = 0; k < n; ++k) {
    v[k] += (f[k] * inv_m[k] + g) * h;
    x[k] += v[k] * dt;
    // Spheres (isotropic bodies): dw/dt = T / I; the orientation follows w over the step.
    const Vec3 wk = w[k] + cmul(t[k], inv_i[k]) * h;
    w[k] = wk;
    const Quat qk = from_rotation_vector(wk * dt) * q[k];
    q[k] = renormalise ? normalized(qk) : qk;
    const Spin s = spin_of(wk);
    spin_dir[k] = s.direction;
    spin_rate[k] = s.rate;
  }
}

void Simulation::kick() {
  const double h = 0.5 * dt_;
  const Vec3 g = scenario_.simulation.gravity;
  BodyStore& b = bodies_;
  const auto n = static_cast<std::int64_t>(b.size());
  Vec3* __restrict v = b.velocity.data();
  Vec3* __restrict w = b.angular_velocity.data();
  const Vec3* __restrict f = b.force.data();
  const Vec3* __restrict t = b.torque.data();
  const double* __restrict inv_m = b.inv_mass.data();
  const Vec3* __restrict inv_i = b.inv_inertia.data();
#pragma omp parallel for schedule(static) if (n >= light_min_)
  for (std::int64_t k = 0; k < n; ++k) {
    v[k] += (f[k] * inv_m[k] + g) * h;
    w[k] += cmul(t[k], inv_i[k]) * h;
  }
}

void Simulation::update_spheres() {
  const auto n = static_cast<std::int64_t>(bodies_.size());
  spheres_.hot.resize(spheres_.size());
  SphereHot* hot = spheres_.hot.data();
  if (single_spheres_) {
#pragma omp parallel for schedule(static) if (n >= light_min_)
    for (std::int64_t k = 0; k < n; ++k) {
      spheres_.position[k] = bodies_.position[k];
      spheres_.velocity[k] = bodies_.velocity[k];
      hot[k] = {bodies_.position[k],         spheres_.radius[k],           bodies_.velocity[k],
                spheres_.material[k],        static_cast<std::int32_t>(k), bodies_.inv_mass[k],
                bodies_.angular_velocity[k], bodies_.spin_direction[k]};
    }
    return;
  }
#pragma omp parallel for schedule(static) if (n >= light_min_)
  for (std::int64_t k = 0; k < n; ++k) {
    for (std::int32_t s = bodies_.sphere_begin[k]; s < bodies_.sphere_begin[k + 1]; ++s) {
      const Vec3 offset = rotate(bodies_.orientation[k], spheres_.local_offset[s]);
      spheres_.offset[s] = offset;
      spheres_.position[s] = bodies_.position[k] + offset;
      spheres_.velocity[s] = bodies_.velocity[k] + cross(bodies_.angular_velocity[k], offset);
      hot[s] = {spheres_.position[s],        spheres_.radius[s],           spheres_.velocity[s],
                spheres_.material[s],        static_cast<std::int32_t>(k), bodies_.inv_mass[k],
                bodies_.angular_velocity[k], bodies_.spin_direction[k]};
    }
  }
}

void Simulation::rebuild_neighbors() {
  neighbors_.build(bodies_, spheres_, pairs_, walls_, primitives_, ranges_, /*reorder=*/true);
  update_spheres();  // the reorder renumbered the spheres: refresh their packed copies
  if (bonds_.size() > 0) index_bonds(bonds_, spheres_);
  resolve_special_bodies();
}

void Simulation::compute_contacts(double history_dt, double bond_dt) {
  ForceStage stage;
  stage.bodies = &bodies_;
  stage.spheres = &spheres_;
  stage.pairs = &pairs_;
  stage.walls = &walls_;
  stage.primitives = &primitives_;
  stage.primitive_velocity = &primitive_velocity_;
  stage.laws = &laws_;
  stage.history_dt = history_dt;
  stage.dt = dt_;
  stage.single_spheres = single_spheres_;
  stage.scratch = &batches_;
  stage.parallel_min = heavy_min_;
  {
    StageTimer t(stage_seconds_, Stage::contacts);
    evaluate_contacts(stage);
  }
  if (bonds_.size() > 0) {
    StageTimer t(stage_seconds_, Stage::bonds);
    evaluate_bonds(bonds_, spheres_, bond_table_, bond_dt, time_ + bond_dt, heavy_min_);
  }
}

void Simulation::recompute_contacts() {
  // The forces at t = 0 for the first half kick: each spring as if it had loaded for one step
  // (so that a contact sliding from the start is on its Coulomb cone), then the springs are put
  // back so that the first step loads them from the start.
  const std::vector<Vec3> springs = pairs_.tangential, wall_springs = walls_.tangential;
  compute_contacts(dt_, 0.0);
  pairs_.tangential = springs;
  walls_.tangential = wall_springs;
  reduce_to_bodies(spheres_, bodies_, single_spheres_, light_min_);
  add_external_loads();
  accumulate_loads();
}

void Simulation::accumulate_loads() {
  for (GeometryLoad& l : loads_) l = GeometryLoad{};
  // Serial and in wall-pair order: the sums have the same bits for any thread count.
  const std::size_t n = walls_.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!walls_.active[k]) continue;
    const Primitive& p = primitives_[static_cast<std::size_t>(walls_.primitive[k])];
    GeometryLoad& l = loads_[static_cast<std::size_t>(p.geometry)];
    const Vec3 arm =
        walls_.point[k] - scenario_.geometries[static_cast<std::size_t>(p.geometry)].torque_point;
    l.force += walls_.force[k];
    l.torque += cross(arm, walls_.force[k]);
  }
  for (std::size_t g = 0; g < loads_.size(); ++g) {
    const double f = norm(loads_[g].force);
    LoadStats& s = load_stats_[g];
    if (f > s.peak) {
      s.peak = f;
      s.peak_time = time_;
    }
    if (f > 0.0) {
      s.sum += f;
      ++s.active_steps;
    }
  }
}

void Simulation::step() {
  {
    StageTimer t(stage_seconds_, Stage::integrate);
    hold_fixed_bodies(false);
    kick_drift();
    hold_fixed_bodies(true);
    update_spheres();
  }
  {
    StageTimer t(stage_seconds_, Stage::neighbor);
    if (neighbors_.needs_rebuild(spheres_)) rebuild_neighbors();
  }
  {
    form_due_bonds(time_ + dt_);
    compute_contacts(dt_, dt_);  // times its own stages: contacts, bonds
  }
  {
    StageTimer t(stage_seconds_, Stage::bodies);
    reduce_to_bodies(spheres_, bodies_, single_spheres_, light_min_);
    add_external_loads();
    kick();
    for (const SpecialBody& sb : special_) {
      if (!sb.fixed) continue;
      bodies_.velocity[static_cast<std::size_t>(sb.local)] = sb.velocity;
      bodies_.angular_velocity[static_cast<std::size_t>(sb.local)] = sb.angular_velocity;
    }
  }
  time_ = static_cast<double>(step_ + 1) * dt_;
  ++step_;
  {
    StageTimer t(stage_seconds_, Stage::loads);
    accumulate_loads();
  }
}

double Simulation::kinetic_energy() const {
  const BodyStore& b = bodies_;
  return deterministic_sum(
      b.size(),
      [&](std::size_t k) {
        const Vec3 wb = rotate_inverse(b.orientation[k], b.angular_velocity[k]);
        return 0.5 * b.mass[k] * norm2(b.velocity[k]) + 0.5 * dot(wb, cmul(b.inertia[k], wb));
      },
      light_min_);
}

double Simulation::elastic_energy() const {
  const double pair_energy = deterministic_sum(
      spheres_.size(),
      [&](std::size_t i) {
        double e = 0.0;
        for (std::int32_t p = pairs_.begin[i]; p < pairs_.begin[i + 1]; ++p) {
          if (!pairs_.active[static_cast<std::size_t>(p)]) continue;
          const auto j = static_cast<std::size_t>(pairs_.j[static_cast<std::size_t>(p)]);
          const double overlap = spheres_.radius[i] + spheres_.radius[j] -
                                 norm(spheres_.position[i] - spheres_.position[j]);
          const double r_eff =
              spheres_.radius[i] * spheres_.radius[j] / (spheres_.radius[i] + spheres_.radius[j]);
          if (overlap > 0.0) {
            e += hertz_normal_energy(laws_(spheres_.material[i], spheres_.material[j]).hertz.e_star,
                                     r_eff, overlap);
          }
        }
        for (std::int32_t k = walls_.begin[i]; k < walls_.begin[i + 1]; ++k) {
          if (!walls_.active[static_cast<std::size_t>(k)]) continue;
          const Primitive& prim =
              primitives_[static_cast<std::size_t>(walls_.primitive[static_cast<std::size_t>(k)])];
          const WallDistance wd = wall_distance(prim, spheres_.position[i], spheres_.radius[i]);
          const double overlap = spheres_.radius[i] - wd.gap;
          if (wd.found && overlap > 0.0) {
            e += hertz_normal_energy(laws_(spheres_.material[i], prim.material).hertz.e_star,
                                     spheres_.radius[i], overlap);
          }
        }
        return e;
      },
      heavy_min_);
  return pair_energy;
}

std::int64_t Simulation::contact_count() const {
  std::int64_t c = 0;
  for (std::uint8_t a : pairs_.active) c += a;
  for (std::uint8_t a : walls_.active) c += a;
  return c;
}

double Simulation::max_overlap() const {
  double m = 0.0;
  for (std::size_t i = 0; i + 1 < pairs_.begin.size(); ++i) {
    for (std::int32_t p = pairs_.begin[i]; p < pairs_.begin[i + 1]; ++p) {
      if (!pairs_.active[static_cast<std::size_t>(p)]) continue;
      const auto j = static_cast<std::size_t>(pairs_.j[static_cast<std::size_t>(p)]);
      m = std::max(m, spheres_.radius[i] + spheres_.radius[j] -
                          norm(spheres_.position[i] - spheres_.position[j]));
    }
    for (std::int32_t k = walls_.begin[i]; k < walls_.begin[i + 1]; ++k) {
      if (!walls_.active[static_cast<std::size_t>(k)]) continue;
      const Primitive& prim =
          primitives_[static_cast<std::size_t>(walls_.primitive[static_cast<std::size_t>(k)])];
      const WallDistance wd = wall_distance(prim, spheres_.position[i], spheres_.radius[i]);
      if (wd.found) m = std::max(m, spheres_.radius[i] - wd.gap);
    }
  }
  return m;
}

double Simulation::max_normal_force() const {
  double m = 0.0;
  for (std::size_t i = 0; i + 1 < pairs_.begin.size(); ++i) {
    for (std::int32_t p = pairs_.begin[i]; p < pairs_.begin[i + 1]; ++p) {
      if (!pairs_.active[static_cast<std::size_t>(p)]) continue;
      const auto j = static_cast<std::size_t>(pairs_.j[static_cast<std::size_t>(p)]);
      const Vec3 n = normalized(spheres_.position[i] - spheres_.position[j]);
      m = std::max(m, std::fabs(dot(pairs_.load_j[static_cast<std::size_t>(p)].force, n)));
    }
    for (std::int32_t k = walls_.begin[i]; k < walls_.begin[i + 1]; ++k) {
      if (!walls_.active[static_cast<std::size_t>(k)]) continue;
      const Primitive& prim =
          primitives_[static_cast<std::size_t>(walls_.primitive[static_cast<std::size_t>(k)])];
      const WallDistance wd = wall_distance(prim, spheres_.position[i], spheres_.radius[i]);
      if (wd.found)
        m = std::max(m, std::fabs(dot(walls_.force[static_cast<std::size_t>(k)], wd.normal)));
    }
  }
  return m;
}

}  // namespace clod
