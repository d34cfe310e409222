#pragma once
// The embedded default of `clod demo`. Until the study's own experiments land, it pours 2,000
// soil-like spheres into the study's 300 x 50 x 100 mm bin and lets them settle.
#include "model/scenario.hpp"

namespace clod {

struct DemoOptions {
  int particles = 2000;
  double duration = 0.35;  ///< s
  std::uint64_t seed = 1;
};

/// Builds the demo scenario in C++ (no text templating): the study's soil parameters
/// (STUDY.md section 3) on single spheres of radius 2 mm, steel walls.
Scenario demo_scenario(const DemoOptions& options = {});

}  // namespace clod
