#pragma once
// The sweep's aggregation (docs/sweep.md): one row per case (cases.csv) and, per experiment x
// design x speed and headline figure, the replicates' statistics with the difference to the
// original disk, its Welch interval and p-value, and the ranking of the designs (summary.csv,
// summary.json). Nothing here depends on wall times or order of finishing, so an interrupted and
// resumed sweep writes the same bytes as an uninterrupted one.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/sweep/sweep_plan.hpp"
#include "study/sweep/sweep_state.hpp"

namespace clod::study {

struct GroupStats {
  std::size_t n = 0;
  double mean = 0.0;
  std::optional<double> sd, se, ci_lo, ci_hi;  ///< need n >= 2
  double min = 0.0, max = 0.0;
};

/// Difference of two independent samples' means (a - b) with Welch's unequal-variance t: the
/// 95 % interval from the Welch-Satterthwaite degrees of freedom, and the two-sided p-value.
struct WelchResult {
  double diff = 0.0;
  std::optional<double> ci_lo, ci_hi, p;  ///< need n >= 2 in both and a non-zero spread
  double dof = 0.0;
};

GroupStats group_stats(const std::vector<double>& x, double level = 0.95);
WelchResult welch(const std::vector<double>& a, const std::vector<double>& b, double level = 0.95);

struct SummaryRow {
  std::string experiment, design, profile;
  double magnification = 0.0;
  std::optional<double> speed_kmh;
  std::string figure, unit;
  bool primary = false;
  GroupStats stats;
  std::optional<WelchResult> vs_original;
  std::optional<int> rank;
};

struct SweepSummary {
  std::size_t total = 0, finished = 0;
  std::vector<std::pair<std::string, std::string>> failed;  ///< case, reason
  std::vector<std::string> warnings;
  std::vector<SummaryRow> rows;
  /// By experiment with primary rows: true where the highest value ranks first.
  std::map<std::string, bool> highest_first;
  bool complete() const { return finished == total; }
};

SweepSummary summarize(const SweepPlan& plan, const std::vector<CaseState>& states);

/// Writes cases.csv, summary.csv and summary.json into `dir` (each through a temporary file).
void write_summary(const std::string& dir, const SweepPlan& plan,
                   const std::vector<CaseState>& states, const SweepSummary& summary,
                   const nlohmann::ordered_json& provenance);

}  // namespace clod::study
