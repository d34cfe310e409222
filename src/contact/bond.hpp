#pragma once
// The parallel bond (MODELS.md section 4; Potyondy & Cundall 2004, Int. J. Rock Mech. 41:1329,
// eqs. 6-12; EDEM "Hertz-Mindlin with bonding"): a cemented disk of radius R_B between two
// spheres that carries a normal and a shear force and a twisting and a bending moment, built up
// incrementally from the relative motion at the contact point, and that breaks for good when its
// tensile or shear stress reaches the critical value, or when the two contact spheres part.
// Stateless: the state (forces, moments, the normal they live in) is the bond store's.
#include <cmath>
#include <cstdint>

#include "core/vec3.hpp"

namespace clod {

/// Why a bond ended (0 = it has not).
enum class BondEnd : std::uint8_t { intact = 0, tension = 1, shear = 2, separation = 3 };

/// One material pair's bond parameters, SI.
struct BondParams {
  double normal_stiffness = 0.0;        ///< S_n, N/m^3 (stiffness per unit area)
  double shear_stiffness = 0.0;         ///< S_t, N/m^3
  double critical_normal_stress = 0.0;  ///< sigma_c, Pa
  double critical_shear_stress = 0.0;   ///< tau_c, Pa
  double radius = 0.0;                  ///< R_B, m (absolute); 0 = radius_scale x min(R_i, R_j)
  double radius_scale = 1.0;            ///< lambda (EDEM V2 style)
  double contact_radius = 0.0;          ///< m, of each sphere; 0 = the physical radius
  bool break_on_separation = true;      ///< the bond ends when the contact spheres part
};

/// Cross-section of the bond disk: A = pi R^2, I = pi R^4 / 4, J = pi R^4 / 2.
struct BondSection {
  double radius = 0.0;
  double area = 0.0;
  double inertia = 0.0;  ///< second moment of area about a diameter (bending)
  double polar = 0.0;    ///< polar moment (twist)
};

inline BondSection bond_section(double radius) {
  const double r2 = radius * radius;
  return {radius, M_PI * r2, 0.25 * M_PI * r2 * r2, 0.5 * M_PI * r2 * r2};
}

/// The radius of a sphere's contact sphere, which must overlap its partner's for a bond to form
/// and to last (break_on_separation).
inline double bond_contact_radius(const BondParams& p, double radius) {
  return p.contact_radius > 0.0 ? p.contact_radius : radius;
}

inline double bond_radius(const BondParams& p, double ri, double rj) {
  return p.radius > 0.0 ? p.radius : p.radius_scale * std::fmin(ri, rj);
}

/// The stored loads of one bond, in the world frame; `normal` is the bond axis they were last
/// expressed for (unit, from j to i).
struct BondLoads {
  double fn = 0.0;  ///< N, normal force, compression positive
  Vec3 ft;          ///< N, shear force on i
  double mn = 0.0;  ///< N m, twisting moment on i about the normal
  Vec3 mt;          ///< N m, bending moment on i
  Vec3 normal;
};

/// The relative motion of the pair: n from j to i, the levers (distance of each centre to the
/// contact point, so l_i = -a n and l_j = c n), velocities and angular velocities of the centres.
struct BondKinematics {
  Vec3 normal;
  double lever_i = 0.0, lever_j = 0.0;
  Vec3 vi, vj, wi, wj;
};

/// The rotation that carries vectors lying in the plane normal to `from` into the plane normal to
/// `to` (unit vectors): the smallest rotation taking one onto the other (Rodrigues), then a turn
/// about `to` by the angle `twist`. This is how the shear force and bending moment follow the
/// bond as the pair rotates rigidly; lengths are kept.
/// kSmallTwist: the caller guarantees |twist| < 1e-2 (no cos/sin: the batched, vectorised loop;
/// rows with a larger twist are redone without it), giving the same bits as the general form.
template <bool kSmallTwist = false>
class BondFollow {
 public:
  BondFollow(const Vec3& from, const Vec3& to, double twist) : k_(cross(from, to)), to_(to) {
    // Rodrigues with k = from x to unnormalised: R v = c v + k x v + k (k.v) / (1 + c), exact for
    // unit vectors (|k|^2 = 1 - c^2) and free of square roots; the bond turns by far less than
    // pi in a step, so 1 + c > 0.
    c_ = dot(from, to);
    inv_ = 1.0 / (1.0 + c_);
    // The twist of a step is tiny: Taylor series of cos and sin, exact in double below 1e-2
    // (the first omitted terms are below 3e-18 of the result).
    const double t2 = twist * twist;
    if (kSmallTwist || std::fabs(twist) < 1e-2) {
      ct_ = 1.0 - t2 * (0.5 - t2 * (1.0 / 24.0 - t2 * (1.0 / 720.0)));
      st_ = twist * (1.0 - t2 * (1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 * (1.0 / 5040.0))));
    } else {
      ct_ = std::cos(twist);
      st_ = std::sin(twist);
    }
  }
  Vec3 operator()(const Vec3& v) const {
    const Vec3 r = v * c_ + cross(k_, v) + k_ * (dot(k_, v) * inv_);
    return r * ct_ + cross(to_, r) * st_ + to_ * (dot(to_, r) * (1.0 - ct_));
  }

 private:
  Vec3 k_, to_;
  double c_ = 1.0, inv_ = 0.5, ct_ = 1.0, st_ = 0.0;
};

inline Vec3 follow_bond(const Vec3& v, const Vec3& from, const Vec3& to, double twist) {
  return BondFollow<>(from, to, twist)(v);
}

/// The twist of one step, 0.5 (w_i + w_j).n dt: BondFollow's turn about the new normal.
inline double bond_twist(const Vec3& wi, const Vec3& wj, const Vec3& n, double dt) {
  return 0.5 * dot(wi + wj, n) * dt;
}

/// Result of one bond update: the force on i (-F on j), the moments about each centre, and the
/// stresses of the breakage criteria.
struct BondResult {
  Vec3 force;          ///< N on i, applied at the contact point
  Vec3 torque_i;       ///< N m on i about its centre (bond moment plus lever x force)
  Vec3 torque_j;       ///< N m on j about its centre
  double sigma = 0.0;  ///< Pa, -F_n/A + |M_t| R_B / I
  double tau = 0.0;    ///< Pa, |F_t|/A + |M_n| R_B / J
};

/// Advances the loads of one bond by one step of length dt (Potyondy & Cundall 2004 eq. 6-9) and
/// returns the forces and stresses for the new state. The relative velocity at the contact point
/// includes the rotation of both spheres (v_i + w_i x l_i - v_j - w_j x l_j): without it a bent
/// chain is too soft.
/// kSmallTwist: see BondFollow (|bond_twist| < 1e-2 guaranteed by the caller).
template <bool kSmallTwist = false>
[[gnu::always_inline]] inline BondResult bond_update(const BondParams& p, const BondSection& s,
                                                     const BondKinematics& k, double dt,
                                                     BondLoads& loads) {
  const Vec3 n = k.normal;
  // The stored shear force and bending moment turn with the bond: the axis change plus the mean
  // spin of the pair about the axis over the step.
  const double twist = bond_twist(k.wi, k.wj, n, dt);
  const BondFollow<kSmallTwist> follow(loads.normal, n, twist);
  loads.ft = follow(loads.ft);
  loads.mt = follow(loads.mt);
  // Keep them exactly in the new tangent plane (round-off).
  loads.ft -= n * dot(loads.ft, n);
  loads.mt -= n * dot(loads.mt, n);
  loads.normal = n;

  const Vec3 v = (k.vi + cross(k.wi, -k.lever_i * n)) - (k.vj + cross(k.wj, k.lever_j * n));
  const double vn = dot(v, n);
  const Vec3 vt = v - n * vn;
  const Vec3 w = k.wi - k.wj;
  const double wn = dot(w, n);
  const Vec3 wt = w - n * wn;

  loads.fn -= p.normal_stiffness * s.area * vn * dt;
  loads.ft -= vt * (p.shear_stiffness * s.area * dt);
  loads.mn -= p.shear_stiffness * s.polar * wn * dt;
  loads.mt -= wt * (p.normal_stiffness * s.inertia * dt);

  BondResult r;
  r.force = n * loads.fn + loads.ft;
  const Vec3 moment = n * loads.mn + loads.mt;
  const Vec3 nxf = cross(n, r.force);
  // l_i x F = -a (n x F) on i; l_j x (-F) = -c (n x F) on j; the bond moment is equal and opposite.
  r.torque_i = moment - nxf * k.lever_i;
  r.torque_j = -moment - nxf * k.lever_j;
  r.sigma = -loads.fn / s.area + norm(loads.mt) * s.radius / s.inertia;
  r.tau = norm(loads.ft) / s.area + std::fabs(loads.mn) * s.radius / s.polar;
  return r;
}

/// The breakage criteria (MODELS.md section 4): tension first, then shear.
inline BondEnd bond_breakage(const BondParams& p, const BondResult& r) {
  if (r.sigma >= p.critical_normal_stress) {
    return BondEnd::tension;
  }
  if (r.tau >= p.critical_shear_stress) {
    return BondEnd::shear;
  }
  return BondEnd::intact;
}

/// Stiffnesses, strengths and the stable time step of one bonded pair of equal spheres of
/// radius r and density rho (for `clod check`).
struct BondReport {
  BondSection section;
  double k_n = 0.0, k_t = 0.0;      ///< N/m: S_n A, S_t A
  double k_b = 0.0, k_twist = 0.0;  ///< N m/rad: S_n I, S_t J
  double tensile_force = 0.0;       ///< N: sigma_c A (pure tension)
  double shear_force = 0.0;         ///< N: tau_c A (pure shear)
  double bending_moment = 0.0;      ///< N m: sigma_c I / R_B
  double twisting_moment = 0.0;     ///< N m: tau_c J / R_B
  double critical_step = 0.0;       ///< s: 2 / omega_max of the pair
};

/// The pair's highest natural frequency is the largest of its four uncoupled modes for two equal
/// spheres (mass m, I = 0.4 m r^2, lever r): axial 2 k_n / m, shear with rotation
/// 2 k_t (1/m + r^2/I) = 7 k_t / m, bending 2 k_b / I, twist 2 k_twist / I; central differences
/// are stable for omega dt < 2. A sphere with z bonds is stiffer: divide by about sqrt(z).
inline BondReport bond_report(const BondParams& p, double r, double density) {
  BondReport rep;
  rep.section = bond_section(bond_radius(p, r, r));
  const BondSection& s = rep.section;
  rep.k_n = p.normal_stiffness * s.area;
  rep.k_t = p.shear_stiffness * s.area;
  rep.k_b = p.normal_stiffness * s.inertia;
  rep.k_twist = p.shear_stiffness * s.polar;
  rep.tensile_force = p.critical_normal_stress * s.area;
  rep.shear_force = p.critical_shear_stress * s.area;
  rep.bending_moment = p.critical_normal_stress * s.inertia / s.radius;
  rep.twisting_moment = p.critical_shear_stress * s.polar / s.radius;
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r, inertia = 0.4 * m * r * r;
  const double w2 =
      std::fmax(std::fmax(2.0 * rep.k_n / m, 2.0 * rep.k_t * (1.0 / m + r * r / inertia)),
                std::fmax(2.0 * rep.k_b / inertia, 2.0 * rep.k_twist / inertia));
  rep.critical_step = 2.0 / std::sqrt(w2);
  return rep;
}

}  // namespace clod
