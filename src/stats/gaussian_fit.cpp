#include "stats/gaussian_fit.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/NonLinearOptimization>
#include <vector>

#include "stats/descriptive.hpp"

namespace clod::stats {

namespace {

// The residuals r_i = g(x_i; A, mu, w) - y_i in the form Eigen's LevenbergMarquardt expects.
struct GaussianResiduals {
  std::span<const double> x;
  std::span<const double> y;
  std::span<const double> inv_sd;  ///< 1 / sqrt(variance) of each y: the square root of its weight

  int values() const { return static_cast<int>(x.size()); }

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double d = x[i] - p[1];
      r[static_cast<Eigen::Index>(i)] =
          (p[0] * std::exp(-d * d / (2.0 * p[2] * p[2])) - y[i]) * inv_sd[i];
    }
    return 0;
  }

  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& jac) const {
    const double w2 = p[2] * p[2];
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const double d = x[i] - p[1];
      const double e = std::exp(-d * d / (2.0 * w2)) * inv_sd[i];
      jac(row, 0) = e;
      jac(row, 1) = p[0] * e * d / w2;
      jac(row, 2) = p[0] * e * d * d / (w2 * p[2]);
    }
    return 0;
  }
};

const char* status_message(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case ImproperInputParameters:
      return "improper input parameters";
    case RelativeReductionTooSmall:
      return "converged: relative reduction of the sum of squares";
    case RelativeErrorTooSmall:
      return "converged: relative change of the parameters";
    case RelativeErrorAndReductionTooSmall:
      return "converged: sum of squares and parameters";
    case CosinusTooSmall:
      return "converged: residuals orthogonal to the Jacobian";
    case TooManyFunctionEvaluation:
      return "stopped: too many function evaluations";
    case FtolTooSmall:
      return "converged: no further reduction of the sum of squares possible";
    case XtolTooSmall:
      return "converged: no further improvement of the parameters possible";
    case GtolTooSmall:
      return "converged: residuals orthogonal to the Jacobian (machine precision)";
    case UserAsked:
      return "stopped by the residual function";
    default:
      return "not started";
  }
}

bool converged_status(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  return s == RelativeReductionTooSmall || s == RelativeErrorTooSmall ||
         s == RelativeErrorAndReductionTooSmall || s == CosinusTooSmall || s == FtolTooSmall ||
         s == XtolTooSmall || s == GtolTooSmall;
}

}  // namespace

const char* to_string(FitWeights w) { return w == FitWeights::poisson ? "poisson" : "equal"; }

double evaluate(const GaussianCurve& g, double x) {
  const double d = x - g.centre;
  return g.amplitude * std::exp(-d * d / (2.0 * g.width * g.width));
}

GaussianFit fit_gaussian(std::span<const double> x, std::span<const double> y, FitWeights weights) {
  GaussianFit fit;
  fit.weights = weights;
  fit.r_squared = std::numeric_limits<double>::quiet_NaN();
  if (x.size() != y.size()) {
    fit.message = "x and y differ in size";
    return fit;
  }
  if (x.size() < 3) {
    fit.message = "fewer than 3 points for 3 parameters";
    return fit;
  }
  double sum_y = 0.0, sum_yx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      fit.message = "non-finite point";
      return fit;
    }
    sum_y += y[i];
    sum_yx += y[i] * x[i];
  }
  if (!(sum_y > 0.0)) {
    fit.message = "no positive weight in y";
    return fit;
  }
  const double centre0 = sum_yx / sum_y;
  double sum_yd2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sum_yd2 += y[i] * (x[i] - centre0) * (x[i] - centre0);
  }
  const double width0 = std::sqrt(sum_yd2 / sum_y);
  fit.curve = {*std::max_element(y.begin(), y.end()), centre0, width0};
  if (!(width0 > 0.0)) {
    fit.message = "all weight at one point: the width is undetermined";
    return fit;
  }

  std::vector<double> inv_sd(x.size(), 1.0);
  GaussianResiduals residuals{x, y, inv_sd};
  Eigen::VectorXd p(3);
  p << fit.curve.amplitude, fit.curve.centre, fit.curve.width;
  constexpr int kMaxReweightings = 20;
  for (int round = 0; round <= kMaxReweightings; ++round) {
    if (round > 0) {
      // Poisson variance of each count, from the previous fit, floored at one count.
      const GaussianCurve previous{p[0], p[1], p[2]};
      for (std::size_t i = 0; i < x.size(); ++i) {
        inv_sd[i] = 1.0 / std::sqrt(std::max(evaluate(previous, x[i]), 1.0));
      }
    }
    const Eigen::VectorXd before = p;
    Eigen::LevenbergMarquardt<GaussianResiduals> lm(residuals);
    lm.parameters.maxfev = 2000;
    const auto status = lm.minimize(p);
    fit.status = static_cast<int>(status);
    fit.evaluations += static_cast<int>(lm.nfev);
    fit.message = status_message(status);
    fit.converged = converged_status(status) && p.allFinite() && p[2] != 0.0;
    fit.reweightings = round;
    if (!fit.converged || weights == FitWeights::equal) {
      break;
    }
    // Settled when no parameter moves by more than the minimiser's own tolerance (about 1.5e-8).
    if (round > 0 && ((p - before).array().abs() <= 1e-7 * before.array().abs()).all()) {
      break;
    }
    if (round == kMaxReweightings) {
      fit.message += "; reweighting stopped after 20 rounds";
    }
  }
  if (!p.allFinite() || p[2] == 0.0) {
    fit.converged = false;
    fit.message = "the minimiser left the finite parameter range";
    return fit;
  }
  // The model depends on w only through w^2: report the positive root.
  fit.curve = {p[0], p[1], std::fabs(p[2])};
  // A least-squares minimum need not be a peak: points without one (flat, U-shaped or monotone)
  // are best matched by the tail of a far-away or very wide curve. That is no Gaussian fit.
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const double span = *x_hi - *x_lo;
  if (fit.converged && (fit.curve.centre < *x_lo || fit.curve.centre > *x_hi ||
                        fit.curve.width > 10.0 * span || fit.curve.amplitude <= 0.0)) {
    fit.converged = false;
    fit.message = fmt::format(
        "no Gaussian peak in the points: the best curve has centre {:.4g}, width {:.4g} and "
        "amplitude {:.4g} for points on [{:.4g}, {:.4g}]",
        fit.curve.centre, fit.curve.width, fit.curve.amplitude, *x_lo, *x_hi);
  }
  std::vector<double> predicted(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    predicted[i] = evaluate(fit.curve, x[i]);
  }
  fit.r_squared = r_squared(y, predicted);
  return fit;
}

GaussianFit fit_gaussian(const Histogram& h, FitWeights weights) {
  return fit_gaussian(h.centres, h.counts, weights);
}

}  // namespace clod::stats
