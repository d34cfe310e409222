#pragma once
// Analytic wall primitives and their distance to a sphere centre. A plane is one-sided (its normal
// points to the particles); a rectangle (a face of a box) is two-sided with edges; a cylinder is
// the inside of its mantle; a rod is the outside of a cylinder's mantle (a solid core). Each
// primitive belongs to one geometry, whose loads it adds to.
#include <algorithm>
#include <cstdint>

#include "core/vec3.hpp"

namespace clod {

enum class PrimitiveKind : std::uint8_t { plane, rectangle, cylinder, rod };

struct Primitive {
  PrimitiveKind kind = PrimitiveKind::plane;
  Vec3 origin;        ///< plane: a point; rectangle: centre; cylinder: centre of the axis segment
  Vec3 normal;        ///< plane, rectangle: unit normal; cylinder, rod: unit axis
  Vec3 u, v;          ///< rectangle: unit in-plane axes (u x v = normal)
  double half_u = 0;  ///< m, rectangle half extent along u
  double half_v = 0;  ///< m, rectangle half extent along v
  double radius = 0;  ///< m, cylinder or rod radius
  double half_length = 0;     ///< m, cylinder or rod half length; <= 0 infinite
  std::int32_t geometry = 0;  ///< owning geometry
  std::int32_t material = 0;
  bool active = true;  ///< inside its geometry's activity window now (else no contacts)
};

/// The nearest point of a primitive to a sphere centre: `gap` is the distance from the centre to
/// the surface along `normal` (unit, from the wall towards the centre). `found` is false where the
/// primitive cannot touch the centre (behind a plane, outside a cylinder's mantle or inside a rod's
/// by more than `reach`, beyond a cylinder's or rod's end, on its axis).
struct WallDistance {
  bool found = false;
  Vec3 normal;
  double gap = 0.0;  ///< m
};

inline WallDistance wall_distance(const Primitive& p, const Vec3& x, double reach) {
  WallDistance out;
  switch (p.kind) {
    case PrimitiveKind::plane: {
      const double h = dot(x - p.origin, p.normal);
      if (h < -reach) {
        return out;
      }
      return {true, p.normal, h};
    }
    case PrimitiveKind::rectangle: {
      const Vec3 w = x - p.origin;
      const double s = std::clamp(dot(w, p.u), -p.half_u, p.half_u);
      const double t = std::clamp(dot(w, p.v), -p.half_v, p.half_v);
      const Vec3 d = w - s * p.u - t * p.v;
      const double dist = norm(d);
      if (dist > 1e-14) {
        return {true, d / dist, dist};
      }
      return {true, p.normal, 0.0};
    }
    case PrimitiveKind::cylinder:
    case PrimitiveKind::rod: {
      // The mantle: a pipe pushes towards the axis (gap = R - rho), a rod away from it
      // (gap = rho - R); the same geometry with the side's sign.
      const Vec3 w = x - p.origin;
      const double z = dot(w, p.normal);
      if (p.half_length > 0.0 && std::fabs(z) > p.half_length) {
        return out;
      }
      const Vec3 radial = w - z * p.normal;
      const double rho = norm(radial);
      const double side = p.kind == PrimitiveKind::rod ? 1.0 : -1.0;
      const double gap = side * (rho - p.radius);
      if (rho <= 0.0 || gap < -reach) {
        return out;  // on the axis, or far behind the mantle
      }
      return {true, radial * (side / rho), gap};
    }
  }
  return out;
}

/// Whether a sphere (centre x, radius r) may not be placed there: it overlaps the primitive, or
/// lies behind a one-sided wall (a plane) or inside a solid one (a rod).
inline bool blocks_placement(const Primitive& p, const Vec3& x, double r) {
  switch (p.kind) {
    case PrimitiveKind::plane:
      return dot(x - p.origin, p.normal) < r;
    case PrimitiveKind::rod: {
      const Vec3 w = x - p.origin;
      const double z = dot(w, p.normal);
      if (p.half_length > 0.0 && std::fabs(z) > p.half_length + r) {
        return false;
      }
      return norm(w - z * p.normal) - p.radius < r;
    }
    default: {
      const WallDistance wd = wall_distance(p, x, r);
      return wd.found && wd.gap < r;
    }
  }
}

}  // namespace clod
