#pragma once
// Quantiles and tail probabilities of the sampling distributions the statistics need. Thin wrappers
// around Boost.Math, so the rest of the room sees plain doubles and no template machinery.
namespace clod::stats {

/// Quantile of the standard normal distribution: z with P(Z <= z) = p, 0 < p < 1.
double normal_quantile(double p);

/// Quantile of Student's t with `dof` degrees of freedom: t with P(T <= t) = p, 0 < p < 1.
double student_t_quantile(double p, double dof);

/// Quantile of the chi-square distribution with `dof` degrees of freedom, 0 < p < 1.
double chi_squared_quantile(double p, double dof);

/// Quantile of Fisher's F distribution with (dof1, dof2) degrees of freedom, 0 < p < 1.
double f_quantile(double p, double dof1, double dof2);

/// Upper tail P(F > f) of Fisher's F distribution: the p-value of an F statistic. f >= 0.
double f_upper_tail(double f, double dof1, double dof2);

/// Upper tail P(|T| > |t|) of Student's t: the two-sided p-value of a t statistic.
double student_t_two_sided(double t, double dof);

}  // namespace clod::stats
