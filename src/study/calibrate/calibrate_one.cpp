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
#include <optional>

#include "study/calibrate/calibrate_runs.hpp"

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

/// The search's bracket: each end's parameter and miss (replicate mean minus target).
struct Bracket {
  std::pair<double, double> lo, hi;
  bool brackets() const { return lo.second * hi.second <= 0.0; }
  /// A point with the miss m narrows the bracket on m's side; an end keeps its place, with m.
  void narrow(double x, double m) {
    if (x == lo.first || x == hi.first) {
      (x == lo.first ? lo : hi).second = m;
    } else {
      (m * lo.second > 0.0 ? lo : hi) = {x, m};
    }
  }
};

/// One run of Boost's finder inside the bracket, which follows every point it evaluates: the
/// search point that met the target, or none when the bracket closed or the evaluations ran out.
template <class Miss>
std::optional<PointResult> search_round(const CalibrationPlan& plan, PointSource& ev,
                                        Bracket& bracket, const Miss& miss) {
  const std::size_t used = ev.history().size();
  if (used >= static_cast<std::size_t>(plan.max_evaluations) || !bracket.brackets()) {
    return std::nullopt;
  }
  const Bracket start = bracket;
  // Boost evaluates the ends again: they keep their bracket values.
  auto f = [&](double x) {
    if (x == start.lo.first || x == start.hi.first) {
      return x == start.lo.first ? start.lo.second : start.hi.second;
    }
    const double m = miss(ev.evaluate({{x}}, "search", plan.replicates)[0]);
    if (m != 0.0) {
      bracket.narrow(x, m);
    }
    return m;
  };
  const CalibrationParameter& par = plan.parameters[0];
  const double xtol =
      plan.parameter_tolerance > 0 ? plan.parameter_tolerance : 1e-4 * (par.max - par.min);
  auto tol = [xtol](double a, double b) { return std::abs(b - a) <= xtol; };
  // Boost's counts: TOMS 748 (given the ends' values) evaluates `iterations` points, bisect
  // three fewer midpoints (it counts its two calls at the ends and one more). The bracket Boost
  // returns is not needed: ours has followed every point.
  const std::uintmax_t left = static_cast<std::uintmax_t>(plan.max_evaluations) - used;
  if (plan.method == CalibrationMethod::brent) {
    std::uintmax_t iterations = left;
    boost::math::tools::toms748_solve(f, start.lo.first, start.hi.first, start.lo.second,
                                      start.hi.second, tol, iterations);
  } else {
    std::uintmax_t iterations = left + 3;
    boost::math::tools::bisect(f, start.lo.first, start.hi.first, tol, iterations);
  }
  const PointResult& last = ev.history().back();
  if (ev.history().size() == used || last.stage != "search" || miss(last) != 0.0) {
    return std::nullopt;
  }
  return last;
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
  // A point the confirmation refutes narrows the bracket as a missed point does, and the search
  // goes on inside it.
  Bracket bracket{{par.min, fa}, {par.max, fb}};
  nlohmann::ordered_json refuted = nlohmann::ordered_json::array();
  while (true) {
    std::optional<PointResult> found;
    if (refuted.empty() && (fa == 0.0 || fb == 0.0)) {
      found = ends[fa == 0.0 ? 0 : 1];
    } else {
      found = search_round(plan, ev, bracket, miss);
    }
    if (!found) {
      break;
    }
    // The search stopped on its own replicates, and where their interval first held the target:
    // other packings (the next seeds) at that point, judged together with the search's, tell
    // whether the answer holds or was the luck of those few.
    const PointResult& search = *found;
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
      out["bracket"] = {bracket.lo.first, bracket.hi.first};
      out["evaluations"] = ev.history().size();
      out["optimum"] = point_json(plan, all);
      out["optimum"]["search"] = point_json(plan, search);
      out["optimum"]["confirmed"] = point_json(plan, conf);
      out["refuted"] = refuted;
      out["estimate"] = {search.x[0]};
      return true;
    }
    refuted.push_back(point_json(plan, all));
    bracket.narrow(search.x[0], all.stats[0].mean - target.value);
  }
  const PointResult* best = nearest_point(plan, ev);
  out["status"] = "not converged";
  out["message"] = fmt::format(
      "no point met the target within {} evaluations (bracket [{:.6g}, {:.6g}]); the nearest is "
      "{} = {:.6g} with {} = {:.6g}",
      ev.history().size(), bracket.lo.first, bracket.hi.first, par.key, best->x[0], target.response,
      best->stats[0].mean);
  out["bracket"] = {bracket.lo.first, bracket.hi.first};
  out["evaluations"] = ev.history().size();
  out["optimum"] = point_json(plan, *best);
  out["refuted"] = refuted;
  out["estimate"] = {best->x[0]};
  return false;
}

}  // namespace clod::study
