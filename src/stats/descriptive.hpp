#pragma once
// Descriptive statistics of one sample and the classical confidence intervals for a normal sample.
// Values carry the unit of the data (written "u" below: mm for sowing depths).
#include <cstddef>
#include <span>

namespace clod::stats {

/// Summary of one sample. Standard deviation and variance use the n - 1 (Bessel) denominator.
struct Descriptive {
  std::size_t n = 0;      ///< number of values
  double mean = 0.0;      ///< arithmetic mean [u]
  double variance = 0.0;  ///< sample variance s^2 = sum (x - mean)^2 / (n - 1) [u^2]
  double sd = 0.0;        ///< sample standard deviation s [u]
  double cv = 0.0;        ///< coefficient of variation s / mean [-] (NaN when mean == 0)
  double min = 0.0;       ///< smallest value [u]
  double max = 0.0;       ///< largest value [u]
  double range = 0.0;     ///< max - min [u]
  double median = 0.0;    ///< middle value (mean of the two middle values for even n) [u]
};

/// Closed interval [lower, upper].
struct Interval {
  double lower = 0.0;  ///< [u]
  double upper = 0.0;  ///< [u]
};

/// Mean, variance, spread and extremes of `values` (n >= 2, all finite; throws otherwise).
/// The sums are taken about a first-pass mean (two-pass algorithm) so that large offsets, such as
/// depths of 40 mm with a spread of 0.01 mm, lose no digits.
Descriptive describe(std::span<const double> values);

/// Sample quantile by linear interpolation between order statistics (Hyndman & Fan 1996, type 7,
/// the default of R and NumPy): h = (n - 1) p, q = x_(floor h) + (h - floor h)(x_(floor h + 1) -
/// x_(floor h)), zero-based order statistics. 0 <= p <= 1, n >= 1.
double quantile(std::span<const double> values, double p);

/// Median (type-7 quantile at p = 0.5).
double median(std::span<const double> values);

/// Confidence interval of the mean of a normal sample: mean -+ t_{1-a/2, n-1} s / sqrt(n), with
/// a = 1 - level (Student 1908). level in (0, 1), e.g. 0.95.
Interval mean_confidence_interval(const Descriptive& d, double level);

/// Confidence interval of the standard deviation of a normal sample, from (n - 1) s^2 / sigma^2 ~
/// chi^2_{n-1}: [s sqrt((n-1)/chi^2_{1-a/2}), s sqrt((n-1)/chi^2_{a/2})]. level in (0, 1).
Interval sd_confidence_interval(const Descriptive& d, double level);

/// Share of values with lower <= x <= upper, in [0, 1] (NaN for an empty sample).
double share_within(std::span<const double> values, double lower, double upper);

/// Coefficient of determination of a fit: R^2 = 1 - SS_res / SS_tot, SS_res = sum (y - yhat)^2,
/// SS_tot = sum (y - mean y)^2. NaN when SS_tot == 0. Sizes must match (throws otherwise).
double r_squared(std::span<const double> observed, std::span<const double> predicted);

}  // namespace clod::stats
