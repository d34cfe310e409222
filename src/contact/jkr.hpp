#pragma once
// JKR cohesion (Johnson, Kendall & Roberts 1971) as EDEM's "Hertz-Mindlin with JKR", MODELS.md
// section 3. gamma is EDEM's surface energy (the work of adhesion is 2 gamma). The contact radius a
// follows from the overlap by delta = a^2/R* - sqrt(4 pi gamma a / E*) on the stable branch; the
// normal force is F = 4 E* a^3 / (3 R*) - 4 sqrt(pi gamma E*) a^{3/2}; the contact exists while
// delta >= delta_c (EDEM's cut-off, a negative overlap: the attraction acts across a small gap).
// Pure functions of the contact geometry and the parameters, written once: the batched force stage
// (engine/contact_batch.cpp) calls jkr_newton_start, jkr_newton and jkr_contact on its rows (the
// Newton solve as passes over the batch), and the scalar jkr_sqrt_radius and jkr_force wrap the
// same functions.
#include <algorithm>
#include <cmath>

#include "contact/hertz_mindlin.hpp"
#include "model/scenario.hpp"

namespace clod {

/// The constants of one JKR material pair, derived once from E* and gamma.
struct JkrParams {
  double e_star = 0.0;          ///< Pa, E*
  double surface_energy = 0.0;  ///< J/m^2, gamma
  /// m^{1/2}: c = sqrt(4 pi gamma / E*), the coefficient of sqrt(a) in delta(a).
  double c = 0.0;
  /// N/m^{3/2}: 4 sqrt(pi gamma E*) = 2 c E*, the coefficient of a^{3/2} in F(a).
  double attraction = 0.0;
  /// m^{2/3}: delta_c = cutoff_factor R*^{1/3} (negative).
  double cutoff_factor = 0.0;
  /// m^{1/3}: the Newton start (2 c R*)^{1/3} = start_factor R*^{1/3}.
  double start_factor = 0.0;
};

/// The JKR normal sub-model (contact/submodel.hpp): no history of its own; its rows take the
/// extended arithmetic (kActive out: nothing beyond the cut-off) and the JKR columns.
struct JkrNormal {
  using Params = JkrParams;
  static constexpr SubmodelTraits traits{0, 0, kColumnsExtended | kColumnsJkr};
};

inline JkrParams jkr_params(double e_star, double surface_energy) {
  JkrParams p;
  p.e_star = e_star;
  p.surface_energy = surface_energy;
  p.c = std::sqrt(4.0 * M_PI * surface_energy / e_star);
  p.attraction = 4.0 * std::sqrt(M_PI * surface_energy * e_star);
  // a_c = [9 pi gamma R*^2 / (2 E*) (3/4 - 1/sqrt 2)]^{1/3} = k^{1/3} R*^{2/3}, so
  // delta_c = a_c^2/R* - c sqrt(a_c) = (k^{2/3} - c k^{1/6}) R*^{1/3}.
  const double k = 9.0 * M_PI * surface_energy / (2.0 * e_star) * (0.75 - 1.0 / std::sqrt(2.0));
  p.cutoff_factor = std::cbrt(k) * std::cbrt(k) - p.c * std::sqrt(std::cbrt(k));
  p.start_factor = std::cbrt(2.0 * p.c);
  return p;
}

/// The constants of one JKR pair from its interaction's keys (`cohesion:`, docs/scenario.md) and
/// the pair's E* (PairTable::build): a new key is read here and nowhere else in the engine.
inline JkrParams jkr_params(const InteractionSpec& row, double e_star) {
  return jkr_params(e_star, row.surface_energy);
}

/// EDEM's cut-off contact radius a_c (m), on the unstable branch.
inline double jkr_cutoff_radius(const JkrParams& p, double r_eff) {
  return std::cbrt(9.0 * M_PI * p.surface_energy * r_eff * r_eff / (2.0 * p.e_star) *
                   (0.75 - 1.0 / std::sqrt(2.0)));
}

/// The cut-off overlap delta_c (m, <= 0): the contact exists while delta >= delta_c.
inline double jkr_cutoff_overlap(const JkrParams& p, double r_eff) {
  return p.cutoff_factor * std::cbrt(r_eff);
}

/// Overlap for a contact radius, delta(a) = a^2/R* - c sqrt(a) (m).
inline double jkr_overlap(const JkrParams& p, double r_eff, double a) {
  return a * a / r_eff - p.c * std::sqrt(a);
}

/// Newton iterations of the contact-radius solve: from the start below, the iteration decreases
/// monotonically onto the stable root, quadratically once near it; 12 reach round-off over the
/// whole range delta >= delta_c (tests/unit/contact/test_jkr.cpp checks the worst cases).
inline constexpr int kJkrNewtonIterations = 12;

/// The overlap the Newton solve works on, max(delta, delta_c) with delta_c = cutoff_factor
/// R*^{1/3}: below the cut-off no root exists far down, and the row is no contact anyway
/// (jkr_contact).
[[gnu::always_inline]] inline double jkr_solved_overlap(double cutoff_factor, double cbrt_r,
                                                        double delta) {
  return std::max(delta, cutoff_factor * cbrt_r);
}

/// The Newton start x0 = max((2 c R*)^{1/3}, (2 R* max(d, 0))^{1/4}) for the solved overlap d,
/// with (2 c R*)^{1/3} = start_factor R*^{1/3}.
[[gnu::always_inline]] inline double jkr_newton_start(double start_factor, double r_eff,
                                                      double cbrt_r, double d) {
  return std::max(start_factor * cbrt_r, std::sqrt(std::sqrt(2.0 * r_eff * std::max(d, 0.0))));
}

/// One Newton step on f(x) = x^4/R* - c x - d for x = sqrt(a), `inv_r` = 1/R*.
[[gnu::always_inline]] inline double jkr_newton(double x, double inv_r, double c, double d) {
  const double x2 = x * x;
  const double f = x2 * x2 * inv_r - c * x - d;
  const double df = 4.0 * x2 * x * inv_r - c;
  return x - f / df;
}

/// The stable-branch root x = sqrt(a) of f(x) = x^4/R* - c x - delta (MODELS.md section 3).
/// f is convex for x > 0 and increasing on the stable branch x^3 > c R*/4; the start
/// x0 = max((2 c R*)^{1/3}, (2 R* max(delta, 0))^{1/4}) has f(x0) >= 0 and lies on that branch,
/// so Newton descends monotonically to the stable root and never reaches the unstable one.
/// `cbrt_r` is R*^{1/3}; delta below delta_c is solved at delta_c (no root exists far below).
inline double jkr_sqrt_radius(const JkrParams& p, double r_eff, double cbrt_r, double delta,
                              int iterations = kJkrNewtonIterations) {
  const double d = jkr_solved_overlap(p.cutoff_factor, cbrt_r, delta);
  double x = jkr_newton_start(p.start_factor, r_eff, cbrt_r, d);
  const double inv_r = 1.0 / r_eff;
  for (int k = 0; k < iterations; ++k) {
    x = jkr_newton(x, inv_r, p.c, d);
  }
  return x;
}

/// The contact of one row as the Hertz-Mindlin arithmetic takes it (hertz_normal and on).
struct JkrContact {
  double radius;         ///< m, a: x^2 with cohesion, else Hertz's sqrt(R* delta)
  double hertz_overlap;  ///< m, a^2/R*: the overlap Hertz would have at a (delta without cohesion)
  double attraction;     ///< N, 4 sqrt(pi gamma E*) a^{3/2} = attraction x^3 (0 without cohesion)
  bool touching;         ///< delta >= delta_c: beyond it the row is no contact
};

/// From the solved x = sqrt(a): the repulsive part 4 E* a^3/(3 R*) = 4/3 E* a (a^2/R*) and the
/// attraction 2 c E* a^{3/2}. A row with c = 0 (no cohesion) keeps a = `hertz_radius` and its
/// overlap, so that it gives Hertz-Mindlin's bits; `cutoff_factor` x `cbrt_r` is delta_c.
[[gnu::always_inline]] inline JkrContact jkr_contact(double c, double attraction,
                                                     double cutoff_factor, double cbrt_r,
                                                     double inv_r, double x, double overlap,
                                                     double hertz_radius) {
  const bool cohesive = c > 0.0;
  const double radius = cohesive ? x * x : hertz_radius;
  const double hertz_overlap = cohesive ? radius * radius * inv_r : overlap;
  const bool touching = !cohesive || overlap >= cutoff_factor * cbrt_r;
  const double pull = cohesive ? attraction * (x * x * x) : 0.0;
  return {radius, hertz_overlap, pull, touching};
}

/// Contact radius a(delta) on the stable branch (m).
inline double jkr_contact_radius(const JkrParams& p, double r_eff, double delta) {
  const double x = jkr_sqrt_radius(p, r_eff, std::cbrt(r_eff), delta);
  return x * x;
}

/// The JKR normal force at an overlap at rest (N), zero below the cut-off: the force stage's
/// arithmetic (jkr_contact, then hertz_normal) without damping.
inline double jkr_force(const JkrParams& p, double r_eff, double delta) {
  if (delta < jkr_cutoff_overlap(p, r_eff)) {
    return 0.0;  // also for c = 0, where jkr_contact keeps Hertz's radius (none for delta < 0)
  }
  const double cbrt_r = std::cbrt(r_eff);
  const double x = jkr_sqrt_radius(p, r_eff, cbrt_r, delta);
  const JkrContact j = jkr_contact(p.c, p.attraction, p.cutoff_factor, cbrt_r, 1.0 / r_eff, x,
                                   delta, hertz_contact_radius(r_eff, delta));
  const NormalForce fn = hertz_normal(p.e_star, 0.0, tension_floor(false), j.radius,
                                      j.hertz_overlap, j.attraction, 0.0, 0.0);
  return fn.force;
}

/// The pull-off force scale 3 pi gamma R* (N): minus the minimum of the stable branch.
inline double jkr_pull_off_force(double surface_energy, double r_eff) {
  return 3.0 * M_PI * surface_energy * r_eff;
}

}  // namespace clod
