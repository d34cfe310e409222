#include "study/sweep/sweep_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "io/results.hpp"
#include "study/sweep/sweep_state.hpp"

namespace clod::study {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string duration_text(double s) {
  if (!(s >= 0.0) || s > 1e8) {
    return "?";
  }
  const auto t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}h{:02}m", t / 3600, t / 60 % 60)
                   : fmt::format("{}m{:02}s", t / 60, t % 60);
}

namespace {

std::string cost_key(const SweepCase& c) {
  return fmt::format("{} {:g}", c.options.name, c.options.speed_kmh);
}

/// Measured wall seconds per experiment and speed from the folder's finished cases.
std::map<std::string, double> measured_walls(const SweepPlan& plan,
                                             const std::vector<CaseState>& states) {
  std::map<std::string, std::pair<double, int>> sum;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    if (states[i].status == CaseStatus::finished) {
      auto& [s, n] = sum[cost_key(plan.cases[i])];
      s += states[i].wall_seconds;
      ++n;
    }
  }
  std::map<std::string, double> out;
  for (const auto& [e, sn] : sum) {
    out[e] = sn.first / sn.second;
  }
  return out;
}

}  // namespace

int dry_run(const SweepPlan& plan, const std::vector<std::size_t>& mine, const std::string& dir,
            int jobs) {
  const std::vector<CaseState> states = read_states(dir, plan);
  const std::map<std::string, double> measured = measured_walls(plan, states);
  double total = 0.0;
  std::printf("%-44s %-12s %s\n", "case", "status", "estimate");
  for (const std::size_t i : mine) {
    const SweepCase& c = plan.cases[i];
    const CaseState& s = states[i];
    std::string est;
    if (s.status == CaseStatus::finished) {
      est = fmt::format("took {}", duration_text(s.wall_seconds));
    } else {
      const auto it = measured.find(cost_key(c));
      const bool have = it != measured.end();
      const double w = have ? it->second : estimated_wall(c.options);
      total += w;
      est = fmt::format("{} ({})", duration_text(w),
                        have ? "measured here"
                             : (c.options.sets.empty() ? "full size, 1 core"
                                                       : "full size, 1 core; "
                                                         "overrides not counted"));
    }
    std::printf("%-44s %-12s %s\n", c.name.c_str(), to_string(s.status), est.c_str());
  }
  // The prepared beds and tubes: one per replicate and kind, unless some case of it finished.
  std::map<std::string, bool> prepared;
  for (const std::size_t i : mine) {
    const Prepared p = experiment_traits(plan.cases[i].options.name).prepares;
    if (p == Prepared::nothing) {
      continue;
    }
    const std::string kind = preparing_experiment(p);
    const std::string key = fmt::format("{} {}", kind, plan.cases[i].options.replicate);
    prepared[key] = prepared[key] || states[i].status == CaseStatus::finished;
  }
  double beds = 0.0;
  for (const auto& [key, made] : prepared) {
    ExperimentOptions bed;
    bed.name = key.substr(0, key.find(' '));
    beds += made ? 0.0 : estimated_wall(bed);
  }
  std::printf(
      "%zu cases: %s of one-core work left, %s of it the %zu prepared beds and tubes; "
      "about %s of wall time with %d job%s at once (less with threads: a second thread "
      "gains 1.1-1.9x)\n",
      mine.size(), duration_text(total + beds).c_str(), duration_text(beds).c_str(),
      prepared.size(), duration_text((total + beds) / std::max(1, jobs)).c_str(), jobs,
      jobs == 1 ? "" : "s");
  return 0;
}

int sweep_status(const std::string& dir) {
  const std::optional<Json> j = read_json(fs::path(dir) / "sweep.json");
  if (!j || !j->contains("study")) {
    throw InputError(SourceLocation{(fs::path(dir) / "sweep.json").string(), 0, 0}, "",
                     "not a sweep folder (no readable sweep.json)");
  }
  const SweepPlan plan = load_sweep_plan((*j)["study"].get<std::string>());
  const std::vector<CaseState> states = read_states(dir, plan);
  std::map<CaseStatus, std::size_t> count;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    ++count[states[i].status];
    if (states[i].status == CaseStatus::failed) {
      std::printf("failed   %s: %s\n", plan.cases[i].name.c_str(), states[i].reason.c_str());
    } else if (states[i].status == CaseStatus::running) {
      std::printf("running  %s\n", plan.cases[i].name.c_str());
    }
  }
  const std::map<std::string, double> measured = measured_walls(plan, states);
  double left = 0.0;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    if (states[i].status != CaseStatus::finished) {
      const auto it = measured.find(cost_key(plan.cases[i]));
      left += it != measured.end() ? it->second : estimated_wall(plan.cases[i].options);
    }
  }
  const std::size_t pending =
      count[CaseStatus::pending] + count[CaseStatus::interrupted] + count[CaseStatus::changed];
  std::printf(
      "%zu cases: %zu done, %zu running, %zu failed, %zu pending (%zu interrupted, %zu "
      "changed); ETA %s of work on one job\n",
      plan.cases.size(), count[CaseStatus::finished], count[CaseStatus::running],
      count[CaseStatus::failed], pending, count[CaseStatus::interrupted],
      count[CaseStatus::changed], duration_text(left).c_str());
  return 0;
}

}  // namespace clod::study
