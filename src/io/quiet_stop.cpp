#include "io/quiet_stop.hpp"

#include "engine/simulation.hpp"

namespace clod {

bool QuietWatch::done(const Simulation& sim) {
  if (!rule_.on || sim.step_count() % kQuietEvery != 0) {
    return false;
  }
  const auto broken = static_cast<double>(sim.bond_counts().broken());
  const bool quiet =
      checked_ && broken == broken_ && (rule_.speed == 0.0 || sim.max_body_speed() < rule_.speed);
  checked_ = true;
  broken_ = broken;
  const double t = sim.time();
  if (!quiet) {
    since_ = -1.0;
  } else if (since_ < 0.0) {
    since_ = t;
  }
  // Quiet since before `after` counts: the rule asks how long nothing has changed, and `after`
  // only says the run may not end sooner.
  return t >= rule_.after && since_ >= 0.0 && t - since_ >= rule_.quiet_for;
}

std::vector<double> QuietWatch::state() const {
  if (!checked_) {
    return {};
  }
  return {since_, broken_};
}

void QuietWatch::restore(const std::vector<double>& state) {
  checked_ = state.size() == 2;
  if (checked_) {
    since_ = state[0];
    broken_ = state[1];
  }
}

}  // namespace clod
