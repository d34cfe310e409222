#pragma once
// `clod sweep STUDY.yaml`: runs a study's cases (study/sweep/sweep_plan.hpp) as child `clod
// experiment` processes, N at a time, each in its own folder under DIR/cases/, and aggregates what
// finished (study/sweep/sweep_summary.hpp). A case holds an advisory lock on DIR/cases/NAME.lock
// while it runs, so shards and concurrent sweeps on one folder never run a case twice, and a case
// whose folder says "running" while nobody holds its lock was interrupted and is run again.
#include <string>
#include <vector>

#include "study/sweep/sweep_estimate.hpp"
#include "study/sweep/sweep_plan.hpp"
#include "study/sweep/sweep_state.hpp"
#include "study/sweep/sweep_summary.hpp"

namespace clod::study {

struct SweepOptions {
  std::string study;  ///< the study file
  std::string out;    ///< the sweep folder; empty = results/sweep-<name>
  std::string cache;  ///< prepared beds and tubes; empty = <out>/cache
  int jobs = 0;       ///< cases at once; 0 = the default, 1 (docs/sweep.md)
  int threads = 0;    ///< OpenMP threads per case; 0 = cores / jobs
  int shard_k = 0, shard_n = 1;
  bool dry_run = false;
  bool aggregate_only = false;  ///< run nothing, aggregate what finished
  bool quiet = false;
  std::string command_line;
  /// The `clod` executable that runs each case; empty = this process's own (/proc/self/exe). The
  /// Python package names the clod built beside it, since its own process is the interpreter.
  std::string executable;
};

/// Returns the exit code: 0 when every case of the shard finished, 1 when some failed.
/// Throws InputError for a bad study file or options (nothing written).
int run_sweep(const SweepOptions& options);

/// Runs (or, with `dry_run`, lists) the cases of a plan built in C++ (make_sweep_case) in the
/// folder `options.out`: the runner of every many-run command (a calibration, say), so each run
/// is a case folder that a rerun reuses. `options.study` is not read.
int run_plan(const SweepPlan& plan, const SweepOptions& options);

}  // namespace clod::study
