// The response-surface procedure of the agricultural DEM calibration literature
// (docs/calibration.md): a first-order stage (Plackett-Burman screening with three or more
// parameters, else a 2^k factorial with a centre point), a steepest-ascent series from the centre
// on the significant parameters, a Box-Behnken design (a 3^k factorial for one or two) around the
// best point of the series, a quadratic per target fitted by least squares, the point where the
// quadratics meet the targets (NLopt, several targets at once) and a confirmation run there.
// Coded units: u = (x - centre) / half-range, over the parameters' ranges for the first two
// stages and over the Box-Behnken box for the quadratic.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stats/designs.hpp"
#include "stats/distributions.hpp"
#include "stats/response_surface.hpp"
#include "stats/surface_optimum.hpp"
#include "study/calibrate/calibrate_runs.hpp"

namespace clod::study {

using stats::DesignMatrix;
using stats::SurfaceFit;
using stats::SurfaceOrder;
using Json = nlohmann::ordered_json;

namespace {

/// Natural values from coded ones: x_i = c_i + h_i u_i.
struct Box {
  std::vector<double> centre, half;
  std::vector<double> natural(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      x[i] = centre[i] + half[i] * u[i];
    }
    return x;
  }
};

/// Every replicate one observation: the coded point repeated for each value.
SurfaceFit fit_target(const std::vector<PointResult>& rs, const DesignMatrix& coded, std::size_t k,
                      SurfaceOrder order) {
  DesignMatrix x;
  std::vector<double> y;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    for (const double v : rs[i].values[k]) {
      x.push_back(coded[i]);
      y.push_back(v);
    }
  }
  return stats::fit_surface(x, y, order);
}

Json fit_json(const SurfaceFit& f, const std::vector<std::string>& names) {
  Json j;
  j["order"] = f.order == SurfaceOrder::linear ? "linear" : "quadratic";
  for (std::size_t k = 0; k < f.terms.size(); ++k) {
    const stats::Coefficient& c = f.coefficients[k];
    j["terms"].push_back({{"term", f.terms[k].name(names)},
                          {"coefficient", c.value},
                          {"se", c.se ? Json(*c.se) : Json(nullptr)},
                          {"p", c.p ? Json(*c.p) : Json(nullptr)}});
  }
  auto num_or_null = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  j["r_squared"] = num_or_null(f.r_squared);
  j["adjusted_r_squared"] = num_or_null(f.adjusted_r_squared);
  j["residual_dof"] = f.residual_dof;
  if (f.lack_of_fit) {
    const stats::LackOfFit& l = *f.lack_of_fit;
    j["lack_of_fit"] = {{"ss_lack", l.ss_lack},
                        {"dof_lack", l.dof_lack},
                        {"ss_pure", l.ss_pure},
                        {"dof_pure", l.dof_pure},
                        {"f", l.f ? Json(*l.f) : Json(nullptr)},
                        {"p", l.p ? Json(*l.p) : Json(nullptr)}};
  } else {
    j["lack_of_fit"] = nullptr;
  }
  return j;
}

DesignMatrix first_order_design(int k) {
  DesignMatrix d;
  for (int r = 0; r < (1 << k); ++r) {
    std::vector<double> row;
    for (int c = 0; c < k; ++c) {
      row.push_back((r >> (k - 1 - c)) & 1 ? 1.0 : -1.0);
    }
    d.push_back(row);
  }
  d.emplace_back(static_cast<std::size_t>(k), 0.0);
  return d;
}

/// The significant factors of the first-order fits (p below the significance for some target;
/// a fit without residual degrees of freedom keeps them all), at most five, by their largest
/// |t|; the largest effect alone when none is significant.
std::vector<int> significant(const std::vector<SurfaceFit>& fits, double alpha, int k) {
  std::vector<std::pair<double, int>> sig, all;
  for (int i = 0; i < k; ++i) {
    bool keep = false;
    double score = 0.0;
    for (const SurfaceFit& f : fits) {
      const stats::Coefficient& c = f.coefficients[static_cast<std::size_t>(i) + 1];
      keep = keep || !c.p || *c.p < alpha;
      score = std::max(score, c.t ? std::abs(*c.t) : std::abs(c.value));
    }
    all.push_back({score, i});
    if (keep) {
      sig.push_back({score, i});
    }
  }
  std::vector<std::pair<double, int>>& pick = sig.empty() ? all : sig;
  std::sort(pick.rbegin(), pick.rend());
  const std::size_t n = sig.empty() ? 1 : std::min<std::size_t>(5, pick.size());
  std::vector<int> out;
  for (std::size_t j = 0; j < n; ++j) {
    out.push_back(pick[j].second);
  }
  std::sort(out.begin(), out.end());
  return out;
}

double miss_scale(const CalibrationTarget& t) { return t.value != 0.0 ? 1.0 / t.value : 1.0; }

/// The steepest descent of the targets' objective from the centre, on the active factors,
/// scaled so that its largest component is 1 (coded); zero when the objective is flat there.
std::vector<double> descent(const CalibrationPlan& plan, const std::vector<SurfaceFit>& fits,
                            const std::vector<int>& active, int k) {
  std::vector<double> d(static_cast<std::size_t>(k), 0.0);
  const std::vector<double> zero(static_cast<std::size_t>(k), 0.0);
  for (std::size_t t = 0; t < fits.size(); ++t) {
    const CalibrationTarget& tg = plan.targets[t];
    const double s = miss_scale(tg);
    const double m = (fits[t].predict(zero) - tg.value) * s;
    const std::vector<double> g = fits[t].gradient(zero);
    for (const int i : active) {
      d[static_cast<std::size_t>(i)] -= 2.0 * tg.weight * m * s * g[static_cast<std::size_t>(i)];
    }
  }
  double big = 0.0;
  for (const double v : d) {
    big = std::max(big, std::abs(v));
  }
  for (double& v : d) {
    v = big > 0 ? v / big : 0.0;
  }
  return d;
}

/// The quadratic stage's design for `n` active factors, in its own coded units.
DesignMatrix quadratic_design(int n, int centre_points) {
  if (n >= 3) {
    return stats::box_behnken(
        n, centre_points > 0 ? centre_points : stats::box_behnken_centre_points(n));
  }
  return stats::three_level_factorial(n, centre_points > 0 ? centre_points : 3);
}

std::size_t best_index(const CalibrationPlan& plan, const std::vector<PointResult>& rs) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < rs.size(); ++j) {
    if (objective(plan, rs[j]) < objective(plan, rs[best])) {
      best = j;
    }
  }
  return best;
}

/// What the stages hand on: the parameters' names and ranges, the first-order models, the
/// active parameters, the best point of the series and the quadratics' box.
struct Procedure {
  const CalibrationPlan& plan;
  PointSource& ev;
  Json& out;
  int k = 0;
  std::vector<std::string> names;
  Box full;
  std::vector<SurfaceFit> linear;
  std::vector<int> active;
  std::vector<double> best_u, best_x;  ///< all k parameters: coded over the ranges, natural
  Box box;                             ///< the quadratic stage's, over the active parameters
  std::vector<SurfaceFit> quadratic;

  /// The best point with the active parameters at `v` (the box's coded units).
  std::vector<double> in_box(const std::vector<double>& v) const {
    std::vector<double> x = best_x;
    const std::vector<double> xa = box.natural(v);
    for (std::size_t j = 0; j < active.size(); ++j) {
      x[static_cast<std::size_t>(active[j])] = xa[j];
    }
    return x;
  }
};

/// 1. Plackett-Burman screening (or a 2^k factorial) and its first-order models.
void first_order_stage(Procedure& s) {
  const CalibrationPlan& plan = s.plan;
  const bool screen = plan.screening && s.k >= 3;
  if (!screen && s.k > 5) {
    throw std::runtime_error("more than 5 parameters need the screening stage (screening: true)");
  }
  const DesignMatrix d = screen ? stats::plackett_burman(stats::plackett_burman_runs(s.k), s.k)
                                : first_order_design(s.k);
  std::vector<std::vector<double>> x;
  for (const auto& u : d) {
    x.push_back(s.full.natural(u));
  }
  const std::string stage = screen ? "screening" : "first-order";
  const std::vector<PointResult> r = s.ev.evaluate(x, stage, plan.replicates);
  Json j;
  j["design"] = screen ? fmt::format("Plackett-Burman, {} runs", d.size())
                       : fmt::format("2^{} factorial and a centre point", s.k);
  j["coded"] = d;
  for (std::size_t t = 0; t < plan.targets.size(); ++t) {
    s.linear.push_back(fit_target(r, d, t, SurfaceOrder::linear));
    j["models"][plan.targets[t].response] = fit_json(s.linear.back(), s.names);
  }
  if (screen) {
    s.active = significant(s.linear, plan.significance, s.k);
  } else {
    for (int i = 0; i < s.k; ++i) {
      s.active.push_back(i);
    }
  }
  for (const int i : s.active) {
    j["significant"].push_back(s.names[static_cast<std::size_t>(i)]);
  }
  s.out["stages"][stage] = j;
}

/// 2. The steepest-ascent series from the centre; its best point.
void steepest_stage(Procedure& s) {
  const std::vector<double> dir = descent(s.plan, s.linear, s.active, s.k);
  const int steps = s.plan.steepest_steps;
  std::vector<std::vector<double>> u, x;
  for (int j = 0; j <= steps; ++j) {
    std::vector<double> p(static_cast<std::size_t>(s.k));
    for (std::size_t i = 0; i < p.size(); ++i) {
      p[i] = dir[i] * j / steps;
    }
    u.push_back(p);
    x.push_back(s.full.natural(p));
  }
  const std::vector<PointResult> r = s.ev.evaluate(x, "steepest", s.plan.replicates);
  const std::size_t best = best_index(s.plan, r);
  s.best_u = u[best];
  s.best_x = x[best];
  s.out["stages"]["steepest"] = {{"direction", dir}, {"coded", u}, {"best", best}};
}

/// 3-4. The Box-Behnken (or 3^k) design around the best point, one step wide each way and
/// inside the ranges, and a quadratic per target.
void quadratic_stage(Procedure& s) {
  const double half = std::max(1.0 / s.plan.steepest_steps, 0.1);
  for (const int i : s.active) {
    const auto a = static_cast<std::size_t>(i);
    const double c = std::clamp(s.best_u[a], -1.0 + half, 1.0 - half);
    s.box.centre.push_back(s.full.centre[a] + s.full.half[a] * c);
    s.box.half.push_back(s.full.half[a] * half);
  }
  const int na = static_cast<int>(s.active.size());
  const DesignMatrix d = quadratic_design(na, s.plan.centre_points);
  // Distinct points once; the centre's repeats become more replicates (other seeds), so they
  // measure the pure error.
  DesignMatrix rows;
  std::vector<int> repeats;
  for (const auto& v : d) {
    const auto it = std::find(rows.begin(), rows.end(), v);
    if (it == rows.end()) {
      rows.push_back(v);
      repeats.push_back(1);
    } else {
      ++repeats[static_cast<std::size_t>(it - rows.begin())];
    }
  }
  const std::string stage = na >= 3 ? "box-behnken" : "three-level";
  std::vector<PointResult> r;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    r.push_back(s.ev.evaluate({s.in_box(rows[i])}, stage, s.plan.replicates * repeats[i])[0]);
  }
  std::vector<std::string> names;
  for (const int i : s.active) {
    names.push_back(s.names[static_cast<std::size_t>(i)]);
  }
  Json j;
  j["design"] = na >= 3 ? fmt::format("Box-Behnken, {} factors, {} runs", na, d.size())
                        : fmt::format("3^{} factorial with centre points, {} runs", na, d.size());
  j["factors"] = names;
  j["centre"] = s.box.centre;
  j["half_range"] = s.box.half;
  j["coded"] = d;
  for (std::size_t t = 0; t < s.plan.targets.size(); ++t) {
    s.quadratic.push_back(fit_target(r, rows, t, SurfaceOrder::quadratic));
    j["models"][s.plan.targets[t].response] = fit_json(s.quadratic.back(), names);
  }
  s.out["stages"][stage] = j;
}

/// 5-6. The quadratics solved for the targets with NLopt, and the confirmation run there.
bool solve_and_confirm(Procedure& s) {
  const CalibrationPlan& plan = s.plan;
  const std::size_t nt = plan.targets.size();
  std::vector<stats::SurfaceTarget> goals;
  for (std::size_t t = 0; t < nt; ++t) {
    goals.push_back({&s.quadratic[t], plan.targets[t].value, plan.targets[t].weight});
  }
  const std::vector<double> lo(s.active.size(), -1.0), hi(s.active.size(), 1.0);
  const stats::SurfaceOptimum opt = stats::solve_targets(goals, lo, hi);
  const std::vector<double> x = s.in_box(opt.x);
  const PointResult conf = s.ev.evaluate({x}, "confirmation", plan.confirmation_replicates)[0];
  Json o;
  for (std::size_t i = 0; i < x.size(); ++i) {
    o["parameters"][s.names[i]] = x[i];
  }
  o["coded"] = opt.x;
  o["objective"] = opt.objective;
  o["algorithm"] = opt.algorithm;
  bool ok = true;
  std::string text;
  for (std::size_t t = 0; t < nt; ++t) {
    const SurfaceFit& f = s.quadratic[t];
    const double se = f.mean_se(opt.x);
    Json pred = {{"value", opt.predicted[t]}, {"ci95", nullptr}};
    if (std::isfinite(se) && f.residual_dof > 0) {
      const double h = stats::student_t_quantile(0.975, f.residual_dof) * se;
      pred["ci95"] = {opt.predicted[t] - h, opt.predicted[t] + h};
    }
    o["predicted"][plan.targets[t].response] = pred;
    ok = ok && meets(plan.targets[t], conf.stats[t]);
    text += fmt::format("{}{} = {:.6g} (target {:g})", t == 0 ? "" : ", ", plan.targets[t].response,
                        conf.stats[t].mean, plan.targets[t].value);
  }
  o["confirmed"] = point_json(plan, conf);
  s.out["optimum"] = o;
  s.out["estimate"] = x;
  s.out["status"] = ok ? "converged" : "not converged";
  s.out["message"] = fmt::format("the confirmation run {} the target{}: {}",
                                 ok ? "meets" : "misses", nt > 1 ? "s" : "", text);
  return ok;
}

}  // namespace

bool solve_response_surface(const CalibrationPlan& plan, PointSource& ev, Json& out) {
  Procedure s{plan, ev, out, static_cast<int>(plan.parameters.size()), {}, {}, {}, {}, {},
              {},   {}, {}};
  for (const CalibrationParameter& p : plan.parameters) {
    s.names.push_back(p.key);
    s.full.centre.push_back(0.5 * (p.min + p.max));
    s.full.half.push_back(0.5 * (p.max - p.min));
  }
  out["method"] = "response-surface";
  first_order_stage(s);
  steepest_stage(s);
  quadratic_stage(s);
  return solve_and_confirm(s);
}

}  // namespace clod::study
