// Diagnostics computed on demand from the current state (timeseries.csv, summary.json, tests):
// deterministic sums, never part of a step.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/reduce.hpp"
#include "engine/simulation.hpp"

namespace clod {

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
          if (!pairs_.active[static_cast<std::size_t>(p)]) {
            continue;
          }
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
          if (!walls_.active[static_cast<std::size_t>(k)]) {
            continue;
          }
          const Primitive& prim =
              primitives_[static_cast<std::size_t>(walls_.primitive[static_cast<std::size_t>(k)])];
          const WallDistance wd = wall_distance(prim, spheres_.position[i], spheres_.radius[i]);
          const double overlap = spheres_.radius[i] - wd.gap;
          if (wd.found && overlap > 0.0) {
            e += hertz_normal_energy(laws_(spheres_.material[i], prim.material).hertz.e_star,
                                     spheres_.radius[i], overlap);
          }
        }
        for_mesh_rows(i, [&](std::size_t q) {
          const int mat = meshes_[static_cast<std::size_t>(mesh_of(walls_.geometry[q]))].material;
          if (walls_.overlap[q] > 0.0) {
            e += hertz_normal_energy(laws_(spheres_.material[i], mat).hertz.e_star,
                                     spheres_.radius[i], walls_.overlap[q]);
          }
        });
        return e;
      },
      heavy_min_);
  return pair_energy;
}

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

double Simulation::max_overlap() const {
  double m = 0.0;
  for_each_overlap([&](std::size_t, double overlap, double, int) { m = std::max(m, overlap); });
  return m;
}

double Simulation::max_normal_force() const {
  double m = pairs_.max_normal_force;  // the force stage's, over the sphere pairs
  for (std::size_t i = 0; i + 1 < pairs_.begin.size(); ++i) {
    for (std::int32_t k = walls_.begin[i]; k < walls_.begin[i + 1]; ++k) {
      if (!walls_.active[static_cast<std::size_t>(k)]) {
        continue;
      }
      const Primitive& prim =
          primitives_[static_cast<std::size_t>(walls_.primitive[static_cast<std::size_t>(k)])];
      const WallDistance wd = wall_distance(prim, spheres_.position[i], spheres_.radius[i]);
      if (wd.found) {
        m = std::max(m, std::fabs(dot(walls_.force[static_cast<std::size_t>(k)], wd.normal)));
      }
    }
    for_mesh_rows(i, [&](std::size_t q) {
      m = std::max(m, std::fabs(dot(walls_.force[q], walls_.normal[q])));
    });
  }
  return m;
}

}  // namespace clod
