#pragma once
// Unit quaternion for body orientation (body frame -> world frame), w first.
#include <cmath>

#include "core/vec3.hpp"

namespace clod {

struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
  constexpr bool operator==(const Quat&) const = default;
};

/// dst = q, one component at a time (for the reason of store3, core/vec3.hpp).
constexpr void store4(Quat& dst, const Quat& q) {
  dst.w = q.w;
  dst.x = q.x;
  dst.y = q.y;
  dst.z = q.z;
}

constexpr Quat operator*(const Quat& a, const Quat& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
constexpr Quat conj(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }

inline Quat normalized(const Quat& q) {
  const double inv = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}

/// Rotates v from the body frame to the world frame.
constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u the vector part.
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
/// Rotates v from the world frame to the body frame.
constexpr Vec3 rotate_inverse(const Quat& q, const Vec3& v) { return rotate(conj(q), v); }

/// Below this |phi|^2 the Taylor series of from_small_rotation_vector is exact to round-off.
inline constexpr double kSmallRotation2 = 1e-4;

/// The rotation by a small vector phi, |phi|^2 = a2 < kSmallRotation2: the Taylor series of
/// cos(a/2) and sin(a/2)/a (error below 1e-16), with no square root or transcendental call, and
/// no branch (the clumps' vectorised drift calls it for every body of a block).
constexpr Quat from_small_rotation_vector(const Vec3& phi, double a2) {
  const double c = 1.0 - a2 / 8.0 + a2 * a2 / 384.0;
  const double s = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;
  return {c, phi.x * s, phi.y * s, phi.z * s};
}

/// The rotation by the vector phi (axis phi/|phi|, angle |phi|), the exact exponential map;
/// small angles by the series.
inline Quat from_rotation_vector(const Vec3& phi) {
  const double a2 = norm2(phi);
  if (a2 < kSmallRotation2) {
    return from_small_rotation_vector(phi, a2);
  }
  const double angle = std::sqrt(a2);
  const double half = 0.5 * angle;
  const double s = std::sin(half) / angle;
  return {std::cos(half), phi.x * s, phi.y * s, phi.z * s};
}

}  // namespace clod
