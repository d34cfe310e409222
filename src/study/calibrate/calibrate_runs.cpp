#include "study/calibrate/calibrate_runs.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/yaml_reader.hpp"
#include "stats/distributions.hpp"
#include "study/sweep/sweep_state.hpp"

namespace clod::study {

namespace fs = std::filesystem;

ResponseStats response_stats(const std::vector<double>& v) {
  ResponseStats s;
  s.n = static_cast<int>(v.size());
  for (const double x : v) {
    s.mean += x / s.n;
  }
  if (s.n >= 2) {
    double ss = 0.0;
    for (const double x : v) {
      ss += (x - s.mean) * (x - s.mean);
    }
    s.sd = std::sqrt(ss / (s.n - 1));
    const double h = stats::student_t_quantile(0.975, s.n - 1) * *s.sd / std::sqrt(s.n);
    s.ci_lo = s.mean - h;
    s.ci_hi = s.mean + h;
  }
  return s;
}

double objective(const CalibrationPlan& plan, const PointResult& r) {
  double f = 0.0;
  for (std::size_t k = 0; k < plan.targets.size(); ++k) {
    const CalibrationTarget& t = plan.targets[k];
    const double m = t.value != 0.0 ? (r.stats[k].mean - t.value) / t.value : r.stats[k].mean;
    f += t.weight * m * m;
  }
  return f;
}

bool meets(const CalibrationTarget& t, const ResponseStats& s) {
  if (s.ci_lo && t.value >= *s.ci_lo && t.value <= *s.ci_hi) {
    return true;
  }
  return std::abs(s.mean - t.value) <= t.tolerance;
}

Evaluator::Evaluator(const CalibrationPlan& plan, const CalibrateOptions& o, std::string dir)
    : plan_(plan), dir_(std::move(dir)) {
  sweep_.out = dir_;
  sweep_.cache = o.cache.empty() ? (fs::path(dir_) / "cache").string() : o.cache;
  sweep_.jobs = o.jobs;
  sweep_.threads = o.threads;
  sweep_.quiet = true;  // one line per point instead (below)
  quiet_ = o.quiet;
  sweep_.command_line = o.command_line;
  all_.file = plan.file;
  all_.name = plan.name;
}

PointResult Evaluator::add_point(const std::vector<double>& x, const std::string& stage,
                                 int replicates, int first) {
  PointResult r;
  r.stage = stage;
  r.x = x;
  std::vector<std::string> sets = plan_.sets;
  std::string point;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sets.push_back(fmt::format("{}={:.17g}", plan_.parameters[i].key, x[i]));
    point += sets.back() + "\n";
  }
  for (int rep = first; rep < first + replicates; ++rep) {
    ExperimentOptions o;
    o.name = plan_.experiment;
    o.replicate = rep;
    o.sets = sets;
    SweepCase c = make_sweep_case(o, stage);
    // Named by the point, not by its order: the same point is the same folder in any stage.
    c.name = fmt::format("{}_{}_r{}", plan_.experiment, fnv1a_hex(point).substr(0, 10), rep);
    r.cases.push_back(c.name);
    if (cases_.emplace(c.name, all_.cases.size()).second) {
      all_.cases.push_back(c);
    }
  }
  return r;
}

void Evaluator::read_point(PointResult& r) const {
  r.values.assign(plan_.targets.size(), {});
  for (const std::string& name : r.cases) {
    const CaseState s = read_state(dir_, all_.cases[cases_.at(name)]);
    if (s.status != CaseStatus::finished) {
      throw std::runtime_error(fmt::format("calibration run {} {}: {}", name, to_string(s.status),
                                           s.reason.empty() ? "see its log.txt" : s.reason));
    }
    for (std::size_t k = 0; k < plan_.targets.size(); ++k) {
      const auto f = std::find_if(s.headline.begin(), s.headline.end(), [&](const Figure& g) {
        return g.key == plan_.targets[k].response;
      });
      if (f == s.headline.end()) {
        throw std::runtime_error(
            fmt::format("experiment {} has no headline figure '{}' ({}: the "
                        "plan's target)",
                        plan_.experiment, plan_.targets[k].response, plan_.file));
      }
      if (!std::isfinite(f->value)) {
        const std::string why =
            s.warnings.empty() ? "" : fmt::format(": {}", fmt::join(s.warnings, "; "));
        throw std::runtime_error(fmt::format("calibration run {}: {} is undefined{}", name,
                                             plan_.targets[k].response, why));
      }
      r.values[k].push_back(f->value);
    }
  }
  for (const auto& v : r.values) {
    r.stats.push_back(response_stats(v));
  }
}

void Evaluator::report(const PointResult& r, std::size_t number) const {
  std::string text;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    text += fmt::format("{}{} = {:.6g}", i == 0 ? "" : ", ", plan_.parameters[i].key, r.x[i]);
  }
  for (std::size_t k = 0; k < r.stats.size(); ++k) {
    text += fmt::format("; {} = {:.6g} (n = {})", plan_.targets[k].response, r.stats[k].mean,
                        r.stats[k].n);
  }
  std::fprintf(stderr, "calibrate: %s %zu: %s\n", r.stage.c_str(), number, text.c_str());
}

std::vector<PointResult> Evaluator::run_points(const std::vector<std::vector<double>>& points,
                                               const std::string& stage, int replicates,
                                               int first) {
  std::vector<PointResult> out;
  out.reserve(points.size());
  for (const std::vector<double>& x : points) {
    out.push_back(add_point(x, stage, replicates, first));
  }
  // One call for the whole batch: its runs go side by side (--jobs).
  finish_plan(all_);
  run_plan(all_, sweep_);
  for (PointResult& r : out) {
    read_point(r);
    if (!quiet_) {
      report(r, history().size() + static_cast<std::size_t>(&r - out.data()) + 1);
    }
  }
  return out;
}

void write_calibration_csv(const CalibrationPlan& plan, const Evaluator& ev) {
  std::string text = "stage,case,replicate";
  for (const CalibrationParameter& p : plan.parameters) {
    text += "," + p.key;
  }
  for (const CalibrationTarget& t : plan.targets) {
    text += "," + t.response;
  }
  text += "\n";
  for (const PointResult& r : ev.history()) {
    for (std::size_t rep = 0; rep < r.cases.size(); ++rep) {
      text += fmt::format("{},{},{}", r.stage, r.cases[rep], rep + 1);
      for (const double x : r.x) {
        text += fmt::format(",{:.10g}", x);
      }
      for (const auto& v : r.values) {
        text += fmt::format(",{:.10g}", v[rep]);
      }
      text += "\n";
    }
  }
  write_file_atomic(fs::path(ev.dir()) / "calibration.csv", text);
}

nlohmann::ordered_json plan_json(const CalibrationPlan& plan) {
  nlohmann::ordered_json j;
  j["file"] = fs::absolute(plan.file).lexically_normal().string();
  j["name"] = plan.name;
  j["experiment"] = plan.experiment;
  j["set"] = plan.sets;
  j["replicates"] = plan.replicates;
  for (const CalibrationTarget& t : plan.targets) {
    j["targets"].push_back({{"response", t.response},
                            {"value", t.value},
                            {"weight", t.weight},
                            {"tolerance", t.tolerance}});
  }
  for (const CalibrationParameter& p : plan.parameters) {
    j["parameters"].push_back({{"key", p.key}, {"min", p.min}, {"max", p.max}});
  }
  return j;
}

nlohmann::ordered_json point_json(const CalibrationPlan& plan, const PointResult& r) {
  nlohmann::ordered_json j;
  j["stage"] = r.stage;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    j["parameters"][plan.parameters[i].key] = r.x[i];
  }
  for (std::size_t k = 0; k < plan.targets.size(); ++k) {
    const ResponseStats& s = r.stats[k];
    nlohmann::ordered_json m;
    m["n"] = s.n;
    m["mean"] = s.mean;
    m["sd"] = s.sd ? nlohmann::ordered_json(*s.sd) : nullptr;
    m["ci95"] = s.ci_lo ? nlohmann::ordered_json({*s.ci_lo, *s.ci_hi}) : nullptr;
    m["values"] = r.values[k];
    m["meets_target"] = meets(plan.targets[k], s);
    j["responses"][plan.targets[k].response] = m;
  }
  j["objective"] = objective(plan, r);
  j["cases"] = r.cases;
  return j;
}

}  // namespace clod::study
