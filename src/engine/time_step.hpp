#pragma once
// Critical time steps, MODELS.md section 6.
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace clod {

/// Rayleigh step T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766) (s).
double rayleigh_time(double radius, double density, double shear_modulus, double poisson);
/// Hertz contact duration T_H = 2.87 (m*^2 / (R* E*^2 v))^{1/5} (s).
double hertz_contact_time(double m_eff, double r_eff, double e_star, double speed);

struct TimeStepReport {
  double rayleigh = 0.0;   ///< s, smallest Rayleigh step over the spheres present
  double hertz = 0.0;      ///< s, shortest Hertz contact time at `speed` (0 if not computed)
  double speed = 0.0;      ///< m/s, largest expected impact speed used for `hertz`
  double time_step = 0.0;  ///< s, the step the run uses
  double smallest_radius = 0.0;
  std::vector<std::string> warnings;
};

/// What particle factories add to the check: per template the smallest scale any body of it will
/// have (1 where none is scaled), and the largest factory speed.
struct ScaleRange {
  std::vector<double> smallest_scale;  ///< per template; empty = all 1
  double speed = 0.0;                  ///< m/s
};

/// Chooses dt (explicit or a Rayleigh fraction) and checks it. Throws InputError, naming
/// simulation.time_step, when dt exceeds the Rayleigh step.
TimeStepReport choose_time_step(const Scenario& scenario, const ScaleRange& scales = {});

/// The counts that follow from dt: steps, timeseries rows, VTK frames, checkpoints. Throws
/// InputError naming the key when one is not finite or beyond what a run can write or reach
/// (docs/scenario.md "Limits").
void check_step_counts(const Scenario& scenario, double dt);

}  // namespace clod
