#include "neighbor/neighbor_list.hpp"

#include "core/parallel.hpp"
#include "neighbor/contact_history.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace clod {
namespace {

/// m: how much wider a mesh tree's query is than the reach (see build_mesh_walls).
constexpr double kTreeSlack = 1e-9;

}  // namespace

double RangeTable::max() const {
  double m = 0.0;
  for (double r : range) {
    m = std::max(m, r);
  }
  return m;
}

std::int32_t NeighborList::Grid::index(const Vec3& x) const {
  auto clampi = [](double v, std::int32_t n) {
    const auto k = static_cast<std::int64_t>(std::floor(v));
    return static_cast<std::int32_t>(std::clamp<std::int64_t>(k, 0, n - 1));
  };
  const std::int32_t i = clampi((x.x - lo.x) / cell, nx);
  const std::int32_t j = clampi((x.y - lo.y) / cell, ny);
  const std::int32_t k = clampi((x.z - lo.z) / cell, nz);
  return (k * ny + j) * nx + i;
}

bool NeighborList::checkable(const SphereStore& spheres) const {
  const std::size_t n = spheres.size();
  return reference_.size() == n && mesh_reference_.size() == n && allow2_.size() == n &&
         mesh_allow_.size() == n;
}

int NeighborList::displaced(const SphereStore& spheres, std::size_t s0, std::size_t s1,
                            double mesh_travel) const {
  const Vec3* x = spheres.position.data();
  const Vec3* x0 = reference_.data();
  const Vec3* xm = mesh_reference_.data();
  int exceeded = 0;
  // A pair of spheres missing from the list was more than the skin apart at the build and both
  // may have moved: half the skin each (or half a fast sphere's clearance, see `widen`). A sphere
  // and a moving mesh's triangle missing from it were more than the skin apart too, but only the
  // sphere's displacement and the mesh's travel add up: the whole skin (or the clearance). A mesh
  // that has travelled its bound makes the candidates stale whatever the spheres did (the limit
  // is then negative and every sphere passes); the pairs are still checked.
  if (wide_.empty()) {
    // No fast sphere since the last full build: every bound is the plain one, so the loop reads
    // no bound arrays (the reference bed's check costs what it did before the per-sphere bounds).
    const double half2 = 0.25 * skin_ * skin_;
    const double mesh_limit = skin_ - mesh_travel;
    const double mesh2 = mesh_limit > 0.0 ? mesh_limit * mesh_limit : -1.0;
    if (!mesh_reference_moved_ && mesh2 >= half2) {
      // The mesh test's reference is the pairs' and its limit no tighter: a sphere past it is
      // past the half skin too, and Due::all includes the meshes. Not reading mesh_reference_
      // saves a third of the check's memory traffic (the reference bed's integration stage).
      for (std::size_t s = s0; s < s1; ++s) {
        exceeded |= norm2(x[s] - x0[s]) > half2 ? 2 : 0;
      }
      return exceeded;
    }
    for (std::size_t s = s0; s < s1; ++s) {
      exceeded |= (norm2(x[s] - x0[s]) > half2 ? 2 : 0) | (norm2(x[s] - xm[s]) > mesh2 ? 1 : 0);
    }
    return exceeded;
  }
  const double* allow2 = allow2_.data();
  const double* mesh_allow = mesh_allow_.data();
  for (std::size_t s = s0; s < s1; ++s) {
    const double mesh_limit = mesh_allow[s] - mesh_travel;
    const double mesh2 = mesh_limit > 0.0 ? mesh_limit * mesh_limit : -1.0;
    exceeded |= (norm2(x[s] - x0[s]) > allow2[s] ? 2 : 0) | (norm2(x[s] - xm[s]) > mesh2 ? 1 : 0);
  }
  return exceeded;
}

NeighborList::Due NeighborList::due(const SphereStore& spheres, double mesh_travel) const {
  if (!checkable(spheres)) {
    return Due::all;
  }
  const auto n = static_cast<std::int64_t>(spheres.size());
  int exceeded = 0;
#pragma omp parallel reduction(| : exceeded) if (n >= kLightLoopFactor * parallel_min_)
  {
    const auto team = static_cast<std::int64_t>(omp_get_num_threads());
    const auto t = static_cast<std::int64_t>(omp_get_thread_num());
    exceeded |= displaced(spheres, static_cast<std::size_t>(share_begin(n, t, team)),
                          static_cast<std::size_t>(share_begin(n, t + 1, team)), mesh_travel);
  }
  return due_of(exceeded);
}

namespace {

/// Narrows [lo, hi] (the box of every sphere) to the 0.5 and 99.5 percentiles of each
/// coordinate, widened by two cells.
void bulk_bounds(const SphereStore& spheres, double cell, Vec3& lo, Vec3& hi) {
  std::vector<double> v(spheres.size());
  const std::size_t n = v.size(), k0 = n / 200, k1 = n - 1 - n / 200;
  auto percentiles = [&](auto coordinate, double& a, double& b) {
    for (std::size_t s = 0; s < n; ++s) {
      v[s] = coordinate(spheres.position[s]);
    }
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k0), v.end());
    a = std::max(a, v[k0] - 2.0 * cell);  // never wider than the box of every sphere
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k1), v.end());
    b = std::min(b, v[k1] + 2.0 * cell);
  };
  percentiles([](const Vec3& x) { return x.x; }, lo.x, hi.x);
  percentiles([](const Vec3& x) { return x.y; }, lo.y, hi.y);
  percentiles([](const Vec3& x) { return x.z; }, lo.z, hi.z);
}

}  // namespace

NeighborList::Grid NeighborList::make_grid(const SphereStore& spheres, double cell) const {
  Grid g;
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  for (const Vec3& x : spheres.position) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  if (spheres.size() == 0) {
    lo = hi = Vec3{};
  }
  // Cap the cell count at a few per sphere so that a stray particle far away cannot make the
  // grid huge; the cells then grow, which is correct, only slower.
  const double max_cells = std::max(64.0, 4.0 * static_cast<double>(spheres.size()));
  auto cells_of = [cell](const Vec3& a, const Vec3& b) {
    return (std::floor((b.x - a.x) / cell) + 1) * (std::floor((b.y - a.y) / cell) + 1) *
           (std::floor((b.z - a.z) / cell) + 1);
  };
  if (cells_of(lo, hi) > max_cells && spheres.size() >= 64) {
    // A few strays (straw fragments flung away by the disk) would grow the cells until each held
    // much of the bed. Bound the grid by the bulk instead; Grid::index clamps the strays into the
    // border cells, and as the clamp is monotone, two spheres within a cell of each other stay
    // within a cell of each other, so no pair is lost.
    bulk_bounds(spheres, cell, lo, hi);
  }
  const Vec3 span = hi - lo;
  for (;;) {
    const double nx = std::floor(span.x / cell) + 1, ny = std::floor(span.y / cell) + 1,
                 nz = std::floor(span.z / cell) + 1;
    if (nx * ny * nz <= max_cells) {
      g.nx = static_cast<std::int32_t>(nx);
      g.ny = static_cast<std::int32_t>(ny);
      g.nz = static_cast<std::int32_t>(nz);
      break;
    }
    cell *= 1.25;
  }
  g.lo = lo;
  g.cell = cell;
  return g;
}

namespace {

/// Spreads the low 21 bits of v so that one zero bit separates each (for 2-D Morton codes).
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 16) & 0x0000ffff0000ffffULL;
  v = (v | v << 8) & 0x00ff00ff00ff00ffULL;
  v = (v | v << 4) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | v << 2) & 0x3333333333333333ULL;
  v = (v | v << 1) & 0x5555555555555555ULL;
  return v;
}

}  // namespace

void NeighborList::sort_bodies(BodyStore& bodies, SphereStore& spheres, const Grid& grid) {
  // Bodies in layers of cells across the grid's longest axis, and in Morton (Z-order) order of
  // their cells within a layer. A sphere's neighbours are then in its own layer or the next one,
  // a few hundred spheres away in memory, which keeps the force stage's reads of a pair's second
  // sphere in cache; and the layers make the force stage's ranges (SpherePairs::range_begin),
  // whose pairs reach only the next range, so that the loads on j are added directly.
  const std::size_t n = bodies.size();
  std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(n);
  const int axis = grid.nx >= grid.ny && grid.nx >= grid.nz ? 0 : (grid.ny >= grid.nz ? 1 : 2);
  for (std::size_t b = 0; b < n; ++b) {
    const std::int32_t c = grid.index(bodies.position[b]);
    const std::int32_t cell[3] = {c % grid.nx, (c / grid.nx) % grid.ny, c / (grid.nx * grid.ny)};
    const auto layer = static_cast<std::uint64_t>(cell[axis]);
    const auto u = static_cast<std::uint64_t>(cell[(axis + 1) % 3]);
    const auto v = static_cast<std::uint64_t>(cell[(axis + 2) % 3]);
    const std::uint64_t key = layer << 42 | spread_bits(u) | spread_bits(v) << 1;
    keyed[b] = {key, static_cast<std::int32_t>(b)};
  }
  std::sort(keyed.begin(), keyed.end());  // (key, index) pairs are unique: a deterministic order
  std::vector<std::int32_t> order(n);
  bool identity = true;
  for (std::size_t b = 0; b < n; ++b) {
    order[b] = keyed[b].second;
    identity = identity && order[b] == static_cast<std::int32_t>(b);
  }
  if (!identity) {
    reorder_bodies(bodies, spheres, order);
  }
}

void NeighborList::build_pairs(const SphereStore& spheres, SpherePairs& pairs, const Grid& grid,
                               const RangeTable& ranges) {
  const std::size_t n = spheres.size();
  const std::size_t cells = static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz;
  cell_start_.assign(cells + 1, 0);
  cell_of_.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    cell_of_[s] = grid.index(spheres.position[s]);
    ++cell_start_[static_cast<std::size_t>(cell_of_[s]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) {
    cell_start_[c + 1] += cell_start_[c];
  }
  cell_items_.resize(n);
  {
    std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t s = 0; s < n; ++s) {
      cell_items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of_[s])]++)] =
          static_cast<std::int32_t>(s);
    }
  }

  const int threads = static_cast<std::int64_t>(n) >= parallel_min_ ? omp_get_max_threads() : 1;
  thread_j_.resize(static_cast<std::size_t>(threads));
  thread_count_.resize(static_cast<std::size_t>(threads));
  const double skin = skin_;
  const Vec3* x = spheres.position.data();
  const double* r = spheres.radius.data();
  const std::int32_t* mat = spheres.material.data();
  const std::int32_t* body = spheres.body.data();
  std::vector<std::size_t> chunk(static_cast<std::size_t>(threads) + 1);
  for (int t = 0; t <= threads; ++t) {
    chunk[static_cast<std::size_t>(t)] =
        n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
  }

#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    std::vector<std::int32_t>& js = thread_j_[t];
    std::vector<std::int32_t>& counts = thread_count_[t];
    js.clear();
    counts.clear();
    const std::int32_t* const items = cell_items_.data();
    for (std::size_t i = chunk[t]; i < chunk[t + 1]; ++i) {
      const auto self = static_cast<std::int32_t>(i);
      const std::int32_t ci = cell_of_[i];
      const std::int32_t cx = ci % grid.nx, cy = (ci / grid.nx) % grid.ny,
                         cz = ci / (grid.nx * grid.ny);
      const std::size_t before = js.size();
      for (std::int32_t dz = -1; dz <= 1; ++dz) {
        const std::int32_t z = cz + dz;
        if (z < 0 || z >= grid.nz) {
          continue;
        }
        for (std::int32_t dy = -1; dy <= 1; ++dy) {
          const std::int32_t y = cy + dy;
          if (y < 0 || y >= grid.ny) {
            continue;
          }
          for (std::int32_t dx = -1; dx <= 1; ++dx) {
            const std::int32_t xx = cx + dx;
            if (xx < 0 || xx >= grid.nx) {
              continue;
            }
            const auto c = (static_cast<std::size_t>(z) * static_cast<std::size_t>(grid.ny) +
                            static_cast<std::size_t>(y)) *
                               static_cast<std::size_t>(grid.nx) +
                           static_cast<std::size_t>(xx);
            // A cell's spheres are listed in increasing index (the fill above), so those up to
            // i, which pair with i from their own side, are passed at once (after a sort by cell,
            // every cell before i's): the same pairs, half the candidates tested.
            const std::int32_t* const q_end = items + cell_start_[c + 1];
            for (const std::int32_t* q = std::upper_bound(items + cell_start_[c], q_end, self);
                 q < q_end; ++q) {
              const std::int32_t j = *q;
              if (body[j] == body[i]) {
                continue;
              }
              const double cut = r[i] + r[j] + ranges(mat[i], mat[j]) + skin;
              if (norm2(x[i] - x[j]) < cut * cut) {
                js.push_back(j);
              }
            }
          }
        }
      }
      // Increasing j: a deterministic order that also walks memory forward.
      std::sort(js.begin() + static_cast<std::ptrdiff_t>(before), js.end());
      const std::size_t m = js.size() - before;
      counts.push_back(static_cast<std::int32_t>(m));
    }
  }

  // Concatenate the threads' lists in order: the result does not depend on the thread count.
  pairs.begin.assign(n + 1, 0);
  std::size_t total = 0;
  for (int t = 0; t < threads; ++t) {
    const auto& counts = thread_count_[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < counts.size(); ++k) {
      const std::size_t i = chunk[static_cast<std::size_t>(t)] + k;
      pairs.begin[i] = static_cast<std::int32_t>(total);
      total += static_cast<std::size_t>(counts[k]);
    }
  }
  pairs.begin[n] = static_cast<std::int32_t>(total);
  pairs.j.resize(total);
  for (int t = 0; t < threads; ++t) {
    const auto& js = thread_j_[static_cast<std::size_t>(t)];
    const std::size_t start =
        chunk[static_cast<std::size_t>(t)] < n
            ? static_cast<std::size_t>(pairs.begin[chunk[static_cast<std::size_t>(t)]])
            : total;
    std::copy(js.begin(), js.end(), pairs.j.begin() + static_cast<std::ptrdiff_t>(start));
  }
  pairs.owner.resize(total);
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(pairs.owner.begin() + pairs.begin[i], pairs.owner.begin() + pairs.begin[i + 1],
              static_cast<std::int32_t>(i));
  }
  pairs.active.assign(total, 0);
  size_history(pairs, total, /*fresh=*/true);
  pairs.cbrt_r_eff.clear();
  if (ranges.cohesive) {
    pairs.cbrt_r_eff.resize(total);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::int32_t p = pairs.begin[i]; p < pairs.begin[i + 1]; ++p) {
        const double rj = r[pairs.j[static_cast<std::size_t>(p)]];
        pairs.cbrt_r_eff[static_cast<std::size_t>(p)] = std::cbrt(r[i] * rj / (r[i] + rj));
      }
    }
  }

  make_ranges(pairs);
}

void make_ranges(SpherePairs& pairs) {
  // Greedy: a range ends where the pairs of the range before it stop reaching, and holds at least
  // kMinRange spheres. Range k's pairs then have j < range_begin[k + 2], whatever the order of
  // the spheres (the layer order above makes the ranges about one layer each).
  constexpr std::size_t kMinRange = 128;
  const std::size_t n = pairs.begin.empty() ? 0 : pairs.begin.size() - 1;
  auto reach = [&](std::size_t lo, std::size_t hi) {  // one past the farthest j of [lo, hi)
    std::size_t end = hi;
    for (std::size_t i = lo; i < hi; ++i) {
      if (pairs.begin[i + 1] > pairs.begin[i]) {  // j increases within a sphere's pairs
        end = std::max(end, static_cast<std::size_t>(
                                pairs.j[static_cast<std::size_t>(pairs.begin[i + 1] - 1)]) +
                                1);
      }
    }
    return end;
  };
  pairs.range_begin.assign(1, 0);
  std::size_t lo = 0, hi = std::min(n, kMinRange);
  pairs.range_begin.push_back(static_cast<std::int32_t>(hi));
  while (hi < n) {
    const std::size_t next = std::min(n, std::max(hi + kMinRange, reach(lo, hi)));
    pairs.range_begin.push_back(static_cast<std::int32_t>(next));
    lo = hi;
    hi = next;
  }
}

void NeighborList::build_walls(const SphereStore& spheres, WallPairs& walls,
                               const std::vector<Primitive>& primitives,
                               const RangeTable& ranges) const {
  const std::size_t n = spheres.size();
  walls.begin.assign(n + 1, 0);
  walls.primitive.clear();
  for (std::size_t s = 0; s < n; ++s) {
    walls.begin[s] = static_cast<std::int32_t>(walls.primitive.size());
    for (std::size_t w = 0; w < primitives.size(); ++w) {
      const Primitive& p = primitives[w];
      if (!p.active) {
        continue;  // outside its activity window: no candidates
      }
      const double reach = spheres.radius[s] + ranges(spheres.material[s], p.material) + skin_;
      const WallDistance d = wall_distance(p, spheres.position[s], reach);
      if (d.found && d.gap < reach) {
        walls.primitive.push_back(static_cast<std::int32_t>(w));
      }
    }
  }
  walls.begin[n] = static_cast<std::int32_t>(walls.primitive.size());
  const std::size_t total = walls.primitive.size();
  walls.active.assign(total, 0);
  size_history(walls, total, /*fresh=*/true);
  walls.force.resize(total);
  walls.point.resize(total);
  walls.geometry.resize(total);
  for (std::size_t k = 0; k < total; ++k) {
    walls.geometry[k] = primitives[static_cast<std::size_t>(walls.primitive[k])].geometry;
  }
}

void NeighborList::build_mesh_walls(const SphereStore& spheres, WallPairs& walls,
                                    const std::vector<MeshWall>& meshes, const RangeTable& ranges) {
  const std::size_t n = spheres.size();
  walls.mesh_row0 = static_cast<std::int32_t>(walls.primitive.size());
  walls.mesh_begin.assign(n + 1, 0);
  walls.mesh_index.clear();
  walls.tri_begin.assign(1, 0);
  walls.candidates.clear();
  // Per sphere and mesh (in mesh order): the triangles within reach + skin, in increasing
  // order. The tree lives in the mesh's t = 0 frame; its boxes are widened by a nanometre so that
  // the rounding of the inverse placement cannot drop a triangle, and the exact test is made on
  // the moved vertices.
  MeshHit hit;
  std::vector<std::int32_t>& near = tree_hits_;
  for (std::size_t s = 0; s < n; ++s) {
    walls.mesh_begin[s] = static_cast<std::int32_t>(walls.mesh_index.size());
    for (std::size_t mi = 0; mi < meshes.size(); ++mi) {
      const MeshWall& mesh = meshes[mi];
      if (!mesh.active) {
        continue;  // outside its activity window: no candidates
      }
      const auto m = static_cast<std::int32_t>(mi);
      const double reach = spheres.radius[s] + ranges(spheres.material[s], mesh.material) + skin_;
      near.clear();
      mesh.tree.query(mesh.to_reference(spheres.position[s]), reach + kTreeSlack, near);
      bool any = false;
      for (const std::int32_t t : near) {
        if (!mesh_hit(mesh, t, spheres.position[s], reach, hit)) {
          continue;
        }
        if (!any) {
          walls.mesh_index.push_back(m);
          any = true;
        }
        walls.candidates.push_back(t);
      }
      if (any) {
        walls.tri_begin.push_back(static_cast<std::int32_t>(walls.candidates.size()));
      }
    }
  }
  walls.mesh_begin[n] = static_cast<std::int32_t>(walls.mesh_index.size());
  const std::size_t rows =
      static_cast<std::size_t>(walls.mesh_row0) + WallPairs::kMeshSlots * walls.mesh_index.size();
  walls.active.resize(rows, 0);
  size_history(walls, rows, /*fresh=*/false);
  walls.force.resize(rows);
  walls.point.resize(rows);
  walls.geometry.resize(rows);
  walls.triangle.assign(rows, -1);
  walls.normal.assign(rows, Vec3{});
  walls.overlap.assign(rows, 0.0);
  for (std::size_t e = 0; e < walls.mesh_index.size(); ++e) {
    const std::int32_t g = meshes[static_cast<std::size_t>(walls.mesh_index[e])].geometry;
    const auto row = static_cast<std::size_t>(walls.slot_row(static_cast<std::int32_t>(e)));
    for (int k = 0; k < WallPairs::kMeshSlots; ++k) {
      walls.active[row + k] = 0;
      walls.history().reset(row + k);
      walls.geometry[row + k] = g;
    }
  }
  stats_.mesh_entries = walls.mesh_index.size();
  stats_.mesh_candidates = walls.candidates.size();
}

void NeighborList::rebuild_meshes(const SphereStore& spheres, WallPairs& walls,
                                  const std::vector<MeshWall>& meshes, const RangeTable& ranges) {
  const ContactHistory old = ContactHistory::save_meshes(spheres, walls);
  build_mesh_walls(spheres, walls, meshes, ranges);
  old.restore(spheres, nullptr, walls);
  mesh_reference_ = spheres.position;
  mesh_reference_moved_ = true;
  widen_meshes(spheres, meshes, ranges);  // no reorder since the full build: wide_ still holds
  ++stats_.mesh_builds;
}

void NeighborList::build(BodyStore& bodies, SphereStore& spheres, SpherePairs& pairs,
                         WallPairs& walls, const std::vector<Primitive>& primitives,
                         const RangeTable& ranges, bool reorder,
                         const std::vector<MeshWall>& meshes) {
  // 1. Save the histories of the contacts alive now, keyed by stable sphere keys.
  const ContactHistory old = ContactHistory::save(spheres, pairs, walls);
  const std::vector<std::uint64_t> fast = fast_keys(spheres);  // by key: the sort renumbers

  // 2. Grid, locality sort, lists.
  double r_max = 0.0;
  for (double r : spheres.radius) {
    r_max = std::max(r_max, r);
  }
  const double cell = 2.0 * r_max + ranges.max() + skin_;
  const Grid grid = make_grid(spheres, cell > 0.0 ? cell : 1.0);
  if (reorder) {
    sort_bodies(bodies, spheres, grid);
  }
  build_pairs(spheres, pairs, grid, ranges);
  pairs.material = spheres.common_material();
  build_walls(spheres, walls, primitives, ranges);
  build_mesh_walls(spheres, walls, meshes, ranges);

  // 3. Carry the histories over.
  old.restore(spheres, &pairs, walls);

  reference_ = spheres.position;
  mesh_reference_ = spheres.position;
  mesh_reference_moved_ = false;
  widen(spheres, primitives, meshes, ranges, grid, r_max, fast);
  ++stats_.builds;
  stats_.pairs = pairs.size();
  stats_.wall_pairs = walls.size();
  stats_.cells = static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz;
}

}  // namespace clod
