// `clod field DEPTHS.csv`: sowing-depth statistics per opener structure, Gaussian fits of the
// histograms and the comparison with a baseline structure (docs/field.md).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "stats/field_analysis.hpp"
#include "stats/field_figure.hpp"
#include "stats/field_report.hpp"

namespace clod::cli {

namespace {

struct FieldSettings {
  std::string input;                    ///< CSV of depths
  std::string out = "field-results";    ///< output folder
  std::string baseline;                 ///< structure name (only when given)
  double target_depth = 0.0;            ///< [mm] (only when given)
  stats::FieldOptions options;          ///< the rest of the analysis settings
  stats::DepthColumns columns;          ///< CSV column names
  std::string fit_weights = "poisson";  ///< "poisson" or "equal"
  bool no_figure = false;               ///< skip gnuplot
  bool quiet = false;                   ///< print nothing on success
};

std::string cell(double x, int decimals) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, decimals) : std::string("-");
}

std::string p_cell(double p) {
  if (!std::isfinite(p)) {
    return "-";
  }
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p);
}

void print_summary(const stats::FieldAnalysis& a, const std::string& out, bool figure) {
  fmt::print("clod field: {} structures, baseline '{}'\n", a.structures.size(),
             a.structures[a.baseline].name);
  fmt::print("{:<16} {:>5} {:>8} {:>7} {:>7} {:>8} {:>11} {:>7} {:>9}  {}\n", "structure", "n",
             "mean_mm", "sd_mm", "cv_%", "1-cv_%", "qualified_%", "fit_R2", "BF_p", "spread");
  for (std::size_t s = 0; s < a.structures.size(); ++s) {
    const auto& r = a.structures[s];
    const auto* c = stats::comparison_of(a, s);
    fmt::print("{:<16} {:>5} {:>8} {:>7} {:>7} {:>8} {:>11} {:>7} {:>9}  {}\n", r.name, r.summary.n,
               cell(r.summary.mean, 2), cell(r.summary.sd, 2), cell(r.summary.cv * 100.0, 2),
               cell(r.stability * 100.0, 2), cell(r.qualified_rate * 100.0, 1),
               r.fit.converged ? cell(r.fit.r_squared, 3) : std::string("-"),
               c ? p_cell(c->brown_forsythe.p_value) : std::string("-"),
               c ? stats::to_string(c->spread) : "baseline");
  }
  fmt::print("wrote {}/ (table.md, table.csv, summary.json, run.json{})\n", out,
             figure ? ", histograms.png, histograms.svg" : "");
}

void run_field(const FieldSettings& s, const CLI::Option* baseline, const CLI::Option* target,
               CommandContext& ctx) {
  const auto started = std::chrono::system_clock::now();
  stats::FieldOptions options = s.options;
  if (baseline->count() > 0) {
    options.baseline = s.baseline;
  }
  if (target->count() > 0) {
    options.target_depth = s.target_depth;
  }
  options.fit_weights =
      s.fit_weights == "equal" ? stats::FitWeights::equal : stats::FitWeights::poisson;

  // Every input is read and checked before anything is written.
  const stats::DepthTable table = stats::read_depth_csv(s.input, s.columns);
  const stats::FieldAnalysis analysis = stats::analyse_field(table, options);

  const std::filesystem::path dir = s.out;
  stats::write_field_tables(analysis, dir);
  stats::FieldRunInfo info{s.input, s.columns, started, "not requested (--no-figure)"};
  bool figure = false;
  if (!s.no_figure) {
    const char* path = std::getenv("PATH");
    const auto result = stats::write_field_figure(analysis, dir, path ? path : "");
    figure = result.written;
    info.figure = result.note;
    if (!result.written) {
      std::fprintf(stderr, "clod field: notice: %s\n", result.note.c_str());
    }
  }
  stats::write_text_file(dir / "run.json",
                         stats::field_run_json(analysis, table, info).dump(2) + "\n");
  if (!s.quiet) {
    print_summary(analysis, s.out, figure);
  }
  ctx.exit_code = 0;
}

}  // namespace

void add_field_command(CLI::App& app, CommandContext& ctx) {
  auto s = std::make_shared<FieldSettings>();
  CLI::App* cmd = app.add_subcommand(
      "field", "Sowing-depth statistics, Gaussian fits and stability comparison of a field trial");
  cmd->add_option("depths", s->input, "CSV with one row per measured depth")
      ->required()
      ->type_name("DEPTHS.csv");
  CLI::Option* baseline = cmd->add_option(
      "--baseline", s->baseline,
      "Reference structure (default: 'original' if present, else the first in the file)");
  CLI::Option* target = cmd->add_option("--target-depth", s->target_depth,
                                        "Intended sowing depth in mm; enables the qualified rate");
  cmd->add_option("--tolerance", s->options.tolerance,
                  "Half-width in mm of the qualified band target +- tolerance")
      ->capture_default_str();
  cmd->add_option("--confidence", s->options.confidence, "Level of the confidence intervals")
      ->capture_default_str();
  cmd->add_option("--alpha", s->options.alpha,
                  "Significance level of the spread verdict (Brown-Forsythe)")
      ->capture_default_str();
  cmd->add_option("--bin-width", s->options.bin_width,
                  "Histogram bin width in mm (0: Freedman-Diaconis rule per structure)")
      ->capture_default_str();
  cmd->add_option("--fit-weights", s->fit_weights,
                  "Weights of the Gaussian fit to the counts: poisson (maximum likelihood) or "
                  "equal (ordinary least squares)")
      ->check(CLI::IsMember({"poisson", "equal"}))
      ->capture_default_str();
  cmd->add_option("--structure-column", s->columns.structure, "Column with the structure name")
      ->capture_default_str();
  cmd->add_option("--depth-column", s->columns.depth, "Column with the depth in mm")
      ->capture_default_str();
  cmd->add_option("--out", s->out, "Output folder")->capture_default_str();
  cmd->add_flag("--no-figure", s->no_figure, "Do not draw the figure (gnuplot)");
  cmd->add_flag("--quiet", s->quiet, "Print nothing on success");
  cmd->callback([s, baseline, target, &ctx] { run_field(*s, baseline, target, ctx); });
}

}  // namespace clod::cli
