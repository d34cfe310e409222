#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/rng.hpp"
#include "stats/descriptive.hpp"

namespace clod::stats {

namespace {

std::vector<double> normal_sample(std::size_t n, double mean, double sd, std::uint64_t seed) {
  CounterRng rng(seed, 0);
  std::vector<double> x(n);
  for (auto& v : x) v = mean + sd * rng.normal();
  return x;
}

}  // namespace

// By hand: values 2 4 4 4 5 5 7 9, sum 40, mean 5; deviations -3 -1 -1 -1 0 0 2 4, squares sum to
// 9 + 1 + 1 + 1 + 0 + 0 + 4 + 16 = 32, s^2 = 32 / 7 = 4.571428..., s = 2.138089935...
TEST(Descriptive, HandComputedSample) {
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  const Descriptive d = describe(x);
  EXPECT_EQ(d.n, 8u);
  EXPECT_DOUBLE_EQ(d.mean, 5.0);
  EXPECT_DOUBLE_EQ(d.variance, 32.0 / 7.0);
  EXPECT_NEAR(d.sd, 2.1380899352993950, 1e-14);
  EXPECT_NEAR(d.cv, 2.1380899352993950 / 5.0, 1e-14);
  EXPECT_DOUBLE_EQ(d.min, 2.0);
  EXPECT_DOUBLE_EQ(d.max, 9.0);
  EXPECT_DOUBLE_EQ(d.range, 7.0);
  EXPECT_DOUBLE_EQ(d.median, 4.5);
}

TEST(Descriptive, LargeOffsetLosesNoDigits) {
  // 1e9 + {1, 2, 3}: variance exactly 1. A one-pass sum of squares would lose it to cancellation.
  const std::vector<double> x = {1e9 + 1.0, 1e9 + 2.0, 1e9 + 3.0};
  EXPECT_DOUBLE_EQ(describe(x).variance, 1.0);
}

TEST(Descriptive, QuantileType7) {
  const std::vector<double> x = {4, 1, 3, 2};  // sorted 1 2 3 4
  EXPECT_DOUBLE_EQ(quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(x, 0.25), 1.75);  // h = 3 * 0.25 = 0.75
  EXPECT_DOUBLE_EQ(quantile(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(x, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(x, 1.0), 4.0);
}

// By hand for the sample above: t_{0.975, 7} = 2.364624, chi2_{0.975, 7} = 16.012764,
// chi2_{0.025, 7} = 1.689869 (tables); half-width 2.364624 * 2.138090 / sqrt(8) = 1.787488;
// sd interval 2.138090 * sqrt(7 / 16.012764) = 1.413650 and 2.138090 * sqrt(7 / 1.689869) =
// 4.351595.
TEST(Descriptive, ConfidenceIntervalsHandComputed) {
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  const Descriptive d = describe(x);
  const Interval m = mean_confidence_interval(d, 0.95);
  EXPECT_NEAR(m.lower, 5.0 - 1.787488, 2e-6);
  EXPECT_NEAR(m.upper, 5.0 + 1.787488, 2e-6);
  const Interval s = sd_confidence_interval(d, 0.95);
  EXPECT_NEAR(s.lower, 1.413650, 2e-6);
  EXPECT_NEAR(s.upper, 4.351595, 2e-6);
}

TEST(Descriptive, EstimatesFallInTheirIntervalsAtLargeN) {
  const double mu = 40.0, sigma = 5.0;
  const auto x = normal_sample(2000, mu, sigma, 2024);
  const Descriptive d = describe(x);
  const Interval m = mean_confidence_interval(d, 0.95);
  const Interval s = sd_confidence_interval(d, 0.95);
  EXPECT_LT(m.lower, mu);
  EXPECT_GT(m.upper, mu);
  EXPECT_LT(s.lower, sigma);
  EXPECT_GT(s.upper, sigma);
  EXPECT_TRUE(m.lower < d.mean && d.mean < m.upper);
  EXPECT_TRUE(s.lower < d.sd && d.sd < s.upper);
  // At n = 2000 the 95 % half-widths are about 1.96 sigma / sqrt(n) = 0.22 and 1.96 sigma /
  // sqrt(2 (n - 1)) = 0.155: the intervals are not vacuous.
  EXPECT_NEAR(m.upper - m.lower, 2.0 * 1.96 * sigma / std::sqrt(2000.0), 0.02);
  EXPECT_NEAR(s.upper - s.lower, 2.0 * 1.96 * sigma / std::sqrt(2.0 * 1999.0), 0.02);
}

TEST(Descriptive, IntervalsCoverTheTruthAtTheirLevel) {
  // 4000 samples of n = 10: each interval must cover the truth in 95 % of them, within 4 standard
  // errors of a binomial share, 4 sqrt(0.95 * 0.05 / 4000) = 0.0138.
  const int replicates = 4000;
  int mean_hits = 0, sd_hits = 0;
  for (int r = 0; r < replicates; ++r) {
    const auto x = normal_sample(10, 35.7, 7.74, 1000 + static_cast<std::uint64_t>(r));
    const Descriptive d = describe(x);
    const Interval m = mean_confidence_interval(d, 0.95);
    const Interval s = sd_confidence_interval(d, 0.95);
    mean_hits += (m.lower <= 35.7 && 35.7 <= m.upper) ? 1 : 0;
    sd_hits += (s.lower <= 7.74 && 7.74 <= s.upper) ? 1 : 0;
  }
  EXPECT_NEAR(mean_hits / static_cast<double>(replicates), 0.95, 0.0138);
  EXPECT_NEAR(sd_hits / static_cast<double>(replicates), 0.95, 0.0138);
}

TEST(Descriptive, ShareWithinIsInclusive) {
  const std::vector<double> x = {29.9, 30.0, 40.0, 50.0, 50.1};
  EXPECT_DOUBLE_EQ(share_within(x, 30.0, 50.0), 3.0 / 5.0);
  EXPECT_TRUE(std::isnan(share_within(std::vector<double>{}, 0.0, 1.0)));
}

// By hand: y = 1 2 3 4, yhat = 1.1 1.9 3.2 3.8; SS_res = 0.01 + 0.01 + 0.04 + 0.04 = 0.10;
// mean y = 2.5, SS_tot = 2.25 + 0.25 + 0.25 + 2.25 = 5; R^2 = 1 - 0.10 / 5 = 0.98.
TEST(Descriptive, RSquaredHandComputed) {
  const std::vector<double> y = {1, 2, 3, 4};
  const std::vector<double> yhat = {1.1, 1.9, 3.2, 3.8};
  EXPECT_NEAR(r_squared(y, yhat), 0.98, 1e-14);
  EXPECT_DOUBLE_EQ(r_squared(y, y), 1.0);
  EXPECT_TRUE(std::isnan(r_squared(std::vector<double>{2, 2}, std::vector<double>{1, 3})));
  EXPECT_THROW(r_squared(y, std::vector<double>{1.0}), std::invalid_argument);
}

TEST(Descriptive, RejectsTooFewOrNonFiniteValues) {
  EXPECT_THROW(describe(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(describe(std::vector<double>{1.0, NAN}), std::invalid_argument);
  EXPECT_TRUE(std::isnan(describe(std::vector<double>{-1.0, 1.0}).cv));  // mean 0
}

}  // namespace clod::stats
