#include "stats/surface_optimum.hpp"

#include <cmath>
#include <nlopt.hpp>
#include <stdexcept>

namespace clod::stats {

namespace {

struct Problem {
  const std::vector<SurfaceTarget>* targets = nullptr;
  int evaluations = 0;
};

double miss(const SurfaceTarget& t, double predicted) {
  return t.target != 0.0 ? (predicted - t.target) / t.target : predicted;
}

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  double f = 0.0;
  if (!grad.empty()) {
    std::fill(grad.begin(), grad.end(), 0.0);
  }
  for (const SurfaceTarget& t : *p->targets) {
    const double m = miss(t, t.fit->predict(x));
    f += t.weight * m * m;
    if (!grad.empty()) {
      const double scale = t.target != 0.0 ? 1.0 / t.target : 1.0;
      const std::vector<double> g = t.fit->gradient(x);
      for (std::size_t i = 0; i < x.size(); ++i) {
        grad[i] += 2.0 * t.weight * m * scale * g[i];
      }
    }
  }
  return f;
}

}  // namespace

SurfaceOptimum solve_targets(const std::vector<SurfaceTarget>& targets,
                             const std::vector<double>& lower, const std::vector<double>& upper) {
  if (targets.empty() || lower.size() != upper.size() || lower.empty()) {
    throw std::invalid_argument("solve_targets: targets and a box of matching dimensions");
  }
  for (const SurfaceTarget& t : targets) {
    if (t.fit == nullptr || t.fit->factors != static_cast<int>(lower.size()) || !(t.weight > 0)) {
      throw std::invalid_argument("solve_targets: a target without a fit of the box's dimension");
    }
  }
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (!(lower[i] <= upper[i])) {
      throw std::invalid_argument("solve_targets: lower bound above the upper one");
    }
  }
  const auto n = static_cast<unsigned>(lower.size());
  Problem problem{&targets, 0};
  std::vector<double> x(lower.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 0.5 * (lower[i] + upper[i]);
  }
  double best = 0.0;
  // Global first: a quadratic's misfit may have several valleys in the box (one target and
  // two factors give a whole curve of exact solutions), and a local search alone would give the
  // one nearest the start.
  nlopt::opt global(nlopt::GN_DIRECT_L, n);
  global.set_lower_bounds(lower);
  global.set_upper_bounds(upper);
  global.set_min_objective(objective, &problem);
  global.set_maxeval(400 * static_cast<int>(n) * static_cast<int>(n) + 200);
  global.set_stopval(1e-24);
  try {
    global.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    // DIRECT stops on round-off when it cannot improve: x holds its best point.
  }
  nlopt::opt local(nlopt::LN_BOBYQA, n);
  local.set_lower_bounds(lower);
  local.set_upper_bounds(upper);
  local.set_min_objective(objective, &problem);
  local.set_xtol_rel(1e-12);
  local.set_ftol_abs(1e-30);
  local.set_maxeval(20000);
  try {
    local.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
  }
  SurfaceOptimum out;
  out.x = x;
  for (const SurfaceTarget& t : targets) {
    out.predicted.push_back(t.fit->predict(x));
  }
  std::vector<double> no_grad;
  out.objective = objective(x, no_grad, &problem);
  out.evaluations = problem.evaluations;
  out.algorithm = "NLopt GN_DIRECT_L + LN_BOBYQA";
  return out;
}

}  // namespace clod::stats
