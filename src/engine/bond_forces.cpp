#include "engine/bond_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"
#include "engine/bond_batch.hpp"

namespace clod {

namespace {

/// Ends bond b by `end`: it no longer acts (its slots hold zeros until the next reindexing, for a
/// sphere that sums through them).
void end_bond(BondStore& bonds, std::size_t b, BondEnd end) {
  bonds.end[b] = static_cast<std::uint8_t>(end);
  bonds.slots[static_cast<std::size_t>(bonds.slot_i[b])] = BondSlot{};
  bonds.slots[static_cast<std::size_t>(bonds.slot_j[b])] = BondSlot{};
}

/// Plans the sums for a team of `team` threads, thread t taking the bond blocks
/// [share_begin(blocks, t, team), share_begin(blocks, t + 1, team)): a sphere whose bonds lie in
/// one share takes its loads into `sums` from that thread alone; a sphere touched by two shares
/// is marked and takes them through its slots. Either way its loads are added in bond order from
/// zero, as the slots' sum does, so the plan changes no bit. O(bonds), once per reindexing.
void plan_sums(BondStore& bonds, std::size_t ns, int team, std::int64_t blocks) {
  const auto nb = static_cast<std::int64_t>(bonds.intact_count);
  constexpr auto kRows = static_cast<std::int64_t>(BondBatch::kCapacity);
  bonds.sums.assign(ns, BondSlot{});
  bonds.shared_sphere.assign(ns, 0);
  bonds.route.assign(static_cast<std::size_t>(nb), 0);
  bonds.sum_team = team;
  if (team == 1) {
    return;
  }
  std::vector<std::int32_t> owner(ns, -1);
  for (std::int32_t t = 0; t < team; ++t) {
    const std::int64_t b0 = std::min(nb, share_begin(blocks, t, team) * kRows);
    const std::int64_t b1 = std::min(nb, share_begin(blocks, t + 1, team) * kRows);
    for (std::int64_t b = b0; b < b1; ++b) {
      for (const std::int32_t s : {bonds.i[b], bonds.j[b]}) {
        std::int32_t& o = owner[static_cast<std::size_t>(s)];
        if (o >= 0 && o != t) {
          bonds.shared_sphere[static_cast<std::size_t>(s)] = 1;
        }
        o = t;
      }
    }
  }
  for (std::int64_t b = 0; b < nb; ++b) {
    bonds.route[b] = static_cast<std::uint8_t>(bonds.shared_sphere[bonds.i[b]] |
                                               (bonds.shared_sphere[bonds.j[b]] << 1));
  }
}

/// Adds bond b's load on i and on j to their spheres' sums, or puts it in their slots for a sphere
/// that two threads' shares touch (kRouted: the team has more than one thread).
template <bool kRouted>
inline void add_bond_load(BondStore& bonds, std::size_t b, const Vec3& force, const Vec3& torque_i,
                          const Vec3& torque_j) {
  const std::uint8_t route = kRouted ? bonds.route[b] : 0;
  if (route & 1) {
    bonds.slots[static_cast<std::size_t>(bonds.slot_i[b])] = BondSlot{force, torque_i};
  } else {
    BondSlot& s = bonds.sums[static_cast<std::size_t>(bonds.i[b])];
    s.force += force;
    s.torque += torque_i;
  }
  if (route & 2) {
    bonds.slots[static_cast<std::size_t>(bonds.slot_j[b])] = BondSlot{-force, torque_j};
  } else {
    BondSlot& s = bonds.sums[static_cast<std::size_t>(bonds.j[b])];
    s.force += -force;
    s.torque += torque_j;
  }
}

/// One bond with the scalar law (the reference the batch reproduces bit for bit; used for the
/// rows whose twist is too large for the batch's small-twist rotation).
void update_bond_scalar(BondStore& bonds, const SphereHot* hot, const SphereSpin* spin,
                        const std::vector<BondLaw>& laws, std::size_t b, double dt) {
  const SphereHot& si = hot[bonds.i[b]];
  const SphereHot& sj = hot[bonds.j[b]];
  const BondParams& p = laws[static_cast<std::size_t>(bonds.law[b])].params;
  const Vec3 d = si.position - sj.position;
  const double dist = std::sqrt(norm2(d));
  if (p.break_on_separation && dt > 0.0) {
    const double reach = bond_contact_radius(p, si.radius) + bond_contact_radius(p, sj.radius);
    if (dist >= reach) {
      end_bond(bonds, b, BondEnd::separation);
      return;
    }
  }
  const BondSection section = bond_section(bonds.radius[b]);
  BondKinematics k;
  k.normal = d * (1.0 / dist);
  const double overlap = si.radius + sj.radius - dist;
  k.lever_i = si.radius - 0.5 * overlap;
  k.lever_j = sj.radius - 0.5 * overlap;
  k.vi = si.velocity;
  k.vj = sj.velocity;
  k.wi = spin[bonds.i[b]].angular_velocity;
  k.wj = spin[bonds.j[b]].angular_velocity;
  BondLoads loads{bonds.fn[b], bonds.ft[b], bonds.mn[b], bonds.mt[b], bonds.normal[b]};
  const BondResult r = bond_update(p, section, k, dt, loads);
  bonds.sigma[b] = r.sigma;
  if (dt > 0.0) {
    bonds.fn[b] = loads.fn;
    bonds.ft[b] = loads.ft;
    bonds.mn[b] = loads.mn;
    bonds.mt[b] = loads.mt;
    bonds.normal[b] = loads.normal;
    const BondEnd end = bond_breakage(p, r);
    if (end != BondEnd::intact) {
      end_bond(bonds, b, end);
      return;
    }
  }
  if (bonds.sum_team > 1) {
    add_bond_load<true>(bonds, b, r.force, r.torque_i, r.torque_j);
  } else {
    add_bond_load<false>(bonds, b, r.force, r.torque_i, r.torque_j);
  }
}

using F = BondBatch::Field;
constexpr std::int64_t kPrefetch = 16;  ///< bonds ahead (measured: 8-32 alike)

/// Fills the batch's rows with bonds [b0, b1): the pair and its motion, the law's constants and
/// whether the bond is still intact (a bond broken earlier in this stretch between reindexings is
/// computed with the others and its results dropped). A batch of one law (the usual case) takes
/// the law's constants as whole columns.
void gather_bonds(BondBatch& B, const BondStore& bonds, const SphereHot* hot,
                  const SphereSpin* spin, const std::vector<BondLaw>& laws, std::int64_t b0,
                  std::int64_t b1, double dt) {
  auto& f = B.f;
  const auto nb = static_cast<std::int64_t>(bonds.intact_count);
  const std::int32_t* bi = bonds.i.data();
  const std::int32_t* bj = bonds.j.data();
  const std::int32_t* law = bonds.law.data() + b0;
  const std::uint8_t* end = bonds.end.data() + b0;
  const std::size_t n = static_cast<std::size_t>(b1 - b0);
  B.size = n;
  for (std::size_t k = 0; k < n; ++k) {
    const auto b = b0 + static_cast<std::int64_t>(k);
    // The second sphere of a bond is rarely the previous bond's: ask for its lines well ahead
    // (the bond store streams through the cache and pushes the spheres' out of it).
    if (b + kPrefetch < nb) {
      const std::int32_t pi = bi[b + kPrefetch], pj = bj[b + kPrefetch];
      __builtin_prefetch(hot + pi);
      __builtin_prefetch(hot + pj);
      __builtin_prefetch(spin + pi);
      __builtin_prefetch(spin + pj);
    }
    const SphereHot& si = hot[bi[b]];
    const SphereHot& sj = hot[bj[b]];
    auto put = [&](int x, const Vec3& v) {
      f[x][k] = v.x;
      f[x + 1][k] = v.y;
      f[x + 2][k] = v.z;
    };
    put(F::kDx, si.position - sj.position);
    f[F::kRi][k] = si.radius;
    f[F::kRj][k] = sj.radius;
    put(F::kVix, si.velocity);
    put(F::kVjx, sj.velocity);
    put(F::kWix, spin[bi[b]].angular_velocity);
    put(F::kWjx, spin[bj[b]].angular_velocity);
  }
  bool one_law = true;
  for (std::size_t k = 1; k < n; ++k) {
    one_law &= law[k] == law[0];
  }
  for (std::size_t k = 0; k < n; ++k) {
    f[F::kLive][k] = end[k] == 0 ? 1.0 : 0.0;
  }
  auto column = [&](int x, double v) { std::fill(f[x], f[x] + n, v); };
  const double kApartNever = std::numeric_limits<double>::infinity();
  if (one_law) {
    const BondParams& p = laws[static_cast<std::size_t>(law[0])].params;
    column(F::kSn, p.normal_stiffness);
    column(F::kSt, p.shear_stiffness);
    column(F::kCritN, p.critical_normal_stress);
    column(F::kCritS, p.critical_shear_stress);
    if (!(p.break_on_separation && dt > 0.0)) {
      column(F::kReach, kApartNever);
    } else if (p.contact_radius > 0.0) {
      column(F::kReach, p.contact_radius + p.contact_radius);  // = bond_contact_radius(p, r) twice
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        f[F::kReach][k] = f[F::kRi][k] + f[F::kRj][k];
      }
    }
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const BondParams& p = laws[static_cast<std::size_t>(law[k])].params;
    f[F::kSn][k] = p.normal_stiffness;
    f[F::kSt][k] = p.shear_stiffness;
    f[F::kReach][k] = p.break_on_separation && dt > 0.0 ? bond_contact_radius(p, f[F::kRi][k]) +
                                                              bond_contact_radius(p, f[F::kRj][k])
                                                        : kApartNever;
    f[F::kCritN][k] = p.critical_normal_stress;
    f[F::kCritS][k] = p.critical_shear_stress;
  }
}

/// Takes the batch's rows in bond order (the batch has stored the loads and stresses of the
/// plain rows): redoes the big-twist rows with the scalar law, ends the bonds that part or break,
/// and adds each other bond's load to its spheres.
template <bool kRouted>
void finish_batch(const BondBatch& B, BondStore& bonds, const SphereHot* hot,
                  const SphereSpin* spin, const std::vector<BondLaw>& laws, std::int64_t b0,
                  double dt) {
  const auto& f = B.f;
  auto get = [&](int x, std::size_t k) { return Vec3{f[x][k], f[x + 1][k], f[x + 2][k]}; };
  for (std::size_t k = 0; k < B.size; ++k) {
    const auto b = static_cast<std::size_t>(b0) + k;
    if (f[F::kPlain][k] != 0.0) {
      add_bond_load<kRouted>(bonds, b, get(F::kForceX, k), get(F::kTix, k), get(F::kTjx, k));
      continue;
    }
    if (f[F::kLive][k] == 0.0) {
      continue;
    }
    if (f[F::kBigTwist][k] != 0.0) {
      update_bond_scalar(bonds, hot, spin, laws, b, dt);  // the store still holds the old loads
      continue;
    }
    if (f[F::kApart][k] != 0.0) {
      end_bond(bonds, b, BondEnd::separation);
      continue;
    }
    end_bond(bonds, b, static_cast<BondEnd>(static_cast<int>(f[F::kEnd][k])));
  }
}

}  // namespace

void evaluate_bonds(BondStore& bonds, SphereStore& spheres, const BondTable& table, double dt,
                    std::int64_t parallel_min) {
  const auto nb = static_cast<std::int64_t>(bonds.intact_count);
  if (nb == 0) {
    return;
  }
  const std::vector<BondLaw>& laws = table.laws();
  const SphereHot* hot = spheres.hot.data();
  const SphereSpin* spin = spheres.spin.data();
  const auto ns = static_cast<std::int64_t>(spheres.size());
  constexpr auto kRows = static_cast<std::int64_t>(BondBatch::kCapacity);
  const std::int64_t blocks = (nb + kRows - 1) / kRows;
  // Each thread takes a share of the bond blocks: gathers the intact ones into a batch (struct of
  // arrays), runs the law over it vectorised, stores the new loads and adds each bond's load on
  // its two spheres, in bond order; then a share of the spheres adds its sums to their loads.
  // The plan is made for the team asked for, before the team starts: a barrier less per step
  // (on shared cores one barrier can wait a scheduler slice).
  const int want = nb >= parallel_min ? omp_get_max_threads() : 1;
  if (bonds.sum_team != want) {
    plan_sums(bonds, spheres.size(), want, blocks);
  }
  const bool routed = want > 1;
#pragma omp parallel num_threads(want) if (want > 1)
  {
    // A team smaller than asked for runs on its first thread alone: the plan keeps every sphere's
    // sum with one thread for that split too (the spheres it marks still sum through the slots).
    const bool whole = omp_get_num_threads() == want;
    const int team = whole ? want : 1;
    const int t = whole ? omp_get_thread_num() : (omp_get_thread_num() == 0 ? 0 : team);
    static thread_local BondBatch batch;
    const std::int64_t blk1 = share_begin(blocks, t + 1, team);
    for (std::int64_t blk = share_begin(blocks, t, team); t < team && blk < blk1; ++blk) {
      const std::int64_t b0 = blk * kRows;
      gather_bonds(batch, bonds, hot, spin, laws, b0, std::min(nb, b0 + kRows), dt);
      const auto o = static_cast<std::size_t>(b0);
      batch_bond_update(batch,
                        BondRows{bonds.radius.data() + o, bonds.fn.data() + o, bonds.ft.data() + o,
                                 bonds.mn.data() + o, bonds.mt.data() + o, bonds.normal.data() + o,
                                 bonds.sigma.data() + o},
                        dt);
      if (routed) {
        finish_batch<true>(batch, bonds, hot, spin, laws, b0, dt);
      } else {
        finish_batch<false>(batch, bonds, hot, spin, laws, b0, dt);
      }
    }
#pragma omp barrier
    // A bond broken this step added nothing (or left zeros in its slots) until the next
    // reindexing drops it; a sphere with no intact bond at that reindexing gets nothing.
    const std::int32_t* begin = bonds.sphere_begin.data();
    const BondSlot* slots = bonds.slots.data();
    const std::int64_t s1 = share_begin(ns, t + 1, team);
    for (std::int64_t s = share_begin(ns, t, team); t < team && s < s1; ++s) {
      if (begin[s] == begin[s + 1]) {
        continue;
      }
      Vec3 f, tq;
      if (routed && bonds.shared_sphere[s] != 0) {
        for (std::int32_t k = begin[s]; k < begin[s + 1]; ++k) {
          f += slots[k].force;
          tq += slots[k].torque;
        }
      } else {
        BondSlot& sum = bonds.sums[s];
        f = sum.force;
        tq = sum.torque;
        sum = BondSlot{};
      }
      spheres.force[s] += f;
      spheres.torque[s] += tq;
    }
  }
}

BondCounts count_bonds(const BondStore& bonds) {
  BondCounts c;
  c.formed = static_cast<std::int64_t>(bonds.size());
  for (std::uint8_t e : bonds.end) {
    switch (static_cast<BondEnd>(e)) {
      case BondEnd::intact:
        ++c.intact;
        break;
      case BondEnd::tension:
        ++c.broken_tension;
        break;
      case BondEnd::shear:
        ++c.broken_shear;
        break;
      case BondEnd::separation:
        ++c.broken_separation;
        break;
    }
  }
  return c;
}

}  // namespace clod
