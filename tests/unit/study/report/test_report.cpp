// study/svg_chart, study/paper_values, study/report_input, study/report: the pure pieces of
// `clod report` (axis ticks, escaping, the paper's table, the summary's checks, chart contents).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "study/chart/svg_chart.hpp"
#include "study/report/paper_values.hpp"
#include "study/report/report.hpp"
#include "study/report/report_charts.hpp"
#include "study/report/report_page.hpp"

namespace clod::study {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(Report, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(html_escape("plain 1.5 N"), "plain 1.5 N");
  EXPECT_EQ(html_escape(""), "");
}

TEST(Report, FormatsNumbersWithFourDigits) {
  EXPECT_EQ(format_number(224.57), "224.6");
  EXPECT_EQ(format_number(0.000123456), "0.0001235");
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "-");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "-");
}

TEST(Report, TicksAreRoundAndCoverTheRange) {
  const Ticks t = nice_ticks(0.0, 331.0, 5);
  EXPECT_DOUBLE_EQ(t.step, 100.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 400.0);
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_DOUBLE_EQ(t.values[3], 300.0);

  const Ticks u = nice_ticks(-0.013, 0.0512, 5);  // step 0.0129 -> 0.02
  EXPECT_DOUBLE_EQ(u.step, 0.02);
  EXPECT_LE(u.lo, -0.013);
  EXPECT_GE(u.hi, 0.0512);
  EXPECT_NEAR(u.lo, -0.02, 1e-15);
  EXPECT_NEAR(u.hi, 0.06, 1e-15);

  EXPECT_DOUBLE_EQ(nice_ticks(0.0, 1.0, 4).step, 0.25);  // 2.5 x a power of ten
  EXPECT_DOUBLE_EQ(nice_ticks(0.0, 1.0, 5).step, 0.2);
}

TEST(Report, TicksOfADegenerateRangeAreUsable) {
  const Ticks zero = nice_ticks(0.0, 0.0);
  EXPECT_LT(zero.lo, 0.0 + 1e-12);
  EXPECT_GT(zero.hi, 0.0);
  const Ticks one = nice_ticks(62.0, 62.0);
  EXPECT_LT(one.lo, 62.0);
  EXPECT_GT(one.hi, 62.0);
  const Ticks bad = nice_ticks(std::numeric_limits<double>::quiet_NaN(), 1.0);
  EXPECT_DOUBLE_EQ(bad.lo, 0.0);
  EXPECT_DOUBLE_EQ(bad.hi, 1.0);
  const Ticks swapped = nice_ticks(10.0, 0.0);
  EXPECT_DOUBLE_EQ(swapped.lo, 0.0);
  EXPECT_DOUBLE_EQ(swapped.hi, 10.0);
}

TEST(Report, TickLabelsHaveTheDecimalsOfTheStep) {
  EXPECT_EQ(tick_label(200.0, 100.0), "200");
  EXPECT_EQ(tick_label(0.25, 0.25), "0.25");
  EXPECT_EQ(tick_label(0.5, 0.25), "0.50");
  EXPECT_EQ(tick_label(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(tick_label(-1e-18, 0.1), "0.0");
  EXPECT_EQ(tick_label(0.0075, 0.0025), "0.0075");
}

TEST(Report, ThinningKeepsThePeak) {
  std::vector<double> x;
  std::vector<double> y;
  for (int k = 0; k < 10000; ++k) {
    x.push_back(k * 1e-3);
    y.push_back(k == 6543 ? 99.0 : std::sin(k * 1e-3));
  }
  const auto thin = thin_polyline(x, y, 400);
  EXPECT_LE(thin.size(), 400u);
  bool peak = false;
  for (std::size_t k = 0; k < thin.size(); ++k) {
    peak = peak || thin[k].second == 99.0;
    if (k > 0) {
      EXPECT_LT(thin[k - 1].first, thin[k].first);  // still in time order
    }
  }
  EXPECT_TRUE(peak);
  EXPECT_EQ(thin_polyline({0, 1, 2}, {5, 6, 7}, 400).size(), 3u);  // short lines are kept whole
}

TEST(PaperValues, TableHoldsStudySection6) {
  EXPECT_EQ(paper_values().size(), 32u);
  const PaperValue* no1 = find_paper_value("soil-cutting", "no1", 1000, std::nullopt);
  ASSERT_NE(no1, nullptr);
  EXPECT_DOUBLE_EQ(no1->mean, 330.61);
  EXPECT_DOUBLE_EQ(no1->error, 13.27);
  EXPECT_EQ(no1->unit, "N");
  EXPECT_EQ(find_paper_value("soil-cutting", "no1", 500, std::nullopt), nullptr);
  // The original has no profile: any magnification of the sweep's design matches.
  const PaperValue* orig = find_paper_value("straw-seeding", "original", 1000, 3.0);
  ASSERT_NE(orig, nullptr);
  EXPECT_DOUBLE_EQ(orig->mean, 59.26);
  // Not printed with an error.
  const PaperValue* bare = find_paper_value("straw-seeding", "no1", 500, 1.0);
  ASSERT_NE(bare, nullptr);
  EXPECT_TRUE(std::isnan(bare->error));
  EXPECT_EQ(find_paper_value("soil-seeding", "no2", 2000, 5.0)->mean, 299.70);
  EXPECT_EQ(find_paper_value("soil-seeding", "no2", 2000, 3.0), nullptr);
  EXPECT_FALSE(find_paper_value("straw-cutting", "no3", 1000, std::nullopt)->magnification_printed);
  EXPECT_EQ(find_paper_value("soil-cutting", "no1", 1000, 1.0), nullptr);  // cutting has no speed
  EXPECT_EQ(paper_figure("soil-seeding"), "Figure 13");
  EXPECT_TRUE(paper_figure("repose").empty());
}

TEST(Report, ChartIdsAndLabels) {
  EXPECT_EQ(chart_id("soil-cutting", std::nullopt), "soil-cutting");
  EXPECT_EQ(chart_id("soil-seeding", 5.0), "soil-seeding-5kmh");
  EXPECT_EQ(chart_id("soil-seeding", 2.5), "soil-seeding-2.5kmh");
  EXPECT_EQ(design_label("no1", 1000), "No. 1 1000x");
  EXPECT_EQ(design_label("original", 1000), "original");
  EXPECT_EQ(design_label("wavy", 500), "wavy 500x");
  EXPECT_EQ(profile_label("no12"), "No. 12");
  EXPECT_EQ(profile_label("nox"), "nox");
}

nlohmann::json row(const std::string& experiment, const std::string& design, double mean,
                   nlohmann::json speed = nullptr) {
  const std::string profile = design.substr(0, design.find('-'));
  return {{"experiment", experiment},
          {"design", design},
          {"profile", profile},
          {"magnification", design == "no3-500x" ? 500 : 1000},
          {"speed_kmh", speed},
          {"figure", "peak_force"},
          {"unit", "N"},
          {"primary", true},
          {"n", 2},
          {"mean", mean},
          {"ci_lo", mean - 10},
          {"ci_hi", mean + 10},
          {"rank", nullptr}};
}

TEST(Report, SummaryKeysAreChecked) {
  nlohmann::json j = {{"complete", false},
                      {"cases_total", 4},
                      {"cases_finished", 3},
                      {"rows", {row("soil-cutting", "original", 250.0)}}};
  const ReportSummary s = parse_sweep_summary(j, "summary.json");
  ASSERT_EQ(s.rows.size(), 1u);
  EXPECT_FALSE(s.rows[0].speed_kmh.has_value());
  EXPECT_TRUE(std::isnan(s.rows[0].diff));  // absent -> NaN
  EXPECT_FALSE(s.rows[0].rank.has_value());

  auto expect_error = [](nlohmann::json bad, const std::string& key) {
    try {
      parse_sweep_summary(bad, "summary.json");
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.where().file, "summary.json");
    }
  };
  nlohmann::json no_rows = j;
  no_rows.erase("rows");
  expect_error(no_rows, "rows");
  nlohmann::json no_complete = j;
  no_complete.erase("complete");
  expect_error(no_complete, "complete");
  nlohmann::json text_mean = j;
  text_mean["rows"][0]["mean"] = "big";
  expect_error(text_mean, "rows.0.mean");
  nlohmann::json bad_n = j;
  bad_n["rows"][0]["n"] = 1.5;
  expect_error(bad_n, "rows.0.n");
  expect_error(nlohmann::json::array(), "(top level)");
}

TEST(Report, BarChartHasABarPerRowAndPaperMarkers) {
  nlohmann::json j = {
      {"complete", true},
      {"rows",
       {row("soil-seeding", "no3-500x", 150.0, 3), row("soil-seeding", "original", 240.0, 3),
        row("soil-seeding", "no1-1000x", 200.0, 3), row("soil-cutting", "original", 1.0)}}};
  j["rows"][1]["ci_lo"] = nullptr;  // n < 2: no interval
  const ReportSummary s = parse_sweep_summary(j, "summary.json");
  const auto keys = chart_keys(s);
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0].experiment, "soil-cutting");  // the paper's order, not the file's
  const BarChart c = bar_chart(s, keys[1]);
  ASSERT_EQ(c.groups.size(), 3u);
  EXPECT_EQ(c.groups[0].bars[0].design, "original");  // the control first, then by magnification
  EXPECT_EQ(c.groups[1].label, "500x");
  const std::string svg = render_bar_chart(c);
  EXPECT_NE(svg.find("data-chart=\"soil-seeding-3kmh\""), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"bar\""), 3u);
  EXPECT_EQ(count(svg, "class=\"errorbar\""), 2u);
  // Printed at 3 km/h: the original and No. 3 at 500x; No. 1 only at 500x, not 1000x.
  EXPECT_EQ(count(svg, "class=\"paper-marker\""), 2u);
  EXPECT_NE(svg.find("paper (EDEM)"), std::string::npos);
  EXPECT_EQ(svg.find("http://", svg.find("2000/svg") + 1), std::string::npos);
}

TEST(Report, InlineSvgDropsPrologScriptsAndXlinkNamespace) {
  const std::string gnuplot =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg viewBox=\"0 0 10 10\"\n"
      " xmlns=\"http://www.w3.org/2000/svg\"\n xmlns:xlink=\"http://www.w3.org/1999/xlink\"\n>"
      "<script type=\"text/javascript\">x()</script><use xlink:href='#gpPt1'/></svg>\n";
  const std::string s = inline_svg(gnuplot);
  EXPECT_EQ(s.rfind("<svg", 0), 0u);
  EXPECT_EQ(s.find("<?xml"), std::string::npos);
  EXPECT_EQ(s.find("script"), std::string::npos);
  EXPECT_EQ(s.find("1999/xlink"), std::string::npos);
  EXPECT_NE(s.find("xlink:href='#gpPt1'"), std::string::npos);
  EXPECT_NE(s.find("\n>"), std::string::npos);  // the tag is still closed
  EXPECT_TRUE(inline_svg("no svg here").empty());
}

}  // namespace
}  // namespace clod::study
