#include "engine/bond_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <utility>

#include "engine/bond_batch.hpp"
#include "state/key_index.hpp"

namespace clod {
namespace {

double contact_radius(const BondParams& p, double radius) {
  return p.contact_radius > 0.0 ? p.contact_radius : radius;
}

/// Cell of a point on a grid of spacing h, packed in 64 bits (21 bits a coordinate).
std::uint64_t cell_key(const Vec3& x, const Vec3& origin, double h) {
  const auto c = [&](double v, double o) {
    return static_cast<std::uint64_t>(std::floor((v - o) / h)) & 0x1FFFFFu;
  };
  return (c(x.x, origin.x) << 42) | (c(x.y, origin.y) << 21) | c(x.z, origin.z);
}

}  // namespace

std::int64_t form_bonds(BondStore& bonds, const SphereStore& spheres, const BondTable& table,
                        int law_index) {
  const BondLaw& law = table.laws()[static_cast<std::size_t>(law_index)];
  const int count = table.material_count();
  const int mat_a = law_index / count, mat_b = law_index % count;
  // The spheres that can take part, and the largest contact radius among them.
  std::vector<std::int32_t> members;
  double r_max = 0.0;
  Vec3 lo{1e300, 1e300, 1e300};
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    const int m = spheres.material[s];
    if (m != mat_a && m != mat_b) {
      continue;
    }
    members.push_back(static_cast<std::int32_t>(s));
    r_max = std::max(r_max, contact_radius(law.params, spheres.radius[s]));
    lo = {std::min(lo.x, spheres.position[s].x), std::min(lo.y, spheres.position[s].y),
          std::min(lo.z, spheres.position[s].z)};
  }
  if (members.empty()) {
    return 0;
  }
  // Sort the members by cell of size 2 r_max: overlapping contact spheres are in neighbouring
  // cells. Once per formation, so a sort is simple and fast enough.
  const double h = 2.0 * r_max;
  std::vector<std::pair<std::uint64_t, std::int32_t>> cells;
  cells.reserve(members.size());
  for (std::int32_t s : members) {
    cells.emplace_back(cell_key(spheres.position[s], lo, h), s);
  }
  std::sort(cells.begin(), cells.end());
  auto range_of = [&](std::uint64_t key) {
    const auto first = std::lower_bound(cells.begin(), cells.end(),
                                        std::pair<std::uint64_t, std::int32_t>{key, -1});
    auto last = first;
    while (last != cells.end() && last->first == key) {
      ++last;
    }
    return std::pair{first, last};
  };
  std::vector<std::tuple<std::uint64_t, std::uint64_t, std::int32_t, std::int32_t>> found;
  for (const auto& [key, s] : cells) {
    const std::int64_t cx = static_cast<std::int64_t>(key >> 42), cy = (key >> 21) & 0x1FFFFF,
                       cz = key & 0x1FFFFF;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          if (cx + dx < 0 || cy + dy < 0 || cz + dz < 0) {
            continue;
          }
          const std::uint64_t other = (static_cast<std::uint64_t>(cx + dx) << 42) |
                                      (static_cast<std::uint64_t>(cy + dy) << 21) |
                                      static_cast<std::uint64_t>(cz + dz);
          const auto [first, last] = range_of(other);
          for (auto it = first; it != last; ++it) {
            const std::int32_t t = it->second;
            if (spheres.key[static_cast<std::size_t>(t)] <=
                spheres.key[static_cast<std::size_t>(s)]) {
              continue;  // each pair once, from its smaller key
            }
            const auto su = static_cast<std::size_t>(s), tu = static_cast<std::size_t>(t);
            if (spheres.body[su] == spheres.body[tu]) {
              continue;
            }
            const int ms = spheres.material[su], mt = spheres.material[tu];
            if (!((ms == mat_a && mt == mat_b) || (ms == mat_b && mt == mat_a))) {
              continue;
            }
            const double reach = contact_radius(law.params, spheres.radius[su]) +
                                 contact_radius(law.params, spheres.radius[tu]);
            if (norm2(spheres.position[su] - spheres.position[tu]) < reach * reach) {
              found.emplace_back(spheres.key[su], spheres.key[tu], s, t);
            }
          }
        }
      }
    }
  }
  std::sort(found.begin(), found.end());  // by (key_i, key_j): independent of sphere order
  for (const auto& [ki, kj, i, j] : found) {
    const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(j);
    bonds.key_i.push_back(ki);
    bonds.key_j.push_back(kj);
    bonds.i.push_back(i);
    bonds.j.push_back(j);
    bonds.law.push_back(law_index);
    bonds.radius.push_back(bond_radius(law.params, spheres.radius[iu], spheres.radius[ju]));
    bonds.fn.push_back(0.0);
    bonds.ft.emplace_back();
    bonds.mn.push_back(0.0);
    bonds.mt.emplace_back();
    bonds.normal.push_back(normalized(spheres.position[iu] - spheres.position[ju]));
    bonds.end.push_back(static_cast<std::uint8_t>(BondEnd::intact));
    bonds.sigma.push_back(0.0);
  }
  return static_cast<std::int64_t>(found.size());
}

namespace {

template <class T>
void permute(std::vector<T>& v, const std::vector<std::int32_t>& order) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    out[k] = v[static_cast<std::size_t>(order[k])];
  }
  v.swap(out);
}

}  // namespace

void index_bonds(BondStore& bonds, const SphereStore& spheres) {
  const std::size_t ns = spheres.size();
  const std::size_t nb = bonds.size();
  const KeyIndex local(spheres);
  for (std::size_t b = 0; b < nb; ++b) {
    bonds.i[b] = local(bonds.key_i[b]);
    bonds.j[b] = local(bonds.key_j[b]);
  }
  // Bonds in the spheres' memory order (the engine sorts spheres for locality), intact first:
  // the update streams through them and the broken ones stay out of the loop. The order depends
  // only on the state, so the per-sphere sums below keep the same bits for any thread count.
  // Sorted by (broken, min(i, j), max(i, j)) with three stable counting passes, last key first
  // (two bonds never join the same two spheres: a pair bonds once).
  std::vector<std::int32_t> order(nb), next(nb);
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::int32_t> count;
  auto pass = [&](std::size_t buckets, auto key_of) {
    count.assign(buckets + 1, 0);
    for (std::size_t k = 0; k < nb; ++k) {
      ++count[key_of(static_cast<std::size_t>(order[k])) + 1];
    }
    std::partial_sum(count.begin(), count.end(), count.begin());
    for (std::size_t k = 0; k < nb; ++k) {
      next[static_cast<std::size_t>(count[key_of(static_cast<std::size_t>(order[k]))]++)] =
          order[k];
    }
    order.swap(next);
  };
  auto lo = [&](std::size_t b) {
    return static_cast<std::size_t>(std::min(bonds.i[b], bonds.j[b]));
  };
  auto hi = [&](std::size_t b) {
    return static_cast<std::size_t>(std::max(bonds.i[b], bonds.j[b]));
  };
  pass(ns, hi);
  pass(ns, lo);
  pass(2, [&](std::size_t b) -> std::size_t { return bonds.end[b] != 0 ? 1 : 0; });
  permute(bonds.key_i, order);
  permute(bonds.key_j, order);
  permute(bonds.i, order);
  permute(bonds.j, order);
  permute(bonds.law, order);
  permute(bonds.radius, order);
  permute(bonds.fn, order);
  permute(bonds.ft, order);
  permute(bonds.mn, order);
  permute(bonds.mt, order);
  permute(bonds.normal, order);
  permute(bonds.end, order);
  permute(bonds.sigma, order);
  bonds.intact_count = 0;
  while (bonds.intact_count < nb && bonds.end[bonds.intact_count] == 0) {
    ++bonds.intact_count;
  }
  // Per-sphere slots of the intact bonds, in increasing bond order.
  bonds.sphere_begin.assign(ns + 1, 0);
  const std::size_t live = bonds.intact_count;
  for (std::size_t b = 0; b < live; ++b) {
    ++bonds.sphere_begin[static_cast<std::size_t>(bonds.i[b]) + 1];
    ++bonds.sphere_begin[static_cast<std::size_t>(bonds.j[b]) + 1];
  }
  std::partial_sum(bonds.sphere_begin.begin(), bonds.sphere_begin.end(),
                   bonds.sphere_begin.begin());
  std::vector<std::int32_t> fill(bonds.sphere_begin.begin(), bonds.sphere_begin.end() - 1);
  bonds.slot_i.assign(nb, -1);
  bonds.slot_j.assign(nb, -1);
  for (std::size_t b = 0; b < live; ++b) {
    bonds.slot_i[b] = fill[static_cast<std::size_t>(bonds.i[b])]++;
    bonds.slot_j[b] = fill[static_cast<std::size_t>(bonds.j[b])]++;
  }
  bonds.slots.assign(static_cast<std::size_t>(bonds.sphere_begin[ns]), BondSlot{});
}

namespace {

/// Ends bond b by `end`: it no longer acts (its slots hold zeros until the next reindexing).
void end_bond(BondStore& bonds, std::size_t b, BondEnd end) {
  bonds.end[b] = static_cast<std::uint8_t>(end);
  bonds.slots[static_cast<std::size_t>(bonds.slot_i[b])] = BondSlot{};
  bonds.slots[static_cast<std::size_t>(bonds.slot_j[b])] = BondSlot{};
}

/// Stores bond b's evaluation: its stress, and when the step advances (dt > 0) its new loads and
/// `end`, the verdict of the breakage criteria on them; an intact bond puts its force and torques
/// in its two spheres' slots.
void store_bond(BondStore& bonds, std::size_t b, BondEnd end, double dt, const BondLoads& loads,
                const BondResult& r) {
  bonds.sigma[b] = r.sigma;
  if (dt > 0.0) {
    bonds.fn[b] = loads.fn;
    bonds.ft[b] = loads.ft;
    bonds.mn[b] = loads.mn;
    bonds.mt[b] = loads.mt;
    bonds.normal[b] = loads.normal;
    if (end != BondEnd::intact) {
      end_bond(bonds, b, end);
      return;
    }
  }
  bonds.slots[static_cast<std::size_t>(bonds.slot_i[b])] = BondSlot{r.force, r.torque_i};
  bonds.slots[static_cast<std::size_t>(bonds.slot_j[b])] = BondSlot{-r.force, r.torque_j};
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
    const double reach = contact_radius(p, si.radius) + contact_radius(p, sj.radius);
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
  store_bond(bonds, b, dt > 0.0 ? bond_breakage(p, r) : BondEnd::intact, dt, loads, r);
}

}  // namespace

void evaluate_bonds(BondStore& bonds, SphereStore& spheres, const BondTable& table, double dt,
                    std::int64_t parallel_min) {
  using F = BondBatch::Field;
  const auto nb = static_cast<std::int64_t>(bonds.intact_count);
  if (nb == 0) {
    return;
  }
  const std::vector<BondLaw>& laws = table.laws();
  const SphereHot* hot = spheres.hot.data();
  const SphereSpin* spin = spheres.spin.data();
  constexpr auto kRows = static_cast<std::int64_t>(BondBatch::kCapacity);
  const std::int64_t blocks = (nb + kRows - 1) / kRows;
  // Blocks of bonds: gather the intact ones into a batch (struct of arrays), run the law over it
  // vectorised, then store the new loads and each bond's load on its two spheres, in bond order.
#pragma omp parallel for schedule(static) if (nb >= parallel_min)
  for (std::int64_t blk = 0; blk < blocks; ++blk) {
    static thread_local BondBatch batch;
    BondBatch& B = batch;
    auto& f = B.f;
    B.size = 0;
    const std::int64_t b1 = std::min(nb, (blk + 1) * kRows);
    for (std::int64_t b = blk * kRows; b < b1; ++b) {
      if (bonds.end[b] != 0) {
        continue;  // broken earlier in this stretch between reindexings
      }
      const SphereHot& si = hot[bonds.i[b]];
      const SphereHot& sj = hot[bonds.j[b]];
      const BondParams& p = laws[static_cast<std::size_t>(bonds.law[b])].params;
      const std::size_t k = B.size++;
      B.index[k] = static_cast<std::int32_t>(b);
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
      put(F::kWix, spin[bonds.i[b]].angular_velocity);
      put(F::kWjx, spin[bonds.j[b]].angular_velocity);
      f[F::kRadius][k] = bonds.radius[b];
      f[F::kSn][k] = p.normal_stiffness;
      f[F::kSt][k] = p.shear_stiffness;
      f[F::kReach][k] = p.break_on_separation && dt > 0.0
                            ? contact_radius(p, si.radius) + contact_radius(p, sj.radius)
                            : std::numeric_limits<double>::infinity();
      f[F::kCritN][k] = p.critical_normal_stress;
      f[F::kCritS][k] = p.critical_shear_stress;
      f[F::kFn][k] = bonds.fn[b];
      put(F::kFtx, bonds.ft[b]);
      f[F::kMn][k] = bonds.mn[b];
      put(F::kMtx, bonds.mt[b]);
      put(F::kNx, bonds.normal[b]);
    }
    batch_bond_update(B, dt);
    auto get = [&](int x, std::size_t k) { return Vec3{f[x][k], f[x + 1][k], f[x + 2][k]}; };
    for (std::size_t k = 0; k < B.size; ++k) {
      const auto b = static_cast<std::size_t>(B.index[k]);
      if (f[F::kBigTwist][k] != 0.0) {
        update_bond_scalar(bonds, hot, spin, laws, b, dt);  // the store still holds the old loads
        continue;
      }
      if (f[F::kApart][k] != 0.0) {
        end_bond(bonds, b, BondEnd::separation);
        continue;
      }
      const BondLoads loads{f[F::kFn][k], get(F::kFtx, k), f[F::kMn][k], get(F::kMtx, k),
                            get(F::kNx, k)};
      BondResult r;
      r.force = get(F::kForceX, k);
      r.torque_i = get(F::kTix, k);
      r.torque_j = get(F::kTjx, k);
      r.sigma = f[F::kSigma][k];
      r.tau = f[F::kTau][k];
      store_bond(bonds, b, static_cast<BondEnd>(static_cast<int>(f[F::kEnd][k])), dt, loads, r);
    }
  }
  // Sum per sphere over its slots, in bond order. A bond broken this step left zeros in its slots
  // until the next reindexing drops it.
  const auto ns = static_cast<std::int64_t>(spheres.size());
  const std::int32_t* begin = bonds.sphere_begin.data();
  const BondSlot* slots = bonds.slots.data();
#pragma omp parallel for schedule(static) if (ns >= parallel_min)
  for (std::int64_t s = 0; s < ns; ++s) {
    if (begin[s] == begin[s + 1]) {
      continue;
    }
    Vec3 f, t;
    for (std::int32_t k = begin[s]; k < begin[s + 1]; ++k) {
      f += slots[k].force;
      t += slots[k].torque;
    }
    spheres.force[s] += f;
    spheres.torque[s] += t;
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
