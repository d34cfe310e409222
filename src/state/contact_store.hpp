#pragma once
// Candidate contacts from the neighbour list, with their history, struct of arrays.
// Sphere-sphere pairs are grouped by their first sphere i (CSR), j > i. The force stage adds each
// pair's loads on i and on j directly to the spheres, range by range (`range_begin`): a range's
// pairs reach only into the next range, so the even ranges run at once, then the odd ones, and
// every sphere gets its loads in one fixed order: the same bits for any thread count.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace clod {

/// The history one contact carries from step to step, one member per sub-model that keeps one:
/// the tangential spring (Hertz-Mindlin), the rolling spring (type C) and the largest overlap
/// (EEPA). A contact that ends or starts anew gets ContactHistoryRow{}; a new history member is
/// added here and in HistoryColumns, and every reset and carry-over follows.
struct ContactHistoryRow {
  Vec3 tangential;           ///< m
  Vec3 rolling;              ///< N m
  double max_overlap = 0.0;  ///< m
  /// The same history seen from the other sphere: the vector histories flip sign.
  ContactHistoryRow reversed() const { return {-tangential, -rolling, max_overlap}; }
};

/// Raw views of a store's history columns (the force stage's loops use them without a store).
struct HistoryColumns {
  Vec3* tangential = nullptr;
  Vec3* rolling = nullptr;
  double* max_overlap = nullptr;
  ContactHistoryRow get(std::size_t q) const { return {tangential[q], rolling[q], max_overlap[q]}; }
  void set(std::size_t q, const ContactHistoryRow& h) const {
    tangential[q] = h.tangential;
    rolling[q] = h.rolling;
    max_overlap[q] = h.max_overlap;
  }
  /// The contact has ended or starts anew: every history back to zero.
  void reset(std::size_t q) const { set(q, ContactHistoryRow{}); }
};

struct SpherePairs {
  std::vector<std::int32_t> begin;   ///< CSR over spheres i: pairs [begin[i], begin[i+1])
  std::vector<std::int32_t> j;       ///< second sphere
  std::vector<std::int32_t> owner;   ///< first sphere i of each pair (flat loops over pairs)
  std::vector<std::uint8_t> active;  ///< in contact at the last evaluation
  std::vector<Vec3> tangential;      ///< m, Hertz-Mindlin tangential spring xi (history)
  std::vector<Vec3> rolling;         ///< N m, type C rolling spring M_k on i (history)
  std::vector<double> max_overlap;   ///< m, EEPA: the largest overlap of the contact (history)
  /// m^{1/3}: R*^{1/3} of each pair, set at the list build when some pair is cohesive (JKR's
  /// cut-off and Newton start need it; a cube root per contact and step would cost more than the
  /// rest of the law).
  std::vector<double> cbrt_r_eff;
  /// Ranges of spheres i, [range_begin[k], range_begin[k+1]): every pair of range k has its j in
  /// range k or k+1 (neighbor/make_ranges). Ranges of one parity write disjoint spheres.
  std::vector<std::int32_t> range_begin;
  /// The one material of every sphere at the last build or restore (SphereStore::common_material;
  /// -1: they differ): the force stage then knows every pair's law without a lookup per pair
  /// (the same bits either way). Derived, so not in a checkpoint.
  std::int32_t material = -1;
  /// N: the largest |F.n| of any pair at the last evaluation (0 when none touches).
  double max_normal_force = 0.0;

  std::size_t size() const { return j.size(); }
  HistoryColumns history() { return {tangential.data(), rolling.data(), max_overlap.data()}; }
  ContactHistoryRow history(std::size_t p) const {
    return {tangential[p], rolling[p], max_overlap[p]};
  }
};

/// Sphere-wall contacts. Rows [0, mesh_row0) are sphere-primitive candidates of the analytic
/// walls (CSR `begin` over spheres). Rows from mesh_row0 on are the contact slots of the
/// (sphere, mesh) entries: entry e owns rows mesh_row0 + kMeshSlots e + [0, kMeshSlots). A slot
/// is one contact of the sphere with the mesh, wherever on the mesh it is: its history stays when
/// the contact slides from one triangle onto the next.
struct WallPairs {
  static constexpr int kMeshSlots = 4;  ///< contacts one sphere may have with one mesh at once

  std::vector<std::int32_t> begin;      ///< CSR over spheres (analytic rows)
  std::vector<std::int32_t> primitive;  ///< analytic rows: wall primitive index
  std::vector<std::uint8_t> active;     ///< every row
  std::vector<Vec3> tangential;         ///< m, history, every row
  std::vector<Vec3> rolling;            ///< N m, type C rolling spring on the particle, every row
  std::vector<double> max_overlap;      ///< m, EEPA: the largest overlap (history), every row
  std::vector<Vec3> force;              ///< N, force the particle exerts on the wall (where active)
  std::vector<Vec3> point;              ///< m, contact point (where active)
  std::vector<std::int32_t> geometry;   ///< every row: the geometry it loads

  // Mesh entries and their slot rows.
  std::int32_t mesh_row0 = 0;
  std::vector<std::int32_t> mesh_begin;  ///< CSR over spheres: entries [mesh_begin[i], [i+1])
  std::vector<std::int32_t> mesh_index;  ///< per entry: index of the mesh wall
  std::vector<std::int32_t> tri_begin;   ///< per entry (+1): candidates [tri_begin[e], [e+1])
  std::vector<std::int32_t> candidates;  ///< triangle indices, increasing within an entry
  std::vector<std::int32_t> triangle;    ///< mesh rows: triangle of the contact point
  std::vector<Vec3> normal;              ///< mesh rows: unit normal, wall to sphere
  std::vector<double> overlap;           ///< mesh rows: m

  std::size_t size() const { return active.size(); }
  HistoryColumns history() { return {tangential.data(), rolling.data(), max_overlap.data()}; }
  ContactHistoryRow history(std::size_t q) const {
    return {tangential[q], rolling[q], max_overlap[q]};
  }
  std::size_t analytic_size() const { return primitive.size(); }
  std::int32_t slot_row(std::int32_t entry) const { return mesh_row0 + kMeshSlots * entry; }
};

/// Sizes a store's history columns to `rows`: every row zero (`fresh`), or the first rows kept
/// and the new ones zero.
template <class Store>
void size_history(Store& s, std::size_t rows, bool fresh) {
  if (fresh) {
    s.tangential.assign(rows, Vec3{});
    s.rolling.assign(rows, Vec3{});
    s.max_overlap.assign(rows, 0.0);
  } else {
    s.tangential.resize(rows);
    s.rolling.resize(rows);
    s.max_overlap.resize(rows);
  }
}

template <typename A>
void visit_state(A& a, SpherePairs& p) {
  a.field("pairs.begin", p.begin);
  a.field("pairs.j", p.j);
  a.field("pairs.owner", p.owner);
  a.field("pairs.active", p.active);
  a.field("pairs.tangential", p.tangential);
  a.field("pairs.rolling", p.rolling);
  a.optional_field("pairs.max_overlap", p.max_overlap, p.j.size());
  a.field("pairs.cbrt_r_eff", p.cbrt_r_eff);
  a.field("pairs.range_begin", p.range_begin);
  a.scalar("pairs.max_normal_force", p.max_normal_force);
}

template <typename A>
void visit_state(A& a, WallPairs& w) {
  a.field("walls.begin", w.begin);
  a.field("walls.primitive", w.primitive);
  a.field("walls.active", w.active);
  a.field("walls.tangential", w.tangential);
  a.field("walls.rolling", w.rolling);
  a.optional_field("walls.max_overlap", w.max_overlap, w.active.size());
  a.field("walls.force", w.force);
  a.field("walls.point", w.point);
  a.field("walls.geometry", w.geometry);
  a.scalar("walls.mesh_row0", w.mesh_row0);
  a.field("walls.mesh_begin", w.mesh_begin);
  a.field("walls.mesh_index", w.mesh_index);
  a.field("walls.tri_begin", w.tri_begin);
  a.field("walls.candidates", w.candidates);
  a.field("walls.triangle", w.triangle);
  a.field("walls.normal", w.normal);
  a.field("walls.overlap", w.overlap);
}

}  // namespace clod
