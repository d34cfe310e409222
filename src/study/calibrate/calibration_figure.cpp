// calibration.svg (docs/calibration.md): each target's response against the first parameter.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "study/calibrate/calibrate_runs.hpp"
#include "study/chart/svg_chart.hpp"
#include "study/sweep/sweep_state.hpp"

namespace clod::study {

namespace {

constexpr double kW = 560, kH = 320, kLeft = 70, kRight = 20, kTop = 34, kBottom = 48;

/// One panel: every run a dot, the target a line in its band (shaded), the estimate a ring.
std::string panel(const CalibrationPlan& plan, const Evaluator& ev, std::size_t k, double y0,
                  const std::vector<double>& estimate) {
  const CalibrationTarget& t = plan.targets[k];
  const CalibrationParameter& p = plan.parameters[0];
  double lo = t.value - t.tolerance, hi = t.value + t.tolerance;
  for (const PointResult& r : ev.history()) {
    for (const double v : r.values[k]) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  const Ticks xt = nice_ticks(p.min, p.max), yt = nice_ticks(lo, hi);
  const double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  auto sx = [&](double x) { return kLeft + (x - xt.lo) / (xt.hi - xt.lo) * pw; };
  auto sy = [&](double y) { return y0 + kTop + ph - (y - yt.lo) / (yt.hi - yt.lo) * ph; };
  std::string s =
      fmt::format("<text class=\"title\" x=\"{}\" y=\"{}\" font-size=\"14\">{} against {}</text>\n",
                  kLeft, y0 + 20, html_escape(t.response), html_escape(p.key));
  const double b0 = sy(std::min(yt.hi, t.value + t.tolerance));
  const double b1 = sy(std::max(yt.lo, t.value - t.tolerance));
  s += fmt::format(
      "<rect class=\"target-band\" x=\"{}\" y=\"{:.2f}\" width=\"{}\" height=\"{:.2f}\" "
      "fill=\"#2ca02c\" fill-opacity=\"0.15\"/>\n",
      kLeft, b0, pw, std::max(0.5, b1 - b0));
  s += fmt::format(
      "<line class=\"target\" x1=\"{}\" x2=\"{}\" y1=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#2ca02c\" "
      "stroke-dasharray=\"6 3\"/>\n",
      kLeft, kLeft + pw, sy(t.value), sy(t.value));
  for (const double v : xt.values) {
    s += fmt::format(
        "<text x=\"{:.2f}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{}</text>\n", sx(v),
        y0 + kTop + ph + 16, tick_label(v, xt.step));
  }
  for (const double v : yt.values) {
    s += fmt::format("<text x=\"{}\" y=\"{:.2f}\" font-size=\"11\" text-anchor=\"end\">{}</text>\n",
                     kLeft - 6, sy(v) + 4, tick_label(v, yt.step));
  }
  s += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", kLeft,
      y0 + kTop, pw, ph);
  for (const PointResult& r : ev.history()) {
    for (const double v : r.values[k]) {
      s += fmt::format(
          "<circle class=\"run\" data-stage=\"{}\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" "
          "fill=\"#1f77b4\"/>\n",
          html_escape(r.stage), sx(r.x[0]), sy(v));
    }
  }
  if (!estimate.empty()) {
    s += fmt::format(
        "<line class=\"estimate\" x1=\"{0:.2f}\" x2=\"{0:.2f}\" y1=\"{1}\" y2=\"{2}\" "
        "stroke=\"#d62728\"/>\n",
        sx(estimate[0]), y0 + kTop, y0 + kTop + ph);
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\">{}</text>\n",
                   kLeft + pw / 2, y0 + kH - 8, html_escape(p.key));
  return s;
}

}  // namespace

void write_calibration_figure(const CalibrationPlan& plan, const Evaluator& ev,
                              const std::vector<double>& estimate) {
  const double h = kH * static_cast<double>(plan.targets.size());
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart calibration-chart\" "
      "width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"sans-serif\">\n",
      kW, h, kW, h);
  for (std::size_t k = 0; k < plan.targets.size(); ++k) {
    svg += panel(plan, ev, k, kH * static_cast<double>(k), estimate);
  }
  svg += "</svg>\n";
  write_file_atomic(std::filesystem::path(ev.dir()) / "calibration.svg", svg);
}

}  // namespace clod::study
