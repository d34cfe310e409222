// Diagnostics computed on demand from the current state (timeseries.csv, summary.json, tests):
// deterministic sums, never part of a step.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/reduce.hpp"
#include "engine/simulation.hpp"

namespace clod {

NeighborAudit Simulation::audit_neighbors() const {
  return audit_lists(spheres_, pairs_, walls_, primitives_, meshes_, ranges_);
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

double Simulation::max_body_speed() const {
  double v2 = 0.0;
  for (const Vec3& v : bodies_.velocity) {
    v2 = std::max(v2, norm2(v));
  }
  return std::sqrt(v2);
}

template <typename F>
void Simulation::for_each_contact(F&& f) const {
  for (std::size_t i = 0; i + 1 < pairs_.begin.size(); ++i) {
    const double ri = spheres_.radius[i];
    for (std::int32_t p = pairs_.begin[i]; p < pairs_.begin[i + 1]; ++p) {
      if (!pairs_.active[static_cast<std::size_t>(p)]) {
        continue;
      }
      const auto j = static_cast<std::size_t>(pairs_.j[static_cast<std::size_t>(p)]);
      const double rj = spheres_.radius[j];
      f(ContactSample{i, j, ri + rj - norm(spheres_.position[i] - spheres_.position[j]),
                      std::min(ri, rj), ri * rj / (ri + rj), spheres_.material[j], -1, -1.0});
    }
    for (std::int32_t k = walls_.begin[i]; k < walls_.begin[i + 1]; ++k) {
      const auto q = static_cast<std::size_t>(k);
      if (!walls_.active[q]) {
        continue;
      }
      const Primitive& prim = primitives_[static_cast<std::size_t>(walls_.primitive[q])];
      const WallDistance wd = wall_distance(prim, spheres_.position[i], ri);
      if (wd.found) {
        f(ContactSample{i, kNoSphere, ri - wd.gap, ri, ri, prim.material, -1,
                        std::fabs(dot(walls_.force[q], wd.normal))});
      }
    }
    for_mesh_rows(i, [&](std::size_t q) {
      const int mat = meshes_[static_cast<std::size_t>(mesh_of(walls_.geometry[q]))].material;
      f(ContactSample{i, kNoSphere, walls_.overlap[q], ri, ri, mat, walls_.geometry[q],
                      std::fabs(dot(walls_.force[q], walls_.normal[q]))});
    });
  }
}

void Simulation::add_contact_stiffness(const ContactSample& c, const PairLaw& law) const {
  // The tangent of Hertz's normal force, 2 E* sqrt(R* delta); EEPA's reloading branch is
  // 1 / (1 - lambda_p) stiffer than its loading one at the same overlap (contact/eepa.hpp). A
  // body's Gershgorin row counts a pair contact twice (its diagonal and its neighbour's entry).
  // Bonds are not counted: a bonded specimen may ring faster than this bound says.
  double k = 2.0 * law.hertz.e_star * hertz_contact_radius(c.r_eff, c.overlap);
  if (law.eepa) {
    k /= 1.0 - law.eepa_params.plasticity;
  }
  const auto bi = static_cast<std::size_t>(spheres_.body[c.i]);
  if (c.j == kNoSphere) {
    body_stiffness_[bi] += k;
    return;
  }
  body_stiffness_[bi] += 2.0 * k;
  body_stiffness_[static_cast<std::size_t>(spheres_.body[c.j])] += 2.0 * k;
}

const Simulation::ContactSummary& Simulation::contact_summary() const {
  if (summary_valid_) {
    return summary_;
  }
  ContactSummary s;
  s.max_normal_force = pairs_.max_normal_force;  // the force stage's, over the sphere pairs
  s.deepest = -std::numeric_limits<double>::infinity();
  sphere_energy_.assign(spheres_.size(), 0.0);
  body_stiffness_.assign(bodies_.size(), 0.0);
  for_each_contact([&](const ContactSample& c) {
    s.max_overlap = std::max(s.max_overlap, c.overlap);
    if (c.overlap > 0.0) {
      const PairLaw& law = laws_(spheres_.material[c.i], c.material);
      sphere_energy_[c.i] += hertz_normal_energy(law.hertz.e_star, c.r_eff, c.overlap);
      add_contact_stiffness(c, law);
    }
    if (c.normal_force >= 0.0) {
      s.max_normal_force = std::max(s.max_normal_force, c.normal_force);
    }
    const double r = c.overlap / c.radius;
    if (r > s.deepest) {
      s.deepest = r;
      s.deepest_body = bodies_.id[static_cast<std::size_t>(spheres_.body[c.i])];
      s.deepest_mesh = c.mesh_geometry;
    }
  });
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const double w2 = body_stiffness_[b] * bodies_.inv_mass[b];  // as the kicks: no division
    if (dt_ * dt_ * w2 > s.step_ratio * s.step_ratio) {
      s.step_ratio = dt_ * std::sqrt(w2);
      s.stiffest_body = bodies_.id[b];
    }
  }
  s.elastic_energy = deterministic_sum(
      sphere_energy_.size(), [&](std::size_t i) { return sphere_energy_[i]; }, heavy_min_);
  summary_ = s;
  summary_valid_ = true;
  return summary_;
}

double Simulation::elastic_energy() const { return contact_summary().elastic_energy; }

std::int64_t Simulation::contact_count() const {
  std::int64_t c = 0;
  for (std::uint8_t a : pairs_.active) {
    c += a;
  }
  for (std::uint8_t a : walls_.active) {
    c += a;
  }
  return c;
}

double Simulation::max_overlap() const { return contact_summary().max_overlap; }

double Simulation::max_normal_force() const { return contact_summary().max_normal_force; }

double Simulation::step_ratio() const { return contact_summary().step_ratio; }

}  // namespace clod
