// Bond formation (a cell sort of the spheres of a bonded pair) and the reindexing of the bonds
// after every reorder of the spheres: declared in engine/bond_forces.hpp beside the step's update.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <utility>

#include "engine/bond_forces.hpp"
#include "state/key_index.hpp"
#include "state/permute.hpp"

namespace clod {
namespace {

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
    r_max = std::max(r_max, bond_contact_radius(law.params, spheres.radius[s]));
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
            const double reach = bond_contact_radius(law.params, spheres.radius[su]) +
                                 bond_contact_radius(law.params, spheres.radius[tu]);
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
  for_each_bond_field(bonds, [&](const char*, auto& v) { permute(v, order); });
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
  bonds.sum_team = 0;  // evaluate_bonds plans its sums anew
}

}  // namespace clod
