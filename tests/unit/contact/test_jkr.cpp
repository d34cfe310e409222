// JKR cohesion (MODELS.md section 3) against its closed forms.
#include "contact/jkr.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace clod {
namespace {

struct Case {
  double e_star, r_eff, gamma;
};

// A few (E*, R*, gamma): soft rubber to stiff soil grains, small and large spheres.
const std::vector<Case> kCases = {
    {5.49e6, 2.5e-3, 0.5}, {1.59e8, 1.0e-3, 0.74}, {3.0e9, 5.0e-4, 0.05}, {1.0e7, 2.0e-2, 2.0}};

double rel(double measured, double theory) {
  return std::fabs(measured - theory) / std::fabs(theory);
}

TEST(Jkr, ForceAtZeroOverlapIsMinusEightThirdsPiGammaR) {
  for (const Case& c : kCases) {
    const JkrParams p = jkr_params(c.e_star, c.gamma);
    EXPECT_LT(rel(jkr_force(p, c.r_eff, 0.0), -8.0 / 3.0 * M_PI * c.gamma * c.r_eff), 1e-9);
  }
}

TEST(Jkr, ZeroForceContactRadiusIsTheClosedForm) {
  for (const Case& c : kCases) {
    const JkrParams p = jkr_params(c.e_star, c.gamma);
    // a0^3 = 9 pi gamma R*^2 / E*: F(a0) = 0, and a(delta(a0)) = a0.
    const double a0 = std::cbrt(9.0 * M_PI * c.gamma * c.r_eff * c.r_eff / c.e_star);
    const double delta0 = a0 * a0 / c.r_eff - std::sqrt(4.0 * M_PI * c.gamma * a0 / c.e_star);
    EXPECT_GT(delta0, 0.0);
    EXPECT_LT(rel(jkr_contact_radius(p, c.r_eff, delta0), a0), 1e-9);
    // F is a difference of two terms of size F_rep(a0) = 8 pi gamma R*: zero to that scale.
    EXPECT_LT(std::fabs(jkr_force(p, c.r_eff, delta0)) / (8.0 * M_PI * c.gamma * c.r_eff), 1e-9);
  }
}

TEST(Jkr, CutOffIsEdemsDefinition) {
  for (const Case& c : kCases) {
    const JkrParams p = jkr_params(c.e_star, c.gamma);
    // a_c = [9 pi gamma R*^2/(2 E*) (3/4 - 1/sqrt 2)]^{1/3}, delta_c = a_c^2/R* - sqrt(4 pi gamma
    // a_c / E*), written out here independently of the factored form in jkr_params.
    const double a_c = std::pow(
        9.0 * M_PI * c.gamma * c.r_eff * c.r_eff / (2.0 * c.e_star) * (0.75 - 1.0 / std::sqrt(2.0)),
        1.0 / 3.0);
    const double delta_c = a_c * a_c / c.r_eff - std::sqrt(4.0 * M_PI * c.gamma * a_c / c.e_star);
    EXPECT_LT(rel(jkr_cutoff_radius(p, c.r_eff), a_c), 1e-12);
    EXPECT_LT(rel(jkr_cutoff_overlap(p, c.r_eff), delta_c), 1e-9);
    // MODELS.md's rounded constant: about -1.1864 (pi gamma / E*)^{2/3} R*^{1/3}.
    const double approx =
        -1.1864 * std::pow(M_PI * c.gamma / c.e_star, 2.0 / 3.0) * std::cbrt(c.r_eff);
    EXPECT_LT(rel(delta_c, approx), 1e-4);
    // The force just inside the cut-off is attractive; just outside there is none.
    EXPECT_LT(jkr_force(p, c.r_eff, delta_c * (1.0 - 1e-12)), 0.0);
    EXPECT_EQ(jkr_force(p, c.r_eff, delta_c * (1.0 + 1e-9)), 0.0);
  }
}

TEST(Jkr, StableBranchMinimumIsMinusThreePiGammaR) {
  for (const Case& c : kCases) {
    const JkrParams p = jkr_params(c.e_star, c.gamma);
    // Golden-section search of F(delta) on [delta_c, 0]: the minimum of the stable branch.
    double lo = jkr_cutoff_overlap(p, c.r_eff), hi = 0.0;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * std::fabs(lo); ++k) {
      const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
      if (jkr_force(p, c.r_eff, m1) < jkr_force(p, c.r_eff, m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    const double f_min = jkr_force(p, c.r_eff, 0.5 * (lo + hi));
    EXPECT_LT(rel(f_min, -jkr_pull_off_force(c.gamma, c.r_eff)), 1e-9);
  }
}

TEST(Jkr, NewtonDescendsMonotonicallyOnTheStableBranch) {
  for (const Case& c : kCases) {
    const JkrParams p = jkr_params(c.e_star, c.gamma);
    const double dc = jkr_cutoff_overlap(p, c.r_eff);
    const double cbr = std::cbrt(c.r_eff);
    // The stable branch is d delta / d a > 0, i.e. x^3 > c R*/4 for x = sqrt(a).
    const double x_turn = std::cbrt(p.c * c.r_eff / 4.0);
    int worst = 0;
    for (int s = 0; s <= 2000; ++s) {
      // From the cut-off over the gap, then overlaps up to 1e4 |delta_c| (log spaced).
      const double t = s / 2000.0;
      const double delta =
          t < 0.5 ? dc * (1.0 - 2.0 * t) : std::fabs(dc) * std::pow(1e4, 2.0 * (t - 0.5)) - 1e-300;
      double prev = jkr_sqrt_radius(p, c.r_eff, cbr, delta, 0);
      ASSERT_GT(prev, x_turn);
      int steps = 0;
      for (int it = 1; it <= kJkrNewtonIterations; ++it) {
        const double x = jkr_sqrt_radius(p, c.r_eff, cbr, delta, it);
        ASSERT_GT(x, x_turn) << "delta " << delta << " iteration " << it;
        // Monotone from above, to round-off (amplified near the cut-off, where f' is small).
        ASSERT_LE(x, prev * (1.0 + 1e-13)) << "delta " << delta << " iteration " << it;
        if (std::fabs(x - prev) > 1e-13 * x) steps = it;
        prev = x;
      }
      worst = std::max(worst, steps);
      // The root solves delta(a) to round-off of the two terms.
      const double a = prev * prev;
      const double scale = a * a / c.r_eff + p.c * prev;
      EXPECT_LT(std::fabs(jkr_overlap(p, c.r_eff, a) - delta), 1e-13 * scale);
    }
    // Converged before the last iteration: the fixed count has a margin.
    EXPECT_LT(worst, kJkrNewtonIterations);
  }
}

TEST(Jkr, WithoutSurfaceEnergyItIsHertz) {
  const JkrParams p = jkr_params(1.0e7, 0.0);
  EXPECT_EQ(p.c, 0.0);
  EXPECT_EQ(jkr_cutoff_overlap(p, 1e-3), 0.0);
  const double delta = 1e-5, r = 1e-3;
  const double hertz = 4.0 / 3.0 * 1.0e7 * std::sqrt(r) * std::pow(delta, 1.5);
  EXPECT_LT(rel(jkr_force(p, r, delta), hertz), 1e-12);
}

}  // namespace
}  // namespace clod
