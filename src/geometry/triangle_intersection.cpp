#include "geometry/triangle_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

namespace clod {
namespace {

/// Relative tolerance (L a local length): a point closer than kRel * L to a plane lies in it, and
/// |orient2d| below kRel * L^2 is "on the line". Double rounding is about 1e-16 of these.
constexpr double kRel = 1e-12;

struct P2 {
  double x, y;
};

double orient2d(const P2& a, const P2& b, const P2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

int sign_with(double v, double eps) { return v > eps ? 1 : (v < -eps ? -1 : 0); }

/// Projects onto the coordinate plane that the normal n is most perpendicular to.
struct Projector {
  int drop = 0;
  explicit Projector(const Vec3& n) {
    const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    drop = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
  }
  P2 operator()(const Vec3& p) const {
    if (drop == 0) {
      return {p.y, p.z};
    }
    if (drop == 1) {
      return {p.z, p.x};
    }
    return {p.x, p.y};
  }
};

double length_scale(std::initializer_list<Vec3> pts) {
  Vec3 lo = *pts.begin(), hi = *pts.begin();
  for (const Vec3& p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

bool segments_touch_2d(const P2& p, const P2& q, const P2& a, const P2& b, double eps) {
  const int o1 = sign_with(orient2d(p, q, a), eps), o2 = sign_with(orient2d(p, q, b), eps);
  const int o3 = sign_with(orient2d(a, b, p), eps), o4 = sign_with(orient2d(a, b, q), eps);
  if (o1 * o2 > 0 || o3 * o4 > 0) {
    return false;
  }
  if (o1 == 0 && o2 == 0) {  // collinear: overlap of the projections on the longer axis
    const bool use_x =
        std::fabs(q.x - p.x) + std::fabs(b.x - a.x) >= std::fabs(q.y - p.y) + std::fabs(b.y - a.y);
    const double p0 = use_x ? p.x : p.y, p1 = use_x ? q.x : q.y;
    const double a0 = use_x ? a.x : a.y, a1 = use_x ? b.x : b.y;
    return std::max(std::min(p0, p1), std::min(a0, a1)) <=
           std::min(std::max(p0, p1), std::max(a0, a1));
  }
  return true;
}

bool point_in_triangle_2d(const P2& p, const P2& a, const P2& b, const P2& c, double eps) {
  const int s1 = sign_with(orient2d(a, b, p), eps), s2 = sign_with(orient2d(b, c, p), eps);
  const int s3 = sign_with(orient2d(c, a, p), eps);
  const bool has_neg = s1 < 0 || s2 < 0 || s3<0, has_pos = s1> 0 || s2 > 0 || s3 > 0;
  return !(has_neg && has_pos);
}

bool segment_touches_triangle_2d(const P2& p, const P2& q, const P2& a, const P2& b, const P2& c,
                                 double eps) {
  return point_in_triangle_2d(p, a, b, c, eps) || point_in_triangle_2d(q, a, b, c, eps) ||
         segments_touch_2d(p, q, a, b, eps) || segments_touch_2d(p, q, b, c, eps) ||
         segments_touch_2d(p, q, c, a, eps);
}

bool coplanar_triangles_touch(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                              const Vec3& b1, const Vec3& b2, double eps2) {
  const Projector proj(cross(a1 - a0, a2 - a0));
  const std::array<P2, 3> a{proj(a0), proj(a1), proj(a2)}, b{proj(b0), proj(b1), proj(b2)};
  for (int i = 0; i < 3; ++i) {
    if (point_in_triangle_2d(a[i], b[0], b[1], b[2], eps2)) {
      return true;
    }
    if (point_in_triangle_2d(b[i], a[0], a[1], a[2], eps2)) {
      return true;
    }
    for (int j = 0; j < 3; ++j) {
      if (segments_touch_2d(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3], eps2)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

bool segment_touches_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                              const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double nn = norm(n);
  if (nn == 0.0) {
    return false;  // a degenerate triangle has no interior to touch
  }
  const double L = length_scale({p, q, a, b, c});
  // Signed distances to the plane, decided with a tolerance on the distance itself: volumes
  // (orient3d) of thin, nearly coplanar configurations are tiny even far from contact.
  const double tol = kRel * L;
  const double dp = dot(p - a, n) / nn, dq = dot(q - a, n) / nn;
  if ((dp > tol && dq > tol) || (dp < -tol && dq < -tol)) {
    return false;
  }
  const Projector proj(n);
  const double eps2 = kRel * L * L;
  if (std::fabs(dp) <= tol && std::fabs(dq) <= tol) {
    return segment_touches_triangle_2d(proj(p), proj(q), proj(a), proj(b), proj(c), eps2);
  }
  // The segment crosses the plane once: is that point in the triangle?
  const Vec3 x =
      std::fabs(dp) <= tol ? p : (std::fabs(dq) <= tol ? q : p + (dp / (dp - dq)) * (q - p));
  return point_in_triangle_2d(proj(x), proj(a), proj(b), proj(c), eps2);
}

bool triangles_touch(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0, const Vec3& b1,
                     const Vec3& b2) {
  const double L = length_scale({a0, a1, a2, b0, b1, b2});
  const double tol = kRel * L;
  auto separated = [tol](const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& q0,
                         const Vec3& q1, const Vec3& q2, bool& coplanar) {
    const Vec3 n = cross(p1 - p0, p2 - p0);
    const double nn = norm(n);
    coplanar = false;
    if (nn == 0.0) {
      return true;  // degenerate: nothing to touch
    }
    const double d0 = dot(q0 - p0, n) / nn, d1 = dot(q1 - p0, n) / nn, d2 = dot(q2 - p0, n) / nn;
    coplanar = std::fabs(d0) <= tol && std::fabs(d1) <= tol && std::fabs(d2) <= tol;
    return (d0 > tol && d1 > tol && d2 > tol) || (d0 < -tol && d1 < -tol && d2 < -tol);
  };
  bool coplanar = false, unused = false;
  if (separated(a0, a1, a2, b0, b1, b2, coplanar)) {
    return false;
  }
  if (coplanar) {
    return coplanar_triangles_touch(a0, a1, a2, b0, b1, b2, kRel * L * L);
  }
  if (separated(b0, b1, b2, a0, a1, a2, unused)) {
    return false;
  }
  // Two non-coplanar triangles meet in a segment whose ends lie on edges of one or the other.
  return segment_touches_triangle(a0, a1, b0, b1, b2) ||
         segment_touches_triangle(a1, a2, b0, b1, b2) ||
         segment_touches_triangle(a2, a0, b0, b1, b2) ||
         segment_touches_triangle(b0, b1, a0, a1, a2) ||
         segment_touches_triangle(b1, b2, a0, a1, a2) ||
         segment_touches_triangle(b2, b0, a0, a1, a2);
}

bool triangles_overlap_at_vertex(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c,
                                 const Vec3& d) {
  // The common part of two convex triangles is convex and contains v; if it is more than v, it
  // reaches the boundary of one of them away from v, i.e. it touches an opposite edge.
  return segment_touches_triangle(a, b, v, c, d) || segment_touches_triangle(c, d, v, a, b);
}

bool triangles_fold_at_edge(const Vec3& p, const Vec3& q, const Vec3& c, const Vec3& d) {
  const Vec3 e = q - p;
  const Vec3 n1 = cross(e, c - p), n2 = cross(e, d - p);
  const double l1 = norm(n1), l2 = norm(n2);
  if (l1 == 0.0 || l2 == 0.0) {
    return true;  // a degenerate neighbour overlaps its edge
  }
  // Coplanar within the tolerance when the sine of the dihedral angle is tiny, and folded when
  // both normals of (e, c - p) and (e, d - p) point the same way (c and d on one side of pq).
  const double sin_dihedral = norm(cross(n1, n2)) / (l1 * l2);
  return sin_dihedral <= 1e-10 && dot(n1, n2) > 0.0;
}

}  // namespace clod
