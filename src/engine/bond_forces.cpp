#include "engine/bond_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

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
    if (m != mat_a && m != mat_b) continue;
    members.push_back(static_cast<std::int32_t>(s));
    r_max = std::max(r_max, contact_radius(law.params, spheres.radius[s]));
    lo = {std::min(lo.x, spheres.position[s].x), std::min(lo.y, spheres.position[s].y),
          std::min(lo.z, spheres.position[s].z)};
  }
  if (members.empty()) return 0;
  // Sort the members by cell of size 2 r_max: overlapping contact spheres are in neighbouring
  // cells. Once per formation, so a sort is simple and fast enough.
  const double h = 2.0 * r_max;
  std::vector<std::pair<std::uint64_t, std::int32_t>> cells;
  cells.reserve(members.size());
  for (std::int32_t s : members) cells.emplace_back(cell_key(spheres.position[s], lo, h), s);
  std::sort(cells.begin(), cells.end());
  auto range_of = [&](std::uint64_t key) {
    const auto first = std::lower_bound(cells.begin(), cells.end(),
                                        std::pair<std::uint64_t, std::int32_t>{key, -1});
    auto last = first;
    while (last != cells.end() && last->first == key) ++last;
    return std::pair{first, last};
  };
  std::vector<std::pair<std::uint64_t, std::uint64_t>> found;
  for (const auto& [key, s] : cells) {
    const std::int64_t cx = static_cast<std::int64_t>(key >> 42), cy = (key >> 21) & 0x1FFFFF,
                       cz = key & 0x1FFFFF;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          if (cx + dx < 0 || cy + dy < 0 || cz + dz < 0) continue;
          const std::uint64_t other = (static_cast<std::uint64_t>(cx + dx) << 42) |
                                      (static_cast<std::uint64_t>(cy + dy) << 21) |
                                      static_cast<std::uint64_t>(cz + dz);
          const auto [first, last] = range_of(other);
          for (auto it = first; it != last; ++it) {
            const std::int32_t t = it->second;
            if (spheres.key[static_cast<std::size_t>(t)] <=
                spheres.key[static_cast<std::size_t>(s)])
              continue;  // each pair once, from its smaller key
            const auto su = static_cast<std::size_t>(s), tu = static_cast<std::size_t>(t);
            if (spheres.body[su] == spheres.body[tu]) continue;
            const int ms = spheres.material[su], mt = spheres.material[tu];
            if (!((ms == mat_a && mt == mat_b) || (ms == mat_b && mt == mat_a))) continue;
            const double reach = contact_radius(law.params, spheres.radius[su]) +
                                 contact_radius(law.params, spheres.radius[tu]);
            if (norm2(spheres.position[su] - spheres.position[tu]) < reach * reach) {
              found.emplace_back(spheres.key[su], spheres.key[tu]);
            }
          }
        }
      }
    }
  }
  std::sort(found.begin(), found.end());
  // Keys to local indices for the geometry of the new bonds.
  std::vector<std::pair<std::uint64_t, std::int32_t>> by_key(spheres.size());
  for (std::size_t s = 0; s < spheres.size(); ++s)
    by_key[s] = {spheres.key[s], static_cast<std::int32_t>(s)};
  std::sort(by_key.begin(), by_key.end());
  auto local = [&](std::uint64_t key) {
    return std::lower_bound(by_key.begin(), by_key.end(),
                            std::pair<std::uint64_t, std::int32_t>{key, -1})
        ->second;
  };
  for (const auto& [ki, kj] : found) {
    const std::int32_t i = local(ki), j = local(kj);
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
    bonds.end_time.push_back(0.0);
    bonds.force.emplace_back();
    bonds.torque_i.emplace_back();
    bonds.torque_j.emplace_back();
    bonds.sigma.push_back(0.0);
  }
  return static_cast<std::int64_t>(found.size());
}

void index_bonds(BondStore& bonds, const SphereStore& spheres) {
  const std::size_t ns = spheres.size();
  std::vector<std::pair<std::uint64_t, std::int32_t>> by_key(ns);
  for (std::size_t s = 0; s < ns; ++s) by_key[s] = {spheres.key[s], static_cast<std::int32_t>(s)};
  std::sort(by_key.begin(), by_key.end());
  auto local = [&](std::uint64_t key) {
    const auto it = std::lower_bound(by_key.begin(), by_key.end(),
                                     std::pair<std::uint64_t, std::int32_t>{key, -1});
    return (it != by_key.end() && it->first == key) ? it->second : -1;
  };
  const std::size_t nb = bonds.size();
  for (std::size_t b = 0; b < nb; ++b) {
    bonds.i[b] = local(bonds.key_i[b]);
    bonds.j[b] = local(bonds.key_j[b]);
  }
  // Per-sphere CSR of intact bonds, in increasing bond order.
  bonds.sphere_begin.assign(ns + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) {
    if (bonds.end[b] != 0 || bonds.i[b] < 0 || bonds.j[b] < 0) continue;
    ++bonds.sphere_begin[static_cast<std::size_t>(bonds.i[b]) + 1];
    ++bonds.sphere_begin[static_cast<std::size_t>(bonds.j[b]) + 1];
  }
  std::partial_sum(bonds.sphere_begin.begin(), bonds.sphere_begin.end(),
                   bonds.sphere_begin.begin());
  bonds.by_sphere.assign(static_cast<std::size_t>(bonds.sphere_begin[ns]), 0);
  std::vector<std::int32_t> fill(bonds.sphere_begin.begin(), bonds.sphere_begin.end() - 1);
  for (std::size_t b = 0; b < nb; ++b) {
    if (bonds.end[b] != 0 || bonds.i[b] < 0 || bonds.j[b] < 0) continue;
    const auto code = static_cast<std::int32_t>(2 * b);
    bonds.by_sphere[static_cast<std::size_t>(fill[static_cast<std::size_t>(bonds.i[b])]++)] = code;
    bonds.by_sphere[static_cast<std::size_t>(fill[static_cast<std::size_t>(bonds.j[b])]++)] =
        code + 1;
  }
}

void evaluate_bonds(BondStore& bonds, SphereStore& spheres, const BodyStore& bodies,
                    const BondTable& table, double dt, double time, std::int64_t parallel_min) {
  const auto nb = static_cast<std::int64_t>(bonds.size());
  if (nb == 0) return;
  const std::vector<BondLaw>& laws = table.laws();
#pragma omp parallel for schedule(static) if (nb >= parallel_min)
  for (std::int64_t b = 0; b < nb; ++b) {
    if (bonds.end[b] != 0) continue;
    const auto i = static_cast<std::size_t>(bonds.i[b]), j = static_cast<std::size_t>(bonds.j[b]);
    const BondParams& p = laws[static_cast<std::size_t>(bonds.law[b])].params;
    const Vec3 d = spheres.position[i] - spheres.position[j];
    const double dist = norm(d);
    if (p.break_on_separation && dt > 0.0) {
      const double reach =
          contact_radius(p, spheres.radius[i]) + contact_radius(p, spheres.radius[j]);
      if (dist >= reach) {
        bonds.end[b] = static_cast<std::uint8_t>(BondEnd::separation);
        bonds.end_time[b] = time;
        bonds.force[b] = bonds.torque_i[b] = bonds.torque_j[b] = Vec3{};
        continue;
      }
    }
    const BondSection section = bond_section(bonds.radius[b]);
    BondKinematics k;
    k.normal = d / dist;
    const double overlap = spheres.radius[i] + spheres.radius[j] - dist;
    k.lever_i = spheres.radius[i] - 0.5 * overlap;
    k.lever_j = spheres.radius[j] - 0.5 * overlap;
    k.vi = spheres.velocity[i];
    k.vj = spheres.velocity[j];
    k.wi = bodies.angular_velocity[static_cast<std::size_t>(spheres.body[i])];
    k.wj = bodies.angular_velocity[static_cast<std::size_t>(spheres.body[j])];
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
        bonds.end[b] = static_cast<std::uint8_t>(end);
        bonds.end_time[b] = time;
        bonds.force[b] = bonds.torque_i[b] = bonds.torque_j[b] = Vec3{};
        continue;
      }
    }
    bonds.force[b] = r.force;
    bonds.torque_i[b] = r.torque_i;
    bonds.torque_j[b] = r.torque_j;
  }
  // Gather per sphere in bond order. A bond broken this step adds zeros until the next reindex
  // drops it from the per-sphere index (no re-sort at every break).
  const auto ns = static_cast<std::int64_t>(spheres.size());
  const std::int32_t* begin = bonds.sphere_begin.data();
  const std::int32_t* code = bonds.by_sphere.data();
#pragma omp parallel for schedule(static) if (ns >= parallel_min)
  for (std::int64_t s = 0; s < ns; ++s) {
    if (begin[s] == begin[s + 1]) continue;
    Vec3 f, t;
    for (std::int32_t k = begin[s]; k < begin[s + 1]; ++k) {
      const auto b = static_cast<std::size_t>(code[k] >> 1);
      if ((code[k] & 1) == 0) {
        f += bonds.force[b];
        t += bonds.torque_i[b];
      } else {
        f -= bonds.force[b];
        t += bonds.torque_j[b];
      }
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
