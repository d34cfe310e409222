#include "stats/field_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "clod/version.hpp"

namespace clod::stats {

namespace {

using nlohmann::json;

// Undefined values (NaN) are JSON null, not the non-standard NaN token.
json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// Fixed decimals for the Markdown table; an undefined value is an en dash.
std::string fixed(double x, int decimals) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, decimals) : std::string("–");
}

std::string signed_fixed(double x, int decimals) {
  return std::isfinite(x) ? fmt::format("{:+.{}f}", x, decimals) : std::string("–");
}

std::string p_value_text(double p) {
  if (!std::isfinite(p)) {
    return "–";
  }
  return p < 1e-4 ? fmt::format("{:.2e}", p) : fmt::format("{:.4f}", p);
}

// Shortest text that reads back to the same double; empty for NaN (a CSV "missing" cell).
std::string csv_number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : std::string(); }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) {
    return s;
  }
  std::string out = "\"";
  for (char c : s) {
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}

std::string markdown_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  }
  return out;
}

std::string utc_iso8601(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

json test_json(const FTestResult& t) {
  return {{"statistic", number(t.statistic)},
          {"dof", {t.dof_between, t.dof_within}},
          {"p_value", number(t.p_value)}};
}

json options_json(const FieldAnalysis& a) {
  const FieldOptions& o = a.options;
  return {{"baseline", a.structures[a.baseline].name},
          {"baseline_given", o.baseline.has_value()},
          {"target_depth_mm", o.target_depth ? json(*o.target_depth) : json(nullptr)},
          {"tolerance_mm", o.tolerance},
          {"confidence", o.confidence},
          {"alpha", o.alpha},
          {"bin_width_mm", o.bin_width},
          {"min_bins", o.min_bins},
          {"empty_bins", o.empty_bins},
          {"fit_weights", to_string(o.fit_weights)}};
}

double level_percent(const FieldAnalysis& a) { return a.options.confidence * 100.0; }

}  // namespace

const Comparison* comparison_of(const FieldAnalysis& a, std::size_t structure) {
  for (const auto& c : a.comparisons) {
    if (c.structure == structure) {
      return &c;
    }
  }
  return nullptr;
}

std::string field_table_markdown(const FieldAnalysis& a) {
  const FieldOptions& o = a.options;
  const std::string& base = a.structures[a.baseline].name;
  std::size_t total = 0;
  for (const auto& r : a.structures) {
    total += r.summary.n;
  }
  const std::string level = fmt::format("{:g} %", level_percent(a));
  std::string md = "# Sowing depth: field-trial analysis\n\n";
  md += fmt::format("Input `{}`: {} depths in {} structures. Baseline: **{}**. ", a.source, total,
                    a.structures.size(), markdown_text(base));
  md += fmt::format("Confidence level {}. ", level);
  md += o.target_depth
            ? fmt::format("Qualified band: {:g} ± {:g} mm.\n\n", *o.target_depth, o.tolerance)
            : std::string("No target depth given: no qualified rate.\n\n");

  md += "## Per structure\n\n";
  md += fmt::format(
      "| structure | n | mean (mm) | sd (mm) | CV (%) | min (mm) | max (mm) | range (mm) | mean "
      "{0} CI (mm) | sd {0} CI (mm) | 1 - CV (%) | qualified (%) | fit centre (mm) | fit width "
      "(mm) | fit R² |\n",
      level);
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : a.structures) {
    const auto& d = r.summary;
    const bool fitted = r.fit.converged;
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} – {} | {} – {} | {} | {} | {} "
        "| {} | {} |\n",
        markdown_text(r.name), d.n, fixed(d.mean, 2), fixed(d.sd, 2), fixed(d.cv * 100.0, 2),
        fixed(d.min, 2), fixed(d.max, 2), fixed(d.range, 2), fixed(r.mean_ci.lower, 2),
        fixed(r.mean_ci.upper, 2), fixed(r.sd_ci.lower, 2), fixed(r.sd_ci.upper, 2),
        fixed(r.stability * 100.0, 2), fixed(r.qualified_rate * 100.0, 1),
        fitted ? fixed(r.fit.curve.centre, 2) : "–", fitted ? fixed(r.fit.curve.width, 2) : "–",
        fitted ? fixed(r.fit.r_squared, 3) : "–");
  }
  md += fmt::format(
      "\nThe fit is a Gaussian A exp(-(x - centre)² / (2 width²)) fitted to the histogram counts "
      "by Levenberg-Marquardt ({}); R² is that of the counts.\n",
      o.fit_weights == FitWeights::poisson
          ? "Poisson weights 1 / max(expected count, 1), iterated: Poisson maximum likelihood"
          : "equal weights: ordinary least squares");
  for (const auto& r : a.structures) {
    if (!r.fit.converged) {
      md += fmt::format("No fit for {}: {}.\n", markdown_text(r.name), r.fit.message);
    }
  }

  if (!a.comparisons.empty()) {
    md += fmt::format("\n## Against the baseline ({})\n\n", markdown_text(base));
    md +=
        "Change = (x - x_baseline) / |x_baseline| × 100 %. Levene: absolute deviations from each "
        "group's mean; Brown-Forsythe: from each group's median; p = P(F(1, N - 2) > W). ";
    md += fmt::format("The spread verdict uses Brown-Forsythe at α = {:g}.\n\n", o.alpha);
    md +=
        "| structure | Δ mean (%) | Δ sd (%) | Δ CV (%) | Δ range (%) | Δ (1 - CV) (%) | Δ "
        "qualified (%) | s² / s²_baseline | Levene W | Levene p | Brown-Forsythe W | "
        "Brown-Forsythe p | spread vs baseline |\n";
    md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const auto& c : a.comparisons) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                        markdown_text(a.structures[c.structure].name),
                        signed_fixed(c.mean_change, 2), signed_fixed(c.sd_change, 2),
                        signed_fixed(c.cv_change, 2), signed_fixed(c.range_change, 2),
                        signed_fixed(c.stability_change, 2), signed_fixed(c.qualified_change, 2),
                        fixed(c.variance_ratio, 3), fixed(c.levene.statistic, 3),
                        p_value_text(c.levene.p_value), fixed(c.brown_forsythe.statistic, 3),
                        p_value_text(c.brown_forsythe.p_value), to_string(c.spread));
    }
  }
  if (a.levene_all) {
    md += "\n## All structures together\n\n| test | W | dof | p |\n|---|---:|---:|---:|\n";
    const auto row = [&](const char* name, const FTestResult& t) {
      md += fmt::format("| {} | {} | {:g}, {:g} | {} |\n", name, fixed(t.statistic, 3),
                        t.dof_between, t.dof_within, p_value_text(t.p_value));
    };
    row("Levene (equal variances, mean-centred)", *a.levene_all);
    row("Brown-Forsythe (equal variances, median-centred)", *a.brown_forsythe_all);
    row("one-way ANOVA (equal means)", *a.anova_all);
  }
  return md;
}

std::string field_table_csv(const FieldAnalysis& a) {
  std::string csv =
      "structure,n,mean_mm,sd_mm,cv_percent,min_mm,max_mm,range_mm,median_mm,mean_ci_low_mm,"
      "mean_ci_high_mm,sd_ci_low_mm,sd_ci_high_mm,stability_percent,qualified_percent,"
      "fit_amplitude,fit_centre_mm,fit_width_mm,fit_r2,fit_converged,mean_change_percent,"
      "sd_change_percent,cv_change_percent,range_change_percent,stability_change_percent,"
      "qualified_change_percent,variance_ratio,levene_w,levene_p,brown_forsythe_w,"
      "brown_forsythe_p,spread_vs_baseline\n";
  for (std::size_t s = 0; s < a.structures.size(); ++s) {
    const auto& r = a.structures[s];
    const auto& d = r.summary;
    const auto& f = r.fit;
    const double nan = std::nan("");
    csv += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", csv_text(r.name), d.n,
        csv_number(d.mean), csv_number(d.sd), csv_number(d.cv * 100.0), csv_number(d.min),
        csv_number(d.max), csv_number(d.range), csv_number(d.median), csv_number(r.mean_ci.lower),
        csv_number(r.mean_ci.upper), csv_number(r.sd_ci.lower), csv_number(r.sd_ci.upper),
        csv_number(r.stability * 100.0), csv_number(r.qualified_rate * 100.0),
        csv_number(f.converged ? f.curve.amplitude : nan),
        csv_number(f.converged ? f.curve.centre : nan),
        csv_number(f.converged ? f.curve.width : nan), csv_number(f.converged ? f.r_squared : nan),
        f.converged ? "true" : "false");
    if (const Comparison* c = comparison_of(a, s)) {
      csv += fmt::format(",{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_number(c->mean_change),
                         csv_number(c->sd_change), csv_number(c->cv_change),
                         csv_number(c->range_change), csv_number(c->stability_change),
                         csv_number(c->qualified_change), csv_number(c->variance_ratio),
                         csv_number(c->levene.statistic), csv_number(c->levene.p_value),
                         csv_number(c->brown_forsythe.statistic),
                         csv_number(c->brown_forsythe.p_value), csv_text(to_string(c->spread)));
    } else {
      csv += ",,,,,,,,,,,,baseline\n";
    }
  }
  return csv;
}

json field_summary_json(const FieldAnalysis& a) {
  json j;
  j["options"] = options_json(a);
  j["baseline"] = a.structures[a.baseline].name;
  json structures = json::array();
  for (const auto& r : a.structures) {
    const auto& d = r.summary;
    json fit = {{"converged", r.fit.converged},
                {"message", r.fit.message},
                {"amplitude", number(r.fit.curve.amplitude)},
                {"centre_mm", number(r.fit.curve.centre)},
                {"width_mm", number(r.fit.curve.width)},
                {"r_squared", number(r.fit.r_squared)},
                {"evaluations", r.fit.evaluations},
                {"reweightings", r.fit.reweightings},
                {"weights", to_string(r.fit.weights)}};
    structures.push_back({{"name", r.name},
                          {"n", d.n},
                          {"mean_mm", number(d.mean)},
                          {"sd_mm", number(d.sd)},
                          {"variance_mm2", number(d.variance)},
                          {"cv", number(d.cv)},
                          {"min_mm", number(d.min)},
                          {"max_mm", number(d.max)},
                          {"range_mm", number(d.range)},
                          {"median_mm", number(d.median)},
                          {"mean_ci_mm", {number(r.mean_ci.lower), number(r.mean_ci.upper)}},
                          {"sd_ci_mm", {number(r.sd_ci.lower), number(r.sd_ci.upper)}},
                          {"stability_coefficient", number(r.stability)},
                          {"qualified_rate", number(r.qualified_rate)},
                          {"histogram",
                           {{"edges_mm", r.histogram.edges},
                            {"counts", r.histogram.counts},
                            {"bin_width_mm", r.histogram.width}}},
                          {"gaussian_fit", fit}});
  }
  j["structures"] = structures;
  json comparisons = json::array();
  for (const auto& c : a.comparisons) {
    comparisons.push_back({{"structure", a.structures[c.structure].name},
                           {"baseline", a.structures[a.baseline].name},
                           {"change_percent",
                            {{"mean", number(c.mean_change)},
                             {"sd", number(c.sd_change)},
                             {"cv", number(c.cv_change)},
                             {"range", number(c.range_change)},
                             {"stability_coefficient", number(c.stability_change)},
                             {"qualified_rate", number(c.qualified_change)}}},
                           {"variance_ratio", number(c.variance_ratio)},
                           {"levene", test_json(c.levene)},
                           {"brown_forsythe", test_json(c.brown_forsythe)},
                           {"spread", to_string(c.spread)}});
  }
  j["comparisons"] = comparisons;
  if (a.levene_all) {
    j["all_structures"] = {{"levene", test_json(*a.levene_all)},
                           {"brown_forsythe", test_json(*a.brown_forsythe_all)},
                           {"anova_means", test_json(*a.anova_all)}};
  } else {
    j["all_structures"] = nullptr;
  }
  return j;
}

json field_run_json(const FieldAnalysis& a, const DepthTable& table, const FieldRunInfo& info) {
  const auto now = std::chrono::system_clock::now();
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(info.input, ec);
  return {{"command", "clod field"},
          {"clod_version", kVersion},
          {"git_revision", kGitRevision},
          {"input",
           {{"path", info.input},
            {"absolute_path", ec ? info.input : absolute.string()},
            {"bytes", table.bytes},
            {"fnv1a64", fmt::format("{:016x}", table.fnv1a64)},
            {"rows", table.rows},
            {"structures", table.structures}}},
          {"columns", {{"structure", info.columns.structure}, {"depth", info.columns.depth}}},
          {"options", options_json(a)},
          {"started_utc", utc_iso8601(info.started)},
          {"finished_utc", utc_iso8601(now)},
          {"wall_seconds", std::chrono::duration<double>(now - info.started).count()},
          {"figure", info.figure}};
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error("cannot write " + partial.string());
    }
    out << text;
    out.close();
    if (!out) {
      throw std::runtime_error("error while writing " + partial.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    throw std::runtime_error("cannot rename " + partial.string() + ": " + ec.message());
  }
}

std::vector<std::filesystem::path> write_field_tables(const FieldAnalysis& a,
                                                      const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  }
  std::vector<std::filesystem::path> paths = {dir / "table.md", dir / "table.csv",
                                              dir / "summary.json"};
  write_text_file(paths[0], field_table_markdown(a));
  write_text_file(paths[1], field_table_csv(a));
  write_text_file(paths[2], field_summary_json(a).dump(2) + "\n");
  return paths;
}

}  // namespace clod::stats
