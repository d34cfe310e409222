#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "stats/designs.hpp"
#include "stats/response_surface.hpp"
#include "stats/surface_optimum.hpp"

namespace clod::stats {

namespace {

// y = 3 + 2 a - b + 0.5 c + 1.5 a^2 - 0.8 b^2 + 0.3 c^2 + 0.7 ab - 0.4 ac + 0.25 bc
double known(const std::vector<double>& x) {
  const double a = x[0], b = x[1], c = x[2];
  return 3 + 2 * a - b + 0.5 * c + 1.5 * a * a - 0.8 * b * b + 0.3 * c * c + 0.7 * a * b -
         0.4 * a * c + 0.25 * b * c;
}

}  // namespace

// A Box-Behnken design with 3 centre points recovers a known quadratic exactly.
TEST(ResponseSurface, RecoversAKnownQuadratic) {
  const DesignMatrix x = box_behnken(3, 3);
  std::vector<double> y;
  for (const auto& p : x) y.push_back(known(p));
  const SurfaceFit f = fit_surface(x, y, SurfaceOrder::quadratic);
  ASSERT_EQ(f.terms.size(), 10u);
  const std::vector<double> expected = {3, 2, -1, 0.5, 1.5, -0.8, 0.3, 0.7, -0.4, 0.25};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(f.coefficients[k].value, expected[k], 1e-9) << f.terms[k].name({"a", "b", "c"});
  }
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(f.predict({0.3, -0.2, 0.9}), known({0.3, -0.2, 0.9}), 1e-9);
  const std::vector<double> g = f.gradient({0.3, -0.2, 0.9});
  EXPECT_NEAR(g[0], 2 + 3 * 0.3 + 0.7 * -0.2 - 0.4 * 0.9, 1e-9);
  EXPECT_EQ(f.terms[7].name({"a", "b", "c"}), "a*b");
  EXPECT_EQ(f.terms[4].name({"a", "b", "c"}), "a^2");
  // The centre is replicated, but its three responses are equal: no pure error, no F.
  ASSERT_TRUE(f.lack_of_fit.has_value());
  EXPECT_EQ(f.lack_of_fit->dof_pure, 2);
  EXPECT_FALSE(f.lack_of_fit->f.has_value());
}

// Lack of fit: a cubic term that the quadratic cannot follow is flagged (small p), while pure
// noise at the replicated centre is not.
TEST(ResponseSurface, LackOfFitTellsAMissingTermFromNoise) {
  DesignMatrix x;
  const std::vector<double> xs = {-1, -0.5, 0, 0.5, 1};
  for (const double v : xs) {
    for (int r = 0; r < 3; ++r) x.push_back({v});
  }
  CounterRng rng(3, 0);
  std::vector<double> cubic, plain;
  for (const auto& p : x) {
    const double e = 0.01 * rng.normal();
    cubic.push_back(1 + p[0] + 2 * p[0] * p[0] * p[0] + e);
    plain.push_back(1 + p[0] + 0.5 * p[0] * p[0] + e);
  }
  const SurfaceFit bad = fit_surface(x, cubic, SurfaceOrder::quadratic);
  const SurfaceFit good = fit_surface(x, plain, SurfaceOrder::quadratic);
  ASSERT_TRUE(bad.lack_of_fit && bad.lack_of_fit->p && good.lack_of_fit && good.lack_of_fit->p);
  EXPECT_EQ(bad.lack_of_fit->dof_lack, 2);
  EXPECT_EQ(bad.lack_of_fit->dof_pure, 10);
  EXPECT_LT(*bad.lack_of_fit->p, 1e-6);
  EXPECT_GT(*good.lack_of_fit->p, 0.01);
  EXPECT_GT(good.adjusted_r_squared, 0.99);
  EXPECT_LT(good.adjusted_r_squared, good.r_squared);
}

// Screening: the first-order model on a Plackett-Burman design finds the active factors by their
// t tests and leaves the inert ones insignificant.
TEST(ResponseSurface, LinearScreeningSeparatesActiveFactors) {
  const DesignMatrix x = plackett_burman(12, 6);
  CounterRng rng(5, 0);
  std::vector<double> y;
  for (const auto& p : x) y.push_back(10 + 3 * p[0] - 2 * p[3] + 0.05 * rng.normal());
  const SurfaceFit f = fit_surface(x, y, SurfaceOrder::linear);
  ASSERT_EQ(f.terms.size(), 7u);
  EXPECT_NEAR(f.coefficients[1].value, 3.0, 0.05);
  EXPECT_NEAR(f.coefficients[4].value, -2.0, 0.05);
  EXPECT_LT(*f.coefficients[1].p, 1e-6);
  EXPECT_LT(*f.coefficients[4].p, 1e-6);
  EXPECT_GT(*f.coefficients[2].p, 0.01);
}

TEST(ResponseSurface, TooFewPointsOrRankDeficientIsAnError) {
  EXPECT_THROW(fit_surface({{0.0}, {1.0}}, {1, 2}, SurfaceOrder::quadratic), std::invalid_argument);
  EXPECT_THROW(fit_surface({{0.0}, {1.0}, {1.0}}, {1, 2, 2}, SurfaceOrder::quadratic),
               std::invalid_argument);
}

// Two targets, two factors: the surfaces' exact solution inside the box is found, and a target
// out of reach ends at the bound nearest to it.
TEST(SurfaceOptimum, MeetsTwoTargetsAtOnce) {
  DesignMatrix x = three_level_factorial(2, 1);
  std::vector<double> y1, y2;
  for (const auto& p : x) {
    y1.push_back(30 + 5 * p[0] + 2 * p[1] + 1.0 * p[0] * p[0]);
    y2.push_back(100 - 10 * p[0] + 20 * p[1] + 3 * p[0] * p[1]);
  }
  const SurfaceFit f1 = fit_surface(x, y1, SurfaceOrder::quadratic);
  const SurfaceFit f2 = fit_surface(x, y2, SurfaceOrder::quadratic);
  // Targets from a chosen point (0.3, -0.4).
  const std::vector<double> at = {0.3, -0.4};
  const double t1 = f1.predict(at), t2 = f2.predict(at);
  const SurfaceOptimum o = solve_targets({{&f1, t1, 1.0}, {&f2, t2, 1.0}}, {-1, -1}, {1, 1});
  EXPECT_NEAR(o.x[0], 0.3, 1e-5);
  EXPECT_NEAR(o.x[1], -0.4, 1e-5);
  EXPECT_NEAR(o.predicted[0], t1, 1e-6 * t1);
  EXPECT_LT(o.objective, 1e-12);
  const SurfaceOptimum far = solve_targets({{&f1, 60.0, 1.0}}, {-1, -1}, {1, 1});
  EXPECT_NEAR(far.x[0], 1.0, 1e-6);
  EXPECT_NEAR(far.x[1], 1.0, 1e-6);
  EXPECT_THROW(solve_targets({}, {-1}, {1}), std::invalid_argument);
}

}  // namespace clod::stats
