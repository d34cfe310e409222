#include "geometry/shapes.hpp"

#include <cmath>
#include <numbers>

#include "geometry/kinematics.hpp"

namespace clod {
namespace {

/// Adds a grid of (nu + 1) x (nv + 1) points at origin + s u + t v, s, t in [0, 1], as
/// triangles counter-clockwise about u x v.
void add_grid(TriMesh& m, const Vec3& origin, const Vec3& u, const Vec3& v, int nu, int nv) {
  const auto base = static_cast<std::int32_t>(m.vertices.size());
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      m.vertices.push_back(origin + (static_cast<double>(i) / nu) * u +
                           (static_cast<double>(j) / nv) * v);
    }
  }
  auto id = [&](int i, int j) { return base + j * (nu + 1) + i; };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
}

double diagonal(const TriMesh& m) {
  const BoundingBox b = bounding_box(m);
  return b.empty ? 0.0 : norm(b.max - b.min);
}

}  // namespace

std::array<Vec3, 2> plane_axes(const Vec3& normal) {
  const Vec3 n = normalized(normal);
  const Vec3 ref = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(ref - dot(ref, n) * n);
  return {u, cross(n, u)};
}

TriMesh make_rectangle(const Vec3& center, const std::array<double, 2>& size, const Vec3& u,
                       const Vec3& v, int nu, int nv) {
  TriMesh m;
  add_grid(m, center - 0.5 * size[0] * u - 0.5 * size[1] * v, size[0] * u, size[1] * v, nu, nv);
  return m;
}

TriMesh make_box(const Vec3& lo, const Vec3& hi, bool open_top, int n) {
  TriMesh m;
  const Vec3 d = hi - lo;
  const Vec3 ex{d.x, 0, 0}, ey{0, d.y, 0}, ez{0, 0, d.z};
  // Each face spanned by (a, b) from a corner so that a x b points into the box.
  add_grid(m, lo, ex, ey, n, n);  // bottom, +z
  if (!open_top) {
    add_grid(m, lo + ez, ey, ex, n, n);  // top, -z
  }
  add_grid(m, lo, ey, ez, n, n);       // x = min, +x
  add_grid(m, lo + ex, ez, ey, n, n);  // x = max, -x
  add_grid(m, lo, ez, ex, n, n);       // y = min, +y
  add_grid(m, lo + ey, ex, ez, n, n);  // y = max, -y
  weld_vertices(m, 1e-12 * diagonal(m));
  return m;
}

TriMesh make_cylinder(const Vec3& center, const Vec3& axis, double radius, double length,
                      int segments, int rings) {
  const Vec3 a = normalized(axis);
  const auto [e1, e2] = plane_axes(a);
  TriMesh m;
  for (int j = 0; j <= rings; ++j) {
    const double z = length * (static_cast<double>(j) / rings - 0.5);
    for (int k = 0; k < segments; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / segments;
      m.vertices.push_back(center + z * a + radius * (std::cos(phi) * e1 + std::sin(phi) * e2));
    }
  }
  auto id = [&](int k, int j) { return j * segments + (k % segments); };
  for (int j = 0; j < rings; ++j) {
    for (int k = 0; k < segments; ++k) {
      // Counter-clockwise seen from the axis: the normals point inwards.
      m.triangles.push_back({id(k, j), id(k, j + 1), id(k + 1, j + 1)});
      m.triangles.push_back({id(k, j), id(k + 1, j + 1), id(k + 1, j)});
    }
  }
  return m;
}

TriMesh make_disk(const Vec3& center, const Vec3& normal, double radius, int segments) {
  const auto [u, v] = plane_axes(normal);
  TriMesh m;
  m.vertices.push_back(center);
  for (int k = 0; k < segments; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / segments;
    m.vertices.push_back(center + radius * (std::cos(phi) * u + std::sin(phi) * v));
  }
  for (int k = 0; k < segments; ++k) {
    m.triangles.push_back({0, 1 + k, 1 + (k + 1) % segments});
  }
  return m;
}

TriMesh make_cone(const Vec3& center, const Vec3& axis, double r0, double r1, double length,
                  int segments) {
  const Vec3 a = normalized(axis);
  const auto [e1, e2] = plane_axes(a);
  TriMesh m;
  for (int j = 0; j <= 1; ++j) {
    const double z = length * (j - 0.5), r = j == 0 ? r0 : r1;
    for (int k = 0; k < segments; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / segments;
      m.vertices.push_back(center + z * a + r * (std::cos(phi) * e1 + std::sin(phi) * e2));
    }
  }
  auto id = [&](int k, int j) { return j * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) {
    if (r0 > 0.0 || r1 > 0.0) {
      if (r1 > 0.0) {
        m.triangles.push_back({id(k, 0), id(k, 1), id(k + 1, 1)});
      }
      if (r0 > 0.0) {
        m.triangles.push_back({id(k, 0), id(k + 1, 1), id(k + 1, 0)});
      }
    }
  }
  weld_vertices(m, 1e-12 * diagonal(m));  // a tip (radius 0) becomes one vertex
  return m;
}

void transform_mesh(TriMesh& mesh, double scale, const Vec3& rot_deg, const Vec3& translate) {
  for (Vec3& p : mesh.vertices) {
    p = rotate_fixed_axes(scale * p, rot_deg) + translate;
  }
}

Vec3 rotate_fixed_axes(const Vec3& v, const Vec3& rot_deg) {
  const double k = std::numbers::pi / 180.0;
  Vec3 q = rotate_about(v, {1, 0, 0}, rot_deg.x * k);
  q = rotate_about(q, {0, 1, 0}, rot_deg.y * k);
  return rotate_about(q, {0, 0, 1}, rot_deg.z * k);
}

Quat fixed_axes_rotation(const Vec3& rot_deg) {
  const double k = std::numbers::pi / 180.0;
  const auto about = [](double angle, const Vec3& axis) {
    const double s = std::sin(0.5 * angle);
    return Quat{std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s};
  };
  return normalized(about(rot_deg.z * k, {0, 0, 1}) * about(rot_deg.y * k, {0, 1, 0}) *
                    about(rot_deg.x * k, {1, 0, 0}));
}

Vec3 surface_centroid(const TriMesh& mesh) {
  Vec3 sum;
  double area = 0.0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    const double a = 0.5 * norm(triangle_area_vector(mesh, i));
    sum += (a / 3.0) * (mesh.vertices[static_cast<std::size_t>(t[0])] +
                        mesh.vertices[static_cast<std::size_t>(t[1])] +
                        mesh.vertices[static_cast<std::size_t>(t[2])]);
    area += a;
  }
  return area > 0.0 ? sum / area : Vec3{};
}

}  // namespace clod
