#include "study/report/report_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "io/timeseries_csv.hpp"
#include "study/experiments/cuts.hpp"

namespace clod::study {
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& what) {
  throw InputError(SourceLocation{file, 0, 0}, key, what);
}

/// Reads the keys of one JSON object, each check naming `file` and the key path.
class Reader {
 public:
  Reader(const nlohmann::json& j, std::string file, std::string path)
      : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j_.is_object()) {
      bad(file_, path_.empty() ? "(top level)" : path_, "must be an object");
    }
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const nlohmann::json* find(const std::string& k) const {
    const auto it = j_.find(k);
    return it == j_.end() ? nullptr : &*it;
  }
  const nlohmann::json& need(const std::string& k) const {
    const nlohmann::json* v = find(k);
    if (!v) {
      bad(file_, key(k), "missing");
    }
    return *v;
  }
  std::string text(const std::string& k, bool required) const {
    const nlohmann::json* v = required ? &need(k) : find(k);
    if (!v || v->is_null()) {
      return {};
    }
    if (!v->is_string()) {
      bad(file_, key(k), "must be a string");
    }
    return v->get<std::string>();
  }
  /// A number, or NaN for null (or absent when not required).
  double number(const std::string& k, bool required = false) const {
    const nlohmann::json* v = required ? &need(k) : find(k);
    if (!v || v->is_null()) {
      return kNaN;
    }
    if (!v->is_number()) {
      bad(file_, key(k), fmt::format("must be a number or null, not {}", v->dump()));
    }
    return v->get<double>();
  }
  bool flag(const std::string& k, bool required) const {
    const nlohmann::json* v = required ? &need(k) : find(k);
    if (!v || v->is_null()) {
      return false;
    }
    if (!v->is_boolean()) {
      bad(file_, key(k), "must be true or false");
    }
    return v->get<bool>();
  }
  int count(const std::string& k, bool required) const {
    const double x = number(k, required);
    if (std::isnan(x)) {
      return 0;
    }
    if (x < 0 || x != std::floor(x)) {
      bad(file_, key(k), "must be a whole number >= 0");
    }
    return static_cast<int>(x);
  }
  const nlohmann::json& array(const std::string& k, bool required) const {
    static const nlohmann::json empty = nlohmann::json::array();
    const nlohmann::json* v = required ? &need(k) : find(k);
    if (!v || v->is_null()) {
      return empty;
    }
    if (!v->is_array()) {
      bad(file_, key(k), "must be a list");
    }
    return *v;
  }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& j_;
  std::string file_;
  std::string path_;
};

ReportRow parse_row(const Reader& r) {
  ReportRow row;
  row.experiment = r.text("experiment", true);
  row.design = r.text("design", true);
  row.figure = r.text("figure", true);
  if (row.experiment.empty()) {
    bad(r.file(), r.key("experiment"), "must not be empty");
  }
  if (row.design.empty()) {
    bad(r.file(), r.key("design"), "must not be empty");
  }
  row.profile = r.text("profile", false);
  if (row.profile.empty()) {
    row.profile = row.design.substr(0, row.design.find('-'));
  }
  row.magnification = r.number("magnification");
  const double speed = r.number("speed_kmh");
  if (!std::isnan(speed)) {
    row.speed_kmh = speed;
  }
  row.unit = r.text("unit", false);
  row.primary = r.flag("primary", false);
  row.n = r.count("n", true);
  row.mean = r.number("mean", true);
  row.sd = r.number("sd");
  row.se = r.number("se");
  row.ci_lo = r.number("ci_lo");
  row.ci_hi = r.number("ci_hi");
  row.min = r.number("min");
  row.max = r.number("max");
  row.diff = r.number("diff");
  row.diff_ci_lo = r.number("diff_ci_lo");
  row.diff_ci_hi = r.number("diff_ci_hi");
  row.p_welch = r.number("p_welch");
  const double rank = r.number("rank");
  if (!std::isnan(rank)) {
    row.rank = static_cast<int>(rank);
  }
  return row;
}

std::string as_text(const nlohmann::json& v) {
  if (v.is_string()) {
    return v.get<std::string>();
  }
  if (v.is_number_float()) {
    return fmt::format("{:.6g}", v.get<double>());
  }
  return v.dump();
}

void parse_lists(const Reader& top, ReportSummary& s) {
  const auto& failed = top.array("cases_failed", false);
  for (std::size_t k = 0; k < failed.size(); ++k) {
    const Reader r(failed[k], top.file(), fmt::format("cases_failed.{}", k));
    s.failed.push_back({r.text("name", true), r.text("reason", false)});
  }
  const auto& warnings = top.array("warnings", false);
  for (std::size_t k = 0; k < warnings.size(); ++k) {
    s.warnings.push_back(as_text(warnings[k]));
  }
  const nlohmann::json* ranking = top.find("ranking");
  if (ranking && !ranking->is_null()) {
    const Reader r(*ranking, top.file(), "ranking");
    for (const auto& [experiment, order] : ranking->items()) {
      const std::string word = r.text(experiment, true);
      if (word != "highest" && word != "lowest") {
        bad(top.file(), r.key(experiment), "must be \"highest\" or \"lowest\"");
      }
      s.highest_first[experiment] = word == "highest";
    }
  }
  const nlohmann::json* prov = top.find("provenance");
  if (prov && !prov->is_null()) {
    const Reader r(*prov, top.file(), "provenance");
    for (const auto& [k, v] : prov->items()) {
      s.provenance.emplace_back(k, as_text(v));
    }
  }
}

/// 1-based line of byte `offset` in `text`, for a JSON syntax error.
int line_of(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ReportSummary parse_sweep_summary(const nlohmann::json& j, const std::string& file) {
  const Reader top(j, file, "");
  ReportSummary s;
  s.complete = top.flag("complete", true);
  s.cases_total = top.count("cases_total", false);
  s.cases_finished = top.count("cases_finished", false);
  const auto& rows = top.array("rows", true);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    s.rows.push_back(parse_row(Reader(rows[k], file, fmt::format("rows.{}", k))));
  }
  parse_lists(top, s);
  return s;
}

ReportSummary read_sweep_summary(const fs::path& dir) {
  if (!fs::is_directory(dir)) {
    bad(dir.string(), "", "no such folder (clod report reads a sweep folder)");
  }
  const fs::path file = dir / "summary.json";
  if (!fs::is_regular_file(file)) {
    bad(file.string(), "", "no such file: not a sweep folder, or the sweep has not started");
  }
  const std::string text = read_file(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(SourceLocation{file.string(), line_of(text, e.byte), 0}, "", "not valid JSON");
  }
  return parse_sweep_summary(j, file.string());
}

namespace {

double cell_number(const std::string& s) {
  double v = kNaN;
  return parse_finite(s, v) ? v : kNaN;
}

/// Column index of each name in `header`; throws for a missing one.
std::vector<std::size_t> columns_of(const std::vector<std::string>& header,
                                    const std::vector<std::string>& names,
                                    const std::string& file) {
  std::vector<std::size_t> at;
  for (const std::string& name : names) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw InputError(SourceLocation{file, 1, 0}, name, "no such column in the header");
    }
    at.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  return at;
}

}  // namespace

std::vector<CaseEntry> read_cases_csv(const fs::path& dir) {
  const fs::path file = dir / "cases.csv";
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) {
    return {};
  }
  const std::vector<std::string> names{"case",      "experiment", "design",      "speed_kmh",
                                       "replicate", "status",     "wall_seconds"};
  const auto at = columns_of(split_csv_line(line, ',', file.string()), names, file.string());
  std::vector<CaseEntry> cases;
  while (std::getline(in, line)) {
    const auto cells = split_csv_line(line, ',', file.string());
    if (cells.size() <= *std::max_element(at.begin(), at.end())) {
      continue;
    }
    CaseEntry c{cells[at[0]],
                cells[at[1]],
                cells[at[2]],
                std::nullopt,
                0,
                cells[at[5]],
                cell_number(cells[at[6]])};
    const double speed = cell_number(cells[at[3]]);
    if (!std::isnan(speed)) {
      c.speed_kmh = speed;
    }
    const double rep = cell_number(cells[at[4]]);
    c.replicate = std::isnan(rep) ? 0 : static_cast<int>(rep);
    cases.push_back(std::move(c));
  }
  return cases;
}

namespace {

/// Bonds intact at the touch from experiment.json (the base of the headline broken_percent), or
/// NaN when the file or the figure is not there.
double intact_at_touch(const fs::path& case_dir) {
  std::ifstream in(case_dir / "experiment.json");
  if (!in) {
    return kNaN;
  }
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) {
    return kNaN;
  }
  const auto* v = j.contains("headline") ? &j["headline"] : nullptr;
  if (!v || !v->is_object() || !v->contains("bonds_intact_at_touch")) {
    return kNaN;
  }
  const auto& f = (*v)["bonds_intact_at_touch"];
  return f.is_object() && f.contains("value") && f["value"].is_number() ? f["value"].get<double>()
                                                                        : kNaN;
}

/// broken_share (study/experiments/cuts.hpp) per row, against the bonds intact at the touch (or,
/// without that figure, the most bonds formed). NaN (not drawn) for rows before the bonds form: the
/// cut's stage forms them again from bonds.csv.
std::vector<double> broken_share_curve(const TimeseriesTable& t, double base) {
  const auto intact = t.values(t.column("bonds_intact"));
  const auto formed_at = t.find("bonds_formed");
  const auto formed = formed_at >= 0 ? t.values(static_cast<std::size_t>(formed_at)) : intact;
  if (!(base > 0.0)) {
    base = *std::max_element(formed.begin(), formed.end());
  }
  std::vector<double> out;
  if (!(base > 0.0)) {
    return out;
  }
  for (std::size_t k = 0; k < intact.size(); ++k) {
    out.push_back(formed[k] > 0.0 ? broken_share(base, intact[k]) : kNaN);
  }
  return out;
}

}  // namespace

CaseSeries read_case_series(const fs::path& case_dir) {
  CaseSeries s;
  const TimeseriesTable t = read_timeseries(case_dir / "timeseries.csv");
  const auto time = t.find("time");
  if (time < 0 || t.rows.empty()) {
    return s;
  }
  s.time = t.values(static_cast<std::size_t>(time));
  if (const auto f = t.find("opener.f"); f >= 0) {
    s.force = t.values(static_cast<std::size_t>(f));
  }
  if (t.find("bonds_intact") >= 0) {
    s.broken_percent = broken_share_curve(t, intact_at_touch(case_dir));
  }
  return s;
}

}  // namespace clod::study
