#pragma once
// Writers of the field-trial results: table.md, table.csv, summary.json, run.json (docs/field.md).
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stats/field_analysis.hpp"

namespace clod::stats {

/// How a report was made, for run.json.
struct FieldRunInfo {
  std::string input;                              ///< the CSV path as given
  DepthColumns columns;                           ///< column names used
  std::chrono::system_clock::time_point started;  ///< when the command started
  std::string figure = "not requested";           ///< what became of the figure
};

/// The comparison of a structure, or nullptr for the baseline.
const Comparison* comparison_of(const FieldAnalysis& a, std::size_t structure);

/// The Markdown tables (per structure; against the baseline; all structures at once).
std::string field_table_markdown(const FieldAnalysis& a);

/// One CSV row per structure with every measure; comparison columns are empty for the baseline
/// and undefined values (NaN) are empty cells.
std::string field_table_csv(const FieldAnalysis& a);

/// summary.json: options, per-structure results with histograms and fits, comparisons, tests.
nlohmann::json field_summary_json(const FieldAnalysis& a);

/// run.json: clod version and revision, input (path, bytes, digest, rows), options, times.
nlohmann::json field_run_json(const FieldAnalysis& a, const DepthTable& table,
                              const FieldRunInfo& info);

/// Writes `text` to `path` through a temporary file and a rename, so that a reader never sees a
/// half-written file. Throws std::runtime_error on failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// Creates `dir` and writes table.md, table.csv and summary.json; returns the paths written.
std::vector<std::filesystem::path> write_field_tables(const FieldAnalysis& a,
                                                      const std::filesystem::path& dir);

}  // namespace clod::stats
