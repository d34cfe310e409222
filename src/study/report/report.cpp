#include "study/report/report.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/provenance.hpp"
#include "study/chart/svg_chart.hpp"
#include "study/report/paper_values.hpp"
#include "study/report/report_charts.hpp"
#include "study/report/report_page.hpp"
#include "study/sweep/sweep_plan.hpp"

namespace clod::study {
namespace fs = std::filesystem;

namespace {

using Out = std::back_insert_iterator<std::string>;

std::string esc(const std::string& s) { return html_escape(s); }

std::string num(double v) { return format_number(v); }

std::string interval(double lo, double hi) {
  return std::isfinite(lo) && std::isfinite(hi) ? fmt::format("[{}, {}]", num(lo), num(hi))
                                                : std::string("-");
}

void header_section(Out o, const ReportInput& in) {
  const ReportSummary& s = in.summary;
  fmt::format_to(o, "<header id=\"header\">\n<h1>clod report: {}</h1>\n", esc(in.dir));
  const int missing = std::max(s.cases_total - s.cases_finished, 0);
  if (s.complete) {
    fmt::format_to(o,
                   "<p class=\"banner complete\" id=\"banner\">Complete: {} of {} cases "
                   "finished{}.</p>\n",
                   s.cases_finished, s.cases_total,
                   s.failed.empty() ? "" : fmt::format(", {} failed", s.failed.size()));
  } else {
    fmt::format_to(o,
                   "<p class=\"banner incomplete\" id=\"banner\">Incomplete: {} of {} cases "
                   "finished, <span class=\"missing\">{}</span> missing ({} failed). The figures "
                   "show what has finished.</p>\n",
                   s.cases_finished, s.cases_total, missing, s.failed.size());
  }
  fmt::format_to(o, "<h2>Provenance</h2>\n<table class=\"provenance\" id=\"provenance\">\n");
  for (const auto& [key, value] : s.provenance) {
    fmt::format_to(o, "<tr><th>{}</th><td>{}</td></tr>\n", esc(key), esc(value));
  }
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  fmt::format_to(o,
                 "<tr><th>report</th><td>{}, {:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z"
                 "</td></tr>\n</table>\n</header>\n",
                 version_label(), utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour,
                 utc.tm_min, utc.tm_sec);
}

/// Our row of the design the paper value `p` is about, or nullptr.
const ReportRow* our_row(const std::vector<const ReportRow*>& rows, const PaperValue& p) {
  for (const ReportRow* r : rows) {
    if (r->profile == p.profile &&
        (p.profile == "original" || r->magnification == p.magnification)) {
      return r;
    }
  }
  return nullptr;
}

/// The paper's values for one chart beside ours, so that a value without a bar is still shown.
void paper_table(Out o, const ChartKey& k, const std::vector<const ReportRow*>& rows) {
  std::string body;
  for (const PaperValue& p : paper_values()) {
    if (p.experiment != k.experiment || p.speed_kmh != k.speed_kmh.value_or(0.0)) {
      continue;
    }
    const ReportRow* r = our_row(rows, p);
    std::string design = design_label(std::string(p.profile), p.magnification);
    if (!p.magnification_printed) {
      design += " (magnification not printed; our reading)";
    }
    fmt::format_to(std::back_inserter(body),
                   "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                   esc(design), fmt::format("{:g}", p.mean),
                   std::isfinite(p.error) ? fmt::format("{:g}", p.error) : "-",
                   r ? num(r->mean) : "not run", r ? interval(r->ci_lo, r->ci_hi) : "-");
  }
  if (body.empty()) {
    return;
  }
  fmt::format_to(o,
                 "<table class=\"paper-values\" data-chart=\"{}\">\n<tr><th>design</th>"
                 "<th>paper mean</th><th>paper error</th><th>ours, mean</th><th>ours, 95 % CI"
                 "</th></tr>\n{}</table>\n",
                 esc(chart_id(k.experiment, k.speed_kmh)), body);
}

void figures_section(Out o, const ReportInput& in) {
  fmt::format_to(
      o,
      "<section id=\"figures\">\n<h2>The paper's result figures, from our runs</h2>\n"
      "<p>Bars: our mean over the finished replicates, with its 95 % confidence interval "
      "(Student t). Diamonds: the mean the paper printed (EDEM), with its error where "
      "printed. The figure numbers are our reading of the paper.</p>\n");
  for (const ChartKey& k : chart_keys(in.summary)) {
    const auto rows = primary_rows(in.summary, k);
    const std::string_view fig = paper_figure(k.experiment);
    const BarChart chart = bar_chart(in.summary, k);
    std::string axis_note;
    if (paper_axis(chart) == PaperAxis::right) {
      // Say how far apart they are: the two axes alone would hide it.
      axis_note = fmt::format(
          ". The paper's values are on the right-hand axis: {} times ours (largest to largest)",
          num(paper_ratio(chart)));
    }
    fmt::format_to(
        o, "<figure class=\"result\" id=\"fig-{}\">\n{}<figcaption>{}{}{}</figcaption>\n",
        esc(chart_id(k.experiment, k.speed_kmh)), render_bar_chart(chart), esc(chart_name(k)),
        fig.empty() ? std::string() : fmt::format(" (the paper's {}, our reading)", fig),
        esc(axis_note));
    paper_table(o, k, rows);
    fmt::format_to(o, "</figure>\n");
  }
  fmt::format_to(o, "</section>\n");
}

void timeseries_section(Out o, const ReportInput& in) {
  fmt::format_to(o,
                 "<section id=\"timeseries\">\n<h2>Opener force and bond breakage over time"
                 "</h2>\n<p>One line per design: the mean over its finished replicates, row by "
                 "row. Breakage: bonds broken since the disk reached the tube, in % of the bonds "
                 "intact at that moment (the headline broken_percent at the end).</p>\n");
  std::size_t drawn = 0;
  for (const ChartKey& k : chart_keys(in.summary)) {
    for (const auto& chart : {force_chart(in, k), breakage_chart(in, k)}) {
      if (chart) {
        fmt::format_to(o, "<figure class=\"timeseries\">\n{}</figure>\n",
                       render_line_chart(*chart));
        ++drawn;
      }
    }
  }
  if (drawn == 0) {
    fmt::format_to(o,
                   "<p class=\"note\">No finished case has a timeseries.csv "
                   "(cases.csv or the cases/ folders are missing).</p>\n");
  }
  fmt::format_to(o, "</section>\n");
}

/// "highest first" or "lowest first" for a chart's ranking: summary.json's `ranking`, else (an
/// older summary) what its ranks show, else the default of the study file's key.
std::string rank_direction(const ReportSummary& s, const std::vector<const ReportRow*>& ranked) {
  const std::string& experiment = ranked.front()->experiment;
  const auto it = s.highest_first.find(experiment);
  if (it != s.highest_first.end()) {
    return rank_order_word(it->second) + std::string(" first");
  }
  if (ranked.size() >= 2 && ranked[0]->rank && ranked[1]->rank &&
      ranked[0]->mean != ranked[1]->mean) {
    return rank_order_word(ranked[0]->mean > ranked[1]->mean) + std::string(" first");
  }
  return rank_order_word(primary_figure(experiment).larger_is_better) + std::string(" first");
}

void ranking_section(Out o, const ReportInput& in) {
  fmt::format_to(o,
                 "<section id=\"ranking\">\n<h2>Ranking</h2>\n<p>By the primary figure of each "
                 "experiment (peak force on the opener in soil, bonds broken in straw), highest or "
                 "lowest first as the study file's <code>ranking</code> says (default: highest "
                 "first in all four, the paper's reading; docs/sweep.md). "
                 "diff: the design minus the original, with the 95 % interval of the difference "
                 "and Welch's p.</p>\n");
  for (const ChartKey& k : chart_keys(in.summary)) {
    auto rows = primary_rows(in.summary, k);
    std::stable_sort(rows.begin(), rows.end(), [](const ReportRow* a, const ReportRow* b) {
      return a->rank.value_or(1 << 30) < b->rank.value_or(1 << 30);
    });
    const std::string figure = rows.empty() ? std::string() : figure_label(rows.front()->figure);
    fmt::format_to(o,
                   "<h3>{}: {}, <span class=\"rank-order\">{}</span></h3>\n<table "
                   "class=\"ranking\" data-chart=\"{}\" data-order=\"{}\">\n<tr><th>rank</th>"
                   "<th>design</th><th>n</th><th>mean</th><th>95 % CI</th><th>diff</th>"
                   "<th>diff 95 % CI</th><th>p (Welch)</th></tr>\n",
                   esc(chart_name(k)), esc(figure),
                   rows.empty() ? "" : rank_direction(in.summary, rows),
                   esc(chart_id(k.experiment, k.speed_kmh)),
                   rows.empty() ? "" : rank_direction(in.summary, rows));
    for (const ReportRow* r : rows) {
      fmt::format_to(o,
                     "<tr><td>{}</td><td>{}</td><td>{}</td><td>{} {}</td><td>{}</td><td>{}</td>"
                     "<td>{}</td><td>{}</td></tr>\n",
                     r->rank ? std::to_string(*r->rank) : "-",
                     esc(design_label(r->profile, r->magnification)), r->n, num(r->mean),
                     esc(r->unit), interval(r->ci_lo, r->ci_hi), num(r->diff),
                     interval(r->diff_ci_lo, r->diff_ci_hi), num(r->p_welch));
    }
    fmt::format_to(o, "</table>\n");
  }
  fmt::format_to(o, "</section>\n");
}

void summary_section(Out o, const ReportInput& in) {
  fmt::format_to(o,
                 "<section id=\"summary\">\n<h2>Summary table</h2>\n<p>Every figure of every "
                 "design (summary.json); the primary figures are in bold.</p>\n<table "
                 "class=\"summary\" id=\"summary-table\">\n<tr><th>experiment</th><th>speed "
                 "(km/h)</th><th>design</th><th>figure</th><th>unit</th><th>n</th><th>mean</th>"
                 "<th>sd</th><th>se</th><th>95 % CI</th><th>min</th><th>max</th><th>diff</th>"
                 "<th>diff 95 % CI</th><th>p (Welch)</th><th>rank</th></tr>\n");
  for (const ReportRow& r : in.summary.rows) {
    fmt::format_to(o,
                   "<tr class=\"row{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                   "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                   "<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                   r.primary ? " primary" : "", esc(r.experiment),
                   r.speed_kmh ? num(*r.speed_kmh) : "-", esc(r.design), esc(r.figure), esc(r.unit),
                   r.n, num(r.mean), num(r.sd), num(r.se), interval(r.ci_lo, r.ci_hi), num(r.min),
                   num(r.max), num(r.diff), interval(r.diff_ci_lo, r.diff_ci_hi), num(r.p_welch),
                   r.rank ? std::to_string(*r.rank) : "-");
  }
  fmt::format_to(o, "</table>\n</section>\n");
}

void problems_section(Out o, const ReportInput& in) {
  const ReportSummary& s = in.summary;
  fmt::format_to(o, "<section id=\"problems\">\n<h2>Warnings</h2>\n");
  if (s.warnings.empty()) {
    fmt::format_to(o, "<p class=\"note\">None.</p>\n");
  }
  fmt::format_to(o, "<ul class=\"warnings\">\n");
  for (const std::string& w : s.warnings) {
    fmt::format_to(o, "<li>{}</li>\n", esc(w));
  }
  fmt::format_to(o, "</ul>\n<h2>Failed cases</h2>\n");
  if (s.failed.empty()) {
    fmt::format_to(o, "<p class=\"note\">None.</p>\n");
  }
  fmt::format_to(o,
                 "<table class=\"failed\" id=\"failed\">\n<tr><th>case</th><th>reason</th></tr>\n");
  for (const FailedCase& f : s.failed) {
    fmt::format_to(o, "<tr><td>{}</td><td>{}</td></tr>\n", esc(f.name), esc(f.reason));
  }
  fmt::format_to(o, "</table>\n</section>\n");
}

void cases_section(Out o, const ReportInput& in) {
  fmt::format_to(o,
                 "<section id=\"cases\">\n<h2>Cases</h2>\n<details><summary>{} cases "
                 "(cases.csv)</summary>\n<table class=\"cases\">\n<tr><th>case</th><th>experiment"
                 "</th><th>design</th><th>speed (km/h)</th><th>replicate</th><th>status</th>"
                 "<th>wall (s)</th></tr>\n",
                 in.cases.size());
  for (const CaseEntry& c : in.cases) {
    fmt::format_to(o,
                   "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                   "<td>{}</td><td>{}</td></tr>\n",
                   esc(c.status), esc(c.name), esc(c.experiment), esc(c.design),
                   c.speed_kmh ? num(*c.speed_kmh) : "-", c.replicate, esc(c.status),
                   num(c.wall_seconds));
  }
  fmt::format_to(o, "</table>\n</details>\n</section>\n");
}

void write_page(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path());
  }
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      throw std::runtime_error("cannot write " + partial.string());
    }
  }
  fs::rename(partial, path);  // a reader never sees half a page
}

}  // namespace

std::string render_report(const ReportInput& in) {
  std::string s;
  Out o(s);
  page_open(o, "clod report: " + in.dir);
  header_section(o, in);
  fmt::format_to(o, "<main>\n");
  figures_section(o, in);
  timeseries_section(o, in);
  ranking_section(o, in);
  summary_section(o, in);
  problems_section(o, in);
  cases_section(o, in);
  field_sections(o, in.fields);
  if (!in.calibration_svg.empty()) {
    fmt::format_to(o,
                   "<section class=\"calibration\" id=\"calibration\">\n<h2>Calibration</h2>\n"
                   "<p>Each target's response against the first parameter: every run, the target "
                   "in its band, the estimate (calibration.json).</p>\n{}</section>\n",
                   in.calibration_svg);
  }
  fmt::format_to(o, "</main>\n");
  page_close(o);
  return s;
}

ReportOutcome write_report(const ReportOptions& options) {
  ReportInput in;
  in.dir = options.dir.string();
  in.summary = read_sweep_summary(options.dir);
  in.cases = read_cases_csv(options.dir);
  for (const CaseEntry& c : in.cases) {
    if (c.status != "finished") {
      continue;
    }
    CaseSeries series = read_case_series(options.dir / "cases" / c.name);
    if (!series.time.empty()) {
      in.series.emplace(c.name, std::move(series));
    }
  }
  for (const fs::path& f : options.field_dirs) {
    in.fields.push_back(read_field_results(f));
  }
  if (fs::is_regular_file(options.dir / "calibration.svg")) {
    std::ifstream f(options.dir / "calibration.svg");
    in.calibration_svg.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  ReportOutcome r;
  r.out = options.out.empty() ? options.dir / "report.html" : options.out;
  const std::string page = render_report(in);
  write_page(r.out, page);
  for (const ChartKey& k : chart_keys(in.summary)) {
    ++r.bar_charts;
    r.line_charts += (force_chart(in, k) ? 1 : 0) + (breakage_chart(in, k) ? 1 : 0);
  }
  r.rows = in.summary.rows.size();
  r.complete = in.summary.complete;
  return r;
}

}  // namespace clod::study
