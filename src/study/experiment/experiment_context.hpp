#pragma once
// What one experiment's builder gets (study/experiment/experiment.cpp makes it): its options and
// keys, the folders, the scenario overrides split by where they apply, and the experiment.json it
// fills.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/build/params.hpp"
#include "study/build/stage.hpp"
#include "study/experiment/experiment_options.hpp"

namespace clod::study {

struct Context {
  const ExperimentOptions& options;
  Params& keys;
  std::string out;    ///< the results folder of the case
  std::string cache;  ///< prepared states
  /// Overrides of materials.*, interactions.*, templates.*: every stage (the model is one).
  std::vector<std::string> model_overrides;
  /// Overrides of the other sections: the experiment's own (last) stage only.
  std::vector<std::string> run_overrides;
  nlohmann::ordered_json json;  ///< experiment.json (the driver adds the common fields)
  std::vector<Figure> headline;
  std::vector<std::string> warnings;

  std::uint64_t seed() const { return static_cast<std::uint64_t>(options.replicate); }
  StageOptions stage(const std::string& label, bool last) const;
  void figure(const std::string& key, double value, const std::string& unit,
              const std::string& what);
  /// A warning: on stderr (unless quiet) and in experiment.json's `warnings`.
  void warn(const std::string& message);
  /// experiment.json's entry for the prepared bed or tube the case ran on.
  void prepared(const std::string& key, const StageResult& stage);
};

struct ExperimentDef {
  std::string name;
  std::string help;
  std::function<std::vector<ParamDef>(const ExperimentOptions&)> keys;
  /// Checks what can be checked before anything runs (throws InputError), then runs.
  std::function<void(Context&)> check;
  std::function<void(Context&)> run;
  ExperimentTraits traits;
};

std::vector<ExperimentDef> soil_experiments();
std::vector<ExperimentDef> straw_experiments();
/// drop, incline, repose, cone (docs/calibration.md).
std::vector<ExperimentDef> calibration_experiments();
/// drop and incline (calibration_experiments.cpp).
std::vector<ExperimentDef> single_body_experiments();
/// cone (cone_experiment.cpp).
ExperimentDef cone_experiment();
/// compress: confined uniaxial compression in a cylinder (lab_experiments.cpp).
ExperimentDef compress_experiment();
/// shear: the direct shear box at several normal stresses (shear_test.cpp).
ExperimentDef shear_experiment();
/// The soil bed of this replicate, cached (soil_experiments.cpp); `last`: the case's own stage.
StageResult prepare_soil_bed(Context& c, bool last);

/// Copies the result files of a stage folder (not vtk/) into `to`.
void copy_results(const std::string& from, const std::string& to);

}  // namespace clod::study
