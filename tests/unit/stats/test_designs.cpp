#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "stats/designs.hpp"

namespace clod::stats {

namespace {

/// Rows written as in the printed tables: '+' = +1, '-' = -1, '0' = 0.
DesignMatrix table(const std::vector<std::string>& rows) {
  DesignMatrix d;
  for (const std::string& r : rows) {
    std::vector<double> row;
    for (const char c : r) {
      if (c != ' ') {
        row.push_back(c == '+' ? 1.0 : c == '-' ? -1.0 : 0.0);
      }
    }
    d.push_back(row);
  }
  return d;
}

DesignMatrix sorted(DesignMatrix d) {
  std::sort(d.begin(), d.end());
  return d;
}

}  // namespace

// Plackett & Burman (1946), N = 12: the generator row + + - + + + - - - + -, each next row shifted
// one place to the right, a last row of minus signs (as printed in Montgomery, Design and Analysis
// of Experiments, table 8.2x).
TEST(PlackettBurman, TwelveRunsEqualThePublishedTable) {
  const DesignMatrix expected = table({
      "++-+++---+-",
      "-++-+++---+",
      "+-++-+++---",
      "-+-++-+++--",
      "--+-++-+++-",
      "---+-++-+++",
      "+---+-++-++",
      "++---+-++-+",
      "+++---+-++-",
      "-+++---+-++",
      "+-+++---+-+",
      "-----------",
  });
  EXPECT_EQ(plackett_burman(12, 11), expected);
  // Fewer factors: the first columns.
  const DesignMatrix five = plackett_burman(12, 5);
  ASSERT_EQ(five.size(), 12u);
  for (std::size_t r = 0; r < 12; ++r) {
    EXPECT_EQ(five[r], std::vector<double>(expected[r].begin(), expected[r].begin() + 5));
  }
}

// Every size: balanced columns, mutually orthogonal (X^T X = N I), the property that makes the
// main effects independent; a wrong generator row would break it.
TEST(PlackettBurman, EverySizeIsOrthogonalAndBalanced) {
  for (const int n : {8, 12, 16, 20, 24}) {
    const DesignMatrix d = plackett_burman(n, n - 1);
    ASSERT_EQ(static_cast<int>(d.size()), n);
    for (int i = 0; i < n - 1; ++i) {
      double sum = 0.0;
      for (const auto& row : d) sum += row[static_cast<std::size_t>(i)];
      EXPECT_EQ(sum, 0.0) << "N=" << n << " column " << i;
      for (int j = i + 1; j < n - 1; ++j) {
        double dot = 0.0;
        for (const auto& row : d) {
          dot += row[static_cast<std::size_t>(i)] * row[static_cast<std::size_t>(j)];
        }
        EXPECT_EQ(dot, 0.0) << "N=" << n << " columns " << i << ", " << j;
      }
    }
  }
  EXPECT_EQ(plackett_burman_runs(7), 8);
  EXPECT_EQ(plackett_burman_runs(8), 12);
  EXPECT_EQ(plackett_burman_runs(11), 12);
  EXPECT_THROW(plackett_burman(10, 3), std::invalid_argument);
  EXPECT_THROW(plackett_burman(12, 12), std::invalid_argument);
}

// Box & Behnken (1960); the 3-factor table as in the NIST/SEMATECH e-Handbook (5.3.3.6.2).
TEST(BoxBehnken, ThreeFactorsEqualThePublishedTable) {
  const DesignMatrix expected = table({
      "--0",
      "+-0",
      "-+0",
      "++0",
      "-0-",
      "+0-",
      "-0+",
      "+0+",
      "0--",
      "0+-",
      "0-+",
      "0++",
      "000",
      "000",
      "000",
  });
  EXPECT_EQ(box_behnken(3, 3), expected);
  EXPECT_EQ(box_behnken_centre_points(3), 3);
}

// The 4-factor design in Box and Behnken's three orthogonal blocks, with a centre point in each.
TEST(BoxBehnken, FourFactorsEqualThePublishedTable) {
  const DesignMatrix expected = table({
      "--00", "+-00", "-+00", "++00", "00--", "00+-", "00-+", "00++", "0000",
      "-00-", "+00-", "-00+", "+00+", "0--0", "0+-0", "0-+0", "0++0", "0000",
      "-0-0", "+0-0", "-0+0", "+0+0", "0-0-", "0+0-", "0-0+", "0+0+", "0000",
  });
  const DesignMatrix d = box_behnken(4, box_behnken_centre_points(4));
  EXPECT_EQ(d.size(), 27u);
  EXPECT_EQ(sorted(d), sorted(expected));
}

// The 5-factor design: 40 edge points in two blocks and 6 centre points (46 runs).
TEST(BoxBehnken, FiveFactorsEqualThePublishedTable) {
  const DesignMatrix expected = table({
      // block 1: pairs (1,2) (3,4) (2,5) (1,3) (4,5)
      "--000",
      "+-000",
      "-+000",
      "++000",
      "00--0",
      "00+-0",
      "00-+0",
      "00++0",
      "0-00-",
      "0+00-",
      "0-00+",
      "0+00+",
      "-0-00",
      "+0-00",
      "-0+00",
      "+0+00",
      "000--",
      "000+-",
      "000-+",
      "000++",
      "00000",
      "00000",
      "00000",
      // block 2: pairs (1,4) (3,5) (2,3) (1,5) (2,4)
      "-00-0",
      "+00-0",
      "-00+0",
      "+00+0",
      "00-0-",
      "00+0-",
      "00-0+",
      "00+0+",
      "0--00",
      "0+-00",
      "0-+00",
      "0++00",
      "-000-",
      "+000-",
      "-000+",
      "+000+",
      "0-0-0",
      "0+0-0",
      "0-0+0",
      "0+0+0",
      "00000",
      "00000",
      "00000",
  });
  const DesignMatrix d = box_behnken(5, box_behnken_centre_points(5));
  EXPECT_EQ(d.size(), 46u);
  EXPECT_EQ(sorted(d), sorted(expected));
  EXPECT_THROW(box_behnken(2, 3), std::invalid_argument);
  EXPECT_THROW(box_behnken(6, 3), std::invalid_argument);
}

TEST(ThreeLevelFactorial, TwoFactorsAllNinePointsAndExtraCentres) {
  const DesignMatrix d = three_level_factorial(2, 3);
  const DesignMatrix expected =
      table({"--", "-0", "-+", "0-", "00", "0+", "+-", "+0", "++", "00", "00"});
  EXPECT_EQ(d, expected);
}

}  // namespace clod::stats
