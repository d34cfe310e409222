#pragma once
// JKR cohesion (Johnson, Kendall & Roberts 1971) as EDEM's "Hertz-Mindlin with JKR", MODELS.md
// section 3. gamma is EDEM's surface energy (the work of adhesion is 2 gamma). The contact radius a
// follows from the overlap by delta = a^2/R* - sqrt(4 pi gamma a / E*) on the stable branch; the
// normal force is F = 4 E* a^3 / (3 R*) - 4 sqrt(pi gamma E*) a^{3/2}; the contact exists while
// delta >= delta_c (EDEM's cut-off, a negative overlap: the attraction acts across a small gap).
// Pure functions of the contact geometry and the parameters; the batched force stage
// (engine/contact_batch.cpp) does the same arithmetic row by row.
#include <algorithm>
#include <cmath>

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

/// Normal force for a contact radius, F(a) = 4 E* a^3/(3 R*) - 4 sqrt(pi gamma E*) a^{3/2} (N).
inline double jkr_force_of_radius(const JkrParams& p, double r_eff, double a) {
  return 4.0 * p.e_star * a * a * a / (3.0 * r_eff) - p.attraction * a * std::sqrt(a);
}

/// Newton iterations of the contact-radius solve: from the start below, the iteration decreases
/// monotonically onto the stable root, quadratically once near it; 12 reach round-off over the
/// whole range delta >= delta_c (tests/unit/contact/test_jkr.cpp checks the worst cases).
inline constexpr int kJkrNewtonIterations = 12;

/// The stable-branch root x = sqrt(a) of f(x) = x^4/R* - c x - delta (MODELS.md section 3).
/// f is convex for x > 0 and increasing on the stable branch x^3 > c R*/4; the start
/// x0 = max((2 c R*)^{1/3}, (2 R* max(delta, 0))^{1/4}) has f(x0) >= 0 and lies on that branch,
/// so Newton descends monotonically to the stable root and never reaches the unstable one.
/// `cbrt_r` is R*^{1/3}; delta below delta_c is solved at delta_c (no root exists far below).
inline double jkr_sqrt_radius(const JkrParams& p, double r_eff, double cbrt_r, double delta,
                              int iterations = kJkrNewtonIterations) {
  const double d = std::max(delta, p.cutoff_factor * cbrt_r);
  double x =
      std::max(p.start_factor * cbrt_r, std::sqrt(std::sqrt(2.0 * r_eff * std::max(d, 0.0))));
  const double inv_r = 1.0 / r_eff;
  for (int k = 0; k < iterations; ++k) {
    const double x2 = x * x;
    const double f = x2 * x2 * inv_r - p.c * x - d;
    const double df = 4.0 * x2 * x * inv_r - p.c;
    x -= f / df;
  }
  return x;
}

/// Contact radius a(delta) on the stable branch (m).
inline double jkr_contact_radius(const JkrParams& p, double r_eff, double delta) {
  const double x = jkr_sqrt_radius(p, r_eff, std::cbrt(r_eff), delta);
  return x * x;
}

/// The JKR normal force at an overlap (N), zero below the cut-off.
inline double jkr_force(const JkrParams& p, double r_eff, double delta) {
  if (delta < jkr_cutoff_overlap(p, r_eff)) {
    return 0.0;
  }
  return jkr_force_of_radius(p, r_eff, jkr_contact_radius(p, r_eff, delta));
}

/// The pull-off force scale 3 pi gamma R* (N): minus the minimum of the stable branch.
inline double jkr_pull_off_force(double surface_energy, double r_eff) {
  return 3.0 * M_PI * surface_energy * r_eff;
}

}  // namespace clod
