#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "stats/field_analysis.hpp"
#include "stats/field_figure.hpp"
#include "stats/field_report.hpp"

namespace clod::stats {

namespace {

FieldAnalysis small_analysis() {
  const char* text =
      "structure,depth_mm\n"
      "original,30\noriginal,40\noriginal,50\noriginal,35\noriginal,45\n"
      "\"No. 1, teeth\",38\n\"No. 1, teeth\",40\n\"No. 1, teeth\",42\n\"No. 1, teeth\",41\n";
  FieldOptions o;
  o.target_depth = 40.0;
  return analyse_field(parse_depth_csv(text, "small.csv", DepthColumns{}), o);
}

std::size_t count_fields(const std::string& line) {
  std::size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++n;
  }
  return n;
}

}  // namespace

TEST(FieldReport, CsvRowsMatchTheHeader) {
  const std::string csv = field_table_csv(small_analysis());
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  const std::size_t columns = count_fields(header);
  EXPECT_EQ(columns, 32u);
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(count_fields(line), columns) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2);
  EXPECT_NE(csv.find("\"No. 1, teeth\""), std::string::npos);
  EXPECT_NE(csv.find(",baseline\n"), std::string::npos);
}

TEST(FieldReport, MarkdownHasBothTables) {
  const std::string md = field_table_markdown(small_analysis());
  EXPECT_NE(md.find("## Per structure"), std::string::npos);
  EXPECT_NE(md.find("## Against the baseline (original)"), std::string::npos);
  EXPECT_NE(md.find("| original | 5 | 40.00 | 7.91 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Qualified band: 40 ± 10 mm."), std::string::npos);
}

TEST(FieldReport, SummaryJsonFields) {
  const auto j = field_summary_json(small_analysis());
  EXPECT_EQ(j["baseline"], "original");
  ASSERT_EQ(j["structures"].size(), 2u);
  EXPECT_EQ(j["structures"][1]["name"], "No. 1, teeth");
  EXPECT_EQ(j["structures"][0]["n"], 5);
  EXPECT_DOUBLE_EQ(j["structures"][0]["mean_mm"].get<double>(), 40.0);
  EXPECT_EQ(j["structures"][0]["mean_ci_mm"].size(), 2u);
  ASSERT_EQ(j["comparisons"].size(), 1u);
  EXPECT_TRUE(j["comparisons"][0]["brown_forsythe"]["p_value"].is_number());
  EXPECT_EQ(j["comparisons"][0]["levene"]["dof"][1], 7.0);
  // A round trip through text keeps the document valid JSON (NaN becomes null, never "nan").
  const auto reread = nlohmann::json::parse(j.dump());
  EXPECT_EQ(reread, j);
}

TEST(FieldReport, GnuplotScriptHasOneDataBlockPerStructure) {
  const std::string g = field_gnuplot_script(small_analysis(), "h.png", "h.svg");
  EXPECT_NE(g.find("$s0 << EOD"), std::string::npos);
  EXPECT_NE(g.find("$s1 << EOD"), std::string::npos);
  EXPECT_NE(g.find("set output \"h.png\""), std::string::npos);
  EXPECT_NE(g.find("set output \"h.svg\""), std::string::npos);
  EXPECT_NE(g.find("multiplot layout 1,2"), std::string::npos);
}

TEST(FieldReport, FindProgramOnPath) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("clod_path_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto tool = dir / "fake-tool";
  std::ofstream(tool) << "#!/bin/sh\n";
  EXPECT_FALSE(find_program_on_path("fake-tool", "/nonexistent:" + dir.string()).has_value());
  std::filesystem::permissions(tool, std::filesystem::perms::owner_all);
  EXPECT_EQ(find_program_on_path("fake-tool", "/nonexistent::" + dir.string()), tool);
  EXPECT_FALSE(find_program_on_path("fake-tool", "").has_value());
  std::filesystem::remove_all(dir);
}

TEST(FieldReport, WritesTablesIntoANewFolder) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("clod_field_report_" + std::to_string(::getpid())) / "nested";
  const auto paths = write_field_tables(small_analysis(), dir);
  ASSERT_EQ(paths.size(), 3u);
  for (const auto& p : paths) EXPECT_TRUE(std::filesystem::exists(p)) << p;
  EXPECT_FALSE(std::filesystem::exists(dir / "table.md.partial"));
  std::filesystem::remove_all(dir.parent_path());
}

}  // namespace clod::stats
