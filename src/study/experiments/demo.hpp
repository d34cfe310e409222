#pragma once
// The embedded default of `clod demo`: the short study (run_demo_study); `clod demo --pour` keeps
// the first demo, 2,000 soil-like spheres poured into the study's 300 x 50 x 100 mm bin.
#include <string>
#include <vector>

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

namespace clod::study {

/// The short study of `clod demo` (docs/experiments.md "clod demo"): a reduced bin and tube and a
/// 100 mm disk, the plain disk against No. 1 at 1000x, soil cutting and straw cutting.
struct DemoRow {
  std::string design;
  double soil_peak = 0.0, soil_mean = 0.0;  ///< N
  double straw_broken = 0.0;                ///< %
};
std::vector<DemoRow> run_demo_study(const std::string& out, bool quiet);

}  // namespace clod::study
