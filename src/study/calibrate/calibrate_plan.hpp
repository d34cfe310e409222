#pragma once
// A calibration plan (docs/calibration.md) and the options of `clod calibrate`: what the runs
// (study/calibrate/calibrate_runs.hpp) and the driver (study/calibrate/calibrate.hpp) share.
#include <string>
#include <vector>

namespace clod::study {

enum class CalibrationMethod { bisection, brent, response_surface };

struct CalibrationTarget {
  std::string response;    ///< a headline figure of the experiment, e.g. angle_of_repose
  double value = 0.0;      ///< the measured value
  double weight = 1.0;     ///< in the several-target objective
  double tolerance = 0.0;  ///< accepted miss (response unit): the band of the figure
};

struct CalibrationParameter {
  std::string key;  ///< an experiment key or a scenario key path, e.g. interactions.0.friction
  double min = 0.0, max = 0.0;
};

struct CalibrationPlan {
  std::string file;
  std::string name;
  std::string experiment;
  std::vector<std::string> sets;  ///< fixed KEY=VALUE of every run
  int replicates = 1;             ///< runs per point (seeds 1..N)
  CalibrationMethod method = CalibrationMethod::bisection;
  std::vector<CalibrationTarget> targets;
  std::vector<CalibrationParameter> parameters;
  int max_evaluations = 20;        ///< bisection / brent: points evaluated at most
  double parameter_tolerance = 0;  ///< bisection / brent: stop when the bracket is narrower
  // response-surface
  bool screening = true;      ///< Plackett-Burman first (with 3 or more parameters)
  double significance = 0.1;  ///< p below which a screened factor is kept
  int steepest_steps = 4;     ///< points of the steepest-ascent series after the centre
  int centre_points = 0;      ///< of the Box-Behnken stage (0: the published number)
  int confirmation_replicates = 3;
};

/// Reads and checks a plan; errors name the plan file, line and key (InputError).
CalibrationPlan load_calibration_plan(const std::string& file);

struct CalibrateOptions {
  std::string plan;
  std::string out;    ///< default results/calibrate-<name>
  std::string cache;  ///< default <out>/cache
  int jobs = 0, threads = 0;
  bool quiet = false;
  std::string command_line;
};

}  // namespace clod::study
