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

/// The page, from what was read.
std::string render_report(const ReportInput& input);

/// Reads DIR (and the field folders), then writes the page. Throws InputError (exit 2) before
/// writing anything when DIR or a field folder is not what the contract says.
ReportOutcome write_report(const ReportOptions& options);

}  // namespace clod::study
