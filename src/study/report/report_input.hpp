#pragma once
// What `clod report` reads from a sweep folder (docs/report.md): summary.json, cases.csv and
// each case's timeseries.csv and experiment.json. summary.json must be there and well formed (an
// InputError names the file and key otherwise); the rest may be missing in an unfinished sweep,
// and the page then says what it lacks.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace clod::study {

/// One row of summary.json's `rows`: a figure of one design in one experiment (and speed).
/// Numbers the sweep wrote as null are NaN.
struct ReportRow {
  std::string experiment;           ///< soil-cutting, soil-seeding, straw-cutting, straw-seeding
  std::string design;               ///< "original" or PROFILE-MAGx, e.g. "no1-1000x"
  std::string profile;              ///< original, no1, ...
  double magnification = 0.0;       ///< NaN when null
  std::optional<double> speed_kmh;  ///< [km/h], empty for the cutting tests
  std::string figure;               ///< peak_force, broken_percent, ...
  std::string unit;
  bool primary = false;  ///< the figure the experiment's designs are ranked by
  int n = 0;             ///< finished replicates
  double mean = 0.0, sd = 0.0, se = 0.0, ci_lo = 0.0, ci_hi = 0.0, min = 0.0, max = 0.0;
  double diff = 0.0, diff_ci_lo = 0.0, diff_ci_hi = 0.0;  ///< design minus the original
  double p_welch = 0.0;                                   ///< Welch's t test of diff
  std::optional<int> rank;                                ///< 1 = best (primary rows only)
};

struct FailedCase {
  std::string name;
  std::string reason;
};

/// summary.json of a sweep folder.
struct ReportSummary {
  bool complete = false;
  int cases_total = 0;
  int cases_finished = 0;
  std::vector<FailedCase> failed;
  std::vector<std::string> warnings;
  std::vector<ReportRow> rows;
  std::vector<std::pair<std::string, std::string>> provenance;  ///< key, value as text
  /// summary.json's `ranking`, by experiment: true where the highest value ranks first. Empty
  /// for a summary written before the key existed.
  std::map<std::string, bool> highest_first;
};

/// Checks and converts a parsed summary.json; `file` names it in errors (InputError, with the
/// key path, e.g. "rows.3.mean").
ReportSummary parse_sweep_summary(const nlohmann::json& j, const std::string& file);
/// Reads DIR/summary.json. Throws InputError for a missing folder or file, bad JSON or bad keys.
ReportSummary read_sweep_summary(const std::filesystem::path& dir);

/// One row of cases.csv.
struct CaseEntry {
  std::string name;
  std::string experiment;
  std::string design;
  std::optional<double> speed_kmh;
  int replicate = 0;
  std::string status;         ///< finished, failed, running, interrupted, ...
  double wall_seconds = 0.0;  ///< NaN when empty
};

/// Reads DIR/cases.csv; an empty list when there is none. Throws InputError when a column of the
/// contract is missing from its header.
std::vector<CaseEntry> read_cases_csv(const std::filesystem::path& dir);

/// The time series of one case that the report draws.
struct CaseSeries {
  std::vector<double> time;            ///< [s]
  std::vector<double> force;           ///< [N] |F| on the opener (empty: no opener.f column)
  std::vector<double> broken_percent;  ///< [%] bonds broken by the cut (empty: no bonds)
};

/// Reads CASE_DIR/timeseries.csv (and experiment.json for the bonds intact at the touch); an
/// empty result when the file is missing. Rows cut short (a running case) are skipped.
CaseSeries read_case_series(const std::filesystem::path& case_dir);

/// A `clod field` results folder as the report shows it.
// NOLINTNEXTLINE(bugprone-exception-escape): nlohmann::json's moves are not noexcept-marked
struct FieldResults {
  std::string dir;         ///< as given
  nlohmann::json summary;  ///< its summary.json
  std::string figure_svg;  ///< histograms.svg made fit to inline; empty when there is none
};

/// Everything the page shows, read before anything is written.
struct ReportInput {
  std::string dir;  ///< the sweep folder, as given
  ReportSummary summary;
  std::vector<CaseEntry> cases;
  std::map<std::string, CaseSeries> series;  ///< by case name (finished cases with a timeseries)
  std::vector<FieldResults> fields;
  /// A calibration folder's calibration.svg (clod calibrate, docs/calibration.md), or empty.
  std::string calibration_svg;
};

}  // namespace clod::study
