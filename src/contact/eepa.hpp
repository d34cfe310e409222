#pragma once
// The Edinburgh Elasto-Plastic Adhesion (EEPA) normal contact (Morrissey 2013, PhD thesis,
// Edinburgh; Thakur et al. 2014, Granular Matter 16:383-400; EDEM's "Edinburgh Elasto-Plastic
// Adhesion"; LIGGGHTS 3.8 `model edinburgh`), docs/contact-models.md. With the overlap delta, the
// largest overlap of the contact so far delta_max (its one history value) and
//   k1 = 4/3 E* R*^{2-n}          loading (virgin) stiffness; Hertz's 4/3 E* sqrt(R*) at n = 3/2
//   k2 = k1 / (1 - lambda_p)      unloading / reloading stiffness, lambda_p the plasticity ratio
//   delta_p^n = lambda_p delta_max^n   the plastic overlap: where the unloading branch is zero
// the hysteretic force (compression positive) is
//   F_h = -f0 + max(min(k1 delta^n, k2 (delta^n - delta_p^n)), -k_adh delta^chi)
// the min picks the loading branch beyond delta_max and the unloading branch below it (they meet
// at delta_max), the max the adhesive branch once the unloading branch falls below it; f0 >= 0 is
// the constant pull-off force. The adhesive stiffness follows from the surface energy gamma:
//   f_min = min(3/2 pi gamma a_p, k2 delta_p^n / 2),  a_p^2 = 2 R* delta_p (the contact circle of
//   the plastic overlap), delta_min^n = delta_p^n - f_min / k2, k_adh = f_min / delta_min^chi,
// so that the unloading branch meets the adhesive one at its minimum -f_min: the pull-off force is
// f0 + f_min. With lambda_p = 0, f0 = 0 and gamma = 0 the law is Hertz's normal force.
// Pure functions, written once: the batched force stage (engine/contact_batch.cpp) runs
// eepa_contact on its EEPA rows in a pass of its own and eepa_normal in its vectorised loop; the
// scalar eepa_force wraps the same two.
#include <algorithm>
#include <cmath>

#include "contact/hertz_mindlin.hpp"
#include "model/scenario.hpp"

namespace clod {

/// The constants of one EEPA material pair (PairTable::build).
struct EepaParams {
  double k1_factor = 0.0;              ///< Pa: k1 = k1_factor R*^{2-n}, 4/3 E*
  double plasticity = 0.0;             ///< lambda_p = 1 - k1/k2, in [0, 1)
  double exponent = 1.5;               ///< n, the slope exponent of loading and unloading
  double adhesion_exponent = 1.5;      ///< chi, the exponent of the adhesive branch
  double pull_off = 0.0;               ///< N, f0 >= 0 (acts as an attraction)
  double surface_energy = 0.0;         ///< J/m^2, gamma of the f_min term
  double tangential_multiplier = 1.0;  ///< S_t = multiplier x Mindlin's 8 G* a
  /// n = chi = 3/2 (the usual EEPA soil, and Hertz's shape): the powers are square roots, which
  /// cost a tenth of std::pow and vectorise (eepa_contact); plastic_root = lambda_p^{2/3}.
  bool three_halves = false;
  double plastic_root = 0.0;
  /// The constants of that path, so that a row costs three square roots and two divisions:
  /// unload_factor = 1 / (1 - lambda_p) (k2 = k1 unload_factor), plastic_circle =
  /// sqrt(2 lambda_p^{2/3}) (a_p = plastic_circle sqrt(R*) sqrt(delta_max)), adhesion_factor =
  /// 3/2 pi gamma.
  double unload_factor = 1.0;
  double plastic_circle = 0.0;
  double adhesion_factor = 0.0;
};

/// The EEPA normal sub-model (contact/submodel.hpp): it owns the largest overlap (its one history
/// value, kEepaMax in and out) and takes the extended arithmetic and the EEPA columns.
struct EepaNormal {
  using Params = EepaParams;
  static constexpr SubmodelTraits traits{kHistoryMaxOverlap, 1, kColumnsExtended | kColumnsEepa};
};

/// The constants of one EEPA pair from its input keys (EepaSpec, docs/scenario.md `eepa:`) and
/// the pair's E* (PairTable::build): a new key is read here and nowhere else in the engine.
inline EepaParams eepa_params(const EepaSpec& spec, double e_star) {
  EepaParams e;
  e.k1_factor = 4.0 / 3.0 * e_star;
  e.plasticity = spec.plasticity_ratio;
  e.exponent = spec.slope_exponent;
  e.adhesion_exponent = spec.adhesion_exponent;
  e.pull_off = spec.pull_off_force;
  e.surface_energy = spec.surface_energy;
  e.tangential_multiplier = spec.tangential_stiffness_multiplier;
  e.three_halves = e.exponent == 1.5 && e.adhesion_exponent == 1.5;
  e.plastic_root = std::pow(e.plasticity, 1.0 / e.exponent);
  e.unload_factor = 1.0 / (1.0 - e.plasticity);
  e.plastic_circle = std::sqrt(2.0 * e.plastic_root);
  e.adhesion_factor = 1.5 * M_PI * e.surface_energy;
  return e;
}

/// The normal state of one EEPA contact (before damping).
struct EepaContact {
  double force;        ///< N, F_h: f0, the branches and the adhesion (compression positive)
  double repulsive;    ///< N, max(min(k1 delta^n, k2 (delta^n - delta_p^n)), 0): caps friction
  double max_overlap;  ///< m, delta_max after this evaluation (the history)
};

/// The adhesive branch's scale of a contact with plastic overlap delta_p (delta_pn = delta_p^n):
/// f_min (N, >= 0) and k_adh (N/m^chi).
struct EepaAdhesion {
  double f_min;
  double k_adh;
};

[[gnu::always_inline]] inline EepaAdhesion eepa_adhesion(const EepaParams& p, double r_eff,
                                                         double k2, double delta_p,
                                                         double delta_pn) {
  const double a_p = std::sqrt(2.0 * r_eff * delta_p);
  const double f_min = std::min(1.5 * M_PI * p.surface_energy * a_p, 0.5 * k2 * delta_pn);
  const double min_n = delta_pn - f_min / k2;  // delta_min^n >= delta_p^n / 2
  const double d_chi = std::pow(min_n > 0.0 ? min_n : 1.0, p.adhesion_exponent / p.exponent);
  return {f_min, min_n > 0.0 ? f_min / d_chi : 0.0};
}

/// The loading stiffness k1 = k1_factor R*^{2-n} (N/m^n).
[[gnu::always_inline]] inline double eepa_k1(const EepaParams& p, double r_eff) {
  return p.k1_factor * std::pow(r_eff, 2.0 - p.exponent);
}

/// F_h and the new delta_max at overlap `overlap` (> 0) of a contact whose largest overlap so
/// far was `max_overlap`. Idempotent: evaluating the same state twice gives the same result.
/// eepa_contact at n = chi = 3/2: x^{3/2} = x sqrt(x), delta_p = lambda_p^{2/3} delta_max and
/// delta_min^{chi/n} = delta_min, the same law in square roots (within a few ulps of the powers).
/// Branch-free, with no call but the square roots, so that a loop over rows vectorises
/// (engine/contact_batch.cpp eepa_pass).
[[gnu::always_inline]] inline EepaContact eepa_contact_three_halves(const EepaParams& p,
                                                                    double r_eff, double overlap,
                                                                    double max_overlap) {
  const double d_max = std::max(max_overlap, overlap);
  const double sqrt_r = std::sqrt(r_eff), sqrt_max = std::sqrt(d_max);
  const double k1 = p.k1_factor * sqrt_r;
  const double k2 = k1 * p.unload_factor;
  const double dn = overlap * std::sqrt(overlap);
  const double delta_pn = p.plasticity * (d_max * sqrt_max);
  const double a_p = p.plastic_circle * (sqrt_r * sqrt_max);
  const double f_min = std::min(p.adhesion_factor * a_p, 0.5 * k2 * delta_pn);
  const double min_n = delta_pn - f_min / k2;
  const bool adhesive = min_n > 0.0;  // the divisor is made safe before the select
  const double k_adh = adhesive ? f_min / (adhesive ? min_n : 1.0) : 0.0;
  const double branch = std::min(k1 * dn, k2 * (dn - delta_pn));
  return {-p.pull_off + std::max(branch, -k_adh * dn), std::max(branch, 0.0), d_max};
}

[[gnu::always_inline]] inline EepaContact eepa_contact(const EepaParams& p, double r_eff,
                                                       double overlap, double max_overlap) {
  if (p.three_halves) {
    return eepa_contact_three_halves(p, r_eff, overlap, max_overlap);
  }
  const double d_max = std::max(max_overlap, overlap);
  const double k1 = eepa_k1(p, r_eff);
  const double k2 = k1 / (1.0 - p.plasticity);
  const double dn = std::pow(overlap, p.exponent);
  const double delta_pn = p.plasticity * std::pow(d_max, p.exponent);
  const double delta_p = std::pow(delta_pn, 1.0 / p.exponent);
  const EepaAdhesion adh = eepa_adhesion(p, r_eff, k2, delta_p, delta_pn);
  const double branch = std::min(k1 * dn, k2 * (dn - delta_pn));
  const double adhesive = -adh.k_adh * std::pow(overlap, p.adhesion_exponent);
  return {-p.pull_off + std::max(branch, adhesive), std::max(branch, 0.0), d_max};
}

/// The normal force of an EEPA row on Hertz's contact radius a = sqrt(R* delta): F_h less
/// Hertz-Mindlin's damping -2 sqrt(5/6) beta sqrt(S_n m*) v_n with S_n = 2 E* a (the damping EDEM
/// and MODELS.md section 1 give every Hertzian law), not below `floor`; the elastic part that caps
/// friction and rolling is the branches' repulsive part, and k_n = 4/3 E* a (type C rolling) is
/// Hertz's.
[[gnu::always_inline]] inline NormalForce eepa_normal(double e_star, double damping, double floor,
                                                      double a, double force, double repulsive,
                                                      double m_eff, double vn) {
  const double sqrt_sm = std::sqrt(2.0 * e_star * a * m_eff);
  return {std::max(force - damping * sqrt_sm * vn, floor), repulsive, (4.0 / 3.0) * e_star * a,
          sqrt_sm};
}

/// The EEPA normal force at rest (N) at `overlap` after a largest overlap `max_overlap`, zero
/// out of contact (overlap <= 0): the force stage's arithmetic without damping.
inline double eepa_force(const EepaParams& p, double e_star, double r_eff, double overlap,
                         double max_overlap) {
  if (!(overlap > 0.0)) {
    return 0.0;
  }
  const EepaContact c = eepa_contact(p, r_eff, overlap, max_overlap);
  return eepa_normal(e_star, 0.0, tension_floor(false), hertz_contact_radius(r_eff, overlap),
                     c.force, c.repulsive, 0.0, 0.0)
      .force;
}

/// The plastic overlap delta_p = lambda_p^{1/n} delta_max (m): where unloading from delta_max
/// reaches zero branch force.
inline double eepa_plastic_overlap(const EepaParams& p, double max_overlap) {
  return std::pow(p.plasticity, 1.0 / p.exponent) * max_overlap;
}

/// The pull-off force (N, positive) after a largest overlap `max_overlap`: f0 + f_min.
inline double eepa_pull_off(const EepaParams& p, double r_eff, double max_overlap) {
  const double k2 = eepa_k1(p, r_eff) / (1.0 - p.plasticity);
  const double delta_pn = p.plasticity * std::pow(max_overlap, p.exponent);
  return p.pull_off +
         eepa_adhesion(p, r_eff, k2, eepa_plastic_overlap(p, max_overlap), delta_pn).f_min;
}

}  // namespace clod
