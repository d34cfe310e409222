#pragma once
// The sweep's estimates of the work left (`clod sweep --dry-run`, `--status`): measured wall
// times of the folder's finished cases where there are some, else each experiment's cost model
// (ExperimentTraits::wall_seconds). sweep_status is public (study/sweep/sweep.hpp includes it).
#include <cstddef>
#include <string>
#include <vector>

#include "study/sweep/sweep_plan.hpp"

namespace clod::study {

/// "1h05m" or "3m07s"; "?" for a time that is negative or not a number.
std::string duration_text(double seconds);

/// `clod sweep --dry-run`: the cases of the shard (`mine`) with their status and estimate, and
/// the total with the prepared beds and tubes still to make. Returns the exit code, 0.
int dry_run(const SweepPlan& plan, const std::vector<std::size_t>& mine, const std::string& dir,
            int jobs);

/// `clod sweep --status DIR`: done, running, failed (with the reason), pending, and an ETA.
int sweep_status(const std::string& dir);

}  // namespace clod::study
