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

/// The estimate when no point met the target: the nearest miss.
const PointResult* nearest_point(const CalibrationPlan& plan, const PointSource& ev) {
  const PointResult* best = nullptr;
  for (const PointResult& r : ev.history()) {
    if (best == nullptr || objective(plan, r) < objective(plan, *best)) {
      best = &r;
    }
  }
  return best;
}

/// The replicates of two evaluations of one point as one.
PointResult pooled(const PointResult& a, const PointResult& b) {
  PointResult r = a;
  r.stage = a.stage + "+" + b.stage;
  r.stats.clear();
  for (std::size_t k = 0; k < r.values.size(); ++k) {
    r.values[k].insert(r.values[k].end(), b.values[k].begin(), b.values[k].end());
    r.stats.push_back(response_stats(r.values[k]));
  }
  r.cases.insert(r.cases.end(), b.cases.begin(), b.cases.end());
  return r;
}

}  // namespace

bool solve_one_parameter(const CalibrationPlan& plan, PointSource& ev,
                         nlohmann::ordered_json& out) {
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
  const double xtol =
      plan.parameter_tolerance > 0 ? plan.parameter_tolerance : 1e-4 * (par.max - par.min);
  auto tol = [xtol](double a, double b) { return std::abs(b - a) <= xtol; };
  // The bracket: its ends and their misses. A point the confirmation refutes replaces the end of
  // its sign, and the search goes on inside the narrower bracket.
  std::pair<double, double> lo{par.min, fa}, hi{par.max, fb};
  nlohmann::ordered_json refuted = nlohmann::ordered_json::array();
  const PointResult* found = nullptr;
  if (fa == 0.0 || fb == 0.0) {
    found = &ev.history()[fa == 0.0 ? 0 : 1];
  }
  while (true) {
    if (found == nullptr) {
      const std::size_t used = ev.history().size();
      if (used >= static_cast<std::size_t>(plan.max_evaluations) || lo.second * hi.second > 0.0) {
        break;  // out of evaluations, or a refuted end no longer brackets the target
      }
      // Boost evaluates the ends again: they keep their bracket values. Every point with a miss
      // narrows our bracket too, so that a refuted answer restarts inside the narrowest one.
      const std::pair<double, double> a = lo, b = hi;
      auto f = [&, a, b](double x) {
        if (x == a.first || x == b.first) {
          return x == a.first ? a.second : b.second;
        }
        const double m = miss(ev.evaluate({{x}}, "search", plan.replicates)[0]);
        if (m != 0.0) {
          (m * lo.second > 0.0 ? lo : hi) = {x, m};
        }
        return m;
      };
      // Boost's counts: TOMS 748 (given the ends' values) evaluates `iterations` points, bisect
      // three fewer midpoints (it counts its two calls at the ends and one more).
      const std::uintmax_t left = static_cast<std::uintmax_t>(plan.max_evaluations) - used;
      std::uintmax_t iterations = plan.method == CalibrationMethod::brent ? left : left + 3;
      // The bracket Boost returns is not needed: lo and hi follow every point it evaluates.
      if (plan.method == CalibrationMethod::brent) {
        boost::math::tools::toms748_solve(f, a.first, b.first, a.second, b.second, tol, iterations);
      } else {
        boost::math::tools::bisect(f, a.first, b.first, tol, iterations);
      }
      const PointResult& last = ev.history().back();
      if (ev.history().size() == used || last.stage != "search" || miss(last) != 0.0) {
        break;  // the bracket closed, or the evaluations ran out, without a zero
      }
      found = &last;
    }
    // The search stopped on its own replicates, and where their interval first held the target:
    // other packings (the next seeds) at that point, judged together with the search's, tell
    // whether the answer holds or was the luck of those few.
    PointResult search = *found;
    const PointResult conf = ev.evaluate({search.x}, "confirmation", plan.confirmation_replicates,
                                         plan.replicates + 1)[0];
    const PointResult all = pooled(search, conf);
    if (meets(target, all.stats[0])) {
      out["status"] = "converged";
      out["message"] = fmt::format(
          "{} = {:.6g} meets the target {} = {:g}: {:.6g} over its {} packings ({:.6g} in the "
          "search, {:.6g} in the confirmation)",
          par.key, search.x[0], target.response, target.value, all.stats[0].mean, all.stats[0].n,
          search.stats[0].mean, conf.stats[0].mean);
      out["bracket"] = {lo.first, hi.first};
      out["evaluations"] = ev.history().size();
      out["optimum"] = point_json(plan, all);
      out["optimum"]["search"] = point_json(plan, search);
      out["optimum"]["confirmed"] = point_json(plan, conf);
      out["refuted"] = refuted;
      out["estimate"] = {search.x[0]};
      return true;
    }
    const double m = all.stats[0].mean - target.value;
    refuted.push_back(point_json(plan, all));
    if (search.x[0] == lo.first || search.x[0] == hi.first) {
      (search.x[0] == lo.first ? lo : hi).second = m;  // an end, answer by its tolerance
    } else {
      (m * lo.second > 0.0 ? lo : hi) = {search.x[0], m};
    }
    found = nullptr;
  }
  const PointResult* best = nearest_point(plan, ev);
  out["status"] = "not converged";
  out["message"] = fmt::format(
      "no point met the target within {} evaluations (bracket [{:.6g}, {:.6g}]); the nearest is "
      "{} = {:.6g} with {} = {:.6g}",
      ev.history().size(), lo.first, hi.first, par.key, best->x[0], target.response,
      best->stats[0].mean);
  out["bracket"] = {lo.first, hi.first};
  out["evaluations"] = ev.history().size();
  out["optimum"] = point_json(plan, *best);
  out["refuted"] = refuted;
  out["estimate"] = {best->x[0]};
  return false;
}

}  // namespace clod::study
