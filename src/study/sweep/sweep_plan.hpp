#pragma once
// A study file (STUDY.yaml, docs/sweep.md) expanded into its cases: every experiment at every
// design, speed and replicate it names, each with the `--set` overrides that apply to it and a
// digest of everything that decides its result, so a rerun can tell a finished case from a
// changed one.
#include <map>
#include <string>
#include <vector>

#include "study/experiment/experiment.hpp"

namespace clod::study {

struct SweepCase {
  std::string name;           ///< folder under cases/: case_name() of its options
  std::string design;         ///< "original", "no1-1000x", or an opener file's label
  ExperimentOptions options;  ///< out, cache and threads are the runner's
  std::string digest;         ///< of the case's spec and the bytes of the files it reads
  int line = 0;               ///< of its experiment's entry in the study file
};

struct SweepPlan {
  std::string file;  ///< the study file
  std::string name;
  std::vector<SweepCase> cases;
  std::string digest;  ///< of every case's digest, in order
  /// The study file's `ranking:` (docs/sweep.md), by experiment: true where the highest value
  /// of its primary figure ranks first. Experiments it does not name keep primary_figure()'s
  /// default. Not in the digest: a new direction re-ranks the same results.
  std::map<std::string, bool> highest_first;
};

/// Reads and expands a study file; every case's options are checked as `clod experiment` would
/// check them. Throws InputError naming the study file, line and key.
SweepPlan load_sweep_plan(const std::string& file);

/// A case built in C++ (its name and digest filled in), for plans made by other commands.
SweepCase make_sweep_case(const ExperimentOptions& options, const std::string& design);
/// Sets the plan's digest from its cases (after they are all added).
void finish_plan(SweepPlan& plan);

/// Every shard_n-th case starting at shard_k (0-based), in plan order.
std::vector<SweepCase> shard_cases(const SweepPlan& plan, int shard_k, int shard_n);

/// The figure that ranks the designs of an experiment (its traits' `primary`).
PrimaryFigure primary_figure(const std::string& experiment);

/// Whether the plan ranks the highest value of an experiment's primary figure first: its
/// `ranking:` entry, else the default of primary_figure().
bool ranks_highest_first(const SweepPlan& plan, const std::string& experiment);
/// "highest" or "lowest": the words of `ranking:` and of summary.json.
const char* rank_order_word(bool highest_first);

}  // namespace clod::study
