#include "study/report/paper_values.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "study/experiment/experiment.hpp"

namespace clod::study {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// STUDY.md section 6, in its order. Where a sentence gives a magnification for No. 1 only (soil
// and straw cutting), No. 2 and No. 3 are placed at that magnification, marked not printed.
constexpr std::array<PaperValue, 32> kValues{{
    {"soil-cutting", "original", 0, true, 0, 224.57, 12.71, "N"},
    {"soil-cutting", "no1", 1000, true, 0, 330.61, 13.27, "N"},
    {"soil-cutting", "no2", 1000, false, 0, 261.14, 15.20, "N"},
    {"soil-cutting", "no3", 1000, false, 0, 275.29, 14.01, "N"},
    {"soil-seeding", "original", 0, true, 1, 224.58, kNone, "N"},
    {"soil-seeding", "no1", 1000, true, 1, 285.38, 9.11, "N"},
    {"soil-seeding", "no2", 1000, true, 1, 251.53, 9.77, "N"},
    {"soil-seeding", "no3", 1000, true, 1, 246.23, 8.98, "N"},
    {"soil-seeding", "original", 0, true, 3, 244.05, 9.91, "N"},
    {"soil-seeding", "no1", 500, true, 3, 214.81, 10.23, "N"},
    {"soil-seeding", "no2", 500, true, 3, 190.88, 10.21, "N"},
    {"soil-seeding", "no3", 500, true, 3, 157.13, 10.11, "N"},
    {"soil-seeding", "original", 0, true, 5, 244.05, 9.91, "N"},
    {"soil-seeding", "no1", 1000, true, 5, 291.91, 9.71, "N"},
    {"soil-seeding", "no2", 2000, true, 5, 299.70, 10.21, "N"},
    {"soil-seeding", "no3", 1000, true, 5, 319.66, 9.98, "N"},
    {"straw-cutting", "original", 0, true, 0, 62.58, 0.54, "%"},
    {"straw-cutting", "no1", 1000, true, 0, 64.01, 0.22, "%"},
    {"straw-cutting", "no2", 1000, false, 0, 62.35, 0.20, "%"},
    {"straw-cutting", "no3", 1000, false, 0, 61.55, 0.27, "%"},
    {"straw-seeding", "original", 0, true, 1, 61.96, 0.51, "%"},
    {"straw-seeding", "no1", 500, true, 1, 61.95, kNone, "%"},
    {"straw-seeding", "no2", 2000, true, 1, 64.25, 0.61, "%"},
    {"straw-seeding", "no3", 2000, true, 1, 62.81, 0.33, "%"},
    {"straw-seeding", "original", 0, true, 3, 59.26, 0.97, "%"},
    {"straw-seeding", "no1", 1000, true, 3, 63.14, 1.22, "%"},
    {"straw-seeding", "no2", 2000, true, 3, 67.09, 1.51, "%"},
    {"straw-seeding", "no3", 1000, true, 3, 63.58, 1.20, "%"},
    {"straw-seeding", "original", 0, true, 5, 60.85, 1.11, "%"},
    {"straw-seeding", "no1", 500, true, 5, 67.07, 1.01, "%"},
    {"straw-seeding", "no2", 2000, true, 5, 64.18, 1.57, "%"},
    {"straw-seeding", "no3", 500, true, 5, 67.41, 1.03, "%"},
}};

}  // namespace

std::span<const PaperValue> paper_values() { return kValues; }

const PaperValue* find_paper_value(std::string_view experiment, std::string_view profile,
                                   double magnification, std::optional<double> speed_kmh) {
  const double speed = speed_kmh.value_or(0.0);
  for (const PaperValue& v : kValues) {
    if (v.experiment != experiment || v.profile != profile || v.speed_kmh != speed) {
      continue;
    }
    if (profile == "original" || v.magnification == magnification) {
      return &v;
    }
  }
  return nullptr;
}

std::string_view paper_figure(std::string_view experiment) {
  return experiment_traits(std::string(experiment)).paper_figure;  // the registry outlives it
}

}  // namespace clod::study
