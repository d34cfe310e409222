#pragma once
// Rolling resistance, MODELS.md section 2.
#include <algorithm>
#include <cmath>

#include "core/vec3.hpp"

namespace clod {

/// A body's angular velocity as direction and rate, computed once and shared by its contacts.
struct Spin {
  Vec3 direction;     ///< w / |w|, zero when w = 0
  double rate = 0.0;  ///< |w|, rad/s
};

inline Spin spin_of(const Vec3& w) {
  const double rate = norm(w);
  if (rate <= 0.0) return {};
  return {w * (1.0 / rate), rate};
}

/// Standard (EDEM, Ai et al. 2011 type A) rolling torque on one body:
/// tau = -mu_r |F_ne| R w / |w|, R the distance from the body's centre of mass to the contact
/// point, w the body's own absolute angular velocity. Zero when w = 0. With `limit_dt` > 0 the
/// torque is capped at I |w| / dt (the optional anti-chatter limiter; `inv_inertia` in
/// 1/(kg m^2)).
inline Vec3 rolling_standard(double mu_r, double fn_elastic, double lever, const Spin& spin,
                             double inv_inertia = 0.0, double limit_dt = 0.0) {
  if (spin.rate <= 0.0) return {};
  double magnitude = mu_r * fn_elastic * lever;
  if (limit_dt > 0.0) magnitude = std::min(magnitude, spin.rate / (inv_inertia * limit_dt));
  return spin.direction * (-magnitude);
}

}  // namespace clod
