#pragma once
// Hertz-Mindlin (no slip) contact law, MODELS.md section 1, following EDEM's published definition:
// normal force 4/3 E* sqrt(R*) delta^{3/2}, damping -2 sqrt(5/6) beta sqrt(S m*) v, tangential
// spring S_t = 8 G* sqrt(R* delta) on the accumulated displacement xi, Coulomb cap on the elastic
// normal force. A pure function of the contact geometry, its parameters and its own history.
#include <cmath>

#include "core/vec3.hpp"

namespace clod {

struct HertzMindlinParams {
  double e_star = 0.0;   ///< Pa, effective Young's modulus E*
  double g_star = 0.0;   ///< Pa, effective shear modulus G*
  double damping = 0.0;  ///< -2 sqrt(5/6) beta >= 0, beta = ln e / sqrt(ln^2 e + pi^2)
  double tangential_ratio =
      0.0;                ///< sqrt(S_t / S_n) = sqrt(4 G* / E*), so sqrt(S_t m*) is one multiply
  double friction = 0.0;  ///< mu_s
  bool clamp_tension = false;  ///< forbid F_n < 0
};

/// The kinematics of one contact, as the law sees it.
struct ContactKinematics {
  Vec3 normal;     ///< unit, from body j to body i
  double overlap;  ///< m, > 0 in contact
  double r_eff;    ///< m, R*
  double m_eff;    ///< kg, m* of the whole bodies
  Vec3 velocity;   ///< m/s, relative velocity of i with respect to j at the contact point
};

struct ContactForce {
  Vec3 force;                   ///< N, on body i (body j gets the opposite)
  double normal_elastic = 0.0;  ///< N, |F_ne|, used by friction-like sub-models (rolling)
};

/// EDEM's damping factor -2 sqrt(5/6) beta from the restitution coefficient e (0 < e <= 1).
inline double hertz_mindlin_damping(double restitution) {
  const double ln_e = std::log(restitution);
  const double beta = ln_e / std::sqrt(ln_e * ln_e + M_PI * M_PI);
  return -2.0 * std::sqrt(5.0 / 6.0) * beta;
}

/// Evaluates the law and updates the tangential spring `xi` (m) in place.
inline ContactForce hertz_mindlin(const HertzMindlinParams& p, const ContactKinematics& k,
                                  double dt, Vec3& xi) {
  const Vec3& n = k.normal;
  const double root = std::sqrt(k.r_eff * k.overlap);  // sqrt(R* delta)
  const double fn_elastic = (4.0 / 3.0) * p.e_star * root * k.overlap;
  const double s_n = 2.0 * p.e_star * root;
  const double sqrt_sm = std::sqrt(s_n * k.m_eff);
  const double vn = dot(k.velocity, n);
  double fn = fn_elastic - p.damping * sqrt_sm * vn;
  if (p.clamp_tension && fn < 0.0) {
    fn = 0.0;
  }

  // Tangential: rotate the spring into the current tangent plane keeping its length, then add
  // this step's tangential displacement.
  const Vec3 vt = k.velocity - vn * n;
  const double xi_len2 = norm2(xi);
  if (xi_len2 > 0.0) {
    const Vec3 projected = xi - dot(xi, n) * n;
    const double proj_len2 = norm2(projected);
    xi = proj_len2 > 0.0 ? projected * std::sqrt(xi_len2 / proj_len2) : Vec3{};
  }
  xi += vt * dt;
  const double s_t = 8.0 * p.g_star * root;
  const Vec3 ft_elastic = -s_t * xi;
  const double ft_max = p.friction * fn_elastic;
  const double ft_len2 = norm2(ft_elastic);
  Vec3 ft;
  if (ft_len2 > ft_max * ft_max) {
    // Gross sliding: force on the Coulomb cone, spring reset to match it, no tangential damping.
    ft = ft_elastic * (ft_max / std::sqrt(ft_len2));
    xi = ft * (-1.0 / s_t);
  } else {
    ft = ft_elastic - (p.damping * p.tangential_ratio * sqrt_sm) * vt;
  }
  return {fn * n + ft, fn_elastic};
}

/// Elastic strain energy stored in the normal Hertz spring, 8/15 E* sqrt(R*) delta^{5/2} (J).
inline double hertz_normal_energy(double e_star, double r_eff, double overlap) {
  return (8.0 / 15.0) * e_star * std::sqrt(r_eff * overlap) * overlap * overlap;
}

}  // namespace clod
