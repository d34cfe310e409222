#pragma once
// Runs a simulation to its duration with observers (results folder) and progress reporting.
#include <cstdint>
#include <functional>
#include <string>

#include "engine/simulation.hpp"
#include "io/checkpoint.hpp"

namespace clod {

struct RunOptions {
  std::string out_dir;
  std::string command_line;
  bool quiet = false;
  double progress_after = 2.0;  ///< s of wall time before progress is first shown
  /// Called after every step (a measurement that needs the whole history, e.g. a rebound's
  /// apex); it must not change the simulation.
  std::function<void(const Simulation&)> on_step;
  /// SIGINT and SIGTERM write a checkpoint before the run stops (docs/checkpoints.md).
  bool checkpoint_on_signal = true;
  /// A restarted run: what the checkpoint held of the results writer, and its path.
  const ObserverState* resume = nullptr;
  std::string restarted_from;
  /// Asked between two steps, at most every `poll_every` s of wall time: a non-empty answer stops
  /// the run at the end of that step as a signal does (a checkpoint, run.json "interrupted" with
  /// the answer as its reason). The Python package's KeyboardInterrupt and progress callback.
  std::function<std::string(const Simulation&)> poll;
  double poll_every = 0.05;  ///< s of wall time
  /// Also a checkpoint every so many seconds of wall time (0: none), pruned to
  /// output.checkpoint_keep: what lets a cached stage of hours (a bed) outlive its process
  /// (study/build/stage.cpp). The bits do not depend on where the checkpoints fall.
  double checkpoint_wall_every = 0.0;
};

struct RunReport {
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  double body_steps_per_second = 0.0;
  int signal = 0;          ///< the signal that stopped the run early (0: it ran to the end)
  std::string stopped_by;  ///< what `poll` answered when it stopped the run early
  std::int64_t checkpoints = 0;
  double checkpoint_seconds = 0.0;     ///< wall time spent writing them
  std::uint64_t checkpoint_bytes = 0;  ///< size of the last one
};

/// Advances `sim` to scenario().simulation.duration, writing the results folder and checkpoints.
/// Throws RunAborted (exit 3) when the blow-up checks stop the run; returns early with `signal`
/// set after SIGINT or SIGTERM, or with `stopped_by` set when `poll` asked to stop.
RunReport run_to_end(Simulation& sim, const RunOptions& options);

}  // namespace clod
