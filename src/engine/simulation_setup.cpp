// The simulation's bodies, factories and geometries: what set-up and the factories add to the
// stores (Simulation's state stays in simulation.hpp; the step's stages in simulation.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "engine/simulation.hpp"
#include "neighbor/contact_history.hpp"

namespace clod {

void Simulation::setup_bodies() {
  bodies_.position.reserve(scenario_.particles.size());
  for (const ParticleSpec& p : scenario_.particles) {
    next_id_ = std::max(next_id_, p.id + 1);
  }
  bodies_.sphere_begin.assign(1, 0);
  for (const ParticleSpec& p : scenario_.particles) {
    const std::int64_t id = p.id >= 0 ? p.id : next_id_++;
    add_body(p.template_index, p.scale, id, p.position, p.velocity, p.angular_velocity,
             p.orientation);
  }
  single_spheres_ = spheres_.size() == bodies_.size();
  for (std::size_t k = 0; k < scenario_.particles.size(); ++k) {
    const ParticleSpec& p = scenario_.particles[k];
    if (!p.fixed && p.external_force == Vec3{} && p.external_torque == Vec3{}) {
      continue;
    }
    SpecialBody sb;
    sb.id = bodies_.id[k];
    sb.local = static_cast<std::int32_t>(k);
    sb.fixed = p.fixed;
    sb.velocity = p.velocity;
    sb.angular_velocity = p.angular_velocity;
    sb.force = p.external_force;
    sb.torque = p.external_torque;
    if (sb.fixed) {
      prescribed_.push_back(static_cast<std::int32_t>(special_.size()));
    }
    special_.push_back(sb);
  }
}

void Simulation::add_body(int t_index, double s, std::int64_t id, const Vec3& x, const Vec3& v,
                          const Vec3& w, const Quat& q) {
  const TemplateSpec& t = scenario_.templates[static_cast<std::size_t>(t_index)];
  const TemplateMass& tm = template_mass_[static_cast<std::size_t>(t_index)];
  const MaterialSpec& m = scenario_.materials[static_cast<std::size_t>(t.material)];
  BodyStore& b = bodies_;
  double mass = 0.0;
  Vec3 inertia;
  if (t.spheres.size() == 1) {
    // One sphere: its centre is the centre of mass; closed form (the same bits as ever).
    const double r = t.spheres.front().radius * s;
    mass = m.density * 4.0 / 3.0 * M_PI * r * r * r;
    const double i = 0.4 * mass * r * r;
    inertia = {i, i, i};
  } else {
    // Scaling by s: mass x s^3, inertia x s^5 (MODELS.md section 5).
    const double s2 = s * s, s3 = s2 * s;
    mass = m.density * tm.volume * s3;
    inertia = (m.density * s3 * s2) * tm.principal;
  }
  const std::size_t k = append_body(b);
  b.position[k] = x;
  b.velocity[k] = v;
  b.angular_velocity[k] = w;
  b.angular_momentum[k] = rotate(q, cmul(inertia, rotate_inverse(q, w)));
  b.orientation[k] = q;
  b.mass[k] = mass;
  b.inv_mass[k] = 1.0 / mass;
  b.inertia[k] = inertia;
  b.inv_inertia[k] = {1.0 / inertia.x, 1.0 / inertia.y, 1.0 / inertia.z};
  b.scale[k] = s;
  b.template_index[k] = t_index;
  b.id[k] = id;
  const auto body = static_cast<std::int32_t>(k);
  for (std::size_t c = 0; c < t.spheres.size(); ++c) {
    const Vec3 local = s * tm.centers[c];
    const Vec3 offset = rotate(q, local);
    const std::size_t sp = append_sphere(spheres_);
    spheres_.position[sp] = x + offset;
    spheres_.offset[sp] = offset;
    spheres_.local_offset[sp] = local;
    spheres_.radius[sp] = t.spheres[c].radius * s;
    spheres_.body[sp] = body;
    spheres_.material[sp] = t.material;
    spheres_.key[sp] = sphere_key(id, static_cast<int>(c));
  }
  b.sphere_begin.push_back(static_cast<std::int32_t>(spheres_.size()));
}

void Simulation::run_factories(bool advance) {
  factories_pending_ = false;
  const bool was_single = single_spheres_;
  bool added = false;
  for (std::size_t f = 0; f < scenario_.factories.size(); ++f) {
    const FactorySpec& spec = scenario_.factories[f];
    FactoryState& st = factory_state_[f];
    const auto planned = static_cast<std::int64_t>(plans_[f].particles.size());
    if (st.next >= planned) {
      continue;
    }
    factories_pending_ = true;
    // Due from the first step that begins at or after `start` (a tolerance for round-off).
    if (time_ < spec.start - 1e-9 * dt_) {
      continue;
    }
    std::int64_t due = 0;
    if (!spec.dynamic()) {
      due = planned - st.next;
    } else {
      if (!advance) {
        continue;
      }
      // Carry-over: a step's share that is less than the next particle waits for later steps.
      st.budget += (spec.mass_rate > 0.0 ? spec.mass_rate : spec.count_rate) * dt_;
      while (st.next + due < planned) {
        const double cost = spec.mass_rate > 0.0
                                ? plans_[f].particles[static_cast<std::size_t>(st.next + due)].mass
                                : 1.0;
        if (st.budget < cost) {
          break;
        }
        st.budget -= cost;
        ++due;
      }
    }
    if (due == 0) {
      continue;
    }
    place_particles(f, due);
    added = true;
  }
  if (!added) {
    return;
  }
  single_spheres_ = spheres_.size() == bodies_.size();
  if (was_single && !single_spheres_) {
    // The sphere path does not keep angular momenta: derive them now for the clump path.
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const Quat& q = bodies_.orientation[k];
      bodies_.angular_momentum[k] =
          rotate(q, cmul(bodies_.inertia[k], rotate_inverse(q, bodies_.angular_velocity[k])));
    }
  }
}

void Simulation::place_particles(std::size_t f, std::int64_t due) {
  const FactorySpec& spec = scenario_.factories[f];
  FactoryState& st = factory_state_[f];
  FactoryReport& rep = factory_reports_[f];
  const FactoryPlan& plan = plans_[f];
  const ShapeSpec& region = scenario_.geometries[static_cast<std::size_t>(spec.region)].shape;

  // The grid holds the spheres near the region, existing and placed in this pass.
  double r_existing = 0.0, r_new = 0.0, bound_new = 0.0;
  for (double r : spheres_.radius) {
    r_existing = std::max(r_existing, r);
  }
  for (std::int64_t j = 0; j < due; ++j) {
    const PlannedParticle& p = plan.particles[static_cast<std::size_t>(st.next + j)];
    const TemplateSpec& t = scenario_.templates[static_cast<std::size_t>(p.template_index)];
    for (const SphereSpec& sp : t.spheres) {
      r_new = std::max(r_new, sp.radius * p.scale);
    }
    bound_new = std::max(
        bound_new,
        template_mass_[static_cast<std::size_t>(p.template_index)].bounding_radius * p.scale);
  }
  const double r_max = std::max(r_existing, r_new);
  Vec3 lo, hi;
  region_bounds(region, lo, hi);
  const double inflate = bound_new + r_max;
  lo -= Vec3{inflate, inflate, inflate};
  hi += Vec3{inflate, inflate, inflate};
  st.grid.reset(lo, hi, 2.0 * r_max);
  auto near_region = [&](const Vec3& x) {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  };
  for (std::size_t k = 0; k < spheres_.size(); ++k) {
    if (near_region(spheres_.position[k])) {
      st.grid.insert(spheres_.position[k], static_cast<std::int32_t>(k));
    }
  }

  for (std::int64_t j = 0; j < due; ++j) {
    const std::int64_t index = st.next + j;
    const PlannedParticle& p = plan.particles[static_cast<std::size_t>(index)];
    const TemplateSpec& t = scenario_.templates[static_cast<std::size_t>(p.template_index)];
    const TemplateMass& tm = template_mass_[static_cast<std::size_t>(p.template_index)];
    CounterRng rng(scenario_.simulation.seed,
                   factory_stream(static_cast<int>(f), index, FactoryDraw::place));
    Vec3 v = spec.velocity;
    const Vec3& spread = spec.velocity_spread;
    v += Vec3{spread.x * (2.0 * rng.uniform() - 1.0), spread.y * (2.0 * rng.uniform() - 1.0),
              spread.z * (2.0 * rng.uniform() - 1.0)};
    bool placed = false;
    for (int a = 0; a < spec.max_attempts && !placed; ++a) {
      const double u[3] = {rng.uniform(), rng.uniform(), rng.uniform()};
      const double ur[3] = {rng.uniform(), rng.uniform(), rng.uniform()};
      Vec3 x;
      if (!region_point(region, tm.bounding_radius * p.scale, u, x)) {
        break;
      }
      const Quat q = spec.random_orientation ? random_rotation(ur[0], ur[1], ur[2]) : Quat{};
      bool free = true;
      for (std::size_t k = 0; k < t.spheres.size() && free; ++k) {
        const Vec3 xk = x + rotate(q, p.scale * tm.centers[k]);
        const double rk = t.spheres[k].radius * p.scale;
        // Other spheres (contact radius = the sphere's radius).
        if (st.grid.any_near(xk, rk + r_max, [&](std::int32_t s) {
              const double reach = rk + spheres_.radius[static_cast<std::size_t>(s)];
              return norm2(xk - spheres_.position[static_cast<std::size_t>(s)]) < reach * reach;
            })) {
          free = false;
          break;
        }
        // Walls present now: no overlap with any; nothing behind a plane or inside a rod.
        for (const Primitive& prim : primitives_) {
          if (prim.active && blocks_placement(prim, xk, rk)) {
            free = false;
            break;
          }
        }
      }
      if (!free) {
        continue;
      }
      const auto first = static_cast<std::int32_t>(spheres_.size());
      add_body(p.template_index, p.scale, next_id_++, x, v, Vec3{}, q);
      for (auto s = first; s < static_cast<std::int32_t>(spheres_.size()); ++s) {
        st.grid.insert(spheres_.position[static_cast<std::size_t>(s)], s);
      }
      placed = true;
    }
    if (placed) {
      ++rep.placed;
      rep.placed_mass += p.mass;
    } else {
      ++rep.failed;
    }
  }
  st.next += due;
}

void Simulation::setup_geometries() {
  loads_.assign(scenario_.geometries.size(), GeometryLoad{});
  load_stats_.assign(scenario_.geometries.size(), LoadStats{});
  mesh_of_.assign(scenario_.geometries.size(), -1);
  for (std::size_t g = 0; g < scenario_.geometries.size(); ++g) {
    const GeometrySpec& spec = scenario_.geometries[g];
    for (const std::string& note : spec.notes) {
      warnings_.push_back(note);
    }
    if (spec.is_virtual) {
      continue;
    }
    if (const auto* mesh = std::get_if<MeshSpec>(&spec.shape)) {
      mesh_of_[g] = static_cast<int>(meshes_.size());
      meshes_.push_back(
          make_mesh_wall(mesh->mesh, static_cast<std::int32_t>(g), spec.material, spec.motion));
      continue;
    }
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
      if (!box->open_top) {
        face({c.x, c.y, box->max.z}, -ez, ey, h.y, ex, h.x);
      }
      face({box->min.x, c.y, c.z}, ex, ey, h.y, ez, h.z);
      face({box->max.x, c.y, c.z}, -ex, ez, h.z, ey, h.y);
      face({c.x, box->min.y, c.z}, ey, ez, h.z, ex, h.x);
      face({c.x, box->max.y, c.z}, -ey, ex, h.x, ez, h.z);
    } else if (const auto* rect = std::get_if<RectangleSpec>(&spec.shape)) {
      Primitive p = base;
      p.kind = PrimitiveKind::rectangle;
      p.origin = rect->center;
      p.normal = normalized(rect->normal);
      rectangle_axes(*rect, p.u, p.v);
      p.half_u = 0.5 * rect->size_u;
      p.half_v = 0.5 * rect->size_v;
      primitives_.push_back(p);
    } else if (const auto* cyl = std::get_if<CylinderSpec>(&spec.shape)) {
      Primitive p = base;
      p.kind = cyl->outside ? PrimitiveKind::rod : PrimitiveKind::cylinder;
      p.origin = cyl->center;
      p.normal = normalized(cyl->axis);
      p.radius = cyl->radius;
      p.half_length = 0.5 * cyl->length;
      primitives_.push_back(p);
    }
  }
  primitive_velocity_.assign(primitives_.size(), Vec3{});
}

void Simulation::restore_saved_contacts() {
  const SavedContacts& saved = scenario_.saved_contacts;
  if (saved.empty()) {
    return;
  }
  // A saved wall is a wall of this scenario of the same name with as many primitives: its
  // part-th primitive here.
  std::vector<std::vector<std::int32_t>> parts(saved.walls.size());
  for (std::size_t w = 0; w < saved.walls.size(); ++w) {
    for (std::size_t g = 0; g < scenario_.geometries.size(); ++g) {
      if (scenario_.geometries[g].name != saved.walls[w]) {
        continue;
      }
      for (std::size_t k = 0; k < primitives_.size(); ++k) {
        if (primitives_[k].geometry == static_cast<std::int32_t>(g)) {
          parts[w].push_back(static_cast<std::int32_t>(k));
        }
      }
    }
  }
  std::vector<ContactHistory::OldPair> pairs;
  pairs.reserve(saved.pairs.size());
  for (const SavedContacts::Pair& p : saved.pairs) {
    pairs.push_back({p.lo, p.hi, {p.tangential, p.rolling, p.max_overlap}});
  }
  std::vector<ContactHistory::OldWall> walls;
  for (const SavedContacts::Wall& c : saved.wall_contacts) {
    const auto& here = parts[static_cast<std::size_t>(c.wall)];
    if (c.part < static_cast<std::int32_t>(here.size())) {
      walls.push_back({c.key,
                       here[static_cast<std::size_t>(c.part)],
                       {c.tangential, c.rolling, c.max_overlap}});
    }
  }
  ContactHistory(std::move(pairs), std::move(walls)).restore(spheres_, &pairs_, walls_);
}

void Simulation::warn_start_overlaps() {
  // Explicitly placed spheres that overlap at the start are probably a mistake: say which.
  // Spheres of one saved specimen (a file with its bonds) overlap by design: not counted.
  std::unordered_map<std::int64_t, int> specimen_of;
  for (const ParticleSpec& p : scenario_.particles) {
    if (p.specimen >= 0) {
      specimen_of[p.id] = p.specimen;
    }
  }
  auto same_specimen = [&](std::size_t i, std::size_t j) {
    if (specimen_of.empty()) {
      return false;
    }
    const auto a = specimen_of.find(bodies_.id[static_cast<std::size_t>(spheres_.body[i])]);
    const auto b = specimen_of.find(bodies_.id[static_cast<std::size_t>(spheres_.body[j])]);
    return a != specimen_of.end() && b != specimen_of.end() && a->second == b->second;
  };
  std::vector<std::string> overlapping;
  std::size_t count = 0;
  for (std::size_t i = 0; i + 1 < pairs_.begin.size(); ++i) {
    for (std::int32_t p = pairs_.begin[i]; p < pairs_.begin[i + 1]; ++p) {
      const auto j = static_cast<std::size_t>(pairs_.j[static_cast<std::size_t>(p)]);
      // A contact carried over from a saved state (restore_saved_contacts) is its state too.
      if (same_specimen(i, j) || pairs_.active[static_cast<std::size_t>(p)]) {
        continue;
      }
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
    for (const auto& s : overlapping) {
      list += (list.empty() ? "" : ", ") + s;
    }
    warnings_.push_back(
        fmt::format("particles: {} pairs of spheres overlap at the start (ids {}{})", count, list,
                    count > overlapping.size() ? ", ..." : ""));
  }
}

}  // namespace clod
