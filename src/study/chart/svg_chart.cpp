#include "study/chart/svg_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace clod::study {

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string format_number(double value) {
  return std::isfinite(value) ? fmt::format("{:.4g}", value) : std::string("-");
}

Ticks nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi < lo) {
    std::swap(lo, hi);
  }
  if (hi - lo <= 1e-12 * std::max(std::fabs(lo), std::fabs(hi))) {
    // One value (or all zero): a range around it, so that it sits inside the axis.
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(target, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * power;
  for (const double m : {1.0, 2.0, 2.5, 5.0}) {
    if (m * power >= raw * (1.0 - 1e-9)) {
      step = m * power;
      break;
    }
  }
  Ticks t;
  t.step = step;
  const long first = std::lround(std::floor(lo / step + 1e-9));
  const long last = std::lround(std::ceil(hi / step - 1e-9));
  t.lo = static_cast<double>(first) * step;
  t.hi = static_cast<double>(last) * step;
  for (long k = first; k <= last; ++k) {
    t.values.push_back(static_cast<double>(k) * step);  // k * step: no sum of rounding errors
  }
  return t;
}

std::string tick_label(double value, double step) {
  if (!std::isfinite(step) || step <= 0.0) {
    return format_number(value);
  }
  // Decimals of the step (2.5e-3 needs 4); a value that is a multiple of it needs no more.
  int decimals = 0;
  while (decimals < 12) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::fabs(scaled - std::round(scaled)) <= 1e-6 * scaled) {
      break;
    }
    ++decimals;
  }
  const double rounded = std::fabs(value) < 0.5 * step * 1e-9 ? 0.0 : value;
  return fmt::format("{:.{}f}", rounded, decimals);
}

std::vector<std::pair<double, double>> thin_polyline(const std::vector<double>& x,
                                                     const std::vector<double>& y,
                                                     std::size_t max_points) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<std::pair<double, double>> out;
  if (n <= max_points || max_points < 4) {
    for (std::size_t i = 0; i < n; ++i) {
      out.emplace_back(x[i], y[i]);
    }
    return out;
  }
  const std::size_t buckets = max_points / 2;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = b * n / buckets;
    const std::size_t end = (b + 1) * n / buckets;
    std::size_t lo = begin;
    std::size_t hi = begin;
    for (std::size_t i = begin; i < end; ++i) {
      if (y[i] < y[lo]) {
        lo = i;
      }
      if (y[i] > y[hi]) {
        hi = i;
      }
    }
    const std::size_t a = std::min(lo, hi);
    const std::size_t c = std::max(lo, hi);
    out.emplace_back(x[a], y[a]);
    if (c != a) {
      out.emplace_back(x[c], y[c]);
    }
  }
  return out;
}

namespace {

using Out = std::back_insert_iterator<std::string>;

/// The plot area in pixels and the value ranges it shows.
struct Frame {
  double left, top, width, height;
  double x_lo = 0.0, x_hi = 1.0;
  double y_lo = 0.0, y_hi = 1.0;
  double x(double v) const { return left + (v - x_lo) / (x_hi - x_lo) * width; }
  double y(double v) const { return top + (y_hi - v) / (y_hi - y_lo) * height; }
  double bottom() const { return top + height; }
};

void svg_open(Out o, const std::string& kind, const std::string& id, const std::string& title,
              double width, double height, const std::string& attributes = "") {
  fmt::format_to(o,
                 "<svg class=\"chart {}\" data-chart=\"{}\"{} xmlns=\"http://www.w3.org/2000/svg\" "
                 "viewBox=\"0 0 {:.0f} {:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\" role=\"img\" "
                 "aria-label=\"{}\">\n<title>{}</title>\n",
                 kind, html_escape(id), attributes, width, height, width, height,
                 html_escape(title), html_escape(title));
  fmt::format_to(o, "<text class=\"chart-title\" x=\"{:.1f}\" y=\"20\">{}</text>\n", width / 2,
                 html_escape(title));
}

void y_axis(Out o, const Frame& f, const Ticks& t, const std::string& label) {
  fmt::format_to(o, "<g class=\"axis y-axis\">\n");
  for (const double v : t.values) {
    const double py = f.y(v);
    fmt::format_to(o,
                   "<line class=\"grid\" x1=\"{:.1f}\" x2=\"{:.1f}\" y1=\"{:.1f}\" y2=\"{:.1f}\"/>"
                   "<text class=\"tick-label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}"
                   "</text>\n",
                   f.left, f.left + f.width, py, py, f.left - 6, py + 4, tick_label(v, t.step));
  }
  fmt::format_to(o,
                 "<line class=\"axis-line\" x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" "
                 "y2=\"{2:.1f}\"/>\n",
                 f.left, f.top, f.bottom());
  const double cy = f.top + f.height / 2;
  fmt::format_to(o,
                 "<text class=\"axis-label\" x=\"16\" y=\"{0:.1f}\" text-anchor=\"middle\" "
                 "transform=\"rotate(-90 16 {0:.1f})\">{1}</text>\n</g>\n",
                 cy, html_escape(label));
}

void x_axis(Out o, const Frame& f, const Ticks& t, const std::string& label) {
  fmt::format_to(o, "<g class=\"axis x-axis\">\n");
  for (const double v : t.values) {
    const double px = f.x(v);
    fmt::format_to(o,
                   "<line class=\"tick\" x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" "
                   "y2=\"{2:.1f}\"/><text class=\"tick-label\" x=\"{0:.1f}\" y=\"{3:.1f}\" "
                   "text-anchor=\"middle\">{4}</text>\n",
                   px, f.bottom(), f.bottom() + 5, f.bottom() + 18, tick_label(v, t.step));
  }
  fmt::format_to(o,
                 "<text class=\"axis-label\" x=\"{:.1f}\" y=\"{:.1f}\" "
                 "text-anchor=\"middle\">{}</text>\n</g>\n",
                 f.left + f.width / 2, f.bottom() + 36, html_escape(label));
}

void x_baseline(Out o, const Frame& f) {
  const double v = std::clamp(0.0, f.y_lo, f.y_hi);
  fmt::format_to(o,
                 "<line class=\"axis-line\" x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" "
                 "y2=\"{2:.1f}\"/>\n",
                 f.left, f.left + f.width, f.y(v));
}

// ------------------------------------------------------------------------------------------
// Bar charts

constexpr double kBarWidth = 34.0;
constexpr double kBarGap = 10.0;
constexpr double kGroupGap = 30.0;
constexpr double kPad = 16.0;

struct Range {
  double lo = 0.0;
  double hi = 0.0;  ///< both include zero, so that bars start at the axis
  bool any = false;
  void take(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      any = true;
    }
  }
  double largest() const { return std::max(std::fabs(lo), std::fabs(hi)); }
};

/// The value ranges of our bars (means and intervals) and of the paper's values (with errors).
std::pair<Range, Range> bar_ranges(const BarChart& c) {
  Range ours;
  Range paper;
  for (const BarGroup& g : c.groups) {
    for (const Bar& b : g.bars) {
      ours.take(b.mean);
      ours.take(b.ci_lo);
      ours.take(b.ci_hi);
      if (b.paper) {
        const double e = std::isfinite(b.paper->error) ? b.paper->error : 0.0;
        paper.take(b.paper->mean - e);
        paper.take(b.paper->mean + e);
      }
    }
  }
  return {ours, paper};
}

std::string bar_tooltip(const Bar& b) {
  return fmt::format("{}: mean {}, 95 % CI [{}, {}], n = {}", b.label, format_number(b.mean),
                     format_number(b.ci_lo), format_number(b.ci_hi), b.n);
}

/// The paper's own axis, at the right of the plot, in the markers' colour.
void paper_y_axis(Out o, const Frame& f, const Ticks& t, const std::string& label) {
  const double x = f.left + f.width;
  fmt::format_to(o, "<g class=\"axis y-axis paper-axis\">\n");
  for (const double v : t.values) {
    const double py = f.y(v);
    fmt::format_to(o,
                   "<line class=\"tick\" x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" "
                   "y2=\"{2:.1f}\"/><text class=\"tick-label\" x=\"{3:.1f}\" y=\"{4:.1f}\" "
                   "text-anchor=\"start\">{5}</text>\n",
                   x, x + 5, py, x + 8, py + 4, tick_label(v, t.step));
  }
  const double cx = x + 52;
  const double cy = f.top + f.height / 2;
  fmt::format_to(o,
                 "<line class=\"axis-line\" x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" "
                 "y2=\"{2:.1f}\"/>\n<text class=\"axis-label\" x=\"{3:.1f}\" y=\"{4:.1f}\" "
                 "text-anchor=\"middle\" transform=\"rotate(90 {3:.1f} {4:.1f})\">{5}</text>\n"
                 "</g>\n",
                 x, f.top, f.bottom(), cx, cy, html_escape(label));
}

void paper_mark(Out o, const Frame& f, const Bar& b, double cx) {
  const PaperMark& p = *b.paper;
  const double px = cx + kBarWidth * 0.3;
  const double py = f.y(p.mean);
  if (std::isfinite(p.error) && p.error > 0.0) {
    fmt::format_to(o, "<path class=\"paper-error\" d=\"M{0:.1f} {1:.1f}V{2:.1f}\"/>\n", px,
                   f.y(p.mean - p.error), f.y(p.mean + p.error));
  }
  fmt::format_to(o,
                 "<path class=\"paper-marker\" data-design=\"{}\" data-value=\"{}\" "
                 "d=\"M{:.1f} {:.1f}l5 5l-5 5l-5 -5z\"><title>{}</title></path>\n",
                 html_escape(b.design), fmt::format("{:.6g}", p.mean), px, py - 5,
                 html_escape(p.note));
}

void one_bar(Out o, const Frame& f, const Frame& fp, const Bar& b, double x0) {
  const double cx = x0 + kBarWidth / 2;
  if (std::isfinite(b.mean)) {
    const double base = f.y(std::clamp(0.0, f.y_lo, f.y_hi));
    const double top = f.y(b.mean);
    fmt::format_to(o,
                   "<rect class=\"bar\" data-design=\"{}\" data-mean=\"{}\" x=\"{:.1f}\" "
                   "y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"><title>{}</title>"
                   "</rect>\n",
                   html_escape(b.design), format_number(b.mean), x0, std::min(base, top), kBarWidth,
                   std::fabs(base - top), html_escape(b.color), html_escape(bar_tooltip(b)));
  }
  if (std::isfinite(b.ci_lo) && std::isfinite(b.ci_hi)) {
    const double lo = f.y(b.ci_lo);
    const double hi = f.y(b.ci_hi);
    fmt::format_to(o,
                   "<path class=\"errorbar\" data-design=\"{}\" d=\"M{:.1f} {:.1f}h10m-5 0"
                   "V{:.1f}m-5 0h10\"/>\n",
                   html_escape(b.design), cx - 5, lo, hi);
  }
  if (b.paper) {
    paper_mark(o, fp, b, cx);
  }
  fmt::format_to(o,
                 "<text class=\"bar-label\" x=\"{:.1f}\" y=\"{:.1f}\" "
                 "text-anchor=\"middle\">{}</text>\n",
                 cx, f.bottom() + 16, html_escape(b.label));
}

void bar_legend(Out o, double x, double y, PaperAxis axis) {
  fmt::format_to(o,
                 "<g class=\"legend\"><path class=\"legend-errorbar\" d=\"M{0:.1f} {1:.1f}h10m-5 "
                 "0v-12m-5 0h10\"/><text x=\"{2:.1f}\" y=\"{1:.1f}\">ours, 95 % CI{6}</text>"
                 "<path class=\"legend-paper\" d=\"M{3:.1f} {4:.1f}l5 5l-5 5l-5 -5z\"/>"
                 "<text x=\"{5:.1f}\" y=\"{1:.1f}\">paper (EDEM){7}</text></g>\n",
                 x, y, x + 16, x + 160, y - 10, x + 170,
                 axis == PaperAxis::right ? ", left axis" : "",
                 axis == PaperAxis::right ? ", right axis" : "");
}

double groups_width(const BarChart& c) {
  double w = 0.0;
  for (const BarGroup& g : c.groups) {
    const auto n = static_cast<double>(g.bars.size());
    w += n * kBarWidth + std::max(n - 1.0, 0.0) * kBarGap;
  }
  return w + std::max(static_cast<double>(c.groups.size()) - 1.0, 0.0) * kGroupGap;
}

}  // namespace

double paper_ratio(const BarChart& c) {
  const auto [ours, paper] = bar_ranges(c);
  if (!ours.any || !paper.any || ours.largest() == 0.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return paper.largest() / ours.largest();
}

PaperAxis paper_axis(const BarChart& c) {
  const auto [ours, paper] = bar_ranges(c);
  if (!paper.any) {
    return PaperAxis::none;
  }
  const double r = paper_ratio(c);
  return std::isfinite(r) && (r > kPaperAxisRatio || r < 1.0 / kPaperAxisRatio) ? PaperAxis::right
                                                                                : PaperAxis::shared;
}

std::string render_bar_chart(const BarChart& c) {
  const double plot_w = std::max(groups_width(c) + 2 * kPad, 300.0);
  Frame f{70.0, 56.0, plot_w, 230.0};
  const PaperAxis axis = paper_axis(c);
  auto [ours, paper] = bar_ranges(c);
  if (axis == PaperAxis::shared) {
    ours.take(paper.lo);
    ours.take(paper.hi);
  }
  const Ticks t = nice_ticks(ours.lo, ours.hi * 1.04, 5);  // headroom above the highest whisker
  f.y_lo = t.lo;
  f.y_hi = t.hi;
  Frame fp = f;
  Ticks tp;
  if (axis == PaperAxis::right) {
    tp = nice_ticks(paper.lo, paper.hi * 1.04, 5);
    fp.y_lo = tp.lo;
    fp.y_hi = tp.hi;
  }
  const double width = f.left + plot_w + (axis == PaperAxis::right ? 70.0 : 20.0);
  std::string s;
  Out o(s);
  // The kind of axis the paper's values are on, for readers of the SVG and for the tests.
  const char* axis_name = axis == PaperAxis::right    ? "right"
                          : axis == PaperAxis::shared ? "shared"
                                                      : "none";
  svg_open(o, "bar-chart", c.id, c.title, width, f.bottom() + 50,
           fmt::format(" data-paper-axis=\"{}\"", axis_name));
  bar_legend(o, f.left + 4, 42, axis);
  y_axis(o, f, t, axis == PaperAxis::right ? "ours: " + c.y_label : c.y_label);
  if (axis == PaperAxis::right) {
    paper_y_axis(o, fp, tp, c.paper_y_label.empty() ? "paper (EDEM)" : c.paper_y_label);
  }
  x_baseline(o, f);
  double x = f.left + kPad + (plot_w - 2 * kPad - groups_width(c)) / 2;
  for (const BarGroup& g : c.groups) {
    const double start = x;
    for (const Bar& b : g.bars) {
      one_bar(o, f, fp, b, x);
      x += kBarWidth + kBarGap;
    }
    const double mid = (start + x - kBarGap) / 2;
    fmt::format_to(o,
                   "<text class=\"group-label\" x=\"{:.1f}\" y=\"{:.1f}\" "
                   "text-anchor=\"middle\">{}</text>\n",
                   mid, f.bottom() + 34, html_escape(g.label));
    x += kGroupGap - kBarGap;
  }
  s += "</svg>\n";
  return s;
}

namespace {

// ------------------------------------------------------------------------------------------
// Line charts

constexpr std::size_t kMaxPoints = 1200;  // per line: a 600 px wide plot shows no more

void line_ranges(const LineChart& c, Frame& f) {
  double x_lo = std::numeric_limits<double>::infinity();
  double x_hi = -x_lo;
  double y_lo = 0.0;
  double y_hi = 0.0;
  for (const Series& s : c.series) {
    for (const double v : s.x) {
      if (std::isfinite(v)) {
        x_lo = std::min(x_lo, v);
        x_hi = std::max(x_hi, v);
      }
    }
    for (const double v : s.y) {
      if (std::isfinite(v)) {
        y_lo = std::min(y_lo, v);
        y_hi = std::max(y_hi, v);
      }
    }
  }
  f.x_lo = x_lo;
  f.x_hi = x_hi;
  f.y_lo = y_lo;
  f.y_hi = y_hi * 1.04;
}

void one_series(Out o, const Frame& f, const Series& s) {
  fmt::format_to(o, "<polyline class=\"series\" data-design=\"{}\" stroke=\"{}\"",
                 html_escape(s.design), html_escape(s.color));
  if (!s.dash.empty()) {
    fmt::format_to(o, " stroke-dasharray=\"{}\"", html_escape(s.dash));
  }
  std::string points;
  for (const auto& [x, y] : thin_polyline(s.x, s.y, kMaxPoints)) {
    if (std::isfinite(x) && std::isfinite(y)) {
      fmt::format_to(std::back_inserter(points), "{:.1f},{:.1f} ", f.x(x), f.y(y));
    }
  }
  if (!points.empty()) {
    points.pop_back();
  }
  fmt::format_to(o, " points=\"{}\"><title>{}</title></polyline>\n", points, html_escape(s.label));
}

void line_legend(Out o, const LineChart& c, double x, double y) {
  fmt::format_to(o, "<g class=\"legend\">\n");
  for (const Series& s : c.series) {
    fmt::format_to(o,
                   "<line class=\"legend-line\" x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" "
                   "y2=\"{2:.1f}\" stroke=\"{3}\"{4}/><text x=\"{5:.1f}\" y=\"{6:.1f}\">{7}"
                   "</text>\n",
                   x, x + 22, y, html_escape(s.color),
                   s.dash.empty() ? "" : " stroke-dasharray=\"" + html_escape(s.dash) + "\"",
                   x + 28, y + 4, html_escape(s.label));
    y += 18;
  }
  fmt::format_to(o, "</g>\n");
}

}  // namespace

std::string render_line_chart(const LineChart& c) {
  Frame f{70.0, 36.0, 520.0, 220.0};
  line_ranges(c, f);
  const Ticks tx = nice_ticks(f.x_lo, f.x_hi, 6);
  const Ticks ty = nice_ticks(f.y_lo, f.y_hi, 5);
  f.x_lo = tx.lo;
  f.x_hi = tx.hi;
  f.y_lo = ty.lo;
  f.y_hi = ty.hi;
  const double legend_h = 18.0 * static_cast<double>(c.series.size()) + 40.0;
  const double height = std::max(f.bottom() + 50, legend_h);
  std::string s;
  Out o(s);
  svg_open(o, "line-chart", c.id, c.title, f.left + f.width + 190, height);
  y_axis(o, f, ty, c.y_label);
  x_axis(o, f, tx, c.x_label);
  x_baseline(o, f);
  for (const Series& series : c.series) {
    one_series(o, f, series);
  }
  line_legend(o, c, f.left + f.width + 16, f.top + 8);
  s += "</svg>\n";
  return s;
}

}  // namespace clod::study
