// The per-sphere displacement bounds that decide a rebuild (NeighborList::due). Every sphere may
// move half the skin; a fast sphere (one that moved more than a quarter of the skin since the
// last build) may move half its clearance: its smallest gap to any sphere and wall not in its
// lists. A straw cut flings a few fragments away from the specimen at tens of m/s (ARCHITECTURE.md,
// the hot path); with half the skin as their bound they forced a full rebuild at most steps,
// with half their clearance the bound grows with their distance from everything else, so a
// fragment flying away forces a rebuild each time its distance grows by half (a geometric series).
//
// Why no contact is missed: a pair (a, b) missing from the list had a gap g > skin at the build,
// and g is at least the clearance of a and of b, so d_a < c_a / 2 and d_b < c_b / 2 give
// d_a + d_b < g (the bound of a slow sphere, skin / 2, is half the skin, the least gap of a pair
// not listed). A wall is static: a sphere reaches one not in its list only by moving its gap.
// A mesh moves: the sphere's displacement plus the mesh's travel must reach the gap to the mesh's
// box, which bounds the gap to each triangle from below.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "neighbor/neighbor_list.hpp"

namespace clod {
namespace {

/// The most fast spheres a build widens: one alone in its block costs a pass over all spheres;
/// more than this many fast spheres is collective motion (a pour, a fall), where clearances are
/// small anyway.
constexpr std::size_t kMaxWide = 64;
/// m: the largest bound (a sphere alone in an empty world never needs a rebuild; this keeps the
/// square finite).
constexpr double kFarAway = 1e100;

/// m: the distance from x to the set of centres where primitive p can give a contact, plus that
/// contact's reach: from x to the surface itself (a plane's or a rectangle's, a cylinder's or a
/// rod's mantle over its length). A contact needs the centre within the reach of that surface.
double surface_distance(const Primitive& p, const Vec3& x) {
  const Vec3 w = x - p.origin;
  switch (p.kind) {
    case PrimitiveKind::plane:
      return std::fabs(dot(w, p.normal));
    case PrimitiveKind::rectangle: {
      const double s = std::clamp(dot(w, p.u), -p.half_u, p.half_u);
      const double t = std::clamp(dot(w, p.v), -p.half_v, p.half_v);
      return norm(w - s * p.u - t * p.v);
    }
    case PrimitiveKind::cylinder:
    case PrimitiveKind::rod: {
      const double z = dot(w, p.normal);
      const double radial = norm(w - z * p.normal) - p.radius;
      const double beyond = p.half_length > 0.0 ? std::max(0.0, std::fabs(z) - p.half_length) : 0.0;
      return std::sqrt(radial * radial + beyond * beyond);
    }
  }
  return 0.0;
}

/// m: the gap (centre distance less both radii and the pair's range) from sphere s to sphere b
/// when they are of different bodies and not in the list (at least the skin apart at the build).
double unlisted_gap(const SphereStore& spheres, const RangeTable& ranges, std::size_t s,
                    std::size_t b, double skin) {
  if (b == s || spheres.body[b] == spheres.body[s]) {
    return kFarAway;
  }
  const double reach =
      spheres.radius[s] + spheres.radius[b] + ranges(spheres.material[s], spheres.material[b]);
  const double cut = reach + skin;
  const double d2 = norm2(spheres.position[s] - spheres.position[b]);
  // In the list (the test of build_pairs): checked at every step.
  return d2 < cut * cut ? kFarAway : std::sqrt(d2) - reach;
}

/// m: the smallest gap from sphere s to an active primitive not among its candidates.
double wall_clearance(const SphereStore& spheres, const std::vector<Primitive>& primitives,
                      const RangeTable& ranges, std::size_t s, double skin) {
  double c = kFarAway;
  for (const Primitive& p : primitives) {
    if (!p.active) {
      continue;  // switching it on rebuilds the lists
    }
    const double reach = spheres.radius[s] + ranges(spheres.material[s], p.material);
    const WallDistance d = wall_distance(p, spheres.position[s], reach + skin);
    if (d.found && d.gap < reach + skin) {
      continue;  // a candidate (the test of build_walls)
    }
    c = std::min(c, surface_distance(p, spheres.position[s]) - reach);
  }
  return c;
}

}  // namespace

double NeighborList::pair_clearance(const SphereStore& spheres, const RangeTable& ranges,
                                    const Grid& grid, double r_max, std::size_t s) const {
  // Shell by shell of cells around s's own: after shell k every sphere not yet seen lies at least
  // k cells away (the clamp of Grid::index is monotone), so its gap is at least k * cell less the
  // radii and the range; once the nearest gap seen is no more than that, it is the clearance. The
  // minimum over a set that holds the nearest is the minimum over all: the same bits as a pass over
  // every sphere, which is what a sphere far from all others (a fragment flung away) gets once the
  // shells have cost as many cells as there are spheres.
  const double margin = spheres.radius[s] + r_max + ranges.max();
  const std::int32_t c = cell_of_[s];
  const std::int32_t cx = c % grid.nx, cy = (c / grid.nx) % grid.ny, cz = c / (grid.nx * grid.ny);
  const std::int32_t widest =
      std::max({cx, grid.nx - 1 - cx, cy, grid.ny - 1 - cy, cz, grid.nz - 1 - cz});
  auto scan_cell = [&](std::int32_t x, std::int32_t y, std::int32_t z, double& near) {
    const auto k = (static_cast<std::size_t>(z) * static_cast<std::size_t>(grid.ny) +
                    static_cast<std::size_t>(y)) *
                       static_cast<std::size_t>(grid.nx) +
                   static_cast<std::size_t>(x);
    for (std::int32_t q = cell_start_[k]; q < cell_start_[k + 1]; ++q) {
      const auto b = static_cast<std::size_t>(cell_items_[static_cast<std::size_t>(q)]);
      near = std::min(near, unlisted_gap(spheres, ranges, s, b, skin_));
    }
  };
  double near = kFarAway;
  std::size_t cells_seen = 0;
  for (std::int32_t k = 0; k <= widest; ++k) {
    for (std::int32_t z = std::max(0, cz - k); z <= std::min(grid.nz - 1, cz + k); ++z) {
      for (std::int32_t y = std::max(0, cy - k); y <= std::min(grid.ny - 1, cy + k); ++y) {
        // Inside the shell's box only its two ends in x belong to shell k.
        const bool face = std::abs(z - cz) == k || std::abs(y - cy) == k;
        const std::int32_t step = face || k == 0 ? 1 : 2 * k;
        for (std::int32_t x = cx - k; x <= cx + k; x += step) {
          if (x >= 0 && x < grid.nx) {
            scan_cell(x, y, z, near);
            ++cells_seen;
          }
        }
      }
    }
    if (k == widest || (k >= 1 && near <= static_cast<double>(k) * grid.cell - margin)) {
      return near;  // every cell seen, or no sphere beyond shell k can be nearer
    }
    if (cells_seen > spheres.size()) {
      break;  // far from everything: one pass over the spheres is cheaper than more shells
    }
  }
  for (std::size_t b = 0; b < spheres.size(); ++b) {
    near = std::min(near, unlisted_gap(spheres, ranges, s, b, skin_));
  }
  return near;
}

std::vector<std::uint64_t> NeighborList::fast_keys(const SphereStore& spheres) const {
  const std::size_t n = spheres.size();
  std::vector<std::pair<double, std::uint64_t>> moved;
  if (reference_.size() != n) {
    return {};  // bodies were added: no displacement to measure
  }
  const double quarter2 = skin_ * skin_ / 16.0;
  for (std::size_t s = 0; s < n; ++s) {
    const double d2 = norm2(spheres.position[s] - reference_[s]);
    if (d2 > quarter2) {
      moved.emplace_back(-d2, spheres.key[s]);  // the farthest first, then by key
    }
  }
  if (moved.size() > kMaxWide) {
    std::partial_sort(moved.begin(), moved.begin() + kMaxWide, moved.end());
    moved.resize(kMaxWide);
  }
  std::vector<std::uint64_t> keys;
  keys.reserve(moved.size());
  for (const auto& m : moved) {
    keys.push_back(m.second);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

void NeighborList::widen(const SphereStore& spheres, const std::vector<Primitive>& primitives,
                         const std::vector<MeshWall>& meshes, const RangeTable& ranges,
                         const Grid& grid, double r_max, const std::vector<std::uint64_t>& fast) {
  const std::size_t n = spheres.size();
  const double half = 0.5 * skin_;
  allow2_.assign(n, 0.25 * skin_ * skin_);  // the expression of the plain bound, bit for bit
  mesh_allow_.assign(n, skin_);
  wide_.clear();
  if (fast.empty()) {
    return;
  }
  for (std::size_t s = 0; s < n; ++s) {
    if (std::binary_search(fast.begin(), fast.end(), spheres.key[s])) {
      wide_.push_back(static_cast<std::int32_t>(s));
    }
  }
  const auto count = static_cast<std::int64_t>(wide_.size());
  // Each fast sphere's bound is its own: any thread count gives the same bits.
#pragma omp parallel for schedule(static) if (static_cast <std::int64_t>(n) >= parallel_min_)
  for (std::int64_t k = 0; k < count; ++k) {
    const auto s = static_cast<std::size_t>(wide_[static_cast<std::size_t>(k)]);
    const double pairs = pair_clearance(spheres, ranges, grid, r_max, s);
    const double walls = wall_clearance(spheres, primitives, ranges, s, skin_);
    // Never below half the skin: the plain bound, which the gaps of the lists already allow.
    const double a = std::min(kFarAway, std::max(half, std::min(0.5 * pairs, walls)));
    allow2_[s] = a * a;
  }
  widen_meshes(spheres, meshes, ranges);
  stats_.widened += count;
}

void NeighborList::widen_meshes(const SphereStore& spheres, const std::vector<MeshWall>& meshes,
                                const RangeTable& ranges) {
  if (wide_.empty()) {
    return;
  }
  // Each active mesh's box now: the gap to it bounds the gap to each of its triangles.
  std::vector<std::pair<Vec3, Vec3>> boxes(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    Vec3 lo{kFarAway, kFarAway, kFarAway}, hi = -lo;
    for (const Vec3& v : meshes[m].vertices) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    boxes[m] = {lo, hi};
  }
  for (const std::int32_t si : wide_) {
    const auto s = static_cast<std::size_t>(si);
    const Vec3 x = spheres.position[s];
    double c = kFarAway;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      if (!meshes[m].active || meshes[m].vertices.empty()) {
        continue;
      }
      const auto& [lo, hi] = boxes[m];
      const Vec3 out{std::max({lo.x - x.x, 0.0, x.x - hi.x}),
                     std::max({lo.y - x.y, 0.0, x.y - hi.y}),
                     std::max({lo.z - x.z, 0.0, x.z - hi.z})};
      c = std::min(c,
                   norm(out) - spheres.radius[s] - ranges(spheres.material[s], meshes[m].material));
    }
    // A triangle not among the candidates was at least the skin away (build_mesh_walls).
    mesh_allow_[s] = std::max(skin_, c);
  }
}

}  // namespace clod
