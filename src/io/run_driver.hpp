#pragma once
// Runs a simulation to its duration with observers (results folder) and progress reporting.
#include <cstdint>
#include <functional>
#include <string>

#include "engine/simulation.hpp"

namespace clod {

struct RunOptions {
  std::string out_dir;
  std::string command_line;
  bool quiet = false;
  double progress_after = 2.0;  ///< s of wall time before progress is first shown
  /// Called after every step (a measurement that needs the whole history, e.g. a rebound's
  /// apex); it must not change the simulation.
  std::function<void(const Simulation&)> on_step;
};

struct RunReport {
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  double body_steps_per_second = 0.0;
};

/// Advances `sim` to scenario().simulation.duration, writing the results folder.
RunReport run_to_end(Simulation& sim, const RunOptions& options);

}  // namespace clod
