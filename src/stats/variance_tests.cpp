#include "stats/variance_tests.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "stats/descriptive.hpp"
#include "stats/distributions.hpp"

namespace clod::stats {

namespace {

void require_groups(std::span<const std::span<const double>> groups, const char* what) {
  if (groups.size() < 2) {
    throw std::invalid_argument(std::string(what) + ": at least 2 groups are needed");
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].size() < 2) {
      throw std::invalid_argument(std::string(what) + ": group " + std::to_string(g) +
                                  " has fewer than 2 values");
    }
    for (double x : groups[g]) {
      if (!std::isfinite(x)) {
        throw std::invalid_argument(std::string(what) + ": group " + std::to_string(g) +
                                    " holds a value that is not finite");
      }
    }
  }
}

double group_mean(std::span<const double> x) {
  double sum = 0.0;
  for (double v : x) {
    sum += v;
  }
  return sum / static_cast<double>(x.size());
}

}  // namespace

FTestResult one_way_anova(std::span<const std::span<const double>> groups) {
  require_groups(groups, "one_way_anova");
  const auto k = static_cast<double>(groups.size());
  double total = 0.0, count = 0.0;
  for (auto g : groups) {
    for (double v : g) {
      total += v;
    }
    count += static_cast<double>(g.size());
  }
  const double grand = total / count;
  double between = 0.0, within = 0.0;
  for (auto g : groups) {
    const double m = group_mean(g);
    between += static_cast<double>(g.size()) * (m - grand) * (m - grand);
    for (double v : g) {
      within += (v - m) * (v - m);
    }
  }
  FTestResult r;
  r.dof_between = k - 1.0;
  r.dof_within = count - k;
  if (within > 0.0) {
    r.statistic = (between / r.dof_between) / (within / r.dof_within);
    r.p_value = f_upper_tail(r.statistic, r.dof_between, r.dof_within);
  } else {
    r.statistic = std::numeric_limits<double>::quiet_NaN();
    r.p_value = r.statistic;
  }
  return r;
}

FTestResult levene_test(std::span<const std::span<const double>> groups, LeveneCentre centre) {
  require_groups(groups, "levene_test");
  // The test is the ANOVA of the absolute deviations from each group's centre.
  std::vector<std::vector<double>> deviations(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double c = centre == LeveneCentre::mean ? group_mean(groups[g]) : median(groups[g]);
    deviations[g].reserve(groups[g].size());
    for (double v : groups[g]) {
      deviations[g].push_back(std::fabs(v - c));
    }
  }
  std::vector<std::span<const double>> views(deviations.begin(), deviations.end());
  return one_way_anova(views);
}

FTestResult levene_test(std::span<const double> a, std::span<const double> b, LeveneCentre centre) {
  const std::span<const double> groups[] = {a, b};
  return levene_test(groups, centre);
}

}  // namespace clod::stats
