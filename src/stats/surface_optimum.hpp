#pragma once
// The set of factors at which fitted response surfaces meet their targets, found with NLopt
// (Johnson, the NLopt nonlinear-optimization package): several targets at once as one weighted
// least squares of relative misses, inside the bounds of the design.
#include <string>
#include <vector>

#include "stats/response_surface.hpp"

namespace clod::stats {

struct SurfaceTarget {
  const SurfaceFit* fit = nullptr;
  double target = 0.0;  ///< the measured value the surface should predict
  double weight = 1.0;  ///< > 0
};

struct SurfaceOptimum {
  std::vector<double> x;          ///< the factors at the optimum (the fits' coordinates)
  std::vector<double> predicted;  ///< each target's surface at x
  double objective = 0.0;         ///< sum w ((predicted - target) / target)^2 at x
  int evaluations = 0;
  std::string algorithm;  ///< what ran, e.g. "GN_DIRECT_L + LN_BOBYQA"
};

/// Minimises sum_k w_k ((f_k(x) - t_k) / t_k)^2 (the absolute miss where t_k == 0) over
/// lower <= x <= upper: a global search (DIRECT-L) over the box, polished by a local one
/// (BOBYQA) from its best point. Throws std::invalid_argument for empty targets, fits of another
/// dimension or a bound pair with lower > upper.
SurfaceOptimum solve_targets(const std::vector<SurfaceTarget>& targets,
                             const std::vector<double>& lower, const std::vector<double>& upper);

}  // namespace clod::stats
