// The response-surface procedure (study/calibrate/calibrate_rs.cpp) on a stand-in for the runs
// whose response is a known quadratic of the two parameters, with a small noise per seed: the
// screening, steepest-ascent and Box-Behnken stages fit it, and the optimum they find must give
// the target at its confirmation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "function_response.hpp"
#include "study/calibrate/calibrate.hpp"
#include "study/calibrate/calibrate_runs.hpp"

namespace clod::study {
namespace {

/// y(x, seed) = 20 + 30 x0 + 8 x1 - 12 x0^2 + 0.05 (-1)^seed on [0, 1]^2.
double truth(const std::vector<double>& x) {
  return 20.0 + 30.0 * x[0] + 8.0 * x[1] - 12.0 * x[0] * x[0];
}

class QuadraticResponse : public test::FunctionResponse {
 public:
  QuadraticResponse()
      : FunctionResponse([](const std::vector<double>& x, int seed) {
          return truth(x) + (seed % 2 == 0 ? 0.05 : -0.05);
        }) {}
};

TEST(CalibrateResponseSurface, FindsAndConfirmsTheTargetOfAKnownSurface) {
  CalibrationPlan p;
  p.experiment = "known";
  p.method = CalibrationMethod::response_surface;
  p.replicates = 2;
  p.confirmation_replicates = 2;
  p.targets = {{"force", 40.0, 1.0, 0.5}};
  p.parameters = {{"a", 0.0, 1.0}, {"b", 0.0, 1.0}};
  QuadraticResponse runs;
  nlohmann::ordered_json out;
  ASSERT_TRUE(solve_response_surface(p, runs, out)) << out.dump(1);
  EXPECT_EQ(out["status"], "converged");
  const std::vector<double> x = out["estimate"].get<std::vector<double>>();
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(truth(x), 40.0, 0.5);
  EXPECT_GE(x[0], 0.0);
  EXPECT_LE(x[0], 1.0);
  EXPECT_GE(x[1], 0.0);
  EXPECT_LE(x[1], 1.0);
  EXPECT_EQ(runs.history().back().stage, "confirmation");
}

TEST(CalibrateResponseSurface, AnUnreachableTargetIsNotConverged) {
  CalibrationPlan p;
  p.experiment = "known";
  p.method = CalibrationMethod::response_surface;
  p.replicates = 2;
  p.targets = {{"force", 200.0, 1.0, 0.5}};  // the surface tops out at 46.75
  p.parameters = {{"a", 0.0, 1.0}, {"b", 0.0, 1.0}};
  QuadraticResponse runs;
  nlohmann::ordered_json out;
  EXPECT_FALSE(solve_response_surface(p, runs, out));
  EXPECT_EQ(out["status"], "not converged");
}

}  // namespace
}  // namespace clod::study
