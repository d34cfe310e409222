#pragma once
// `clod report DIR`: one self-contained HTML page (inline SVG and CSS, nothing fetched) from a
// sweep folder: the paper's result figures redrawn from our runs with the paper's printed values
// beside them, the opener force and bond breakage over time, the summary table and ranking,
// warnings and failed cases, and optionally the results of `clod field` (docs/report.md).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "study/report/report_input.hpp"

namespace clod::study {

struct ReportOptions {
  std::filesystem::path dir;                      ///< the sweep folder
  std::filesystem::path out;                      ///< empty: DIR/report.html
  std::vector<std::filesystem::path> field_dirs;  ///< results folders of `clod field`
};

struct ReportOutcome {
  std::filesystem::path out;
  std::size_t bar_charts = 0;
  std::size_t line_charts = 0;
  std::size_t rows = 0;
  bool complete = false;
};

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

/// Reads a `clod field` folder: summary.json is required (InputError otherwise).
FieldResults read_field_results(const std::filesystem::path& dir);
/// A gnuplot SVG made fit to sit inside HTML: no XML prolog or doctype, no script, no xlink
/// namespace declaration (HTML knows xlink:href without it).
std::string inline_svg(const std::string& svg);

/// The data-chart id of an experiment's bar chart: "soil-cutting", "soil-seeding-5kmh".
std::string chart_id(const std::string& experiment, std::optional<double> speed_kmh);
/// "original", "No. 1 1000x", "myprofile 500x".
std::string design_label(const std::string& profile, double magnification);

/// The page, from what was read.
std::string render_report(const ReportInput& input);

/// Reads DIR (and the field folders), then writes the page. Throws InputError (exit 2) before
/// writing anything when DIR or a field folder is not what the contract says.
ReportOutcome write_report(const ReportOptions& options);

}  // namespace clod::study
