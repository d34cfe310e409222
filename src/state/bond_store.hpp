#pragma once
// Bonds between spheres (MODELS.md section 4), struct of arrays. A bond is keyed by the stable keys
// of its two spheres; the local indices are refreshed whenever the engine reorders the spheres.
// Bonds are never removed from the store while a run lasts (a broken one keeps its row and state).
// Each reindexing (after formation and after every reorder of the spheres) sorts the bonds, intact
// first, in the spheres' memory order: an order that depends only on the state.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace clod {

/// The load of one bond on one of its spheres this step: force and torque about the sphere's
/// centre (N, N m); zero once broken.
struct BondSlot {
  Vec3 force, torque;
};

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
  std::vector<double> sigma;      ///< Pa, tensile stress of the criterion (for VTK)
  // Per-sphere slots, in increasing bond order: the loads on sphere s are
  // slots[sphere_begin[s] .. sphere_begin[s+1]); bond b writes its load on i to slot_i[b] and on j
  // to slot_j[b], so the sum per sphere streams through memory in a fixed order.
  std::vector<std::int32_t> sphere_begin;
  std::vector<std::int32_t> slot_i, slot_j;
  std::vector<BondSlot> slots;
  /// Bonds [0, intact_count) were intact at the last reindexing (the store keeps them first).
  std::size_t intact_count = 0;
  // Derived, not in the checkpoint: how evaluate_bonds sums the loads for the team it runs on,
  // rebuilt after every reindexing and on a change of team (`sum_team` 0: stale). A sphere whose
  // bonds all lie in one thread's share of the bonds takes its loads straight into `sums`, in bond
  // order; a sphere that two shares touch (`shared_sphere`) takes them through its slots.
  std::vector<BondSlot> sums;               ///< per sphere, zero between steps
  std::vector<std::uint8_t> shared_sphere;  ///< per sphere, 1: summed through its slots
  std::vector<std::uint8_t> route;          ///< per bond: bit 0 i, bit 1 j through the slots
  int sum_team = 0;

  std::size_t size() const { return key_i.size(); }
};

/// Calls f(name, array) for each per-bond array (one row per bond, in this order): what a reorder
/// permutes and the checkpoint's first fields.
template <class Store, class F>
void for_each_bond_field(Store& b, F&& f) {
  f("bond.key_i", b.key_i);
  f("bond.key_j", b.key_j);
  f("bond.i", b.i);
  f("bond.j", b.j);
  f("bond.law", b.law);
  f("bond.radius", b.radius);
  f("bond.fn", b.fn);
  f("bond.ft", b.ft);
  f("bond.mn", b.mn);
  f("bond.mt", b.mt);
  f("bond.normal", b.normal);
  f("bond.end", b.end);
  f("bond.sigma", b.sigma);
}

template <typename A>
void visit_state(A& a, BondStore& b) {
  for_each_bond_field(b, [&](const char* name, auto& v) { a.field(name, v); });
  a.field("bond.sphere_begin", b.sphere_begin);
  a.field("bond.slot_i", b.slot_i);
  a.field("bond.slot_j", b.slot_j);
  a.field("bond.slots", b.slots);
  a.scalar("bond.intact_count", b.intact_count);
  if constexpr (A::kReading) {
    b.sum_team = 0;  // the derived sums are rebuilt for the restored bonds
  }
}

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
