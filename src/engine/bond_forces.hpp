#pragma once
// The bond stage (MODELS.md section 4): formation once per material pair at its `form_at`, then
// every step the parallel-bond update of each intact bond, breakage, and the sum of bond loads onto
// the spheres in a fixed order (the same bits for any thread count).
#include <cstdint>

#include "contact/bond_table.hpp"
#include "state/bond_store.hpp"
#include "state/stores.hpp"

namespace clod {

/// Bonds every pair of spheres of the materials of `law_index` (a BondTable index) whose contact
/// spheres overlap; spheres of one body never bond. New bonds are appended in (key_i, key_j)
/// order; returns how many formed. Afterwards call `index_bonds`.
std::int64_t form_bonds(BondStore& bonds, const SphereStore& spheres, const BondTable& table,
                        int law_index);

/// Refreshes the local sphere indices of every bond from the stable keys and the per-sphere
/// index (after formation and after every reorder of the spheres).
void index_bonds(BondStore& bonds, const SphereStore& spheres);

/// Updates every intact bond over one step of length `dt` (0: forces of the current state, no
/// change of the stored loads and no breakage), marks the broken ones, and adds the
/// bond forces and torques to spheres.force / spheres.torque.
/// Reads the spheres' packed copies (`spheres.hot`, refreshed every step).
void evaluate_bonds(BondStore& bonds, SphereStore& spheres, const BondTable& table, double dt,
                    std::int64_t parallel_min);

/// Counts by state.
BondCounts count_bonds(const BondStore& bonds);

}  // namespace clod
