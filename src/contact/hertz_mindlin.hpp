#pragma once
// Hertz-Mindlin (no slip) contact law, MODELS.md section 1, following EDEM's published definition:
// normal force 4/3 E* sqrt(R*) delta^{3/2}, damping -2 sqrt(5/6) beta sqrt(S m*) v, tangential
// spring S_t = 8 G* sqrt(R* delta) on the accumulated displacement xi, Coulomb cap on the elastic
// normal force. A pure function of the contact geometry, its parameters and its own history.
//
// The law is written once, as the small branch-free functions below (selects, no `if`), on plain
// doubles and Vec3: the batched force stage (engine/contact_batch.cpp) calls them on every row of
// a batch inside one vectorised loop, and the scalar `hertz_mindlin` is a thin wrapper over the
// same functions, so that its unit tests test the arithmetic the engine runs.
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/submodel.hpp"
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

/// The sub-models HertzMindlinParams holds, declared (contact/submodel.hpp): the Hertz normal
/// force with its viscoelastic damping keeps no history and needs only the plain columns; the
/// Mindlin tangential spring with its Coulomb cap owns the tangential history (kXix.. in and out).
struct HertzNormal {
  using Params = HertzMindlinParams;
  static constexpr SubmodelTraits traits{};
};
struct ViscoelasticDamping {
  using Params = HertzMindlinParams;
  static constexpr SubmodelTraits traits{};
};
struct MindlinTangential {
  using Params = HertzMindlinParams;
  static constexpr SubmodelTraits traits{kHistoryTangential, 3, 0};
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

/// The lower bound of the normal force: 0 with clamp_tension, else none (-inf), so that the clamp
/// is one max() and not a branch.
inline double tension_floor(bool clamp_tension) {
  return clamp_tension ? 0.0 : -std::numeric_limits<double>::infinity();
}

/// Relative velocity of i with respect to j at the contact point, v_i + w_i x l_i - v_j - w_j x l_j
/// with the levers l_i = -lever_i n and l_j = lever_j n on the line of centres: `dv` = v_i - v_j,
/// and the two spins enter as dv - (lever_i w_i + lever_j w_j) x n.
[[gnu::always_inline]] inline Vec3 contact_velocity(const Vec3& dv, const Vec3& wi, const Vec3& wj,
                                                    const Vec3& n, double lever_i, double lever_j) {
  return dv - cross(wi * lever_i + wj * lever_j, n);
}

/// A vector split into its part along the unit normal n and the rest (in the tangent plane).
struct NormalSplit {
  double normal;
  Vec3 tangential;
};

[[gnu::always_inline]] inline NormalSplit split_normal(const Vec3& v, const Vec3& n) {
  const double vn = dot(v, n);
  return {vn, v - vn * n};
}

/// A history vector (the tangential spring, the type C rolling spring) turned into the current
/// tangent plane keeping its length: it was built in the plane of an earlier normal. One that lies
/// along n has no tangential part left and is dropped.
[[gnu::always_inline]] inline Vec3 turned_into_tangent_plane(const Vec3& q, const Vec3& n) {
  const double q_len2 = norm2(q);
  const Vec3 p = q - dot(q, n) * n;
  const double p_len2 = norm2(p);
  // The guard keeps the division defined in the lanes that the select drops.
  const double scale = p_len2 > 0.0 ? std::sqrt(q_len2 / (p_len2 > 0.0 ? p_len2 : 1.0)) : 0.0;
  return p * scale;
}

/// Hertz's contact radius a = sqrt(R* delta) (m); JKR has its own (jkr_contact).
[[gnu::always_inline]] inline double hertz_contact_radius(double r_eff, double overlap) {
  return std::sqrt(r_eff * overlap);
}

/// The normal part of the contact, on the contact radius a.
struct NormalForce {
  double force;      ///< N, F_n along n (compression positive), damping and attraction included
  double elastic;    ///< N, the elastic repulsive part |F_ne| (caps friction and rolling)
  double stiffness;  ///< N/m, k_n = 4/3 E* a (type C rolling's k_r)
  double sqrt_sm;    ///< sqrt(S_n m*) (kg/s) with S_n = 2 E* a, for both dampers
};

/// Hertz normal force on the contact radius a: F_ne = 4/3 E* a delta_h, delta_h = a^2/R* (the
/// overlap itself for Hertz, `hertz_overlap`), less the JKR `attraction` (0 without cohesion),
/// less the damping on the normal velocity vn; not below `floor` (tension_floor).
[[gnu::always_inline]] inline NormalForce hertz_normal(double e_star, double damping, double floor,
                                                       double a, double hertz_overlap,
                                                       double attraction, double m_eff, double vn) {
  const double k_n = (4.0 / 3.0) * e_star * a;
  const double elastic = k_n * hertz_overlap;
  const double sqrt_sm = std::sqrt(2.0 * e_star * a * m_eff);
  const double force = std::max((elastic - attraction) - damping * sqrt_sm * vn, floor);
  return {force, elastic, k_n, sqrt_sm};
}

/// The tangential force and the spring after this step.
struct TangentialForce {
  Vec3 force;   ///< N, on body i
  Vec3 spring;  ///< m, xi
};

/// The tangential spring xi turned into the tangent plane and loaded by vt dt, its force
/// -S_t xi (S_t = 8 G* a) plus damping; beyond the Coulomb cap mu_s |F_ne| the force is put on
/// the cone, the spring reset to match it and there is no tangential damping (gross sliding).
[[gnu::always_inline]] inline TangentialForce hertz_tangential(
    double g_star, double friction, double damping, double tangential_ratio, double a,
    const NormalForce& normal, const Vec3& n, const Vec3& vt, double dt, const Vec3& xi) {
  const Vec3 z = turned_into_tangent_plane(xi, n) + vt * dt;
  const double s_t = 8.0 * g_star * a;
  const Vec3 trial = -s_t * z;
  const double ft_max = friction * normal.elastic;
  const double trial_len2 = norm2(trial);
  const bool sliding = trial_len2 > ft_max * ft_max;
  const double ratio = ft_max / std::sqrt(sliding ? trial_len2 : 1.0);
  const double damp_t = damping * tangential_ratio * normal.sqrt_sm;
  TangentialForce r;
  r.force = select(sliding, trial * ratio, trial - damp_t * vt);
  const double inv_st = -1.0 / (s_t > 0.0 ? s_t : 1.0);
  r.spring = select(sliding, r.force * inv_st, z);
  return r;
}

/// Evaluates the law and updates the tangential spring `xi` (m) in place.
inline ContactForce hertz_mindlin(const HertzMindlinParams& p, const ContactKinematics& k,
                                  double dt, Vec3& xi) {
  const double a = hertz_contact_radius(k.r_eff, k.overlap);
  const NormalSplit v = split_normal(k.velocity, k.normal);
  const NormalForce fn = hertz_normal(p.e_star, p.damping, tension_floor(p.clamp_tension), a,
                                      k.overlap, 0.0, k.m_eff, v.normal);
  const TangentialForce ft = hertz_tangential(p.g_star, p.friction, p.damping, p.tangential_ratio,
                                              a, fn, k.normal, v.tangential, dt, xi);
  xi = ft.spring;
  return {fn.force * k.normal + ft.force, fn.elastic};
}

/// Elastic strain energy stored in the normal Hertz spring, 8/15 E* sqrt(R*) delta^{5/2} (J).
inline double hertz_normal_energy(double e_star, double r_eff, double overlap) {
  return (8.0 / 15.0) * e_star * std::sqrt(r_eff * overlap) * overlap * overlap;
}

}  // namespace clod
