#include "study/sweep/sweep_summary.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "stats/descriptive.hpp"
#include "stats/distributions.hpp"
#include "study/sweep/sweep_state.hpp"

namespace clod::study {

namespace fs = std::filesystem;

GroupStats group_stats(const std::vector<double>& x, double level) {
  GroupStats g;
  g.n = x.size();
  if (x.empty()) {
    return g;
  }
  g.min = *std::min_element(x.begin(), x.end());
  g.max = *std::max_element(x.begin(), x.end());
  if (x.size() == 1) {
    g.mean = x[0];
    return g;
  }
  const stats::Descriptive d = stats::describe(x);
  const stats::Interval ci = stats::mean_confidence_interval(d, level);
  g.mean = d.mean;
  g.sd = d.sd;
  g.se = d.sd / std::sqrt(static_cast<double>(d.n));
  g.ci_lo = ci.lower;
  g.ci_hi = ci.upper;
  return g;
}

WelchResult welch(const std::vector<double>& a, const std::vector<double>& b, double level) {
  WelchResult w;
  const GroupStats ga = group_stats(a, level), gb = group_stats(b, level);
  w.diff = ga.mean - gb.mean;
  if (!ga.sd || !gb.sd) {
    return w;
  }
  // Welch (1947); the degrees of freedom of Satterthwaite (1946).
  const double va = *ga.sd * *ga.sd / static_cast<double>(ga.n);
  const double vb = *gb.sd * *gb.sd / static_cast<double>(gb.n);
  const double se = std::sqrt(va + vb);
  if (!(se > 0.0)) {
    return w;
  }
  w.dof = (va + vb) * (va + vb) /
          (va * va / static_cast<double>(ga.n - 1) + vb * vb / static_cast<double>(gb.n - 1));
  const double t = stats::student_t_quantile(0.5 + 0.5 * level, w.dof);
  w.ci_lo = w.diff - t * se;
  w.ci_hi = w.diff + t * se;
  w.p = stats::student_t_two_sided(w.diff / se, w.dof);
  return w;
}

namespace {

bool is_reference(const SweepCase& c) {
  return c.options.disk.profile == "original" && c.options.disk.stl.empty();
}

struct Group {
  const SweepCase* first = nullptr;  ///< the plan's first case of the group
  std::vector<std::string> figures;  ///< headline keys, in the order of the first finished case
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, std::string> units;
};

std::string group_key(const SweepCase& c) {
  return fmt::format("{}|{}|{:.17g}", c.options.name, c.design, c.options.speed_kmh);
}

std::vector<Group> collect(const SweepPlan& plan, const std::vector<CaseState>& states) {
  std::vector<Group> groups;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const SweepCase& c = plan.cases[i];
    const auto [it, added] = index.emplace(group_key(c), groups.size());
    if (added) {
      groups.push_back(Group{&c, {}, {}, {}});
    }
    Group& g = groups[it->second];
    if (states[i].status != CaseStatus::finished) {
      continue;
    }
    for (const Figure& f : states[i].headline) {
      if (std::find(g.figures.begin(), g.figures.end(), f.key) == g.figures.end()) {
        g.figures.push_back(f.key);
      }
      // An undefined figure (NaN: the angle of a heap that did not form) is no value: the
      // statistics (which throw on it) and the ranking (whose sort needs an order) skip it.
      if (std::isfinite(f.value)) {
        g.values[f.key].push_back(f.value);
      } else {
        g.values[f.key];
      }
      g.units[f.key] = f.unit;
    }
  }
  return groups;
}

/// Ranks the primary rows of each experiment and speed: 1 is the best design, the highest or
/// the lowest value as `highest_first` says.
void rank(std::vector<SummaryRow>& rows, const std::map<std::string, bool>& highest_first) {
  std::map<std::string, std::vector<SummaryRow*>> by_test;
  for (SummaryRow& r : rows) {
    if (r.primary && r.stats.n > 0) {
      by_test[fmt::format("{}|{:.17g}", r.experiment, r.speed_kmh.value_or(0.0))].push_back(&r);
    }
  }
  for (auto& [key, list] : by_test) {
    const bool larger = highest_first.at(list.front()->experiment);
    std::stable_sort(list.begin(), list.end(), [&](const SummaryRow* a, const SummaryRow* b) {
      return larger ? a->stats.mean > b->stats.mean : a->stats.mean < b->stats.mean;
    });
    for (std::size_t k = 0; k < list.size(); ++k) {
      list[k]->rank = static_cast<int>(k + 1);
    }
  }
}

}  // namespace

SweepSummary summarize(const SweepPlan& plan, const std::vector<CaseState>& states) {
  SweepSummary s;
  s.total = plan.cases.size();
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    s.finished += states[i].status == CaseStatus::finished ? 1 : 0;
    if (states[i].status == CaseStatus::failed) {
      s.failed.emplace_back(plan.cases[i].name, states[i].reason);
    }
    for (const std::string& w : states[i].warnings) {
      s.warnings.push_back(plan.cases[i].name + ": " + w);
    }
  }
  const std::vector<Group> groups = collect(plan, states);
  for (const Group& g : groups) {
    const SweepCase& c = *g.first;
    const Group* ref = nullptr;
    for (const Group& o : groups) {
      if (is_reference(*o.first) && o.first->options.name == c.options.name &&
          o.first->options.speed_kmh == c.options.speed_kmh) {
        ref = &o;
      }
    }
    for (const std::string& f : g.figures) {
      SummaryRow r;
      r.experiment = c.options.name;
      r.design = c.design;
      r.profile = c.options.disk.stl.empty() ? c.options.disk.profile : c.options.disk.stl;
      r.magnification = c.options.disk.magnification;
      if (experiment_traits(c.options.name).takes_speed) {
        r.speed_kmh = c.options.speed_kmh;
      }
      r.figure = f;
      r.unit = g.units.at(f);
      r.primary = primary_figure(c.options.name).key == f;
      const std::vector<double>& x = g.values.at(f);
      r.stats = group_stats(x);
      if (ref != nullptr && ref != &g && ref->values.count(f) != 0) {
        r.vs_original = welch(x, ref->values.at(f));
      }
      s.rows.push_back(std::move(r));
    }
  }
  for (const SummaryRow& r : s.rows) {
    if (r.primary) {
      s.highest_first[r.experiment] = ranks_highest_first(plan, r.experiment);
    }
  }
  rank(s.rows, s.highest_first);
  return s;
}

namespace {

std::string num(double v) { return fmt::format("{:.10g}", v); }
std::string num(const std::optional<double>& v) { return v ? num(*v) : ""; }
nlohmann::ordered_json jnum(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) {
    return s;
  }
  std::string q = "\"";
  for (const char ch : s) {
    q.push_back(ch);
    if (ch == '"') {
      q.push_back('"');
    }
  }
  q.push_back('"');
  return q;
}

std::string cases_csv(const SweepPlan& plan, const std::vector<CaseState>& states) {
  std::vector<std::string> figures;
  for (const CaseState& st : states) {
    for (const Figure& f : st.headline) {
      if (std::find(figures.begin(), figures.end(), f.key) == figures.end()) {
        figures.push_back(f.key);
      }
    }
  }
  std::string out =
      "case,experiment,design,profile,magnification,speed_kmh,replicate,status,wall_seconds";
  for (const std::string& f : figures) {
    out.push_back(',');
    out.append(f);
  }
  out += "\n";
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const SweepCase& c = plan.cases[i];
    const CaseState& st = states[i];
    const bool seed = experiment_traits(c.options.name).takes_speed;
    out +=
        fmt::format("{},{},{},{},{},{},{},{},{}", field(c.name), c.options.name, field(c.design),
                    field(c.options.disk.stl.empty() ? c.options.disk.profile : c.options.disk.stl),
                    num(c.options.disk.magnification), seed ? num(c.options.speed_kmh) : "",
                    c.options.replicate, to_string(st.status),
                    st.status == CaseStatus::finished ? num(st.wall_seconds) : "");
    for (const std::string& f : figures) {
      const auto it = std::find_if(st.headline.begin(), st.headline.end(),
                                   [&](const Figure& x) { return x.key == f; });
      out.push_back(',');
      if (it != st.headline.end()) {
        out.append(fmt::format("{:.17g}", it->value));  // all digits: the input of any re-analysis
      }
    }
    out += "\n";
  }
  return out;
}

std::string summary_csv(const SweepSummary& s) {
  std::string out =
      "experiment,design,profile,magnification,speed_kmh,figure,unit,primary,n,mean,sd,se,ci_lo,"
      "ci_hi,min,max,diff,diff_ci_lo,diff_ci_hi,p_welch,rank\n";
  for (const SummaryRow& r : s.rows) {
    const WelchResult* w = r.vs_original ? &*r.vs_original : nullptr;
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                       r.experiment, field(r.design), field(r.profile), num(r.magnification),
                       num(r.speed_kmh), r.figure, field(r.unit), r.primary ? 1 : 0, r.stats.n,
                       num(r.stats.mean), num(r.stats.sd), num(r.stats.se), num(r.stats.ci_lo),
                       num(r.stats.ci_hi), num(r.stats.min), num(r.stats.max),
                       w ? num(w->diff) : "", w ? num(w->ci_lo) : "", w ? num(w->ci_hi) : "",
                       w ? num(w->p) : "", r.rank ? std::to_string(*r.rank) : "");
  }
  return out;
}

nlohmann::ordered_json row_json(const SummaryRow& r) {
  const WelchResult* w = r.vs_original ? &*r.vs_original : nullptr;
  nlohmann::ordered_json j;
  j["experiment"] = r.experiment;
  j["design"] = r.design;
  j["profile"] = r.profile;
  j["magnification"] = r.magnification;
  j["speed_kmh"] = jnum(r.speed_kmh);
  j["figure"] = r.figure;
  j["unit"] = r.unit;
  j["primary"] = r.primary;
  j["n"] = r.stats.n;
  j["mean"] = r.stats.mean;
  j["sd"] = jnum(r.stats.sd);
  j["se"] = jnum(r.stats.se);
  j["ci_lo"] = jnum(r.stats.ci_lo);
  j["ci_hi"] = jnum(r.stats.ci_hi);
  j["min"] = r.stats.min;
  j["max"] = r.stats.max;
  j["diff"] = w ? nlohmann::ordered_json(w->diff) : nlohmann::ordered_json(nullptr);
  j["diff_ci_lo"] = jnum(w ? w->ci_lo : std::nullopt);
  j["diff_ci_hi"] = jnum(w ? w->ci_hi : std::nullopt);
  j["p_welch"] = jnum(w ? w->p : std::nullopt);
  j["rank"] = r.rank ? nlohmann::ordered_json(*r.rank) : nlohmann::ordered_json(nullptr);
  return j;
}

}  // namespace

void write_summary(const std::string& dir, const SweepPlan& plan,
                   const std::vector<CaseState>& states, const SweepSummary& summary,
                   const nlohmann::ordered_json& provenance) {
  write_file_atomic(fs::path(dir) / "cases.csv", cases_csv(plan, states));
  write_file_atomic(fs::path(dir) / "summary.csv", summary_csv(summary));
  nlohmann::ordered_json j;
  j["complete"] = summary.complete();
  j["cases_total"] = summary.total;
  j["cases_finished"] = summary.finished;
  j["cases_failed"] = nlohmann::ordered_json::array();
  for (const auto& [name, reason] : summary.failed) {
    j["cases_failed"].push_back({{"name", name}, {"reason", reason}});
  }
  j["warnings"] = summary.warnings;
  j["rows"] = nlohmann::ordered_json::array();
  for (const SummaryRow& r : summary.rows) {
    j["rows"].push_back(row_json(r));
  }
  j["ranking"] = nlohmann::ordered_json::object();
  for (const auto& [experiment, highest] : summary.highest_first) {
    j["ranking"][experiment] = rank_order_word(highest);
  }
  j["provenance"] = provenance;
  write_file_atomic(fs::path(dir) / "summary.json", j.dump(2) + "\n");
}

}  // namespace clod::study
