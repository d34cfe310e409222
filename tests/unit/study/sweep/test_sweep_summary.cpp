// study/sweep_summary: an undefined headline figure (NaN, e.g. the angle of a heap that did not
// form) is skipped by the statistics instead of stopping the aggregation.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "study/sweep/sweep_summary.hpp"

namespace clod::study {
namespace {

SweepCase repose_case(int replicate) {
  SweepCase c;
  c.design = std::string("-");
  c.options.name = std::string("repose");
  c.options.replicate = replicate;
  c.name = fmt::format("repose_r{}", replicate);
  return c;
}

CaseState finished(double angle) {
  CaseState s;
  s.status = CaseStatus::finished;
  s.headline = {{"angle_of_repose", angle, "deg", "mean"}};
  return s;
}

TEST(SweepSummary, UndefinedFiguresAreSkipped) {
  SweepPlan plan;
  plan.cases = {repose_case(1), repose_case(2), repose_case(3)};
  const std::vector<CaseState> states = {finished(20.0), finished(std::nan("")), finished(22.0)};
  const SweepSummary s = summarize(plan, states);
  ASSERT_EQ(s.rows.size(), 1u);
  EXPECT_EQ(s.rows[0].stats.n, 2u);
  EXPECT_DOUBLE_EQ(s.rows[0].stats.mean, 21.0);
  ASSERT_TRUE(s.rows[0].stats.sd.has_value());
  // All undefined: a row with no values.
  const SweepSummary none =
      summarize(plan, {finished(std::nan("")), finished(std::nan("")), finished(std::nan(""))});
  ASSERT_EQ(none.rows.size(), 1u);
  EXPECT_EQ(none.rows[0].stats.n, 0u);
}

}  // namespace
}  // namespace clod::study
