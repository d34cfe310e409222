#pragma once
// The report's charts built from a sweep's summary and time series (study/report/report.cpp draws
// the page around them). Inside the study room only.
#include <optional>
#include <string>
#include <vector>

#include "study/chart/svg_chart.hpp"
#include "study/report/report_input.hpp"

namespace clod::study {

/// One experiment at one speed: one bar chart, one force chart, one breakage chart (straw).
struct ChartKey {
  std::string experiment;
  std::optional<double> speed_kmh;  ///< empty for the cutting tests
};

bool same_speed(std::optional<double> a, std::optional<double> b);

/// The experiments (and speeds) with primary rows, in the paper's order: soil cutting, soil
/// seeding by speed, straw cutting, straw seeding by speed, then any other by name.
std::vector<ChartKey> chart_keys(const ReportSummary& s);

/// The primary rows of one chart in bar order: the original, then by magnification and profile.
std::vector<const ReportRow*> primary_rows(const ReportSummary& s, const ChartKey& k);

/// The data-chart id of an experiment's bar chart: "soil-cutting", "soil-seeding-5kmh".
std::string chart_id(const std::string& experiment, std::optional<double> speed_kmh);
/// "original", "No. 1 1000x", "myprofile 500x".
std::string design_label(const std::string& profile, double magnification);

/// "soil seeding at 5 km/h".
std::string chart_name(const ChartKey& k);
/// "No. 1" for no1, the name itself for others.
std::string profile_label(const std::string& profile);
/// "peak |F| on the opener" for peak_force, ...
std::string figure_label(const std::string& figure);

BarChart bar_chart(const ReportSummary& s, const ChartKey& k);
/// |F| on the opener against time, a line per design (mean over its finished replicates);
/// empty when no case of the chart has the opener's force.
std::optional<LineChart> force_chart(const ReportInput& in, const ChartKey& k);
/// Bonds broken (% of those intact at the touch) against time; empty without bonds.
std::optional<LineChart> breakage_chart(const ReportInput& in, const ChartKey& k);

}  // namespace clod::study
