#pragma once
// A stage's wall time added to its entry of the simulation's stage_seconds when the scope ends.
#include <omp.h>

#include <array>

#include "engine/simulation.hpp"

namespace clod {

class StageTimer {
 public:
  StageTimer(std::array<double, static_cast<int>(Stage::count)>& acc, Stage s)
      : acc_(acc), s_(s), start_(omp_get_wtime()) {}
  ~StageTimer() { acc_[static_cast<int>(s_)] += omp_get_wtime() - start_; }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  std::array<double, static_cast<int>(Stage::count)>& acc_;
  Stage s_;
  double start_;
};

}  // namespace clod
