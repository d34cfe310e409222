#pragma once
// The sweep folder as the runner, the status and the aggregation read it (docs/sweep.md): each
// case's folder and lock, its case.json, and files written through a temporary name.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "study/sweep/sweep_plan.hpp"

namespace clod::study {

enum class CaseStatus { pending, running, finished, failed, interrupted, changed };
const char* to_string(CaseStatus s);

/// What the sweep folder says of one case.
struct CaseState {
  CaseStatus status = CaseStatus::pending;
  std::string reason;  ///< failed: the last line the case printed
  double wall_seconds = 0.0;
  int attempt = 0;
  int exit_code = 0;             ///< failed: the case's exit code (-1: killed by a signal)
  std::vector<Figure> headline;  ///< finished: experiment.json's headline figures, in order
  std::vector<std::string> warnings;
};

std::filesystem::path case_dir(const std::string& dir, const SweepCase& c);
std::filesystem::path lock_path(const std::string& dir, const SweepCase& c);
/// Renames the case folders of an older sweep folder (legacy_case_name) to the plan's names, so
/// that a resumed sweep goes on in them and cases.csv names the folders it lists.
void rename_legacy_cases(const std::string& dir, const SweepPlan& plan);

/// The file parsed, or nothing when it is absent or torn (the case then runs again).
std::optional<nlohmann::ordered_json> read_json(const std::filesystem::path& p);
void write_json_file(const std::filesystem::path& p, const nlohmann::ordered_json& j);

/// What the folder says of one case: a "running" case whose lock is free was interrupted.
CaseState read_state(const std::string& dir, const SweepCase& c);
/// What the folder says of each case of the plan (in plan order).
std::vector<CaseState> read_states(const std::string& dir, const SweepPlan& plan);

}  // namespace clod::study
