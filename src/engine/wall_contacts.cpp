// The force stage's wall contacts: analytic primitives and mesh walls, both as rows of one wall
// batch (engine/contact_rows.hpp).
#include <algorithm>
#include <cmath>

#include "engine/contact_rows.hpp"

namespace clod::contact_rows {
namespace {

/// One sphere-wall contact as a batch row: the law of every kind of wall (analytic primitives,
/// triangle meshes) is this row, evaluated by the batch like a pair whose second body is fixed
/// (R* = r, m* = m, no rolling torque on the wall). `gap` is the distance from the sphere centre
/// to the wall along `normal` (unit, from the wall to the centre); `offset` the sphere's centre
/// from its body's centre of mass; `limit` the rolling limiter's cap.
inline void put_wall_row(ContactBatch& b, std::int32_t q, std::int32_t i, const PairLaw& law,
                         const SphereHot& hi, const SphereSpin& wi, double inv_inertia,
                         const Vec3& offset, bool single, const Vec3& normal, double gap,
                         const Vec3& wall_velocity, const Vec3& spring, const Vec3& rolling_spring,
                         double max_overlap, double limit) {
  const double ri = hi.radius;
  const double overlap = ri - gap;
  const double lever = ri - 0.5 * overlap;
  const std::size_t k = begin_row(b, q, i, &law);
  put3(b, F::kNx, k, normal);
  b.f[F::kOverlap][k] = overlap;
  b.f[F::kLeverI][k] = lever;
  b.f[F::kLeverJ][k] = 0.0;
  b.f[F::kRollI][k] = single ? lever : norm(offset - lever * normal);
  b.f[F::kRollJ][k] = 0.0;
  b.f[F::kREff][k] = ri;
  b.f[F::kMEff][k] = 1.0 / wi.inv_mass;
  put3(b, F::kDvx, k, hi.velocity - wall_velocity);
  put3(b, F::kWix, k, wi.angular_velocity);
  put3(b, F::kWjx, k, Vec3{});
  b.f[F::kLimitI][k] = limit;
  b.f[F::kLimitJ][k] = kNoLimit;
  put3(b, F::kXix, k, spring);
  if (law.cohesive) {
    b.f[F::kCbrtR][k] = std::cbrt(ri);
  }
  if (law.eepa) {
    b.f[F::kEepaMax][k] = max_overlap;
  }
  if (law.rolling.model == RollingModel::epsd) {
    put3(b, F::kMkx, k, rolling_spring);
    b.f[F::kInvMi][k] = wi.inv_mass;
    b.f[F::kInvMj][k] = 0.0;
    b.f[F::kInvIi][k] = inv_inertia;
    b.f[F::kInvIj][k] = 0.0;
  }
}

/// Matches this step's contacts of one sphere with one mesh to the entry's slots: a contact keeps
/// the slot (and spring) of the previous step's contact whose normal is nearest to its own (within
/// 60 degrees), wherever on the mesh it now is; the others take free slots with a new spring.
/// Gives, for each hit, its slot and whether it continues the slot's old contact.
void match_slots(const std::uint8_t* was_active, const Vec3* old_normal, const MeshHit* hits,
                 int count, int* slot_of, bool* continues) {
  constexpr int kSlots = WallPairs::kMeshSlots;
  bool taken[kSlots] = {};
  for (int h = 0; h < count; ++h) {
    slot_of[h] = -1;
    double best = 0.5;
    for (int k = 0; k < kSlots; ++k) {
      if (!was_active[k] || taken[k]) {
        continue;
      }
      const double c = dot(old_normal[k], hits[h].normal);
      if (c > best) {
        best = c;
        slot_of[h] = k;
      }
    }
    continues[h] = slot_of[h] >= 0;
    if (slot_of[h] >= 0) {
      taken[slot_of[h]] = true;
    }
  }
  for (int h = 0; h < count; ++h) {
    if (slot_of[h] >= 0) {
      continue;
    }
    for (int pass = 0; pass < 2 && slot_of[h] < 0; ++pass) {
      for (int k = 0; k < kSlots; ++k) {
        // First a slot that was free, then one whose old contact has ended.
        if (taken[k] || (pass == 0 && was_active[k])) {
          continue;
        }
        slot_of[h] = k;
        taken[k] = true;
        break;
      }
    }
  }
}

/// One sphere-wall row, analytic or mesh: the law of every wall kind is put_wall_row's.
inline void wall_row(const ContactViews& v, ContactBatch& bw, std::int32_t q, std::int64_t i,
                     const SphereHot& hi, const PairLaw& law, const Vec3& normal, double gap,
                     const Vec3& wall_velocity) {
  if (bw.size == ContactBatch::kCapacity) {
    flush_walls(v, bw);
  }
  const auto uq = static_cast<std::size_t>(q);
  put_wall_row(bw, q, static_cast<std::int32_t>(i), law, hi, v.spin[i], v.inv_i[hi.body].x, v.d[i],
               v.single, normal, gap, wall_velocity, v.wall_history.tangential[uq],
               v.wall_history.rolling[uq], v.wall_history.max_overlap[uq],
               law.rolling.limiter ? v.limit_of(hi.body) : kNoLimit);
}

/// Sphere i's analytic walls: the distance depends on the primitive's kind, so it is computed
/// here; a candidate out of reach ends its contact.
void analytic_rows(const ContactViews& v, ContactBatch& bw, std::int64_t i) {
  const SphereHot& hi = v.hot[i];
  for (std::int32_t q = v.wb[i]; q < v.wb[i + 1]; ++q) {
    const Primitive& prim = v.prims[v.wp[q]];
    const PairLaw& law = (*v.laws)(hi.material, prim.material);
    const double reach = hi.radius + law.range;
    const WallDistance wd = wall_distance(prim, hi.position, reach);
    if (!wd.found || wd.gap >= reach) {
      if (v.wactive[q]) {
        v.wactive[q] = 0;
        v.wall_history.reset(static_cast<std::size_t>(q));
      }
      continue;
    }
    wall_row(v, bw, q, i, hi, law, wd.normal, wd.gap, v.prim_vel[v.wp[q]]);
  }
}

constexpr int kMaxHits = 64;  // what select_mesh_contacts considers

/// The touching candidate triangles of mesh entry e, reduced to contacts that count each face,
/// edge and vertex once; at most the entry's slots, the deepest ones if more touch at once (not
/// seen in practice). Gives their number.
int mesh_hits(const ContactViews& v, const MeshWall& mesh, std::int32_t e, const SphereHot& hi,
              double reach, MeshHit* hits) {
  const WallPairs& walls = *v.walls;
  int count = 0;
  for (std::int32_t c = walls.tri_begin[e]; c < walls.tri_begin[e + 1] && count < kMaxHits; ++c) {
    if (mesh_hit(mesh, walls.candidates[c], hi.position, reach, hits[count])) {
      ++count;
    }
  }
  if (count > 0) {
    count = select_mesh_contacts(mesh, hits, count, 1e-9 * hi.radius);
  }
  if (count > WallPairs::kMeshSlots) {
    std::stable_sort(hits, hits + count,
                     [](const MeshHit& a, const MeshHit& b) { return a.gap < b.gap; });
    count = WallPairs::kMeshSlots;
  }
  return count;
}

/// Sphere i's mesh entries: each contact kept in its slot (match_slots); a slot without a contact
/// now ends its old one, and a contact in a slot it does not continue starts with relaxed springs.
void mesh_rows(const ContactViews& v, ContactBatch& bw, std::int64_t i) {
  // Scratch for one (sphere, mesh) entry (thread-local: not 4 KiB of zeroing per block).
  static thread_local MeshHit hits[kMaxHits];
  constexpr int kSlots = WallPairs::kMeshSlots;
  const WallPairs& walls = *v.walls;
  const SphereHot& hi = v.hot[i];
  const double ri = hi.radius;
  for (std::int32_t e = walls.mesh_begin[i]; e < walls.mesh_begin[i + 1]; ++e) {
    const MeshWall& mesh = v.meshes[walls.mesh_index[e]];
    const PairLaw& law = (*v.laws)(hi.material, mesh.material);
    const int count = mesh_hits(v, mesh, e, hi, ri + law.range, hits);
    const std::int32_t row = walls.slot_row(e);
    int slot_of[kSlots];
    bool continues[kSlots];
    match_slots(v.wactive + row, v.wnormal + row, hits, count, slot_of, continues);
    // Each slot's history goes back to zero when its contact ends (no hit in it now) or a new
    // contact takes it.
    bool used[kSlots] = {}, fresh[kSlots] = {};
    for (int h = 0; h < count; ++h) {
      used[slot_of[h]] = true;
      fresh[slot_of[h]] = !continues[h];
    }
    for (int k = 0; k < kSlots; ++k) {
      if (!used[k] && v.wactive[row + k]) {
        v.wactive[row + k] = 0;
        fresh[k] = true;
      }
      if (fresh[k]) {
        v.wall_history.reset(static_cast<std::size_t>(row) + static_cast<std::size_t>(k));
      }
    }
    for (int h = 0; h < count; ++h) {
      const std::int32_t q = row + slot_of[h];
      v.wtri[q] = hits[h].triangle;
      v.wnormal[q] = hits[h].normal;
      v.woverlap[q] = ri - hits[h].gap;
      const Vec3 contact = hi.position - (ri - 0.5 * (ri - hits[h].gap)) * hits[h].normal;
      wall_row(v, bw, q, i, hi, law, hits[h].normal, hits[h].gap, mesh.wall_velocity(contact));
    }
  }
}

}  // namespace

void flush_walls(const ContactViews& v, ContactBatch& bw) {
  set_flags(bw);
  fill_laws(bw);
  if (bw.rolling_a) {
    batch_spin_directions(bw);
  }
  batch_hertz_mindlin(bw, v.hdt);
  for (std::size_t k = 0; k < bw.size; ++k) {
    const std::int32_t q = bw.index[k];
    const std::int32_t i = bw.owner[k];
    const Vec3 force = get3(bw, F::kFx, k);
    v.f_out[i] += force;
    v.t_out[i] += get3(bw, F::kTix, k);
    v.wall_history.tangential[q] = get3(bw, F::kXix, k);
    v.wforce[q] = -force;
    v.wpoint[q] = v.x[i] - bw.f[F::kLeverI][k] * get3(bw, F::kNx, k);
    v.wactive[q] = 1;
  }
  if (bw.body_limit) {
    add_rolling_moments(bw, nullptr, v.roll_out, /*pairs=*/false);
  }
  if (bw.extended) {
    for (std::size_t k = 0; k < bw.size; ++k) {
      const std::int32_t q = bw.index[k];
      v.wactive[q] = bw.f[F::kActive][k] != 0.0 ? 1 : 0;
      v.wall_history.rolling[q] = get3(bw, F::kMkx, k);
    }
  }
  if (bw.eepa) {
    for (std::size_t k = 0; k < bw.size; ++k) {
      v.wall_history.max_overlap[bw.index[k]] = bw.f[F::kEepaMax][k];
    }
  }
  bw.size = 0;
}

void wall_contacts(const ContactViews& v, ContactBatch& bw, std::int64_t i0, std::int64_t i1) {
  bw.size = 0;
  for (std::int64_t i = i0; i < i1; ++i) {
    if (v.wb[i] != v.wb[i + 1]) {  // most spheres have no analytic wall near: no call for them
      analytic_rows(v, bw, i);
    }
    if (v.any_mesh) {
      mesh_rows(v, bw, i);
    }
  }
  flush_walls(v, bw);
}

}  // namespace clod::contact_rows
