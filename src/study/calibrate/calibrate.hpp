#pragma once
// `clod calibrate PLAN.yaml` (docs/calibration.md): fits parameters of a scenario (any key an
// experiment takes with --set) to measured targets (headline figures of one experiment). Every
// run is a case folder of the sweep's runner (study/sweep/sweep.hpp), so a rerun of the plan reuses
// the runs that finished and the methods, being deterministic given the runs, take the same path.
#include "study/calibrate/calibrate_plan.hpp"

namespace clod::study {

/// Runs the plan; returns the exit code (0 done, 1 a run failed or the target was not reached).
int run_calibration(const CalibrateOptions& options);

}  // namespace clod::study
