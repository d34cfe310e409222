#pragma once
// Tests of equal variances across k groups that do not assume the groups share a mean.
#include <span>
#include <vector>

namespace clod::stats {

/// Which centre the absolute deviations are taken from.
enum class LeveneCentre {
  mean,    ///< Levene (1960): z = |x - group mean|
  median,  ///< Brown & Forsythe (1974): z = |x - group median|, robust to skewed or heavy tails
};

/// Result of a one-way test whose statistic is F-distributed under the null hypothesis.
struct FTestResult {
  double statistic = 0.0;    ///< W [-]
  double dof_between = 0.0;  ///< k - 1 [-]
  double dof_within = 0.0;   ///< N - k [-]
  double p_value = 0.0;      ///< P(F_{k-1, N-k} > W) [-]
};

/// Levene's test (centre = mean) or the Brown-Forsythe test (centre = median) of H0: all groups
/// have the same variance. With z_ij = |x_ij - c_i| (c_i the group's mean or median), N values in
/// k groups of n_i, group means zbar_i and grand mean zbar of the z (NIST/SEMATECH e-Handbook of
/// Statistical Methods, section 1.3.5.10):
///   W = (N - k) / (k - 1) * sum_i n_i (zbar_i - zbar)^2 / sum_i sum_j (z_ij - zbar_i)^2,
/// which is the one-way ANOVA F statistic of the z; W ~ F(k - 1, N - k) under H0.
/// Needs k >= 2 groups, each of at least 2 finite values (throws otherwise). W is NaN (and so is
/// the p-value) when every deviation equals its group's mean deviation (no within-group spread).
FTestResult levene_test(std::span<const std::span<const double>> groups, LeveneCentre centre);

/// Convenience form for two samples.
FTestResult levene_test(std::span<const double> a, std::span<const double> b, LeveneCentre centre);

/// One-way analysis of variance F test of H0: all groups have the same mean (Fisher):
/// F = [sum_i n_i (xbar_i - xbar)^2 / (k - 1)] / [sum_i sum_j (x_ij - xbar_i)^2 / (N - k)].
FTestResult one_way_anova(std::span<const std::span<const double>> groups);

}  // namespace clod::stats
