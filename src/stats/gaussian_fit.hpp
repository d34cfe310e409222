#pragma once
// Least-squares fit of a Gaussian curve to points (x, y), e.g. a histogram's bin centres and
// counts.
#include <span>
#include <string>

#include "stats/histogram.hpp"

namespace clod::stats {

/// g(x) = amplitude * exp(-(x - centre)^2 / (2 width^2)).
struct GaussianCurve {
  double amplitude = 0.0;  ///< peak height [unit of y, e.g. values per bin]
  double centre = 0.0;     ///< position of the peak [unit of x]
  double width = 0.0;      ///< standard deviation of the curve, > 0 [unit of x]
};

/// Value of the curve at x.
double evaluate(const GaussianCurve& g, double x);

/// How the points are weighted in the sum of squares.
enum class FitWeights {
  equal,    ///< minimise sum (g(x_i) - y_i)^2: ordinary least squares
  poisson,  ///< y_i are counts: weights 1 / max(g(x_i), 1), iterated (see fit_gaussian)
};

/// "equal" or "poisson".
const char* to_string(FitWeights w);

/// Outcome of a fit. On failure `converged` is false, `message` says why and the curve holds the
/// last parameters reached (the starting guess, or zeros when none could be made).
struct GaussianFit {
  GaussianCurve curve;     ///< fitted parameters
  double r_squared = 0.0;  ///< 1 - SS_res / SS_tot of y against the curve [-] (NaN if unknown)
  bool converged = false;  ///< the minimiser stopped at a minimum
  int status = 0;          ///< Eigen::LevenbergMarquardtSpace::Status of the minimiser
  int evaluations = 0;     ///< number of residual evaluations, all rounds together
  int reweightings = 0;    ///< weighted refits after the first, unweighted one (poisson only)
  FitWeights weights = FitWeights::equal;  ///< the weighting used
  std::string message;                     ///< human-readable stop reason
};

/// Fits g to the points by Levenberg-Marquardt (MINPACK lmder as ported in Eigen's unsupported
/// NonLinearOptimization module) with the analytic Jacobian
///   dg/dA = e, dg/dmu = A e (x - mu) / w^2, dg/dw = A e (x - mu)^2 / w^3,
///   e = exp(-(x - mu)^2 / (2 w^2)).
/// Starts from the moments of y as weights over x (centre = sum y x / sum y, width^2 = sum y (x -
/// centre)^2 / sum y, amplitude = max y) and minimises sum (g(x_i) - y_i)^2.
/// With FitWeights::poisson it then refits with weights 1 / v_i, v_i = max(g(x_i), 1) from the
/// previous fit, until no parameter changes by more than 1e-7 relative (at most 20 times). For
/// counts (variance = mean) the fixed point solves sum (y_i - g_i) / g_i dg_i/dtheta = 0, the score
/// equations of the Poisson likelihood (iteratively reweighted least squares, McCullagh & Nelder,
/// Generalized Linear Models, 2nd ed., 1989, section 2.5); the floor of one count keeps a lone far
/// outlier from dominating. The weighting roughly halves the variance of the fitted width
/// against equal weights, which let the crowded central bins dominate.
/// R^2 is always that of the unweighted y. Needs at least 3 points with sum y > 0. A minimum that
/// is no peak (centre outside the span of x, width above 10 spans, or amplitude <= 0) is reported
/// as not converged: the points show no Gaussian peak (e.g. a flat or U-shaped histogram).
GaussianFit fit_gaussian(std::span<const double> x, std::span<const double> y,
                         FitWeights weights = FitWeights::equal);

/// Fits the counts of a histogram against its bin centres (Poisson weights by default). The
/// curve's width then estimates sqrt(sigma^2 + h^2 / 12) for bins of width h (Sheppard's
/// correction), a bias of under 0.5 % of sigma for h < 0.3 sigma.
GaussianFit fit_gaussian(const Histogram& h, FitWeights weights = FitWeights::poisson);

}  // namespace clod::stats
