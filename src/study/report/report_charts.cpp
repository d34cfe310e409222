#include "study/report/report_charts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>

#include "study/experiment/experiment.hpp"
#include "study/report/paper_values.hpp"

namespace clod::study {

std::string chart_id(const std::string& experiment, std::optional<double> speed_kmh) {
  return speed_kmh ? fmt::format("{}-{:g}kmh", experiment, *speed_kmh) : experiment;
}

std::string design_label(const std::string& profile, double magnification) {
  if (profile == "original" || std::isnan(magnification)) {
    return profile_label(profile);
  }
  return fmt::format("{} {:g}x", profile_label(profile), magnification);
}

bool same_speed(std::optional<double> a, std::optional<double> b) {
  if (a.has_value() != b.has_value()) {
    return false;
  }
  return !a || std::fabs(*a - *b) <= 1e-9 * std::max(1.0, std::fabs(*a));
}

namespace {

int experiment_order(const std::string& e) { return experiment_traits(e).order; }

bool chart_before(const ChartKey& a, const ChartKey& b) {
  const int oa = experiment_order(a.experiment);
  const int ob = experiment_order(b.experiment);
  if (oa != ob) {
    return oa < ob;
  }
  if (a.experiment != b.experiment) {
    return a.experiment < b.experiment;
  }
  return a.speed_kmh.value_or(-1.0) < b.speed_kmh.value_or(-1.0);
}

bool is_original(const ReportRow& r) { return r.profile == "original" || r.design == "original"; }

bool bar_before(const ReportRow* a, const ReportRow* b) {
  if (is_original(*a) != is_original(*b)) {
    return is_original(*a);
  }
  const double ma = std::isnan(a->magnification) ? 0.0 : a->magnification;
  const double mb = std::isnan(b->magnification) ? 0.0 : b->magnification;
  if (ma != mb) {
    return ma < mb;
  }
  return a->profile != b->profile ? a->profile < b->profile : a->design < b->design;
}

std::string profile_color(const std::string& profile) {
  static const std::map<std::string, std::string> kKnown{
      {"original", "#707070"}, {"no1", "#1f77b4"}, {"no2", "#e377c2"}, {"no3", "#2ca02c"}};
  static const std::array<const char*, 6> kOthers{"#d62728", "#9467bd", "#8c564b",
                                                  "#17becf", "#bcbd22", "#ff7f0e"};
  const auto it = kKnown.find(profile);
  if (it != kKnown.end()) {
    return it->second;
  }
  std::uint32_t h = 2166136261u;  // FNV-1a: the same colour for a name on every run
  for (const char c : profile) {
    h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  }
  return kOthers[h % kOthers.size()];
}

/// Line style by magnification, so designs of one profile (one colour) stay apart.
std::string magnification_dash(double m) {
  if (m == 500.0) {
    return "7 3";
  }
  if (m == 2000.0) {
    return "2 3";
  }
  if (m == 1000.0 || std::isnan(m)) {
    return "";
  }
  return "9 3 2 3";
}

std::string group_label(const ReportRow& r) {
  if (is_original(r)) {
    return "";  // its bar says "original" already
  }
  return std::isnan(r.magnification) ? std::string("?") : fmt::format("{:g}x", r.magnification);
}

std::optional<PaperMark> paper_mark(const ReportRow& r) {
  const PaperValue* p = find_paper_value(r.experiment, r.profile, r.magnification, r.speed_kmh);
  if (!p) {
    return std::nullopt;
  }
  // The paper's figures as printed (2 decimals), not rounded to 4 digits.
  std::string note = fmt::format("paper (EDEM): {:g}", p->mean);
  if (std::isfinite(p->error)) {
    note += fmt::format(" +- {:g}", p->error);
  }
  note += fmt::format(" {}", p->unit);
  if (!p->magnification_printed) {
    note += " (magnification not printed; our reading)";
  }
  return PaperMark{p->mean, p->error, note};
}

}  // namespace

std::vector<ChartKey> chart_keys(const ReportSummary& s) {
  std::vector<ChartKey> keys;
  for (const ReportRow& r : s.rows) {
    if (!r.primary) {
      continue;
    }
    const bool known = std::any_of(keys.begin(), keys.end(), [&](const ChartKey& k) {
      return k.experiment == r.experiment && same_speed(k.speed_kmh, r.speed_kmh);
    });
    if (!known) {
      keys.push_back({r.experiment, r.speed_kmh});
    }
  }
  std::stable_sort(keys.begin(), keys.end(), chart_before);
  return keys;
}

std::vector<const ReportRow*> primary_rows(const ReportSummary& s, const ChartKey& k) {
  std::vector<const ReportRow*> rows;
  for (const ReportRow& r : s.rows) {
    if (r.primary && r.experiment == k.experiment && same_speed(r.speed_kmh, k.speed_kmh)) {
      rows.push_back(&r);
    }
  }
  std::stable_sort(rows.begin(), rows.end(), bar_before);
  return rows;
}

std::string chart_name(const ChartKey& k) {
  std::string name = k.experiment;
  std::replace(name.begin(), name.end(), '-', ' ');
  if (k.speed_kmh) {
    name += fmt::format(" at {:g} km/h", *k.speed_kmh);
  }
  return name;
}

std::string profile_label(const std::string& profile) {
  if (profile.size() > 2 && profile.starts_with("no") &&
      std::all_of(profile.begin() + 2, profile.end(),
                  [](char c) { return c >= '0' && c <= '9'; })) {
    return "No. " + profile.substr(2);
  }
  return profile;
}

std::string figure_label(const std::string& figure) {
  if (figure == "peak_force") {
    return "peak |F| on the opener";
  }
  if (figure == "broken_percent") {
    return "bonds broken by the cut";
  }
  std::string s = figure;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

BarChart bar_chart(const ReportSummary& s, const ChartKey& k) {
  BarChart c;
  c.id = chart_id(k.experiment, k.speed_kmh);
  const auto rows = primary_rows(s, k);
  const ReportRow* first = rows.empty() ? nullptr : rows.front();
  const std::string figure = first ? first->figure : std::string();
  const std::string unit = first ? first->unit : std::string();
  c.title = fmt::format("{}: {}", chart_name(k), figure_label(figure));
  c.y_label =
      unit.empty() ? figure_label(figure) : fmt::format("{} ({})", figure_label(figure), unit);
  c.paper_y_label = unit.empty() ? "paper (EDEM)" : fmt::format("paper (EDEM), {}", unit);
  for (const ReportRow* r : rows) {
    const std::string group = group_label(*r);
    if (c.groups.empty() || c.groups.back().label != group) {
      c.groups.push_back({group, {}});
    }
    Bar b{r->design,
          profile_label(r->profile),
          profile_color(r->profile),
          r->mean,
          r->ci_lo,
          r->ci_hi,
          r->n,
          paper_mark(*r)};
    c.groups.back().bars.push_back(std::move(b));
  }
  return c;
}

namespace {

using Field = std::vector<double> CaseSeries::*;

struct MeanSeries {
  std::vector<double> time;
  std::vector<double> value;
  int replicates = 0;
};

/// The mean over replicates, row by row, of those sampled at the same times as the first (the
/// replicates of one design share the sampling interval; a case cut short shortens them all).
MeanSeries mean_over(const std::vector<const CaseSeries*>& cases, Field field) {
  MeanSeries m;
  std::vector<const CaseSeries*> use;
  for (const CaseSeries* c : cases) {
    if ((c->*field).empty()) {
      continue;
    }
    if (!use.empty()) {
      const std::size_t n = std::min(c->time.size(), use.front()->time.size());
      bool same = true;
      for (std::size_t i = 0; i < n && same; ++i) {
        same = std::fabs(c->time[i] - use.front()->time[i]) <= 1e-9 * (1.0 + std::fabs(c->time[i]));
      }
      if (!same) {
        continue;
      }
    }
    use.push_back(c);
  }
  if (use.empty()) {
    return m;
  }
  std::size_t n = use.front()->time.size();
  for (const CaseSeries* c : use) {
    n = std::min({n, c->time.size(), (c->*field).size()});
  }
  m.time.assign(use.front()->time.begin(), use.front()->time.begin() + static_cast<long>(n));
  m.value.assign(n, 0.0);
  for (const CaseSeries* c : use) {
    for (std::size_t i = 0; i < n; ++i) {
      m.value[i] += (c->*field)[i] / static_cast<double>(use.size());
    }
  }
  m.replicates = static_cast<int>(use.size());
  return m;
}

std::vector<const CaseSeries*> finished_series(const ReportInput& in, const ChartKey& k,
                                               const std::string& design) {
  std::vector<const CaseSeries*> out;
  for (const CaseEntry& c : in.cases) {
    if (c.experiment != k.experiment || c.design != design ||
        !same_speed(c.speed_kmh, k.speed_kmh) || c.status != "finished") {
      continue;
    }
    const auto it = in.series.find(c.name);
    if (it != in.series.end()) {
      out.push_back(&it->second);
    }
  }
  return out;
}

std::optional<LineChart> time_chart(const ReportInput& in, const ChartKey& k, Field field,
                                    const std::string& prefix) {
  LineChart c;
  c.id = prefix + "-" + chart_id(k.experiment, k.speed_kmh);
  c.x_label = "time (s)";
  for (const ReportRow* r : primary_rows(in.summary, k)) {
    const MeanSeries m = mean_over(finished_series(in, k, r->design), field);
    if (m.replicates == 0) {
      continue;
    }
    std::string label = design_label(r->profile, r->magnification);
    label += m.replicates == 1 ? " (1 run)" : fmt::format(" (mean of {})", m.replicates);
    c.series.push_back({r->design, label, profile_color(r->profile),
                        is_original(*r) ? std::string() : magnification_dash(r->magnification),
                        m.time, m.value});
  }
  if (c.series.empty()) {
    return std::nullopt;
  }
  return c;
}

}  // namespace

std::optional<LineChart> force_chart(const ReportInput& in, const ChartKey& k) {
  auto c = time_chart(in, k, &CaseSeries::force, "force");
  if (c) {
    c->title = fmt::format("{}: |F| on the opener", chart_name(k));
    c->y_label = "|F| on the opener (N)";
  }
  return c;
}

std::optional<LineChart> breakage_chart(const ReportInput& in, const ChartKey& k) {
  auto c = time_chart(in, k, &CaseSeries::broken_percent, "breakage");
  if (c) {
    c->title = fmt::format("{}: bonds broken", chart_name(k));
    c->y_label = "bonds broken (% of intact at the touch)";
  }
  return c;
}

}  // namespace clod::study
