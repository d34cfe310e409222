// Blow-up detection (docs/checkpoints.md "Blow-ups"): a run whose state has stopped meaning
// anything (non-finite numbers, bodies flung far faster than anything the scenario drives, spheres
// deep inside each other or inside a wall) is stopped instead of running on to a "finished"
// status with garbage.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/simulation.hpp"

namespace clod {

double Simulation::reference_speed() const {
  double v = 1.0;  // m/s: a floor, so that a bed at rest still has a sensible limit
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  auto extend = [&](const Vec3& x) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  };
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    extend(bodies_.position[k]);
    v = std::max(v, norm(bodies_.velocity[k]));
  }
  for (const FactorySpec& f : scenario_.factories) {
    Vec3 a, b;
    region_bounds(scenario_.geometries[static_cast<std::size_t>(f.region)].shape, a, b);
    extend(a);
    extend(b);
    v = std::max(v, norm(f.velocity) + norm(f.velocity_spread));
  }
  for (const ParticleSpec& p : scenario_.particles) {
    v = std::max(v, norm(p.velocity));
  }
  for (const MeshWall& m : meshes_) {
    for (const Vec3& x : m.reference) {
      extend(x);
    }
    double speed = 0.0;
    for (const Translation& t : m.motion.translations) {
      double top = norm(t.velocity);
      for (const VelocityPoint& p : t.profile) {
        top = std::max(top, norm(p.velocity));
      }
      speed += top;
    }
    if (m.motion.rotation) {
      speed += std::fabs(m.motion.rotation->omega) * m.arm;
    }
    v = std::max(v, speed);
  }
  for (const Primitive& p : primitives_) {
    if (p.kind != PrimitiveKind::plane) {
      extend(p.origin);
    }
  }
  if (hi.x >= lo.x) {
    // What a fall through the whole domain would reach.
    v = std::max(v, std::sqrt(2.0 * norm(scenario_.simulation.gravity) * norm(hi - lo)));
  }
  return v;
}

HealthIssue Simulation::check_motion() const {
  if (!motion_suspect_) {
    return {};
  }
  const double limit2 = speed_limit_ * speed_limit_;
  const std::size_t n = bodies_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double v2 = norm2(bodies_.velocity[k]);
    if (v2 <= limit2) {
      continue;
    }
    HealthIssue h;
    const Vec3& x = bodies_.position[k];
    const bool finite =
        std::isfinite(v2) && std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z);
    h.kind = finite ? HealthIssue::Kind::too_fast : HealthIssue::Kind::non_finite;
    h.body_id = bodies_.id[k];
    h.value = std::sqrt(v2);
    h.limit = speed_limit_;
    return h;
  }
  return {};
}

HealthIssue Simulation::check_overlaps(double ratio) const {
  const ContactSummary& s = contact_summary();
  HealthIssue worst;
  worst.limit = ratio;
  worst.value = ratio;
  if (s.deepest > ratio) {
    worst.kind = HealthIssue::Kind::overlap;
    worst.value = s.deepest;
    worst.body_id = s.deepest_body;
    worst.mesh_geometry = s.deepest_mesh;
  }
  return worst;
}

HealthIssue Simulation::check_step(double ratio) const {
  const ContactSummary& s = contact_summary();
  HealthIssue h;
  if (s.step_ratio > ratio) {
    h.kind = HealthIssue::Kind::stiff_step;
    h.value = s.step_ratio;
    h.limit = ratio;
    h.body_id = s.stiffest_body;
  }
  return h;
}

HealthIssue Simulation::check_meshes(double ratio) const {
  if (meshes_.empty() || spheres_.size() == 0) {
    return {};
  }
  double r_min = spheres_.radius[0];
  for (double r : spheres_.radius) {
    r_min = std::min(r_min, r);
  }
  for (const MeshWall& m : meshes_) {
    const double per_step = (norm(m.velocity) + norm(m.omega) * m.arm) * dt_;
    if (!m.active || per_step <= ratio * r_min) {
      continue;
    }
    // Too fast only where it touches something: a mesh may travel fast through empty space.
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      bool touches = false;
      for_mesh_rows(i,
                    [&](std::size_t q) { touches = touches || walls_.geometry[q] == m.geometry; });
      if (touches) {
        HealthIssue h;
        h.kind = HealthIssue::Kind::mesh_too_fast;
        h.body_id = bodies_.id[static_cast<std::size_t>(spheres_.body[i])];
        h.value = per_step / r_min;
        h.limit = ratio;
        h.mesh_geometry = m.geometry;
        return h;
      }
    }
  }
  return {};
}

std::string Simulation::likely_cause(const HealthIssue& h) const {
  const double rayleigh = time_report_.rayleigh;
  const std::string step =
      rayleigh > 0.0 ? fmt::format("the time step {:.3g} s is {:.2f} of the Rayleigh step", dt_,
                                   dt_ / rayleigh)
                     : fmt::format("the time step is {:.3g} s", dt_);
  double r_min = 0.0;
  for (double r : spheres_.radius) {
    r_min = r_min == 0.0 ? r : std::min(r_min, r);
  }
  const MeshWall* mesh =
      h.mesh_geometry >= 0 ? &meshes_[static_cast<std::size_t>(mesh_of(h.mesh_geometry))] : nullptr;
  const double per_step = mesh ? (norm(mesh->velocity) + norm(mesh->omega) * mesh->arm) * dt_ : 0.0;
  // A mesh is the likely cause when it moves a good part of a radius per step.
  if (mesh && per_step > 0.1 * r_min) {
    const GeometrySpec& g = scenario_.geometries[static_cast<std::size_t>(h.mesh_geometry)];
    return fmt::format(
        "likely the mesh '{}' moving too fast ({:.3g} m per step at {:.3g} m/s; "
        "{}): slow it or shorten the step",
        g.name, per_step, per_step / dt_, step);
  }
  return fmt::format(
      "likely {}: too large for the stiffness (lower "
      "simulation.time_step.rayleigh_fraction or the Young's modulus)",
      step);
}

}  // namespace clod
