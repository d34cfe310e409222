#include "stats/response_surface.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "stats/distributions.hpp"

namespace clod::stats {

std::string Term::name(const std::vector<std::string>& n) const {
  if (factors.empty()) {
    return "1";
  }
  const auto at = [&](int i) { return n.at(static_cast<std::size_t>(i)); };
  if (factors.size() == 1) {
    return at(factors[0]);
  }
  return factors[0] == factors[1] ? at(factors[0]) + "^2" : at(factors[0]) + "*" + at(factors[1]);
}

double Term::value(const std::vector<double>& x) const {
  double v = 1.0;
  for (const int i : factors) {
    v *= x.at(static_cast<std::size_t>(i));
  }
  return v;
}

std::vector<Term> model_terms(int k, SurfaceOrder order) {
  std::vector<Term> t{{{}}};
  for (int i = 0; i < k; ++i) {
    t.push_back({{i}});
  }
  if (order == SurfaceOrder::quadratic) {
    for (int i = 0; i < k; ++i) {
      t.push_back({{i, i}});
    }
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        t.push_back({{i, j}});
      }
    }
  }
  return t;
}

double SurfaceFit::predict(const std::vector<double>& x) const {
  double y = 0.0;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    y += coefficients[k].value * terms[k].value(x);
  }
  return y;
}

std::vector<double> SurfaceFit::gradient(const std::vector<double>& x) const {
  std::vector<double> g(x.size(), 0.0);
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const std::vector<int>& f = terms[k].factors;
    const double b = coefficients[k].value;
    if (f.size() == 1) {
      g[static_cast<std::size_t>(f[0])] += b;
    } else if (f.size() == 2) {
      const auto i = static_cast<std::size_t>(f[0]), j = static_cast<std::size_t>(f[1]);
      g[i] += b * x[j];
      g[j] += b * x[i];
    }
  }
  return g;
}

double SurfaceFit::mean_se(const std::vector<double>& x) const {
  const std::size_t p = terms.size();
  if (covariance.size() != p * p) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double v = 0.0;
  for (std::size_t i = 0; i < p; ++i) {
    for (std::size_t j = 0; j < p; ++j) {
      v += terms[i].value(x) * covariance[i * p + j] * terms[j].value(x);
    }
  }
  return std::sqrt(std::max(0.0, v));
}

namespace {

/// Pure error: the spread of the replicated points about their own means.
std::optional<LackOfFit> lack_of_fit(const std::vector<std::vector<double>>& x,
                                     const std::vector<double>& y, double residual_ss,
                                     std::size_t p) {
  std::map<std::vector<double>, std::vector<double>> groups;
  for (std::size_t i = 0; i < x.size(); ++i) {
    groups[x[i]].push_back(y[i]);
  }
  if (groups.size() == x.size()) {
    return std::nullopt;
  }
  LackOfFit l;
  for (const auto& [point, ys] : groups) {
    double m = 0.0;
    for (const double v : ys) {
      m += v;
    }
    m /= static_cast<double>(ys.size());
    for (const double v : ys) {
      l.ss_pure += (v - m) * (v - m);
    }
  }
  l.dof_pure = static_cast<int>(x.size() - groups.size());
  l.dof_lack = static_cast<int>(groups.size()) - static_cast<int>(p);
  l.ss_lack = std::max(0.0, residual_ss - l.ss_pure);
  if (l.dof_lack > 0 && l.ss_pure > 0.0) {
    l.f = (l.ss_lack / l.dof_lack) / (l.ss_pure / l.dof_pure);
    l.p = f_upper_tail(*l.f, l.dof_lack, l.dof_pure);
  }
  return l;
}

}  // namespace

SurfaceFit fit_surface(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                       SurfaceOrder order) {
  if (x.empty() || x.size() != y.size()) {
    throw std::invalid_argument("fit_surface: as many responses as points, at least one");
  }
  SurfaceFit fit;
  fit.factors = static_cast<int>(x[0].size());
  fit.order = order;
  fit.terms = model_terms(fit.factors, order);
  const auto n = static_cast<Eigen::Index>(x.size());
  const auto p = static_cast<Eigen::Index>(fit.terms.size());
  if (n < p) {
    throw std::invalid_argument("fit_surface: " + std::to_string(n) + " points for " +
                                std::to_string(p) + " terms");
  }
  Eigen::MatrixXd a(n, p);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& xi = x[static_cast<std::size_t>(i)];
    if (static_cast<int>(xi.size()) != fit.factors) {
      throw std::invalid_argument("fit_surface: points of different dimensions");
    }
    for (Eigen::Index k = 0; k < p; ++k) {
      a(i, k) = fit.terms[static_cast<std::size_t>(k)].value(xi);
    }
    b(i) = y[static_cast<std::size_t>(i)];
  }
  // Column-pivoting QR: a rank-deficient design (too few distinct levels) is told, not solved.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  fit.rank = static_cast<int>(qr.rank());
  if (qr.rank() < p) {
    throw std::invalid_argument("fit_surface: the design cannot separate the model's " +
                                std::to_string(p) + " terms (rank " + std::to_string(qr.rank()) +
                                ")");
  }
  const Eigen::VectorXd beta = qr.solve(b);
  const Eigen::VectorXd r = b - a * beta;
  fit.residual_ss = r.squaredNorm();
  fit.residual_dof = static_cast<int>(n - p);
  const double mean = b.mean();
  const double ss_tot = (b.array() - mean).square().sum();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.r_squared = ss_tot > 0.0 ? 1.0 - fit.residual_ss / ss_tot : nan;
  fit.adjusted_r_squared = ss_tot > 0.0 && n > p
                               ? 1.0 - (fit.residual_ss / static_cast<double>(n - p)) /
                                           (ss_tot / static_cast<double>(n - 1))
                               : nan;
  std::optional<Eigen::MatrixXd> cov;
  if (fit.residual_dof > 0) {
    const double s2 = fit.residual_ss / fit.residual_dof;
    cov = s2 * (a.transpose() * a).inverse();
    for (Eigen::Index i = 0; i < p; ++i) {
      for (Eigen::Index j = 0; j < p; ++j) {
        fit.covariance.push_back((*cov)(i, j));
      }
    }
  }
  for (Eigen::Index k = 0; k < p; ++k) {
    Coefficient c;
    c.value = beta(k);
    if (cov && (*cov)(k, k) > 0.0) {
      c.se = std::sqrt((*cov)(k, k));
      c.t = c.value / *c.se;
      c.p = student_t_two_sided(*c.t, fit.residual_dof);
    }
    fit.coefficients.push_back(c);
  }
  fit.lack_of_fit = lack_of_fit(x, y, fit.residual_ss, static_cast<std::size_t>(p));
  return fit;
}

}  // namespace clod::stats
