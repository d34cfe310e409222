#pragma once
// The quiet stop (simulation.stop_when_quiet, docs/scenario.md): a run that may end before its
// duration once nothing changes any more. A DEM user's "the experiment is over" made a rule that
// the input states and a restart keeps: every kQuietEvery steps from the start, a check compares
// the bonds broken so far with the check before and (with a `speed`) the fastest body with it;
// the run ends at the first check at or after `after` that closes `quiet_for` seconds of such
// checks.
#include <cstdint>
#include <vector>

#include "model/scenario.hpp"

namespace clod {

class Simulation;

/// Steps between two quiet checks: a pass over the bodies and the bonds (the cost of a few
/// thousandths of a step at this spacing).
inline constexpr std::int64_t kQuietEvery = 64;

class QuietWatch {
 public:
  explicit QuietWatch(const QuietStop& rule) : rule_(rule) {}
  /// After a step: true when the run should end now (never when the rule is off).
  bool done(const Simulation& sim);
  /// What a checkpoint keeps ({quiet since, bonds broken at the last check}; empty before the
  /// first check) and what a restart gives back.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);
  /// s, when the quiet that ended the run began (-1 while not quiet).
  double quiet_since() const { return since_; }

 private:
  QuietStop rule_;
  bool checked_ = false;
  double since_ = -1.0;
  double broken_ = 0.0;
};

}  // namespace clod
