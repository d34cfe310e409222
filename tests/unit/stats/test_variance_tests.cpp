#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "stats/variance_tests.hpp"

namespace clod::stats {

namespace {

// GEAR.DAT of the NIST/SEMATECH e-Handbook of Statistical Methods, section 1.3.5.10 "Levene Test
// for Equality of Variances" (https://www.itl.nist.gov/div898/handbook/eda/section3/eda35a.htm):
// gear diameters, 10 batches of 10.
const std::vector<std::vector<double>> kGear = {
    {1.006, 0.996, 0.998, 1.000, 0.992, 0.993, 1.002, 0.999, 0.994, 1.000},
    {0.998, 1.006, 1.000, 1.002, 0.997, 0.998, 0.996, 1.000, 1.006, 0.988},
    {0.991, 0.987, 0.997, 0.999, 0.995, 0.994, 1.000, 0.999, 0.996, 0.996},
    {1.005, 1.002, 0.994, 1.000, 0.995, 0.994, 0.998, 0.996, 1.002, 0.996},
    {0.998, 0.998, 0.982, 0.990, 1.002, 0.984, 0.996, 0.993, 0.980, 0.996},
    {1.009, 1.013, 1.009, 0.997, 0.988, 1.002, 0.995, 0.998, 0.981, 0.996},
    {0.990, 1.004, 0.996, 1.001, 0.998, 1.000, 1.018, 1.010, 0.996, 1.002},
    {0.998, 1.000, 1.006, 1.000, 1.002, 0.996, 0.998, 0.996, 1.002, 1.006},
    {1.002, 0.998, 0.996, 0.995, 0.996, 1.004, 1.004, 0.998, 0.999, 0.991},
    {0.991, 0.995, 0.984, 0.994, 0.997, 0.997, 0.991, 0.998, 1.004, 0.997},
};

std::vector<std::span<const double>> views(const std::vector<std::vector<double>>& groups) {
  return {groups.begin(), groups.end()};
}

}  // namespace

TEST(VarianceTests, NistGearBrownForsythe) {
  // NIST's Levene test "using the median" (= Brown-Forsythe) prints W = 1.705910 with 9 and 90
  // degrees of freedom and critical value F(0.05; 9, 90) = 1.985, so H0 is not rejected. SciPy's
  // test suite (scipy/stats/tests/test_morestats.py, TestLevene.test_data) reproduces it to more
  // digits: W = 1.7059176930008939, p = 0.0990829755522.
  const FTestResult r = levene_test(views(kGear), LeveneCentre::median);
  EXPECT_NEAR(r.statistic, 1.705910, 1e-5);
  EXPECT_NEAR(r.statistic, 1.7059176930008939, 1e-9);
  EXPECT_NEAR(r.p_value, 0.0990829755522, 1e-9);
  EXPECT_DOUBLE_EQ(r.dof_between, 9.0);
  EXPECT_DOUBLE_EQ(r.dof_within, 90.0);
}

// By hand, groups A = {1, 2, 6} and B = {4, 4, 7}.
// Levene (means 3 and 5): z_A = {2, 1, 3}, z_B = {1, 1, 2}; zbar_A = 2, zbar_B = 4/3, zbar = 5/3.
//   between = 3 (1/3)^2 + 3 (1/3)^2 = 2/3; within = (0 + 1 + 1) + (1/9 + 1/9 + 4/9) = 8/3;
//   W = (N - k)/(k - 1) * between / within = 4 * (2/3) / (8/3) = 1.
//   F(1, 4) is t(4)^2 and t(4) has F(t) = 1/2 + t (t^2 + 6) / (2 (t^2 + 4)^(3/2)), so
//   p = P(F > 1) = 1 - 7 / 5^(3/2) = 0.3739009663.
// Brown-Forsythe (medians 2 and 4): z_A = {1, 0, 4}, z_B = {0, 0, 3}; zbar_A = 5/3, zbar_B = 1,
//   zbar = 4/3; between = 3 (1/3)^2 + 3 (1/3)^2 = 2/3; within = (4/9 + 25/9 + 49/9) + (1 + 1 + 4)
//   = 26/3 + 6 = 44/3; W = 4 * (2/3) / (44/3) = 2/11; p = 1 - t (t^2 + 6) / (t^2 + 4)^(3/2) with
//   t = sqrt(2/11): 0.6917613010.
TEST(VarianceTests, TwoGroupsHandComputed) {
  const std::vector<double> a = {1, 2, 6}, b = {4, 4, 7};
  const FTestResult lev = levene_test(a, b, LeveneCentre::mean);
  EXPECT_NEAR(lev.statistic, 1.0, 1e-14);
  EXPECT_NEAR(lev.p_value, 1.0 - 7.0 / std::pow(5.0, 1.5), 1e-12);
  EXPECT_DOUBLE_EQ(lev.dof_between, 1.0);
  EXPECT_DOUBLE_EQ(lev.dof_within, 4.0);
  const FTestResult bf = levene_test(a, b, LeveneCentre::median);
  EXPECT_NEAR(bf.statistic, 2.0 / 11.0, 1e-14);
  const double t = std::sqrt(2.0 / 11.0);
  EXPECT_NEAR(bf.p_value, 1.0 - t * (t * t + 6.0) / std::pow(t * t + 4.0, 1.5), 1e-12);
}

// By hand, A = {1, 2, 6} (mean 3), B = {4, 4, 7} (mean 5), grand mean 4: between = 3 + 3 = 6 on
// 1 dof, within = (4 + 1 + 9) + (1 + 1 + 4) = 20 on 4 dof, F = 6 / (20 / 4) = 1.2.
TEST(VarianceTests, OneWayAnovaHandComputed) {
  const std::vector<std::vector<double>> g = {{1, 2, 6}, {4, 4, 7}};
  const FTestResult r = one_way_anova(views(g));
  EXPECT_NEAR(r.statistic, 1.2, 1e-14);
  EXPECT_DOUBLE_EQ(r.dof_within, 4.0);
}

TEST(VarianceTests, OrderOfGroupsAndShiftsDoNotMatter) {
  std::vector<std::vector<double>> g = {kGear[4], kGear[0], kGear[6]};
  const double w = levene_test(views(g), LeveneCentre::mean).statistic;
  std::swap(g[0], g[2]);
  for (auto& v : g[1]) v += 100.0;  // a location shift of one group leaves its spread unchanged
  EXPECT_NEAR(levene_test(views(g), LeveneCentre::mean).statistic, w, 1e-9);
}

TEST(VarianceTests, DetectsAClearDifferenceInSpread) {
  std::vector<double> narrow, wide;
  for (int i = 0; i < 40; ++i) {
    const double u = std::sin(1.7 * i);  // deterministic spread in [-1, 1]
    narrow.push_back(40.0 + 1.0 * u);
    wide.push_back(40.0 + 5.0 * u);
  }
  EXPECT_LT(levene_test(narrow, wide, LeveneCentre::mean).p_value, 1e-6);
  EXPECT_LT(levene_test(narrow, wide, LeveneCentre::median).p_value, 1e-6);
}

TEST(VarianceTests, RejectsTooFewGroupsOrValues) {
  const std::vector<std::vector<double>> one = {{1, 2, 3}};
  EXPECT_THROW(levene_test(views(one), LeveneCentre::mean), std::invalid_argument);
  const std::vector<double> a = {1, 2, 3}, b = {4};
  EXPECT_THROW(levene_test(a, b, LeveneCentre::median), std::invalid_argument);
}

TEST(VarianceTests, NoSpreadAtAllGivesNaN) {
  const std::vector<double> a = {1, 1, 1}, b = {2, 2, 2};
  const FTestResult r = levene_test(a, b, LeveneCentre::mean);
  EXPECT_TRUE(std::isnan(r.statistic));
  EXPECT_TRUE(std::isnan(r.p_value));
}

}  // namespace clod::stats
