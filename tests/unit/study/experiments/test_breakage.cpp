// study/cuts: a straw cut's bond counts from its timeseries.csv. The reader this replaced found
// a missing column at index header.size() and read past the end of every row.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "study/experiments/cuts.hpp"

namespace clod::study {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(Breakage, CountsAtTheTouchAndAtTheEnd) {
  const auto f = write_file("clod_breakage.csv",
                            "time,bonds_formed,bonds_intact\n0,100,100\n0.1,100,98\n"
                            "0.2,100,90\n0.3,100,49\n");
  const Breakage b = read_breakage(f, 0.15);
  EXPECT_EQ(b.intact_at_touch, 98);
  EXPECT_EQ(b.broken_before, 2);
  EXPECT_EQ(b.intact_end, 49);
  EXPECT_DOUBLE_EQ(b.row_time, 0.1);
  ASSERT_EQ(b.curve.size(), 2u);
  EXPECT_DOUBLE_EQ(b.curve[1][1], 50.0);
}

TEST(Breakage, AMissingColumnIsAnErrorNotAReadPastTheRow) {
  const auto f = write_file("clod_breakage_missing.csv", "time,bonds_intact\n0,100\n0.1,98\n");
  EXPECT_THROW((void)read_breakage(f, 0.05), InputError);
}

TEST(Breakage, TheShareIsNeverNegative) {
  EXPECT_DOUBLE_EQ(broken_share(200, 150), 25.0);
  EXPECT_EQ(broken_share(100, 120), 0.0);  // the tube held more bonds before the touch
  EXPECT_EQ(broken_share(0, 0), 0.0);
}

}  // namespace
}  // namespace clod::study
