#pragma once
// Pieces shared by the commands that run simulations.
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace clod::cli {

/// Sets up (all validation happens here, before anything is written), runs, prints a summary.
/// Returns the exit code.
int run_and_report(const Scenario& scenario, const std::vector<std::string>& warnings,
                   const std::string& out_dir, bool quiet, const std::string& command_line);

/// Where a restarted run continues from: a checkpoint file, or the newest valid checkpoint of a
/// results folder (`resume_dir`, which is also where the results go).
struct RestartChoice {
  std::string checkpoint;
  std::string resume_dir;
  bool any() const { return !checkpoint.empty() || !resume_dir.empty(); }
};
int run_and_report(const Scenario& scenario, const std::vector<std::string>& warnings,
                   const std::string& out_dir, bool quiet, const std::string& command_line,
                   const RestartChoice& restart);

std::string command_line_of(const std::string& command, const std::string& scenario,
                            const std::vector<std::string>& overrides, const std::string& out,
                            int threads = 0, bool quiet = false);

void print_warning(const std::string& message);

}  // namespace clod::cli
