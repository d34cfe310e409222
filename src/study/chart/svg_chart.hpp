#pragma once
// Server-side SVG charts for `clod report` (docs/report.md): bar charts with confidence intervals
// and the paper's markers, line charts of time series. Pure functions of their data: no files, no
// scripts, no fonts or other resources to fetch, so the page they go into is self-contained. Every
// element a test counts has a stable class (bar, errorbar, paper-marker, series).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clod::study {

/// Text for HTML or SVG (element content and quoted attributes): & < > " ' as entities.
std::string html_escape(std::string_view text);

/// A number for a table or a label: 4 significant digits ({:.4g}); "-" for NaN or infinity.
std::string format_number(double value);

/// Axis ticks: a step of 1, 2, 2.5 or 5 times a power of ten giving about `target` intervals,
/// and the range widened to whole steps. An empty or non-finite range gets a usable one.
struct Ticks {
  double lo = 0.0;             ///< first tick (<= the data's low end)
  double hi = 1.0;             ///< last tick (>= the data's high end)
  double step = 0.2;           ///< distance between ticks
  std::vector<double> values;  ///< lo, lo + step, ..., hi
};
Ticks nice_ticks(double lo, double hi, int target = 5);

/// A tick's label with as many decimals as the step needs (0.25 -> "0.25", 200 -> "200").
std::string tick_label(double value, double step);

/// At most `max_points` points of a polyline (x ascending): when there are more, the points are
/// cut into buckets and each keeps its lowest and highest y in time order, so peaks survive.
std::vector<std::pair<double, double>> thin_polyline(const std::vector<double>& x,
                                                     const std::vector<double>& y,
                                                     std::size_t max_points);

/// The paper's value drawn beside a bar.
struct PaperMark {
  double mean = 0.0;
  double error = 0.0;  ///< NaN where none was printed
  std::string note;    ///< tooltip text
};

struct Bar {
  std::string design;  ///< data-design attribute, e.g. "no1-1000x"
  std::string label;   ///< under the bar, e.g. "No. 1"
  std::string color;   ///< fill, CSS colour
  double mean = 0.0;   ///< NaN: no bar is drawn (no finished replicate)
  double ci_lo = 0.0;  ///< NaN: no error bar
  double ci_hi = 0.0;
  int n = 0;
  std::optional<PaperMark> paper;
};

struct BarGroup {
  std::string label;  ///< under the group, e.g. "1000x"
  std::vector<Bar> bars;
};

struct BarChart {
  std::string id;  ///< data-chart attribute
  std::string title;
  std::string y_label;        ///< with its unit
  std::string paper_y_label;  ///< of the paper's own axis, when it gets one, with its unit
  std::vector<BarGroup> groups;
};

/// Where the paper's values are drawn: on our axis, or on an axis of their own at the right
/// when the two disagree by more than kPaperAxisRatio (the paper's 300 N beside our 2 N would
/// flatten our bars to a few pixels; docs/report.md).
enum class PaperAxis { none, shared, right };
constexpr double kPaperAxisRatio = 3.0;
PaperAxis paper_axis(const BarChart& chart);
/// The largest |paper value| over the largest |our value| (mean or interval end); NaN without both.
double paper_ratio(const BarChart& chart);

/// One <svg class="chart bar-chart" data-chart=ID data-paper-axis=shared|right|none>: a bar per
/// design with its 95 % interval and the paper's value as a diamond, on our axis or its own.
std::string render_bar_chart(const BarChart& chart);

struct Series {
  std::string design;  ///< data-design attribute
  std::string label;   ///< legend text
  std::string color;
  std::string dash;  ///< SVG stroke-dasharray, empty for a solid line
  std::vector<double> x;
  std::vector<double> y;
};

struct LineChart {
  std::string id;
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
};

/// One <svg class="chart line-chart" data-chart=ID>: a polyline per series and a legend.
std::string render_line_chart(const LineChart& chart);

}  // namespace clod::study
