// Self-intersection of a triangle mesh: candidate pairs from a uniform grid, exact-in-spirit
// triangle tests for each (geometry/triangle_intersection.hpp).
#include <algorithm>
#include <cmath>

#include "geometry/triangle_intersection.hpp"
#include "geometry/trimesh.hpp"

namespace clod {
namespace {

struct Box {
  Vec3 lo, hi;
};

bool boxes_overlap(const Box& a, const Box& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y &&
         a.lo.z <= b.hi.z && b.lo.z <= a.hi.z;
}

/// The uniform grid: a cell is about the mean triangle size, so a triangle covers a few cells and
/// a cell holds a few triangles; the cell count is kept below about 4 per triangle.
struct Grid {
  Vec3 origin;
  double cell = 1.0;
  std::int64_t nx = 1, ny = 1, nz = 1;

  std::int64_t clampi(double v, std::int64_t n) const {
    const auto i = static_cast<std::int64_t>(std::floor(v / cell));
    return std::clamp<std::int64_t>(i, 0, n - 1);
  }
  std::array<std::int64_t, 3> index(const Vec3& p) const {
    return {clampi(p.x - origin.x, nx), clampi(p.y - origin.y, ny), clampi(p.z - origin.z, nz)};
  }
  std::int64_t flat(const std::array<std::int64_t, 3>& i) const {
    return (i[2] * ny + i[1]) * nx + i[0];
  }
};

Grid make_grid(const std::vector<Box>& boxes) {
  Grid g;
  Box all = boxes.front();
  double size_sum = 0.0;
  for (const Box& b : boxes) {
    all.lo = {std::min(all.lo.x, b.lo.x), std::min(all.lo.y, b.lo.y), std::min(all.lo.z, b.lo.z)};
    all.hi = {std::max(all.hi.x, b.hi.x), std::max(all.hi.y, b.hi.y), std::max(all.hi.z, b.hi.z)};
    size_sum += std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z});
  }
  const Vec3 ext = all.hi - all.lo;
  const double diag = std::max({ext.x, ext.y, ext.z, 1e-300});
  g.origin = all.lo;
  g.cell = std::max(size_sum / static_cast<double>(boxes.size()), diag * 1e-6);
  const double max_cells = 4.0 * static_cast<double>(boxes.size()) + 64.0;
  for (;;) {
    g.nx = static_cast<std::int64_t>(ext.x / g.cell) + 1;
    g.ny = static_cast<std::int64_t>(ext.y / g.cell) + 1;
    g.nz = static_cast<std::int64_t>(ext.z / g.cell) + 1;
    if (static_cast<double>(g.nx) * static_cast<double>(g.ny) * static_cast<double>(g.nz) <=
        max_cells) {
      break;
    }
    g.cell *= 1.25;
  }
  return g;
}

bool usable(const TriMesh& mesh, std::size_t i) {
  const Triangle& t = mesh.triangles[i];
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
    return false;
  }
  return norm2(triangle_area_vector(mesh, i)) > 0.0;
}

/// Whether two triangles meet other than in their shared vertices or edge.
bool pair_intersects(const TriMesh& mesh, const Triangle& s, const Triangle& t) {
  int shared = 0;
  int si[3] = {-1, -1, -1};  // for each vertex of s, its position in t or -1
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      if (s[a] == t[b]) {
        si[a] = b;
        ++shared;
      }
    }
  }
  auto P = [&](std::int32_t v) -> const Vec3& {
    return mesh.vertices[static_cast<std::size_t>(v)];
  };
  if (shared == 0) {
    return triangles_touch(P(s[0]), P(s[1]), P(s[2]), P(t[0]), P(t[1]), P(t[2]));
  }
  if (shared >= 3) {
    return true;  // the same triangle twice
  }
  if (shared == 2) {
    int free_s = 0;
    while (si[free_s] >= 0) {
      ++free_s;
    }
    int free_t = 0;
    while (free_t == si[0] || free_t == si[1] || free_t == si[2]) {
      ++free_t;
    }
    const std::int32_t p = s[(free_s + 1) % 3], q = s[(free_s + 2) % 3];
    return triangles_fold_at_edge(P(p), P(q), P(s[free_s]), P(t[free_t]));
  }
  int vs = 0;
  while (si[vs] < 0) {
    ++vs;
  }
  const int vt = si[vs];
  return triangles_overlap_at_vertex(P(s[vs]), P(s[(vs + 1) % 3]), P(s[(vs + 2) % 3]),
                                     P(t[(vt + 1) % 3]), P(t[(vt + 2) % 3]));
}

}  // namespace

std::vector<IntersectingPair> self_intersections(const TriMesh& mesh, std::size_t max_pairs) {
  std::vector<IntersectingPair> found;
  const std::size_t n = mesh.triangles.size();
  std::vector<Box> boxes(n);
  std::vector<std::size_t> ids;
  ids.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(mesh, i)) {
      continue;
    }
    const Triangle& t = mesh.triangles[i];
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    boxes[i] = {{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})},
                {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})}};
    ids.push_back(i);
  }
  if (ids.size() < 2) {
    return found;
  }
  std::vector<Box> used_boxes;
  used_boxes.reserve(ids.size());
  for (std::size_t i : ids) {
    used_boxes.push_back(boxes[i]);
  }
  const Grid grid = make_grid(used_boxes);

  // Cells in compressed rows: count, prefix sum, fill.
  const auto cells = static_cast<std::size_t>(grid.nx * grid.ny * grid.nz);
  std::vector<std::uint32_t> start(cells + 1, 0);
  auto for_cells = [&](const Box& b, auto&& fn) {
    const auto lo = grid.index(b.lo), hi = grid.index(b.hi);
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
          fn(static_cast<std::size_t>(grid.flat({x, y, z})));
        }
      }
    }
  };
  for (std::size_t i : ids) {
    for_cells(boxes[i], [&](std::size_t c) { ++start[c + 1]; });
  }
  for (std::size_t c = 0; c < cells; ++c) {
    start[c + 1] += start[c];
  }
  std::vector<std::uint32_t> members(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i : ids) {
    for_cells(boxes[i], [&](std::size_t c) { members[fill[c]++] = static_cast<std::uint32_t>(i); });
  }

  for (std::size_t c = 0; c < cells; ++c) {
    for (std::uint32_t u = start[c]; u < start[c + 1]; ++u) {
      const std::size_t i = members[u];
      for (std::uint32_t w = u + 1; w < start[c + 1]; ++w) {
        const std::size_t j = members[w];
        if (!boxes_overlap(boxes[i], boxes[j])) {
          continue;
        }
        // Test each pair once: in the cell holding the lower corner of the boxes' overlap.
        const Vec3 corner{std::max(boxes[i].lo.x, boxes[j].lo.x),
                          std::max(boxes[i].lo.y, boxes[j].lo.y),
                          std::max(boxes[i].lo.z, boxes[j].lo.z)};
        if (static_cast<std::size_t>(grid.flat(grid.index(corner))) != c) {
          continue;
        }
        if (pair_intersects(mesh, mesh.triangles[i], mesh.triangles[j])) {
          found.push_back({std::min(i, j), std::max(i, j)});
          if (max_pairs > 0 && found.size() >= max_pairs) {
            return found;
          }
        }
      }
    }
  }
  return found;
}

}  // namespace clod
