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
        // One-sphere bodies are isotropic: in the world frame, so that the value does not depend
        // on an orientation that simulation.sphere_orientation may leave where it started.
        const Vec3 wb = single_spheres_ ? b.angular_velocity[k]
                                        : rotate_inverse(b.orientation[k], b.angular_velocity[k]);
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
void Simulation::for_each_contact(std::size_t i0, std::size_t i1, F&& f) const {
  i1 = std::min(i1, pairs_.begin.empty() ? 0 : pairs_.begin.size() - 1);
  for (std::size_t i = i0; i < i1; ++i) {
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
  // Bonds are not counted: a bonded specimen may ring faster than this bound says. Summed per
  // sphere here (a range's walk writes only its own spheres and the next range's, as the force
  // stage does), per body after the walk.
  double k = 2.0 * law.hertz.e_star * hertz_contact_radius(c.r_eff, c.overlap);
  if (law.eepa) {
    k /= 1.0 - law.eepa_params.plasticity;
  }
  if (c.j == kNoSphere) {
    sphere_stiffness_[c.i] += k;
    return;
  }
  sphere_stiffness_[c.i] += 2.0 * k;
  sphere_stiffness_[c.j] += 2.0 * k;
}

void Simulation::summarise_spheres(std::size_t i0, std::size_t i1, SummaryPart& part) const {
  for_each_contact(i0, i1, [&](const ContactSample& c) {
    part.max_overlap = std::max(part.max_overlap, c.overlap);
    if (c.overlap > 0.0) {
      const PairLaw& law = laws_(spheres_.material[c.i], c.material);
      sphere_energy_[c.i] += hertz_normal_energy(law.hertz.e_star, c.r_eff, c.overlap);
      add_contact_stiffness(c, law);
    }
    if (c.normal_force >= 0.0) {
      part.max_normal_force = std::max(part.max_normal_force, c.normal_force);
    }
    const double r = c.overlap / c.radius;
    if (r > part.deepest) {
      part.deepest = r;
      part.deepest_sphere = c.i;
      part.deepest_mesh = c.mesh_geometry;
    }
  });
}

void Simulation::summarise_ranges() const {
  const std::size_t n = spheres_.size();
  const std::int32_t* rb = pairs_.range_begin.data();
  const auto ranges = static_cast<std::int64_t>(pairs_.range_begin.size()) - 1;
  if (ranges < 1 || static_cast<std::size_t>(rb[ranges]) != n) {
    summary_parts_.assign(1, SummaryPart{});
    summarise_spheres(0, n, summary_parts_[0]);  // no ranges (yet): one walk
    return;
  }
  summary_parts_.assign(static_cast<std::size_t>(ranges), SummaryPart{});
  const auto count = static_cast<std::int64_t>(n);
  // In the force stage's ranges and phases (even ranges, then odd ones: a range's pairs reach
  // only into the next range), each thread on about the share of the spheres it integrates: the
  // walk stays in the cores' caches, where one thread's walk of all spheres pulled them to one
  // core every 64 steps (3 % of a 2-thread step on the reference bed). The sums per sphere come in
  // the same order on any thread count.
#pragma omp parallel if (count >= heavy_min_)
  for (std::int64_t phase = 0; phase < 2; ++phase) {
#pragma omp for schedule(static)
    for (std::int64_t r = phase; r < ranges; r += 2) {
      summarise_spheres(static_cast<std::size_t>(rb[r]), static_cast<std::size_t>(rb[r + 1]),
                        summary_parts_[static_cast<std::size_t>(r)]);
    }
  }
}

const Simulation::ContactSummary& Simulation::contact_summary() const {
  if (summary_valid_) {
    return summary_;
  }
  sphere_energy_.assign(spheres_.size(), 0.0);
  sphere_stiffness_.assign(spheres_.size(), 0.0);
  summarise_ranges();
  ContactSummary s;
  s.max_normal_force = pairs_.max_normal_force;  // the force stage's, over the sphere pairs
  s.deepest = -std::numeric_limits<double>::infinity();
  for (const SummaryPart& part : summary_parts_) {  // in walk order: the first deepest wins
    s.max_overlap = std::max(s.max_overlap, part.max_overlap);
    s.max_normal_force = std::max(s.max_normal_force, part.max_normal_force);
    if (part.deepest > s.deepest) {
      s.deepest = part.deepest;
      s.deepest_body = bodies_.id[static_cast<std::size_t>(spheres_.body[part.deepest_sphere])];
      s.deepest_mesh = part.deepest_mesh;
    }
  }
  body_stiffness_.assign(bodies_.size(), 0.0);
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    body_stiffness_[static_cast<std::size_t>(spheres_.body[i])] += sphere_stiffness_[i];
  }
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
