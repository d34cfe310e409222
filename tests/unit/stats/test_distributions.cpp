#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "stats/distributions.hpp"

namespace clod::stats {

// Closed forms for small degrees of freedom, so that the check does not rest on tables:
// Student t with 2 dof has F(t) = 1/2 + t / (2 sqrt(2 + t^2)), hence t_p = (2p - 1) sqrt(2 / (1 -
// (2p - 1)^2)); chi-square with 2 dof is exponential with mean 2, so chi2_p = -2 ln(1 - p).
TEST(Distributions, StudentTClosedFormTwoDof) {
  for (double p : {0.6, 0.9, 0.975, 0.995}) {
    const double u = 2.0 * p - 1.0;
    EXPECT_NEAR(student_t_quantile(p, 2.0), u * std::sqrt(2.0 / (1.0 - u * u)), 1e-12) << p;
  }
  EXPECT_NEAR(student_t_quantile(0.975, 2.0), 4.303, 5e-4);  // t table
}

TEST(Distributions, StudentTTableValues) {
  // Two-sided 95 % critical values of Student's t (e.g. NIST/SEMATECH e-Handbook table 1.3.6.7.2).
  EXPECT_NEAR(student_t_quantile(0.975, 7.0), 2.365, 5e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 10.0), 2.228, 5e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 100.0), 1.984, 5e-4);
  EXPECT_NEAR(student_t_quantile(0.025, 10.0), -student_t_quantile(0.975, 10.0), 1e-12);
}

TEST(Distributions, ChiSquaredClosedFormAndTable) {
  for (double p : {0.025, 0.5, 0.975}) {
    EXPECT_NEAR(chi_squared_quantile(p, 2.0), -2.0 * std::log(1.0 - p), 1e-12) << p;
  }
  // Upper and lower critical values for 10 dof (NIST/SEMATECH e-Handbook table 1.3.6.7.4).
  EXPECT_NEAR(chi_squared_quantile(0.975, 10.0), 20.483, 5e-4);
  EXPECT_NEAR(chi_squared_quantile(0.025, 10.0), 3.247, 5e-4);
}

TEST(Distributions, FisherFAgreesWithTSquared) {
  // F(1, nu) is the distribution of T^2 with T ~ t(nu).
  for (double nu : {3.0, 10.0, 58.0}) {
    const double t = student_t_quantile(0.975, nu);
    EXPECT_NEAR(f_quantile(0.95, 1.0, nu), t * t, 1e-9 * t * t) << nu;
    EXPECT_NEAR(f_upper_tail(t * t, 1.0, nu), 0.05, 1e-12) << nu;
    EXPECT_NEAR(student_t_two_sided(t, nu), 0.05, 1e-12) << nu;
  }
  // The critical value NIST quotes for its Levene example: F(0.05; 9, 90) = 1.985.
  EXPECT_NEAR(f_quantile(0.95, 9.0, 90.0), 1.985, 1e-3);
}

TEST(Distributions, UpperTailEdges) {
  EXPECT_DOUBLE_EQ(f_upper_tail(0.0, 2.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(f_upper_tail(INFINITY, 2.0, 10.0), 0.0);
  EXPECT_TRUE(std::isnan(f_upper_tail(NAN, 2.0, 10.0)));
  // Tiny p-values keep their relative accuracy: F(2, 2) has P(F > f) = 1 / (1 + f).
  EXPECT_NEAR(f_upper_tail(1e12, 2.0, 2.0), 1.0 / (1.0 + 1e12), 1e-24);
}

TEST(Distributions, RejectsBadArguments) {
  EXPECT_THROW(student_t_quantile(0.0, 5.0), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(1.0, 5.0), std::invalid_argument);
  EXPECT_THROW(chi_squared_quantile(0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(f_quantile(0.5, 1.0, -1.0), std::invalid_argument);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);
}

}  // namespace clod::stats
