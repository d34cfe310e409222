// study/svg_chart and study/sweep_summary: a report that reads well when the numbers disagree.
// The paper's values get an axis of their own when they and ours are more than kPaperAxisRatio
// apart (our 2 N bars stay tall beside its 330 N), and the ranking's direction is the plan's.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <regex>
#include <string>

#include "study/chart/svg_chart.hpp"
#include "study/report/report_charts.hpp"
#include "study/sweep/sweep_summary.hpp"

namespace clod::study {
namespace {

constexpr double kPlotTop = 56.0;      // render_bar_chart's frame
constexpr double kPlotHeight = 230.0;  // (svg_chart.cpp)

Bar bar(const std::string& design, double mean, double half_ci, double paper) {
  Bar b{design, design, "#000", mean, mean - half_ci, mean + half_ci, 3, std::nullopt};
  if (paper > 0.0) {
    b.paper = PaperMark{paper, 10.0, "paper"};
  }
  return b;
}

BarChart chart(double ours, double paper) {
  BarChart c{"soil-cutting", "soil cutting", "peak |F| on the opener (N)", "paper (EDEM), N", {}};
  c.groups.push_back({"", {bar("original", ours, 0.1 * ours, paper)}});
  c.groups.push_back({"1000x", {bar("no1-1000x", 1.1 * ours, 0.1 * ours, 1.5 * paper)}});
  return c;
}

double number_after(const std::string& svg, const std::string& pattern) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(svg, m, std::regex(pattern))) << pattern;
  return m.empty() ? 0.0 : std::stod(m[1].str());
}

TEST(ReportAxes, PaperValuesFarFromOursGetTheirOwnAxis) {
  const BarChart c = chart(2.0, 220.0);  // ours 2-2.4 N, the paper's 220-340 N
  EXPECT_EQ(paper_axis(c), PaperAxis::right);
  EXPECT_NEAR(paper_ratio(c), (1.5 * 220.0 + 10.0) / (1.1 * 2.0 + 0.2), 1e-9);
  const std::string svg = render_bar_chart(c);
  EXPECT_NE(svg.find("data-paper-axis=\"right\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"axis y-axis paper-axis\""), std::string::npos);
  EXPECT_NE(svg.find(">paper (EDEM), N</text>"), std::string::npos);
  EXPECT_NE(svg.find("right axis"), std::string::npos);
  // Our taller bar (2.2 N of an axis to nice_ticks' top) keeps most of the plot's height.
  const Ticks ours = nice_ticks(0.0, 1.04 * (1.1 * 2.0 + 0.2), 5);
  const double h = number_after(svg,
                                "data-design=\"no1-1000x\" data-mean=\"[^\"]+\" x=\"[^\"]+\" "
                                "y=\"[^\"]+\" width=\"[^\"]+\" height=\"([^\"]+)\"");
  EXPECT_NEAR(h, 2.2 / ours.hi * kPlotHeight, 0.06);  // 1 decimal in the SVG
  EXPECT_GT(h, 0.4 * kPlotHeight);
  // The paper's 330 N diamond sits at its value on its own axis (the path starts 5 px above it).
  const Ticks paper = nice_ticks(0.0, 1.04 * (1.5 * 220.0 + 10.0), 5);
  const double y = number_after(svg,
                                "class=\"paper-marker\" data-design=\"no1-1000x\" "
                                "data-value=\"[^\"]+\" d=\"M[0-9.]+ ([0-9.]+)l");
  EXPECT_NEAR(y + 5.0, kPlotTop + (paper.hi - 330.0) / paper.hi * kPlotHeight, 0.06);
}

TEST(ReportAxes, ValuesWithinTheRatioShareOneAxis) {
  const BarChart c = chart(60.0, 62.0);  // the straw figures: 60 % against 62 %
  EXPECT_EQ(paper_axis(c), PaperAxis::shared);
  const std::string svg = render_bar_chart(c);
  EXPECT_NE(svg.find("data-paper-axis=\"shared\""), std::string::npos);
  EXPECT_EQ(svg.find("paper-axis\""), std::string::npos);
  // Largest to largest: ours 66 + 6, the paper's 1.5 x + 10.
  EXPECT_NEAR(paper_ratio(chart(60.0, 100.0)), 160.0 / 72.0, 1e-12);
  EXPECT_EQ(paper_axis(chart(60.0, 100.0)), PaperAxis::shared);  // 2.2 times ours
  EXPECT_EQ(paper_axis(chart(60.0, 150.0)), PaperAxis::right);   // 3.3 times
  EXPECT_EQ(paper_axis(chart(60.0, 5.0)), PaperAxis::right);     // a quarter of ours
  EXPECT_EQ(paper_axis(chart(60.0, 0.0)), PaperAxis::none);      // no paper value at all
}

SweepCase soil_case(const std::string& design, const std::string& profile) {
  SweepCase c;
  c.design = design;
  c.options.name = "soil-cutting";
  c.options.disk.profile = profile;
  c.name = "soil-cutting_" + design;
  return c;
}

CaseState finished(double peak) {
  CaseState s;
  s.status = CaseStatus::finished;
  s.headline = {{"peak_force", peak, "N", "peak"}};
  return s;
}

int rank_of(const SweepSummary& s, const std::string& design) {
  for (const SummaryRow& r : s.rows) {
    if (r.design == design && r.primary) {
      return r.rank.value_or(-1);
    }
  }
  return -1;
}

TEST(ReportAxes, TheRankingDirectionIsThePlans) {
  SweepPlan plan;
  plan.cases = {soil_case("original", "original"), soil_case("no1-1000x", "no1")};
  const std::vector<CaseState> states = {finished(2.0), finished(3.0)};
  const SweepSummary by_default = summarize(plan, states);  // the paper's reading: highest first
  EXPECT_EQ(rank_of(by_default, "no1-1000x"), 1);
  EXPECT_EQ(rank_of(by_default, "original"), 2);
  EXPECT_TRUE(by_default.highest_first.at("soil-cutting"));
  plan.highest_first["soil-cutting"] = false;  // `ranking: {soil-cutting: lowest}`
  const SweepSummary lowest = summarize(plan, states);
  EXPECT_EQ(rank_of(lowest, "original"), 1);
  EXPECT_EQ(rank_of(lowest, "no1-1000x"), 2);
  EXPECT_FALSE(lowest.highest_first.at("soil-cutting"));
}

}  // namespace
}  // namespace clod::study
