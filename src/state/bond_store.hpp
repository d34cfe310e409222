#pragma once
// Bonds between spheres (MODELS.md section 4), struct of arrays. A bond is keyed by the stable keys
// of its two spheres; the local indices are refreshed whenever the engine reorders the spheres.
// Bonds are never removed from the store while a run lasts (a broken one keeps its row, state and
// time), so bond indices are stable and the per-sphere sums have a fixed order.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace clod {

struct BondStore {
  // identity
  std::vector<std::uint64_t> key_i, key_j;  ///< stable sphere keys, key_i < key_j
  std::vector<std::int32_t> i, j;           ///< local sphere indices (refreshed on reorder)
  std::vector<std::int32_t> law;            ///< index into the bond law table
  // geometry of the disk
  std::vector<double> radius;  ///< R_B, m
  // state (history)
  std::vector<double> fn;         ///< N, normal force, compression positive
  std::vector<Vec3> ft;           ///< N, shear force on i
  std::vector<double> mn;         ///< N m, twisting moment on i
  std::vector<Vec3> mt;           ///< N m, bending moment on i
  std::vector<Vec3> normal;       ///< unit, j -> i, the frame of the stored loads
  std::vector<std::uint8_t> end;  ///< BondEnd: 0 intact, 1 tension, 2 shear, 3 separation
  std::vector<double> end_time;   ///< s, when it broke
  // per step, for the gather and the output
  std::vector<Vec3> force;     ///< N on i (-force on j)
  std::vector<Vec3> torque_i;  ///< N m on i about its centre
  std::vector<Vec3> torque_j;  ///< N m on j about its centre
  std::vector<double> sigma;   ///< Pa, tensile stress of the criterion (for VTK)
  // per-sphere index, in increasing bond order: bonds of sphere s are
  // by_sphere[sphere_begin[s] .. sphere_begin[s+1]), each stored as 2 b (s is i) or 2 b + 1 (s is
  // j).
  std::vector<std::int32_t> sphere_begin;
  std::vector<std::int32_t> by_sphere;

  std::size_t size() const { return key_i.size(); }
};

/// Counts kept by the engine for timeseries.csv and summary.json.
struct BondCounts {
  std::int64_t formed = 0;
  std::int64_t intact = 0;
  std::int64_t broken_tension = 0;
  std::int64_t broken_shear = 0;
  std::int64_t broken_separation = 0;
  std::int64_t broken() const { return broken_tension + broken_shear + broken_separation; }
};

}  // namespace clod
