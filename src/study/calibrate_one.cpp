// bisection and brent: one parameter to one target (docs/calibration.md). The response is
// assumed monotone in the parameter over its range; the range must bracket the target. Boost's
// root finders drive the search (bisection; TOMS 748, Alefeld, Potra & Shi 1995, the refinement
// of Brent's method, for `brent`): we do not hand-write one. The function they see is the
// replicate mean minus the target, and exactly 0 where the point meets the target (the target
// inside the 95 % interval of the mean, or within the tolerance): both finders stop at a zero.
#include <fmt/format.h>

#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>

#include "study/calibrate_runs.hpp"

namespace clod::study {

namespace {

/// Which evaluated point is the estimate: one that meets the target, else the nearest miss.
/// Whether an evaluated point is an answer: a searched point by meets(), an end of the bracket
/// by its mean within the tolerance.
bool accepted(const CalibrationTarget& t, const PointResult& r) {
  return r.stage == "bracket" ? std::abs(r.stats[0].mean - t.value) <= t.tolerance
                              : meets(t, r.stats[0]);
}

/// Which evaluated point is the estimate: the last accepted one, else the nearest miss.
const PointResult* best_point(const CalibrationPlan& plan, const Evaluator& ev) {
  const PointResult* best = nullptr;
  for (const PointResult& r : ev.history()) {
    if (accepted(plan.targets[0], r)) {
      best = &r;
    }
  }
  if (best != nullptr) {
    return best;
  }
  for (const PointResult& r : ev.history()) {
    if (best == nullptr || objective(plan, r) < objective(plan, *best)) {
      best = &r;
    }
  }
  return best;
}

}  // namespace

bool solve_one_parameter(const CalibrationPlan& plan, Evaluator& ev, nlohmann::ordered_json& out) {
  const CalibrationParameter& par = plan.parameters[0];
  const CalibrationTarget& target = plan.targets[0];
  auto miss = [&](const PointResult& r) {
    return meets(target, r.stats[0]) ? 0.0 : r.stats[0].mean - target.value;
  };
  // The ends bracket the target by their means: an end counts as the answer only when its mean
  // is within the tolerance, not by its interval (with few replicates the interval of an end
  // far from the target can reach it, and the search would stop before it began).
  auto end_miss = [&](const PointResult& r) {
    const double m = r.stats[0].mean - target.value;
    return std::abs(m) <= target.tolerance ? 0.0 : m;
  };
  // The two ends in one batch (they run side by side with --jobs 2).
  const std::vector<PointResult> ends =
      ev.evaluate({{par.min}, {par.max}}, "bracket", plan.replicates);
  const double fa = end_miss(ends[0]), fb = end_miss(ends[1]);
  out["method"] =
      plan.method == CalibrationMethod::brent ? "brent (Boost TOMS 748)" : "bisection (Boost)";
  if (fa * fb > 0.0) {
    out["status"] = "not bracketed";
    out["message"] = fmt::format(
        "the range [{:g}, {:g}] of {} does not bracket the target {} = {:g}: the means at its "
        "ends are {:.6g} and {:.6g}",
        par.min, par.max, par.key, target.response, target.value, ends[0].stats[0].mean,
        ends[1].stats[0].mean);
    return false;
  }
  // Boost evaluates the ends again: they keep their bracket values.
  auto f = [&](double x) {
    if (x == par.min || x == par.max) {
      return x == par.min ? fa : fb;
    }
    return miss(ev.evaluate({{x}}, "search", plan.replicates)[0]);
  };
  const double xtol =
      plan.parameter_tolerance > 0 ? plan.parameter_tolerance : 1e-4 * (par.max - par.min);
  auto tol = [xtol](double a, double b) { return std::abs(b - a) <= xtol; };
  std::uintmax_t iterations = static_cast<std::uintmax_t>(plan.max_evaluations);
  std::pair<double, double> bracket{par.min, par.max};
  if (fa != 0.0 && fb != 0.0) {
    if (plan.method == CalibrationMethod::brent) {
      iterations -= 2;
      bracket = boost::math::tools::toms748_solve(f, par.min, par.max, fa, fb, tol, iterations);
    } else {
      bracket = boost::math::tools::bisect(f, par.min, par.max, tol, iterations);
    }
  }
  const PointResult* best = best_point(plan, ev);
  const bool found = best != nullptr && accepted(target, *best);
  out["bracket"] = {bracket.first, bracket.second};
  out["evaluations"] = ev.history().size();
  out["optimum"] = point_json(plan, *best);
  out["estimate"] = {best->x[0]};
  if (!found) {
    out["status"] = "not converged";
    out["message"] = fmt::format(
        "no point met the target within {} evaluations (bracket [{:.6g}, {:.6g}]); the nearest "
        "is {} = {:.6g} with {} = {:.6g}",
        ev.history().size(), bracket.first, bracket.second, par.key, best->x[0], target.response,
        best->stats[0].mean);
    return false;
  }
  // The search stopped on its own replicates: other packings (the next seeds) at the estimate
  // tell whether the answer holds or was the luck of those few.
  const double x = best->x[0];
  const double searched = best->stats[0].mean;
  const PointResult conf =
      ev.evaluate({{x}}, "confirmation", plan.confirmation_replicates, plan.replicates + 1)[0];
  const bool ok = meets(target, conf.stats[0]);
  out["optimum"]["confirmed"] = point_json(plan, conf);
  out["status"] = ok ? "converged" : "not confirmed";
  out["message"] = fmt::format(
      "{} = {:.6g} meets the target {} = {:g} ({:.6g}); the confirmation run ({} other "
      "packing{}) {} it: {:.6g}",
      par.key, x, target.response, target.value, searched, plan.confirmation_replicates,
      plan.confirmation_replicates > 1 ? "s" : "", ok ? "meets" : "misses", conf.stats[0].mean);
  return ok;
}

}  // namespace clod::study
