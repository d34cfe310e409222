#pragma once
// Small closed meshes with known volume, area and topology for the geometry tests.
#include <cmath>
#include <numbers>

#include "geometry/trimesh.hpp"

namespace clod::test {

/// Axis-aligned box [lo, hi], outward normals, 8 vertices and 12 triangles.
inline TriMesh box_mesh(Vec3 lo, Vec3 hi) {
  TriMesh m;
  for (int k = 0; k < 8; ++k) {
    m.vertices.push_back({(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z});
  }
  // Each face as a quad (a, b, c, d) counter-clockwise from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

/// Torus around the z axis: tube centre radius R, tube radius r, n x m quads.
inline TriMesh torus_mesh(double R, double r, int n, int m) {
  TriMesh t;
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * std::numbers::pi * i / n;
    for (int j = 0; j < m; ++j) {
      const double v = 2.0 * std::numbers::pi * j / m;
      t.vertices.push_back({(R + r * std::cos(v)) * std::cos(u),
                            (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  }
  auto id = [&](int i, int j) {
    return static_cast<std::int32_t>(((i + n) % n) * m + (j + m) % m);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      t.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return t;
}

/// Appends b to a (no welding).
inline void append(TriMesh& a, const TriMesh& b) {
  const auto base = static_cast<std::int32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Triangle t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

/// The triangle soup of a mesh: every triangle with its own three vertices.
inline TriMesh soup(const TriMesh& m) {
  TriMesh s;
  for (const Triangle& t : m.triangles) {
    const auto base = static_cast<std::int32_t>(s.vertices.size());
    for (std::int32_t v : t) s.vertices.push_back(m.vertices[static_cast<std::size_t>(v)]);
    s.triangles.push_back({base, base + 1, base + 2});
  }
  return s;
}

}  // namespace clod::test
