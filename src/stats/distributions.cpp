#include "stats/distributions.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace clod::stats {

namespace {

void require_probability(double p, const char* what) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument(std::string(what) + ": probability must be in (0, 1), got " +
                                std::to_string(p));
  }
}

void require_dof(double dof, const char* what) {
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw std::invalid_argument(std::string(what) + ": degrees of freedom must be positive, got " +
                                std::to_string(dof));
  }
}

}  // namespace

double normal_quantile(double p) {
  require_probability(p, "normal_quantile");
  return boost::math::quantile(boost::math::normal_distribution<double>(0.0, 1.0), p);
}

double student_t_quantile(double p, double dof) {
  require_probability(p, "student_t_quantile");
  require_dof(dof, "student_t_quantile");
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

double chi_squared_quantile(double p, double dof) {
  require_probability(p, "chi_squared_quantile");
  require_dof(dof, "chi_squared_quantile");
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), p);
}

double f_quantile(double p, double dof1, double dof2) {
  require_probability(p, "f_quantile");
  require_dof(dof1, "f_quantile");
  require_dof(dof2, "f_quantile");
  return boost::math::quantile(boost::math::fisher_f_distribution<double>(dof1, dof2), p);
}

double f_upper_tail(double f, double dof1, double dof2) {
  require_dof(dof1, "f_upper_tail");
  require_dof(dof2, "f_upper_tail");
  if (std::isnan(f)) {
    return f;
  }
  if (f <= 0.0) {
    return 1.0;
  }
  if (std::isinf(f)) {
    return 0.0;
  }
  // The complement keeps full relative accuracy for tiny p-values (no 1 - cdf cancellation).
  return boost::math::cdf(
      boost::math::complement(boost::math::fisher_f_distribution<double>(dof1, dof2), f));
}

double student_t_two_sided(double t, double dof) {
  require_dof(dof, "student_t_two_sided");
  if (std::isnan(t)) {
    return t;
  }
  if (std::isinf(t)) {
    return 0.0;
  }
  return 2.0 * boost::math::cdf(boost::math::complement(
                   boost::math::students_t_distribution<double>(dof), std::fabs(t)));
}

}  // namespace clod::stats
