#pragma once
// One run of an experiment (a stage: the bed, the tube, the cut), built as a YAML tree and run
// through the same loader as `clod run`: the text is resolved (with the `--set` overrides of the
// scenario sections), validated, written as scenario.yaml and run from exactly that text. So a
// stage's scenario.yaml replays it bit for bit, and a built scenario passes every check a file
// does.
//
// Prepared states (the soil bed, the straw tube) are cached: a stage's folder is named by the
// digest of its resolved scenario (which covers the bytes of every particle file it reads), so
// the same inputs reuse the folder and a changed key makes a new one. A lock file keeps two
// processes (a sweep's jobs) from building the same state at once; a stage is run in a temporary
// folder and renamed when finished, so a killed build never looks finished.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "io/scenario_yaml.hpp"
#include "study/build/materials.hpp"

namespace clod {
class Simulation;
}

namespace clod::study {

/// A YAML scalar of a number in its shortest exact form ("0.1", not "0.10000000000000001").
YAML::Node num(double x);
/// A flow sequence [x, y, z].
YAML::Node vec(const Vec3& v);
YAML::Node vec(std::initializer_list<double> values);

/// materials.NAME: {density, poisson, shear_modulus} (kg/m^3, -, Pa).
void add_material(YAML::Node& root, const std::string& name, double density, double poisson,
                  double shear_modulus);

/// An interaction row {pair: [a, b], restitution, friction, rolling_friction} (MODELS.md 0).
YAML::Node interaction(const std::string& a, const std::string& b, double restitution,
                       double friction, double rolling_friction);

/// The same from the study's values (study/build/materials.hpp).
void add_material(YAML::Node& root, const MaterialValues& m);
YAML::Node interaction(const MaterialValues& a, const MaterialValues& b,
                       const InteractionValues& v);

struct StageOptions {
  std::string label;                   ///< shown in the progress lines
  std::vector<std::string> overrides;  ///< scenario `--set` overrides
  bool quiet = false;
  std::string command_line;  ///< for run.json
  /// Called after every step of the run (RunOptions::on_step); not kept by a cached stage.
  std::function<void(const Simulation&)> watch;
};

// NOLINTNEXTLINE(bugprone-exception-escape): nlohmann::json's moves are not noexcept-marked
struct StageResult {
  std::string dir;
  std::string digest;
  bool cached = false;
  double wall_seconds = 0.0;
  std::int64_t steps = 0;
  nlohmann::ordered_json measures;  ///< what the stage's measurement said (stage.json)
};

/// Measurements taken from the finished simulation (kept in stage.json of a cached stage).
using Measure = std::function<nlohmann::ordered_json(const Simulation&)>;

/// The scenario text of `tree` after `overrides`, as `clod run` would read it from `path`;
/// validates it (throws InputError) and returns the resolved text and its digest.
struct Resolved {
  std::string text;
  ScenarioLoad load;  ///< the scenario as `clod run` reads it (digest, warnings)
};
Resolved resolve_scenario(const YAML::Node& tree, const std::vector<std::string>& overrides,
                          const std::string& path);

/// Runs the scenario in `dir` (which must not hold another run): scenario.yaml, then the results
/// folder of `clod run`.
StageResult run_stage(const std::string& dir, const YAML::Node& tree, const StageOptions& options,
                      const Measure& measure = {});

/// A cached stage: `cache`/NAME-DIGEST/. Reuses a finished folder; else runs it (under a lock).
StageResult cached_stage(const std::string& cache, const std::string& name, const YAML::Node& tree,
                         const StageOptions& options, const Measure& measure = {});

/// The checkpoint of a prepared stage's last step (its scenario has output.final_checkpoint):
/// the state its experiments start from, bodies and contacts (docs/checkpoints.md).
std::string final_checkpoint(const StageResult& stage);

/// `target` relative to folder `from` (for a file that a scenario in `from` names).
std::string relative_to(const std::string& target, const std::string& from);

}  // namespace clod::study
