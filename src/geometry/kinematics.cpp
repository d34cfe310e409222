#include "geometry/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace clod {
namespace {

/// Linear interpolation of the profile at t, held constant outside its span.
Vec3 profile_at(const std::vector<VelocityPoint>& p, double t) {
  if (t <= p.front().time) {
    return p.front().velocity;
  }
  if (t >= p.back().time) {
    return p.back().velocity;
  }
  const auto it = std::upper_bound(p.begin(), p.end(), t,
                                   [](double x, const VelocityPoint& q) { return x < q.time; });
  const VelocityPoint& b = *it;
  const VelocityPoint& a = *(it - 1);
  const double s = (t - a.time) / (b.time - a.time);
  return a.velocity + s * (b.velocity - a.velocity);
}

/// Integral of the profile's velocity over [t0, t1], t0 <= t1, exact (trapezoids on the
/// pieces, rectangles on the held ends).
Vec3 profile_integral(const std::vector<VelocityPoint>& p, double t0, double t1) {
  Vec3 sum;
  double a = t0;
  Vec3 va = profile_at(p, a);
  // The breakpoints strictly inside (t0, t1) split the interval into linear pieces.
  for (const VelocityPoint& q : p) {
    if (q.time <= a) {
      continue;
    }
    if (q.time >= t1) {
      break;
    }
    sum += 0.5 * (q.time - a) * (va + q.velocity);
    a = q.time;
    va = q.velocity;
  }
  sum += 0.5 * (t1 - a) * (va + profile_at(p, t1));
  return sum;
}

}  // namespace

Vec3 Translation::velocity_at(double t) const {
  if (t < start || t > end) {
    return {};
  }
  return profile.empty() ? velocity : profile_at(profile, t);
}

Vec3 Translation::displacement(double t) const {
  const double t1 = std::min(t, end);
  if (t1 <= start) {
    return {};
  }
  return profile.empty() ? velocity * (t1 - start) : profile_integral(profile, start, t1);
}

double Rotation::angle(double t) const {
  const double t1 = std::min(t, end);
  return t1 <= start ? 0.0 : omega * (t1 - start);
}

double Rotation::rate_at(double t) const { return (t < start || t > end) ? 0.0 : omega; }

Vec3 Kinematics::displacement(double t) const {
  Vec3 d;
  for (const Translation& tr : translations) {
    d += tr.displacement(t);
  }
  return d;
}

Vec3 Kinematics::translation_velocity(double t) const {
  Vec3 v;
  for (const Translation& tr : translations) {
    v += tr.velocity_at(t);
  }
  return v;
}

Vec3 Kinematics::angular_velocity(double t) const {
  return rotation ? rotation->rate_at(t) * rotation->axis : Vec3{};
}

Vec3 Kinematics::center(double t) const {
  return (rotation ? rotation->center : Vec3{}) + displacement(t);
}

Vec3 Kinematics::position(const Vec3& p0, double t) const {
  const Vec3 d = displacement(t);
  if (!rotation) {
    return p0 + d;
  }
  const Vec3& c0 = rotation->center;
  return c0 + d + rotate_about(p0 - c0, rotation->axis, rotation->angle(t));
}

Vec3 Kinematics::velocity(const Vec3& x, double t) const {
  Vec3 v = translation_velocity(t);
  if (rotation) {
    v += cross(angular_velocity(t), x - center(t));
  }
  return v;
}

Vec3 rotate_about(const Vec3& v, const Vec3& axis, double angle) {
  if (angle == 0.0) {
    return v;
  }
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * cross(axis, v) + (1.0 - c) * dot(axis, v) * axis;
}

}  // namespace clod
