#pragma once
// The force stage's parts (engine/contact_forces.cpp: the ranges and the sphere pairs,
// engine/wall_contacts.cpp: analytic and mesh walls): the raw views they share, taken once per
// evaluation, and the row helpers of the batches.
#include <cstdint>
#include <limits>

#include "contact/pair_table.hpp"
#include "contact/rolling.hpp"
#include "engine/contact_batch.hpp"
#include "geometry/mesh_wall.hpp"
#include "geometry/primitives.hpp"
#include "state/contact_store.hpp"
#include "state/stores.hpp"

namespace clod::contact_rows {

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// The history the sub-models declare (contact/submodel.hpp) is ContactHistoryRow, member for
// member: a history member added there without the sub-model that owns it fails here.
inline constexpr SubmodelTraits kAllHistory =
    MindlinTangential::traits | RollingEpsd::traits | EepaNormal::traits;
static_assert(kAllHistory.history == (kHistoryTangential | kHistoryRolling | kHistoryMaxOverlap));
static_assert(sizeof(ContactHistoryRow) ==
              sizeof(double) * static_cast<std::size_t>(kAllHistory.history_width));
using F = ContactBatch::Field;

inline void put3(ContactBatch& b, F field, std::size_t k, const Vec3& v) {
  b.f[field][k] = v.x;
  b.f[field + 1][k] = v.y;
  b.f[field + 2][k] = v.z;
}

inline Vec3 get3(const ContactBatch& b, F field, std::size_t k) {
  return {b.f[field][k], b.f[field + 1][k], b.f[field + 2][k]};
}

/// Starts a row with its law (the batch's flags are set from its rows at the flush, set_flags).
inline std::size_t begin_row(ContactBatch& b, std::int32_t index, std::int32_t owner,
                             const PairLaw* law) {
  const std::size_t k = b.size++;
  b.index[k] = index;
  b.owner[k] = owner;
  b.law[k] = law;
  return k;
}

/// The batch's flags from the laws of its rows: they differ (mixed), or some row has the rolling
/// limiter, JKR cohesion or type C rolling.
void set_flags(ContactBatch& b);

/// rolling_limiter: body: each row's standard rolling moments added, in row order, to the
/// spheres' sums (Simulation::limit_body_rolling caps them per body).
void add_rolling_moments(const ContactBatch& b, const std::int32_t* pair_j, double* roll_out,
                         bool pairs);

/// Raw views of everything one evaluation reads and writes, taken once from the stores (the
/// loops copy the ones they store through into locals: a view read through a reference would be
/// reloaded after every store).
struct ContactViews {
  // Spheres and bodies.
  std::int64_t n = 0;
  const Vec3* x = nullptr;       ///< sphere positions
  const Vec3* d = nullptr;       ///< sphere offsets from their body's centre of mass
  const Vec3* body_w = nullptr;  ///< body angular velocities
  const Vec3* inv_i = nullptr;   ///< body inverse inertias
  Vec3* f_out = nullptr;
  Vec3* t_out = nullptr;
  double* roll_out = nullptr;  ///< null unless some law caps its rolling per body
  const SphereHot* hot = nullptr;
  const SphereSpin* spin = nullptr;
  // Sphere pairs.
  const std::int32_t* pb = nullptr;  ///< CSR begin over spheres
  const std::int32_t* pi = nullptr;  ///< owner
  const std::int32_t* pj = nullptr;
  const PairLaw* uniform_law = nullptr;  ///< every pair's law, when all spheres share a material
  std::uint8_t* active = nullptr;
  HistoryColumns pair_history;
  const double* cbrt_r = nullptr;
  const std::int32_t* range_begin = nullptr;
  std::int64_t ranges = 0;
  // Wall pairs (analytic rows, then the mesh slots).
  const WallPairs* walls = nullptr;
  const std::int32_t* wb = nullptr;
  const std::int32_t* wp = nullptr;
  std::uint8_t* wactive = nullptr;
  HistoryColumns wall_history;
  Vec3* wforce = nullptr;
  Vec3* wpoint = nullptr;
  std::int32_t* wtri = nullptr;
  Vec3* wnormal = nullptr;
  double* woverlap = nullptr;
  const Primitive* prims = nullptr;
  const Vec3* prim_vel = nullptr;
  const MeshWall* meshes = nullptr;
  bool any_mesh = false;
  // Laws and the step.
  const PairTable* laws = nullptr;
  double hdt = 0.0;
  double dt = 0.0;
  bool single = false;
  bool any_range = false;

  /// The rolling limiter's cap I |w| / dt for body b (none when dt = 0).
  double limit_of(std::int32_t b) const { return rolling_limit(norm(body_w[b]), inv_i[b].x, dt); }
};

/// Evaluates the collected wall rows and adds them, in row order, to their spheres and walls;
/// empties the batch.
void flush_walls(const ContactViews& v, ContactBatch& bw);

/// The wall contacts of spheres [i0, i1), analytic walls then meshes, evaluated through `bw`
/// (flushed when full and at the end).
void wall_contacts(const ContactViews& v, ContactBatch& bw, std::int64_t i0, std::int64_t i1);

}  // namespace clod::contact_rows
