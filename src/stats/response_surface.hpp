#pragma once
// Polynomial response surfaces fitted by least squares (Eigen), the models of the response-surface
// method of calibration (docs/calibration.md; Montgomery, Design and Analysis of Experiments,
// chapters 10-11): a first-order model for screening and steepest ascent, a full quadratic for
// the Box-Behnken stage, with R^2, adjusted R^2, the coefficients' t tests and, where points are
// replicated, the lack-of-fit F test.
#include <optional>
#include <string>
#include <vector>

namespace clod::stats {

enum class SurfaceOrder { linear, quadratic };

/// One term of the model: a product of at most two factors (empty = the intercept; {i, i} is
/// x_i^2; {i, j} the interaction x_i x_j).
struct Term {
  std::vector<int> factors;
  std::string name(const std::vector<std::string>& factor_names) const;
  double value(const std::vector<double>& x) const;
};

/// The terms of the model in a fixed order: 1, x_1..x_k, then (quadratic) x_1^2..x_k^2, then
/// x_i x_j for i < j.
std::vector<Term> model_terms(int factors, SurfaceOrder order);

struct Coefficient {
  double value = 0.0;
  std::optional<double> se, t, p;  ///< need residual degrees of freedom > 0
};

struct LackOfFit {
  double ss_lack = 0.0, ss_pure = 0.0;  ///< sums of squares
  int dof_lack = 0, dof_pure = 0;
  std::optional<double> f, p;  ///< need dof_lack > 0 and ss_pure > 0
};

struct SurfaceFit {
  int factors = 0;
  SurfaceOrder order = SurfaceOrder::quadratic;
  std::vector<Term> terms;
  std::vector<Coefficient> coefficients;  ///< one per term
  double r_squared = 0.0;                 ///< NaN when the responses do not vary
  double adjusted_r_squared = 0.0;        ///< NaN when n <= p
  double residual_ss = 0.0;
  int residual_dof = 0;
  std::optional<LackOfFit> lack_of_fit;  ///< only when some point is replicated
  int rank = 0;                          ///< of the design's model matrix
  /// Covariance of the coefficients, s^2 (A^T A)^-1, row-major p x p; empty without residual
  /// degrees of freedom.
  std::vector<double> covariance;

  double predict(const std::vector<double>& x) const;
  /// d predict / d x_i at x.
  std::vector<double> gradient(const std::vector<double>& x) const;
  /// Standard error of the predicted mean response at x, sqrt(t^T C t) with t the terms at x;
  /// NaN without a covariance.
  double mean_se(const std::vector<double>& x) const;
};

/// Least squares of y on the model's terms at the points x (rows). Needs at least as many
/// points as terms and a model matrix of full rank (throws std::invalid_argument otherwise).
/// Points count as replicates of one another when all their coordinates are equal.
SurfaceFit fit_surface(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                       SurfaceOrder order);

}  // namespace clod::stats
