#include "study/report/report_page.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "study/chart/svg_chart.hpp"

namespace clod::study {
namespace fs = std::filesystem;

namespace {

// System fonts only: a named web font would be a file to fetch.
constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1200px; color: #222; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.85em; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }
th:first-child, td:first-child { text-align: left; } td { white-space: nowrap; }
table.provenance td, table.ranking td:nth-child(2), table.summary td:nth-child(-n+4),
table.cases td:nth-child(-n+3), table.failed td, table.paper-values td:first-child,
table.field-comparisons td:nth-child(-n+2), table.field-comparisons td:last-child
  { text-align: left; }
table.failed td, .warnings li { white-space: normal; }
tr.primary { font-weight: bold; }
.banner { padding: 0.6em 1em; border-radius: 4px; font-weight: bold; }
.banner.complete { background: #e3f4e1; border: 1px solid #7cbf72; }
.banner.incomplete { background: #fde8e4; border: 1px solid #d9826f; }
.note { color: #666; font-style: italic; }
figure { margin: 1em 0 2em; } figcaption { font-size: 0.9em; color: #444; }
svg.chart { background: #fff; font-size: 11px; display: block; }
svg.chart .chart-title { font-size: 13px; font-weight: bold; text-anchor: middle; }
svg.chart .grid { stroke: #e6e6e6; } svg.chart .tick { stroke: #444; }
svg.chart .axis-line { stroke: #444; }
svg.chart .errorbar, svg.chart .legend-errorbar { stroke: #000; stroke-width: 1.4; fill: none; }
svg.chart .paper-marker, svg.chart .legend-paper { fill: #ffd400; stroke: #000; stroke-width: 1; }
svg.chart .paper-error { stroke: #8a6d00; stroke-width: 1.2; stroke-dasharray: 3 2; }
svg.chart .series { fill: none; stroke-width: 1.4; }
svg.chart .legend-line { stroke-width: 2; }
.field-figure svg { max-width: 100%; height: auto; }
)";

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A number at a key path of `j`, NaN when absent or not a number (null).
double at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* v = &j;
  for (const char* k : path) {
    if (!v->is_object() || !v->contains(k)) {
      return kNaN;
    }
    v = &(*v)[k];
  }
  return v->is_number() ? v->get<double>() : kNaN;
}

std::string text_at(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

std::string pct(double fraction) { return format_number(100.0 * fraction); }

void structures_table(std::back_insert_iterator<std::string> o, const nlohmann::json& s) {
  fmt::format_to(o,
                 "<table class=\"field-structures\">\n<tr><th>structure</th><th>n</th><th>mean"
                 " (mm)</th><th>sd (mm)</th><th>CV (%)</th><th>min (mm)</th><th>max (mm)</th><th>"
                 "mean 95 % CI (mm)</th><th>1 - CV (%)</th><th>qualified (%)</th><th>fit R&#178;"
                 "</th></tr>\n");
  for (const auto& st : s["structures"]) {
    const nlohmann::json ci = st.value("mean_ci_mm", nlohmann::json::array());
    const bool has_ci = ci.is_array() && ci.size() == 2 && ci[0].is_number() && ci[1].is_number();
    fmt::format_to(o,
                   "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>"
                   "{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                   html_escape(text_at(st, "name")), format_number(at(st, {"n"})),
                   format_number(at(st, {"mean_mm"})), format_number(at(st, {"sd_mm"})),
                   pct(at(st, {"cv"})), format_number(at(st, {"min_mm"})),
                   format_number(at(st, {"max_mm"})),
                   has_ci ? fmt::format("[{}, {}]", format_number(ci[0].get<double>()),
                                        format_number(ci[1].get<double>()))
                          : std::string("-"),
                   pct(at(st, {"stability_coefficient"})), pct(at(st, {"qualified_rate"})),
                   format_number(at(st, {"gaussian_fit", "r_squared"})));
  }
  fmt::format_to(o, "</table>\n");
}

void comparisons_table(std::back_insert_iterator<std::string> o, const nlohmann::json& s) {
  if (!s.contains("comparisons") || !s["comparisons"].is_array()) {
    return;
  }
  fmt::format_to(o,
                 "<table class=\"field-comparisons\">\n<tr><th>structure</th><th>against</th>"
                 "<th>sd change (%)</th><th>CV change (%)</th><th>1 - CV change (%)</th><th>"
                 "variance ratio</th><th>Brown-Forsythe p</th><th>spread</th></tr>\n");
  for (const auto& c : s["comparisons"]) {
    fmt::format_to(o,
                   "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>"
                   "{}</td><td>{}</td></tr>\n",
                   html_escape(text_at(c, "structure")), html_escape(text_at(c, "baseline")),
                   format_number(at(c, {"change_percent", "sd"})),
                   format_number(at(c, {"change_percent", "cv"})),
                   format_number(at(c, {"change_percent", "stability_coefficient"})),
                   format_number(at(c, {"variance_ratio"})),
                   format_number(at(c, {"brown_forsythe", "p_value"})),
                   html_escape(text_at(c, "spread")));
  }
  fmt::format_to(o, "</table>\n");
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Removes every `open ... close` span of `s`, both ends included.
void erase_spans(std::string& s, const std::string& open, const std::string& close) {
  for (std::size_t a = s.find(open); a != std::string::npos; a = s.find(open, a)) {
    const std::size_t b = s.find(close, a);
    s.erase(a, b == std::string::npos ? std::string::npos : b + close.size() - a);
  }
}

}  // namespace

void page_open(std::back_insert_iterator<std::string> o, const std::string& title) {
  // The icon link keeps a browser from asking the server for /favicon.ico.
  fmt::format_to(o,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                 "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                 "<link rel=\"icon\" href=\"data:,\">\n<title>{}</title>\n<style>{}</style>\n"
                 "</head>\n<body>\n",
                 html_escape(title), kStyle);
}

void page_close(std::back_insert_iterator<std::string> o) {
  fmt::format_to(o, "</body>\n</html>\n");
}

std::string inline_svg(const std::string& svg) {
  const std::size_t start = svg.find("<svg");
  if (start == std::string::npos) {
    return {};
  }
  std::string s = svg.substr(start);
  erase_spans(s, "<script", "</script>");
  const std::string attr = "xmlns:xlink=";
  const std::size_t a = s.find(attr);
  if (a != std::string::npos && a + attr.size() < s.size()) {
    const std::size_t b = s.find(s[a + attr.size()], a + attr.size() + 1);  // the closing quote
    s.erase(a, b == std::string::npos ? std::string::npos : b + 1 - a);
  }
  return s;
}

FieldResults read_field_results(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  if (!fs::is_regular_file(file)) {
    throw InputError(SourceLocation{file.string(), 0, 0}, "--field",
                     "no such file: not a results folder of clod field");
  }
  FieldResults r;
  r.dir = dir.string();
  r.summary = nlohmann::json::parse(read_text(file), nullptr, false);
  if (r.summary.is_discarded()) {
    throw InputError(SourceLocation{file.string(), 0, 0}, "", "not valid JSON");
  }
  if (!r.summary.is_object() || !r.summary.contains("structures") ||
      !r.summary["structures"].is_array()) {
    throw InputError(SourceLocation{file.string(), 0, 0}, "structures",
                     "missing: not a summary.json of clod field");
  }
  if (fs::is_regular_file(dir / "histograms.svg")) {
    r.figure_svg = inline_svg(read_text(dir / "histograms.svg"));
  }
  return r;
}

void field_sections(std::back_insert_iterator<std::string> o,
                    const std::vector<FieldResults>& fields) {
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const FieldResults& f = fields[k];
    fmt::format_to(o,
                   "<section class=\"field\" id=\"field-{}\">\n<h2>Field trial: {}</h2>\n"
                   "<p>Sowing depth per structure (clod field), baseline '{}'.</p>\n",
                   k + 1, html_escape(f.dir), html_escape(text_at(f.summary, "baseline")));
    structures_table(o, f.summary);
    comparisons_table(o, f.summary);
    if (f.figure_svg.empty()) {
      fmt::format_to(o, "<p class=\"note\">No figure (histograms.svg is not in the folder).</p>\n");
    } else {
      fmt::format_to(o, "<div class=\"field-figure\">\n{}</div>\n", f.figure_svg);
    }
    fmt::format_to(o, "</section>\n");
  }
}

}  // namespace clod::study
