#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "stats/field_analysis.hpp"

namespace clod::stats {

namespace {

const DepthColumns kColumns{};

// Runs `f`, which must throw clod::InputError, and returns it.
template <typename F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError({}, "", "");
}

const char* kSmall =
    "# synthetic test data\n"
    "plot,structure,depth_mm\n"
    "1,original,30\n"
    "2,original,40\n"
    "3,original,50\n"
    "4,No. 1,38\n"
    "5,No. 1,40\n"
    "6,No. 1,42\n";

}  // namespace

TEST(FieldCsv, ReadsGroupsInFileOrder) {
  const DepthTable t = parse_depth_csv(kSmall, "small.csv", kColumns);
  ASSERT_EQ(t.structures.size(), 2u);
  EXPECT_EQ(t.structures[0], "original");
  EXPECT_EQ(t.structures[1], "No. 1");
  EXPECT_EQ(t.depths[1], (std::vector<double>{38, 40, 42}));
  EXPECT_EQ(t.first_line[1], 6);
  EXPECT_EQ(t.rows, 6u);
  EXPECT_NE(t.fnv1a64, 0u);
}

TEST(FieldCsv, QuotesSemicolonsBomCrlfAndOtherColumnNames) {
  const std::string text =
      "\xEF\xBB\xBF"
      "opener;depth\r\n\"No. 3; wavy\";39.5\r\n\"No. 3; wavy\"; +40\r\n\"No. 3; wavy\";41\r\n\r\n";
  const DepthTable t = parse_depth_csv(text, "x.csv", DepthColumns{"opener", "depth"});
  ASSERT_EQ(t.structures.size(), 1u);
  EXPECT_EQ(t.structures[0], "No. 3; wavy");
  EXPECT_EQ(t.depths[0], (std::vector<double>{39.5, 40, 41}));
}

TEST(FieldCsv, MissingColumnNamesTheHeaderLine) {
  const auto e =
      input_error([] { parse_depth_csv("# c\nstructure,depth\noriginal,3\n", "d.csv", kColumns); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.key(), "depth_mm");
  EXPECT_NE(std::string(e.what()).find("d.csv:2: depth_mm: no such column"), std::string::npos)
      << e.what();
  EXPECT_NE(std::string(e.what()).find("'structure', 'depth'"), std::string::npos) << e.what();
}

TEST(FieldCsv, NonNumericDepthNamesTheRow) {
  const auto e = input_error([] {
    parse_depth_csv("structure,depth_mm\noriginal,30\noriginal,3O.5\noriginal,31\n", "d.csv",
                    kColumns);
  });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "depth_mm");
  EXPECT_EQ(std::string(e.what()), "d.csv:3: depth_mm: '3O.5' is not a number (mm)");
  for (const char* bad : {"nan", "inf", "", "12mm", "1e999"}) {
    const auto e2 = input_error([&] {
      parse_depth_csv(std::string("structure,depth_mm\na,1\na,") + bad + "\na,2\n", "d.csv",
                      kColumns);
    });
    EXPECT_EQ(e2.where().line, 3) << bad;
  }
  const auto neg = input_error(
      [] { parse_depth_csv("structure,depth_mm\na,1\na,2\na,-3\n", "d.csv", kColumns); });
  EXPECT_EQ(neg.where().line, 4);
  EXPECT_NE(std::string(neg.what()).find("negative"), std::string::npos);
}

TEST(FieldCsv, TooFewValuesNamesTheStructureAndItsFirstRow) {
  const auto e = input_error(
      [] { parse_depth_csv("structure,depth_mm\na,1\nb,2\na,2\nb,3\na,4\n", "d.csv", kColumns); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "structure");
  EXPECT_NE(std::string(e.what()).find("structure 'b' has 2 depth value(s), at least 3"),
            std::string::npos)
      << e.what();
}

TEST(FieldCsv, ShortRowsEmptyNamesAndEmptyFiles) {
  EXPECT_EQ(input_error([] { parse_depth_csv("structure,depth_mm\na\n", "d.csv", kColumns); })
                .where()
                .line,
            2);
  EXPECT_EQ(
      input_error([] { parse_depth_csv("structure,depth_mm\n,3\n", "d.csv", kColumns); }).key(),
      "structure");
  EXPECT_NE(
      std::string(input_error([] { parse_depth_csv("# only\n\n", "d.csv", kColumns); }).what())
          .find("no header"),
      std::string::npos);
  EXPECT_NE(std::string(input_error([] {
                          parse_depth_csv("structure,depth_mm\n", "d.csv", kColumns);
                        }).what())
                .find("no data rows"),
            std::string::npos);
  EXPECT_EQ(input_error([] { parse_depth_csv("structure,depth_mm\n\"a,3\n", "d.csv", kColumns); })
                .where()
                .line,
            2);
  EXPECT_EQ(input_error([] { read_depth_csv("/nonexistent/depths.csv", kColumns); }).where().file,
            "/nonexistent/depths.csv");
}

TEST(FieldCsv, ExtraFieldsAreAnErrorUnlessEmpty) {
  const auto e = input_error(
      [] { parse_depth_csv("structure,depth_mm\na,1\na,35,7\na,2\n", "d.csv", kColumns); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(std::string(e.what()).find("decimal comma"), std::string::npos) << e.what();
  EXPECT_EQ(parse_depth_csv("structure,depth_mm\na,1,\na,2,,\na,3\n", "d.csv", kColumns).rows, 3u);
  EXPECT_EQ(input_error([] {
              parse_depth_csv("s\na\n", "d.csv", DepthColumns{"s", "s"});
            })
                .where()
                .line,
            1);
}

TEST(FieldAnalysis, UnknownBaselineIsAnInputError) {
  const DepthTable t = parse_depth_csv(kSmall, "small.csv", kColumns);
  FieldOptions o;
  o.baseline = "No. 2";
  const auto e = input_error([&] { analyse_field(t, o); });
  EXPECT_EQ(e.key(), "--baseline");
  EXPECT_EQ(std::string(e.what()),
            "small.csv: --baseline: no structure 'No. 2' in the file (structures: 'original', "
            "'No. 1')");
}

TEST(FieldAnalysis, BadOptionsAreInputErrors) {
  const DepthTable t = parse_depth_csv(kSmall, "small.csv", kColumns);
  FieldOptions o;
  o.confidence = 1.0;
  EXPECT_EQ(input_error([&] { analyse_field(t, o); }).key(), "--confidence");
  o = {};
  o.tolerance = -1.0;
  EXPECT_EQ(input_error([&] { analyse_field(t, o); }).key(), "--tolerance");
  o = {};
  o.bin_width = 1e-6;  // 20 mm / 1e-6 mm: far more than 100000 bins
  EXPECT_EQ(input_error([&] { analyse_field(t, o); }).key(), "--bin-width");
}

// By hand: original {30, 40, 50}: mean 40, s = 10, CV 0.25, 1 - CV 0.75, range 20; No. 1
// {38, 40, 42}: mean 40, s = 2, CV 0.05, 1 - CV 0.95, range 4. Changes: sd (2 - 10)/10 = -80 %,
// CV -80 %, range -80 %, 1 - CV (0.95 - 0.75)/0.75 = +26.67 %. Qualified band 40 +- 5:
// original 1/3, No. 1 3/3, change +200 %.
TEST(FieldAnalysis, HandComputedComparison) {
  const DepthTable t = parse_depth_csv(kSmall, "small.csv", kColumns);
  FieldOptions o;
  o.target_depth = 40.0;
  o.tolerance = 5.0;
  const FieldAnalysis a = analyse_field(t, o);
  EXPECT_EQ(a.baseline, 0u);  // "original" by default
  const auto& base = a.structures[0];
  EXPECT_DOUBLE_EQ(base.summary.sd, 10.0);
  EXPECT_DOUBLE_EQ(base.stability, 0.75);
  EXPECT_DOUBLE_EQ(base.qualified_rate, 1.0 / 3.0);
  ASSERT_EQ(a.comparisons.size(), 1u);
  const Comparison& c = a.comparisons[0];
  EXPECT_EQ(c.structure, 1u);
  EXPECT_NEAR(c.mean_change, 0.0, 1e-12);
  EXPECT_NEAR(c.sd_change, -80.0, 1e-12);
  EXPECT_NEAR(c.cv_change, -80.0, 1e-12);
  EXPECT_NEAR(c.range_change, -80.0, 1e-12);
  EXPECT_NEAR(c.stability_change, 100.0 * (0.95 - 0.75) / 0.75, 1e-12);
  EXPECT_NEAR(c.qualified_change, 200.0, 1e-12);
  EXPECT_NEAR(c.variance_ratio, 0.04, 1e-12);
  // Levene on {30,40,50} vs {38,40,42}: z = {10,0,10} and {2,0,2}, zbar 20/3 and 4/3, grand 4;
  // between = 3 (8/3)^2 + 3 (8/3)^2 = 128/3; within = (100/9 + 400/9 + 100/9) + (4/9 + 16/9 + 4/9)
  // = 200/3 + 8/3 = 208/3; W = 4 * 128 / 208 = 32/13. Means equal medians here, so Brown-Forsythe
  // gives the same W. p = 1 - t (t^2 + 6) / (t^2 + 4)^(3/2), t = sqrt(32/13): 0.19, not
  // significant at 5 %.
  EXPECT_NEAR(c.levene.statistic, 32.0 / 13.0, 1e-12);
  EXPECT_NEAR(c.brown_forsythe.statistic, 32.0 / 13.0, 1e-12);
  const double tt = std::sqrt(32.0 / 13.0);
  EXPECT_NEAR(c.brown_forsythe.p_value, 1.0 - tt * (tt * tt + 6.0) / std::pow(tt * tt + 4.0, 1.5),
              1e-12);
  EXPECT_EQ(c.spread, SpreadVerdict::not_significant);
  ASSERT_TRUE(a.brown_forsythe_all.has_value());
}

TEST(FieldAnalysis, BaselineDefaultsToTheFirstWithoutOriginal) {
  const DepthTable t =
      parse_depth_csv("structure,depth_mm\nB,1\nB,2\nB,4\nA,1\nA,2\nA,3\n", "d.csv", kColumns);
  const FieldAnalysis a = analyse_field(t, {});
  EXPECT_EQ(a.structures[a.baseline].name, "B");
  EXPECT_TRUE(std::isnan(a.structures[0].qualified_rate));  // no target depth given
  EXPECT_TRUE(std::isnan(a.comparisons[0].qualified_change));
  FieldOptions o;
  o.baseline = "A";
  EXPECT_EQ(analyse_field(t, o).baseline, 1u);
}

TEST(FieldAnalysis, PercentChange) {
  EXPECT_DOUBLE_EQ(percent_change(6.99, 7.74), (6.99 - 7.74) / 7.74 * 100.0);
  EXPECT_DOUBLE_EQ(percent_change(-1.0, -2.0), 50.0);  // relative to |base|
  EXPECT_TRUE(std::isnan(percent_change(1.0, 0.0)));
  EXPECT_TRUE(std::isnan(percent_change(NAN, 1.0)));
}

}  // namespace clod::stats
