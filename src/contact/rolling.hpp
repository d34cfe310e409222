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
  if (rate <= 0.0) {
    return {};
  }
  return {w * (1.0 / rate), rate};
}

/// Standard (EDEM, Ai et al. 2011 type A) rolling torque on one body:
/// tau = -mu_r |F_ne| R w / |w|, R the distance from the body's centre of mass to the contact
/// point, w the body's own absolute angular velocity. Zero when w = 0. With `limit_dt` > 0 the
/// torque is capped at I |w| / dt (the optional anti-chatter limiter; `inv_inertia` in
/// 1/(kg m^2)).
inline Vec3 rolling_standard(double mu_r, double fn_elastic, double lever, const Spin& spin,
                             double inv_inertia = 0.0, double limit_dt = 0.0) {
  if (spin.rate <= 0.0) {
    return {};
  }
  double magnitude = mu_r * fn_elastic * lever;
  if (limit_dt > 0.0) {
    magnitude = std::min(magnitude, spin.rate / (inv_inertia * limit_dt));
  }
  return spin.direction * (-magnitude);
}

/// Type C (elastic-plastic spring-dashpot, EPSD; Ai et al. 2011) rolling resistance, MODELS.md
/// section 2: the spring M_k (N m, history in the orientation i -> j) is turned into the current
/// tangent plane keeping its length, then loaded by -k_r w_r dt with w_r = w_i - w_j less its
/// component along n, k_r = 2.25 k_n mu_r^2 R*^2; capped at mu_r R* F_n (then no dashpot), else a
/// dashpot -eta 2 sqrt(I_r k_r) w_r is added. Returns the torque on body i (body j gets the
/// opposite). `k_n` (N/m) is 4/3 E* sqrt(R* delta) (JKR: 4/3 E* a); `fn` (N) the normal force of
/// the cap, the elastic repulsive part as for sliding friction; `i_r` (kg m^2) is
/// [1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)]^-1.
inline Vec3 rolling_epsd(double mu_r, double eta, double k_n, double r_eff, double fn, double i_r,
                         const Vec3& n, const Vec3& w_rel, double dt, Vec3& spring) {
  const Vec3 w_r = w_rel - dot(w_rel, n) * n;
  const double len2 = norm2(spring);
  if (len2 > 0.0) {
    const Vec3 projected = spring - dot(spring, n) * n;
    const double proj2 = norm2(projected);
    spring = proj2 > 0.0 ? projected * std::sqrt(len2 / proj2) : Vec3{};
  }
  const double k_r = 2.25 * k_n * mu_r * mu_r * r_eff * r_eff;
  spring -= k_r * dt * w_r;
  const double cap = mu_r * r_eff * fn;
  const double m2 = norm2(spring);
  if (m2 > cap * cap) {
    spring = spring * (cap / std::sqrt(m2));
    return spring;
  }
  return spring - (eta * 2.0 * std::sqrt(i_r * k_r)) * w_r;
}

}  // namespace clod
