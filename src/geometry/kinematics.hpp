#pragma once
// Prescribed rigid motion of a geometry (MODELS.md section 7): translations, then at most one
// rotation about an axis through a centre that travels with the translation. A point p0 of the
// geometry at t = 0 is at  x(t) = c0 + D(t) + R(theta(t)) (p0 - c0)  and moves with
// v(t) = D'(t) + w(t) x (x(t) - c0 - D(t)). Every term has a closed form (no time stepping), so
// positions do not drift.
#include <limits>
#include <optional>
#include <vector>

#include "core/vec3.hpp"

namespace clod {

/// One point of a piecewise-linear velocity profile.
struct VelocityPoint {
  double time = 0.0;  ///< s
  Vec3 velocity;      ///< m/s
};

/// Translation with a constant `velocity`, or, when `profile` is not empty, a velocity linear
/// between its points (held at the first value before the first point, at the last after the
/// last). Active for start <= t <= end; zero velocity outside the window.
struct Translation {
  Vec3 velocity;                                         ///< m/s
  std::vector<VelocityPoint> profile;                    ///< times increasing
  double start = 0.0;                                    ///< s
  double end = std::numeric_limits<double>::infinity();  ///< s
  Vec3 velocity_at(double t) const;
  /// Displacement from t = 0 to t (exact integral of the piecewise-linear velocity).
  Vec3 displacement(double t) const;
};

/// Rotation at a constant rate about `axis` (unit) through `center` (its position at t = 0),
/// active for start <= t <= end.
struct Rotation {
  Vec3 axis{0, 0, 1};
  Vec3 center;
  double omega = 0.0;  ///< rad/s, right-handed about axis
  double start = 0.0;
  double end = std::numeric_limits<double>::infinity();
  double angle(double t) const;    ///< rad turned since t = 0
  double rate_at(double t) const;  ///< rad/s at t
};

/// The full motion of one geometry. Empty = at rest.
struct Kinematics {
  std::vector<Translation> translations;
  std::optional<Rotation> rotation;

  bool moves() const { return !translations.empty() || rotation.has_value(); }
  Vec3 displacement(double t) const;  ///< sum of the translations, m
  Vec3 translation_velocity(double t) const;
  Vec3 angular_velocity(double t) const;  ///< rad/s (0 without rotation)
  /// The rotation centre at time t (its t = 0 position plus the translation).
  Vec3 center(double t) const;
  /// Where the point that was at p0 at t = 0 is at time t.
  Vec3 position(const Vec3& p0, double t) const;
  /// Velocity of the geometry's material point that is at x at time t.
  Vec3 velocity(const Vec3& x, double t) const;
  /// The point that was at p0 at t = 0 moved to t, with its velocity.
  Vec3 point_velocity(const Vec3& p0, double t) const { return velocity(position(p0, t), t); }
};

/// Rodrigues' rotation of v by `angle` about the unit `axis`.
Vec3 rotate_about(const Vec3& v, const Vec3& axis, double angle);

}  // namespace clod
