#pragma once
// The figure of the field analysis: each structure's histogram with its fitted Gaussian, drawn by
// gnuplot (an optional tool: the tables never depend on it).
#include <filesystem>
#include <optional>
#include <string>

#include "stats/field_analysis.hpp"

namespace clod::stats {

/// The first executable file called `program` in the directories of `path_list` (a PATH-style,
/// ':'-separated list), or nothing.
std::optional<std::filesystem::path> find_program_on_path(const std::string& program,
                                                          const std::string& path_list);

/// A gnuplot script that writes `png_name` and `svg_name` (relative to gnuplot's working
/// directory): one panel per structure with the counts as boxes and the fitted curve as a line.
std::string field_gnuplot_script(const FieldAnalysis& a, const std::string& png_name,
                                 const std::string& svg_name);

/// Outcome of drawing the figure.
struct FigureResult {
  bool written = false;  ///< both images exist
  std::string note;      ///< one line: what was done, or why not
};

/// Writes `dir`/histograms.gp and runs `gnuplot` on it inside `dir` to make histograms.png and
/// histograms.svg. When gnuplot is not on PATH (`path_list`), writes only the script and says so.
FigureResult write_field_figure(const FieldAnalysis& a, const std::filesystem::path& dir,
                                const std::string& path_list);

}  // namespace clod::stats
