#pragma once
// `clod experiment NAME`: the study's virtual experiments (STUDY.md section 5,
// docs/experiments.md). Each one builds its stages (study/build/stage.hpp), reuses the prepared bed
// or tube of its replicate from the cache, runs the cut into the results folder and writes
// experiment.json with the headline figures.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/build/params.hpp"
#include "study/experiment/experiment_options.hpp"

namespace clod::study {

/// The traits of experiment `name` (the defaults, which take nothing, for a name that is not an
/// experiment: a summary of another version may hold one).
const ExperimentTraits& experiment_traits(const std::string& name);
/// The experiment that makes a prepared state (soil-bin, straw-tube); empty for none.
std::string preparing_experiment(Prepared p);
/// Wall seconds of one case at full size on one core (ExperimentTraits::wall_seconds), at the
/// case's speed; 0 when not measured.
double estimated_wall(const ExperimentOptions& o);
/// Whether experiment `name` runs an opener (takes --profile/--magnification or --opener).
bool uses_disk(const std::string& name);
/// The experiments, in the order `clod experiment --help` lists them.
std::vector<std::string> experiment_names();
/// The case's folder name: soil-cutting_no1_1000x_r1, soil-seeding_original_5kmh_r2, ... (the
/// plain disk at the default magnification is named without it: soil-cutting_original_r1).
std::string case_name(const ExperimentOptions& o);
/// The name the same case had before the plain disk lost its magnification
/// (soil-cutting_original_1000x_r1); equal to case_name() for every other case.
std::string legacy_case_name(const ExperimentOptions& o);
/// The magnification a design has when none is given (--magnification, a study's design).
constexpr double kDefaultMagnification = 1000.0;
/// The plain disk (profile original, no teeth) at the default magnification.
bool is_plain_default(const DiskChoice& d);
/// Every key of experiment `name` with its default (docs and `clod experiment NAME --keys`).
std::vector<ParamDef> experiment_keys(const std::string& name);
/// The checks `run_experiment` makes before it writes anything (keys, overrides, the design, a
/// depth beyond the bed): throws InputError, writes nothing.
void check_experiment(const ExperimentOptions& options);
/// Runs it. Throws InputError (exit 2) before anything is written for bad input.
ExperimentOutcome run_experiment(const ExperimentOptions& options);

}  // namespace clod::study
