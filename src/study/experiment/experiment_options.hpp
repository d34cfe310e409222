#pragma once
// What names one case of an experiment (its options), what the case gives back, and the facts
// about an experiment that the rooms above it need (ExperimentTraits). Each experiment states its
// own traits where it is defined (study/experiments/); the sweep, the calibration and the report
// look them up by name (experiment_traits, study/experiment/experiment.hpp) and never read the
// name itself.
#include <string>
#include <vector>

#include "study/build/disk.hpp"

namespace clod::study {

struct ExperimentOptions {
  std::string name;
  DiskChoice disk;
  double speed_kmh = 0.0;         ///< planter speed of the seeding experiments (0 = not given)
  int replicate = 1;              ///< changes only the random packing (the seed of the bed or tube)
  std::string out;                ///< results folder; empty = results/<case name>
  std::string cache;              ///< prepared beds and tubes; empty = results/cache
  std::vector<std::string> sets;  ///< KEY=VALUE: experiment keys and scenario keys
  bool quiet = false;
  std::string command_line;
};

struct Figure {
  std::string key;
  double value = 0.0;
  std::string unit;
  std::string what;
};

struct ExperimentOutcome {
  std::string out;
  std::vector<Figure> headline;
  double wall_seconds = 0.0;
};

/// The prepared state (made once per replicate and cached) that a case runs on.
enum class Prepared { nothing, soil_bed, straw_tube };

/// The figure that ranks the designs of an experiment and whether larger is better by default
/// (the paper's reading, docs/sweep.md); empty key for the experiments that do not compare designs.
struct PrimaryFigure {
  std::string key;
  bool larger_is_better = false;
};

/// Place in the plans and reports of an experiment the paper does not order: after the others.
constexpr int kUnordered = 1000;

struct ExperimentTraits {
  bool takes_disk = false;    ///< runs an opener: --profile/--magnification or --opener
  bool takes_speed = false;   ///< a seeding experiment: --speed (km/h), part of its case name
  bool takes_method = false;  ///< --method funnel|cylinder (the repose test)
  Prepared prepares = Prepared::nothing;  ///< the prepared bed or tube its cases run on
  /// The cost model: wall seconds of one case at the default (full) size on one core of the
  /// development machine (docs/sweep.md), its prepared bed or tube not included; 0 = not measured.
  /// A case that takes a speed cuts a fixed length, so its time goes as 1 / speed (measured at
  /// 5 km/h): estimated_wall().
  double wall_seconds = 0.0;
  int order = kUnordered;      ///< the paper's order in plans and reports (soil cutting first)
  PrimaryFigure primary{};     ///< ranks the designs; empty key: it does not compare designs
  std::string paper_figure{};  ///< the paper's figure of its results ("Figure 12"), or empty
};

/// The traits of an opener experiment, a cut (without rotation) or a seeding run (rolling at
/// --speed) through a prepared specimen: the soil's and the straw's pairs differ only in these
/// values. The seeding run comes right after its cut in the paper's order.
struct OpenerPair {
  Prepared prepares = Prepared::nothing;
  double cut_seconds = 0.0;   ///< wall_seconds of the cut
  double seed_seconds = 0.0;  ///< wall_seconds of the seeding run (at 5 km/h)
  int cut_order = kUnordered;
  PrimaryFigure primary{};
  const char* cut_figure = "";
  const char* seed_figure = "";
};

inline ExperimentTraits opener_traits(const OpenerPair& pair, bool seeding) {
  ExperimentTraits t;
  t.takes_disk = true;
  t.takes_speed = seeding;
  t.prepares = pair.prepares;
  t.wall_seconds = seeding ? pair.seed_seconds : pair.cut_seconds;
  t.order = seeding ? pair.cut_order + 1 : pair.cut_order;
  t.primary = pair.primary;
  t.paper_figure = seeding ? pair.seed_figure : pair.cut_figure;
  return t;
}

}  // namespace clod::study
