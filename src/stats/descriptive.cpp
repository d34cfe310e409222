#include "stats/descriptive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "stats/distributions.hpp"

namespace clod::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_finite(std::span<const double> values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string(what) + ": value " + std::to_string(i) +
                                  " is not finite");
    }
  }
}

void require_level(double level, const char* what) {
  if (!(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument(std::string(what) + ": confidence level must be in (0, 1)");
  }
}

// Type-7 quantile of values already sorted ascending.
double sorted_quantile(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) {
    return sorted.back();
  }
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

}  // namespace

Descriptive describe(std::span<const double> values) {
  if (values.size() < 2) {
    throw std::invalid_argument("describe: at least 2 values are needed, got " +
                                std::to_string(values.size()));
  }
  require_finite(values, "describe");
  Descriptive d;
  d.n = values.size();
  const double n = static_cast<double>(d.n);
  double sum = 0.0;
  for (double x : values) {
    sum += x;
  }
  const double first_mean = sum / n;
  // Second pass with the compensation term of Chan, Golub & LeVeque (1983), eq. 1.7: it removes the
  // rounding error of the first-pass mean from the sum of squares.
  double sum_dev = 0.0, sum_dev2 = 0.0;
  for (double x : values) {
    const double dev = x - first_mean;
    sum_dev += dev;
    sum_dev2 += dev * dev;
  }
  d.mean = first_mean + sum_dev / n;
  d.variance = std::max(0.0, (sum_dev2 - sum_dev * sum_dev / n) / (n - 1.0));
  d.sd = std::sqrt(d.variance);
  d.cv = d.mean != 0.0 ? d.sd / d.mean : kNaN;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  d.min = *lo;
  d.max = *hi;
  d.range = d.max - d.min;
  d.median = median(values);
  return d;
}

double quantile(std::span<const double> values, double p) {
  if (values.empty()) {
    throw std::invalid_argument("quantile: empty sample");
  }
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument("quantile: p must be in [0, 1]");
  }
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted_quantile(sorted, p);
}

double median(std::span<const double> values) { return quantile(values, 0.5); }

Interval mean_confidence_interval(const Descriptive& d, double level) {
  require_level(level, "mean_confidence_interval");
  if (d.n < 2) {
    throw std::invalid_argument("mean_confidence_interval: n < 2");
  }
  const double dof = static_cast<double>(d.n - 1);
  const double t = student_t_quantile(0.5 + 0.5 * level, dof);
  const double half = t * d.sd / std::sqrt(static_cast<double>(d.n));
  return {d.mean - half, d.mean + half};
}

Interval sd_confidence_interval(const Descriptive& d, double level) {
  require_level(level, "sd_confidence_interval");
  if (d.n < 2) {
    throw std::invalid_argument("sd_confidence_interval: n < 2");
  }
  const double dof = static_cast<double>(d.n - 1);
  const double alpha = 1.0 - level;
  const double chi_upper = chi_squared_quantile(1.0 - 0.5 * alpha, dof);
  const double chi_lower = chi_squared_quantile(0.5 * alpha, dof);
  return {d.sd * std::sqrt(dof / chi_upper), d.sd * std::sqrt(dof / chi_lower)};
}

double share_within(std::span<const double> values, double lower, double upper) {
  if (values.empty()) {
    return kNaN;
  }
  const auto inside = std::count_if(values.begin(), values.end(),
                                    [&](double x) { return x >= lower && x <= upper; });
  return static_cast<double>(inside) / static_cast<double>(values.size());
}

double r_squared(std::span<const double> observed, std::span<const double> predicted) {
  if (observed.size() != predicted.size() || observed.empty()) {
    throw std::invalid_argument("r_squared: observed and predicted must be non-empty, same size");
  }
  double mean = 0.0;
  for (double y : observed) {
    mean += y;
  }
  mean /= static_cast<double>(observed.size());
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    ss_res += (observed[i] - predicted[i]) * (observed[i] - predicted[i]);
    ss_tot += (observed[i] - mean) * (observed[i] - mean);
  }
  return ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : kNaN;
}

}  // namespace clod::stats
