// bisection and brent (study/calibrate/calibrate_one.cpp) on a stand-in for the runs whose response
// is known at every seed: the search stops where the target lies inside a point's 95 % interval,
// and the confirmation at other seeds, judged with the search's, can refute that point and send the
// search on inside the narrower bracket.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "function_response.hpp"
#include "study/calibrate/calibrate_runs.hpp"

namespace clod::study {
namespace {

/// response(x, seed) = 100 x + noise[seed]: the first five seeds read 3 high on average (the
/// luck of a search's packings), the later ones true.
class KnownResponse : public test::FunctionResponse {
 public:
  KnownResponse()
      : FunctionResponse([](const std::vector<double>& x, int seed) {
          constexpr double kSearch[] = {4, 2, 3, 4, 2};
          return 100.0 * x[0] + (seed <= 5 ? kSearch[seed - 1] : 0.0);
        }) {}
};

CalibrationPlan plan(CalibrationMethod method) {
  CalibrationPlan p;
  p.experiment = "known";
  p.method = method;
  p.replicates = 5;
  p.confirmation_replicates = 3;
  p.max_evaluations = 20;
  p.targets = {{"angle", 35.0, 1.0, 0.5}};
  p.parameters = {{"x", 0.0, 0.5}};
  return p;
}

TEST(CalibrateOne, TheConfirmationRefutesALuckyPointAndTheSearchGoesOn) {
  // Bisection: 0.25 (28 +- 1.2) and 0.375 (40.5) miss; 0.3125 reads 34.25 [33.0, 35.5] with the
  // search's seeds and meets, but with three more seeds it is 33.1 [31.7, 34.6]: refuted. On
  // [0.3125, 0.375]: 0.34375 misses (37.4 [36.1, 38.6]), 0.328125 meets (35.8) and holds with
  // the confirmation's seeds (34.7 [33.3, 36.1]).
  const CalibrationPlan p = plan(CalibrationMethod::bisection);
  KnownResponse runs;
  nlohmann::ordered_json out;
  ASSERT_TRUE(solve_one_parameter(p, runs, out)) << out.dump(1);
  EXPECT_EQ(out["status"], "converged");
  EXPECT_DOUBLE_EQ(out["estimate"][0].get<double>(), 0.328125);
  ASSERT_EQ(out["refuted"].size(), 1u);
  EXPECT_DOUBLE_EQ(out["refuted"][0]["parameters"]["x"].get<double>(), 0.3125);
  EXPECT_EQ(out["refuted"][0]["responses"]["angle"]["n"], 8);
  EXPECT_NEAR(out["refuted"][0]["responses"]["angle"]["mean"].get<double>(), 33.125, 1e-12);
  // The confirmation runs at the seeds after the search's, and the answer is judged on all 8.
  EXPECT_EQ(out["optimum"]["confirmed"]["cases"], nlohmann::ordered_json({"r6", "r7", "r8"}));
  EXPECT_EQ(out["optimum"]["responses"]["angle"]["n"], 8);
  EXPECT_NEAR(out["optimum"]["responses"]["angle"]["mean"].get<double>(), 34.6875, 1e-12);
  std::vector<std::string> stages;
  for (const PointResult& r : runs.history()) {
    stages.push_back(r.stage);
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"bracket", "bracket", "search", "search", "search",
                                              "confirmation", "search", "search", "confirmation"}));
}

TEST(CalibrateOne, AnEndMetByItsToleranceCanBeRefutedToo) {
  // Target 3.4 +- 0.5: the end x = 0 reads 3.0 with the search's seeds (an answer by the
  // tolerance), 1.875 [0.43, 3.32] with three more: refuted, and bisection from [0, 0.5] finds
  // 0.015625 (4.56 [3.32, 5.80]; with the confirmation 3.44).
  CalibrationPlan p = plan(CalibrationMethod::bisection);
  p.targets = {{"angle", 3.4, 1.0, 0.5}};
  KnownResponse runs;
  nlohmann::ordered_json out;
  ASSERT_TRUE(solve_one_parameter(p, runs, out)) << out.dump(1);
  ASSERT_EQ(out["refuted"].size(), 1u);
  EXPECT_EQ(out["refuted"][0]["parameters"]["x"].get<double>(), 0.0);
  EXPECT_EQ(out["refuted"][0]["responses"]["angle"]["n"], 8);
  EXPECT_DOUBLE_EQ(out["estimate"][0].get<double>(), 0.015625);
  EXPECT_EQ(out["bracket"][0].get<double>(), 0.0);  // the refuted end keeps its place
}

TEST(CalibrateOne, BrentConvergesOnTheSameResponse) {
  const CalibrationPlan p = plan(CalibrationMethod::brent);
  KnownResponse runs;
  nlohmann::ordered_json out;
  ASSERT_TRUE(solve_one_parameter(p, runs, out)) << out.dump(1);
  // Whatever its path, the answer holds over all its seeds.
  const auto& all = out["optimum"]["responses"]["angle"];
  EXPECT_TRUE(all["meets_target"].get<bool>());
  EXPECT_GE(all["n"].get<int>(), 8);
  EXPECT_LE(runs.history().size(), 20u);
}

TEST(CalibrateOne, OutOfEvaluationsIsNotConvergedWithTheNearestPoint) {
  CalibrationPlan p = plan(CalibrationMethod::bisection);
  p.max_evaluations = 4;  // the ends, 0.25 and 0.375: no point meets
  KnownResponse runs;
  nlohmann::ordered_json out;
  EXPECT_FALSE(solve_one_parameter(p, runs, out));
  EXPECT_EQ(out["status"], "not converged");
  EXPECT_EQ(runs.history().size(), 4u);
  EXPECT_DOUBLE_EQ(out["estimate"][0].get<double>(), 0.375);  // 40.5 against 28: the nearer
}

}  // namespace
}  // namespace clod::study
