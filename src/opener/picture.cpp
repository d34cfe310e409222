#include "opener/picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/error.hpp"

namespace clod::opener {
namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) {
    return "";
  }
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string hex(const Rgb& c) { return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b); }

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out.push_back(c);
    }
  }
  return out;
}

cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

constexpr int kShift = 4;  // OpenCV sub-pixel bits: coordinates are drawn at 1/16 px
cv::Point fixed(const Point2& p) {
  return {static_cast<int>(std::lround(p.u * (1 << kShift))),
          static_cast<int>(std::lround(p.v * (1 << kShift)))};
}

/// Splits a polyline into dashes of 8 px with gaps of 5 px.
std::vector<std::vector<Point2>> dashes(const std::vector<Point2>& pts, bool closed) {
  std::vector<std::vector<Point2>> out;
  std::vector<Point2> path = pts;
  if (closed && !pts.empty()) {
    path.push_back(pts.front());
  }
  const double on = 8.0, period = 13.0;
  double phase = 0.0;
  std::vector<Point2> cur;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Point2 a = path[i], b = path[i + 1];
    const double len = std::hypot(b.u - a.u, b.v - a.v);
    double s = 0.0;
    while (s < len) {
      const bool drawing = phase < on;
      const double step = std::min(len - s, drawing ? on - phase : period - phase);
      const Point2 p{a.u + (b.u - a.u) * s / len, a.v + (b.v - a.v) * s / len};
      const Point2 q{a.u + (b.u - a.u) * (s + step) / len, a.v + (b.v - a.v) * (s + step) / len};
      if (drawing) {
        if (cur.empty()) {
          cur.push_back(p);
        }
        cur.push_back(q);
      }
      s += step;
      phase += step;
      if (phase >= period - 1e-12) {
        phase = 0.0;
      }
      if (drawing && phase >= on && !cur.empty()) {
        out.push_back(std::move(cur)), cur.clear();
      }
    }
  }
  if (cur.size() > 1) {
    out.push_back(std::move(cur));
  }
  return out;
}

void draw_png(const Drawing& d, const std::string& path) {
  cv::Mat img(d.height, d.width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const auto& shape : d.shapes) {
    if (const auto* p = std::get_if<PathShape>(&shape)) {
      std::vector<cv::Point> pts;
      for (const Point2& q : p->points) {
        pts.push_back(fixed(q));
      }
      if (p->fill && pts.size() >= 3) {
        const std::vector<std::vector<cv::Point>> polys{pts};
        cv::fillPoly(img, polys, bgr(*p->fill), cv::LINE_AA, kShift);
      }
      if (p->stroke) {
        const int w = std::max(1, static_cast<int>(std::lround(p->stroke->width)));
        std::vector<std::vector<cv::Point>> lines;
        if (p->stroke->dashed) {
          for (const auto& dash : dashes(p->points, p->closed)) {
            lines.emplace_back();
            for (const Point2& q : dash) {
              lines.back().push_back(fixed(q));
            }
          }
        } else {
          lines.push_back(pts);
        }
        cv::polylines(img, lines, p->closed && !p->stroke->dashed, bgr(p->stroke->color), w,
                      cv::LINE_AA, kShift);
      }
    } else {
      const auto& t = std::get<TextShape>(shape);
      const double scale = t.size / 22.0;  // Hershey simplex capitals are about 22 px at scale 1
      int base = 0;
      const cv::Size sz = cv::getTextSize(t.text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
      const double x = t.centered ? t.at.u - 0.5 * sz.width : t.at.u;
      cv::putText(img, t.text, cv::Point(static_cast<int>(x), static_cast<int>(t.at.v)),
                  cv::FONT_HERSHEY_SIMPLEX, scale, bgr(t.color), 1, cv::LINE_AA);
    }
  }
  if (!cv::imwrite(path, img)) {
    throw std::runtime_error("cannot write " + path);
  }
}

/// Maps world coordinates into a pixel box (y up in the world, down on screen).
struct Frame {
  double left = 0, top = 0, sx = 1, sy = 1, x0 = 0, y1 = 0;
  Point2 operator()(double x, double y) const {
    return {left + (x - x0) * sx, top + (y1 - y) * sy};
  }
};

/// Equal scales on both axes, the world box centred in the pixel box, y stretched `exaggerate`
/// times (1: true shape).
Frame fit(double x0, double x1, double y0, double y1, double left, double top, double w, double h,
          double exaggerate = 1.0) {
  Frame f;
  f.sx = std::min(w / std::max(x1 - x0, 1e-300), h / std::max((y1 - y0) * exaggerate, 1e-300));
  f.sy = f.sx * exaggerate;
  f.left = left + 0.5 * (w - (x1 - x0) * f.sx);
  f.top = top + 0.5 * (h - (y1 - y0) * f.sy);
  f.x0 = x0, f.y1 = y1;
  return f;
}

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `n` ticks over `span`.
double nice_step(double span, int n) {
  const double raw = span / n, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) {
      return m * p;
    }
  }
  return 10.0 * p;
}

const Rgb kInk{30, 30, 30}, kSteel{190, 196, 204}, kBlue{31, 90, 170}, kRed{200, 40, 40},
    kGrey{120, 120, 120}, kWhite{255, 255, 255};

PathShape line(std::vector<Point2> pts, Stroke s, bool closed = false) {
  return {std::move(pts), closed, std::nullopt, s};
}

TextShape text(double u, double v, std::string s, double size = 14.0, bool centered = false) {
  return {{u, v}, std::move(s), size, kInk, centered};
}

}  // namespace

std::string to_svg(const Drawing& d) {
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n<rect width=\"100%\" "
      "height=\"100%\" fill=\"#ffffff\"/>\n",
      d.width, d.height);
  for (const auto& shape : d.shapes) {
    if (const auto* p = std::get_if<PathShape>(&shape)) {
      if (p->points.empty()) {
        continue;
      }
      std::string data;
      for (std::size_t i = 0; i < p->points.size(); ++i) {
        data += fmt::format("{}{:.2f} {:.2f}", i == 0 ? "M" : " L", p->points[i].u, p->points[i].v);
      }
      if (p->closed) {
        data += " Z";
      }
      std::string style = p->fill ? fmt::format("fill=\"{}\"", hex(*p->fill)) : "fill=\"none\"";
      if (p->stroke) {
        style += fmt::format(" stroke=\"{}\" stroke-width=\"{:.2f}\" stroke-linejoin=\"round\"",
                             hex(p->stroke->color), p->stroke->width);
        if (p->stroke->dashed) {
          style += " stroke-dasharray=\"8 5\"";
        }
      }
      out += fmt::format("<path d=\"{}\" {}/>\n", data, style);
    } else {
      const auto& t = std::get<TextShape>(shape);
      out += fmt::format(
          "<text x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"sans-serif\" font-size=\"{:.1f}\" "
          "fill=\"{}\"{}>{}</text>\n",
          t.at.u, t.at.v, t.size, hex(t.color), t.centered ? " text-anchor=\"middle\"" : "",
          escape(t.text));
    }
  }
  out += "</svg>\n";
  return out;
}

void check_picture_path(const std::string& path, const std::string& key) {
  const std::string ext = lower_extension(path);
  if (ext != "svg" && ext != "png") {
    throw InputError(SourceLocation{}, key,
                     fmt::format("'{}': a picture must end in .svg or .png", path));
  }
}

void write_picture(const Drawing& drawing, const std::string& path) {
  if (lower_extension(path) == "png") {
    draw_png(drawing, path);
    return;
  }
  std::ofstream out(path, std::ios::trunc);
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
  out << to_svg(drawing);
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
}

Drawing profile_drawing(const Profile& prof, std::optional<double> magnification) {
  Drawing d;
  d.width = 960, d.height = 420;
  if (prof.points.size() < 2) {
    return d;
  }
  double x0 = prof.points.front().x, x1 = x0, y0 = prof.points.front().y, y1 = y0;
  for (const ProfilePoint& p : prof.points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double pad = 0.08 * std::max(x1 - x0, y1 - y0);
  const double base = y0 - std::max(pad, 0.25 * (x1 - x0) * 0.05);  // bottom of the jaw strip
  const Frame f = fit(x0, x1, base, y1 + pad, 70, 100, d.width - 110, d.height - 180);
  // The jaw as a filled strip under the polyline.
  PathShape jaw;
  for (const ProfilePoint& p : prof.points) {
    jaw.points.push_back(f(p.x, p.y));
  }
  jaw.points.push_back(f(prof.points.back().x, base));
  jaw.points.push_back(f(prof.points.front().x, base));
  jaw.closed = true;
  jaw.fill = kSteel;
  d.shapes.push_back(jaw);
  std::vector<Point2> edge;
  for (const ProfilePoint& p : prof.points) {
    edge.push_back(f(p.x, p.y));
  }
  d.shapes.push_back(line(edge, {kBlue, 2.0, false}));
  for (double m : prof.marks) {
    d.shapes.push_back(line({f(m, base), f(m, y1 + pad)}, {kRed, 1.5, true}));
  }
  // x axis with ticks in um.
  const double axis_v = f(x0, base).v + 12.0;
  d.shapes.push_back(line({{f(x0, base).u, axis_v}, {f(x1, base).u, axis_v}}, {kInk, 1.0, false}));
  const double step = nice_step(x1 - x0, 8);
  for (double x = std::ceil(x0 / step) * step; x <= x1 + 1e-9 * step; x += step) {
    const double u = f(x, base).u;
    d.shapes.push_back(line({{u, axis_v}, {u, axis_v + 6}}, {kInk, 1.0, false}));
    d.shapes.push_back(text(u, axis_v + 22, fmt::format("{:g}", x), 13, true));
  }
  d.shapes.push_back(text(f(x1, base).u - 40, axis_v + 42, "x (um)", 13));
  d.shapes.push_back(text(20, 32, fmt::format("profile {}: {}", prof.name, prof.description), 18));
  std::string info = fmt::format("length {:g} um, height {:g} um, {} points, {} segment(s)",
                                 prof.length(), prof.height(), prof.points.size(),
                                 std::max<std::size_t>(1, prof.segment_ranges().size()));
  if (magnification) {
    d.shapes.push_back(text(
        20, 80,
        fmt::format("at {:g}x: {:.2f} mm deep, {:.1f} mm long", *magnification,
                    prof.height() * *magnification * 1e-3, prof.length() * *magnification * 1e-3),
        14));
  }
  d.shapes.push_back(text(20, 56, info, 14));
  return d;
}

Drawing opener_drawing(const DiskOpener& op, const DiskParams& p) {
  Drawing d;
  d.width = 1280, d.height = 640;
  const double R = 0.5 * p.diameter, rh = 0.5 * p.hub_diameter;
  // Left: the face of the disk (x right, z up), millimetres.
  const Frame f = fit(-R * 1e3, R * 1e3, -R * 1e3, R * 1e3, 30, 70, 540, 540);
  auto at = [&](double theta, double r) {
    return f(r * std::sin(theta) * 1e3, r * std::cos(theta) * 1e3);
  };
  auto circle = [&](double r) {
    std::vector<Point2> c;
    c.reserve(720);
    for (int i = 0; i < 720; ++i) {
      c.push_back(at(i * 2.0 * std::numbers::pi / 720, r));
    }
    return c;
  };
  PathShape disk;
  for (const auto& q : op.rim) {
    disk.points.push_back(at(q[0], q[1]));
  }
  disk.closed = true;
  disk.fill = kSteel;
  disk.stroke = Stroke{kInk, 1.0, false};
  d.shapes.push_back(disk);
  d.shapes.push_back(PathShape{circle(rh), true, kWhite, Stroke{kInk, 1.0, false}});
  d.shapes.push_back(line(circle(R), {kRed, 1.0, true}, true));
  if (op.crease_radius < R) {
    d.shapes.push_back(line(circle(op.crease_radius), {kGrey, 1.0, true}, true));
  }

  // Right: one copy unrolled, arc length on the nominal circle (mm) against r - R (mm).
  const double copy = op.copy_length * 1e3, depth = std::max(op.tooth_depth, 1e-3) * 1e3;
  const double bottom = -std::max(1.6 * depth, 1.3 * (R - op.crease_radius) * 1e3);
  // A shallow rim over a long copy is drawn with its radial scale stretched by 2, 5, 10, ... so
  // that it fills half the panel at least (said in the caption).
  const double span_x = 1.5 * copy, span_y = 0.25 * depth - bottom;
  double exaggerate = 1.0;
  for (double k : {2.0, 5.0, 10.0, 20.0, 50.0}) {
    if (span_y * exaggerate * 550.0 / span_x < 0.5 * 420.0) {
      exaggerate = k;
    }
  }
  const Frame g =
      fit(-0.25 * copy, 1.25 * copy, bottom, 0.25 * depth, 610, 90, 550, 420, exaggerate);
  PathShape rim;
  std::vector<Point2> edge;
  // The end of the turn (shifted back by one turn) and then its start, in order of angle.
  for (int turn : {-1, 0}) {
    for (const auto& q : op.rim) {
      const double s = (q[0] + turn * 2.0 * std::numbers::pi) * R * 1e3;
      const bool keep = turn < 0 ? (s >= -0.25 * copy && s < 0.0) : (s >= 0.0 && s <= 1.25 * copy);
      if (keep) {
        edge.push_back(g(s, (q[1] - R) * 1e3));
      }
    }
  }
  rim.points = edge;
  if (!edge.empty()) {
    rim.points.push_back({edge.back().u, g(0, bottom).v});
    rim.points.push_back({edge.front().u, g(0, bottom).v});
  }
  rim.closed = true;
  rim.fill = kSteel;
  d.shapes.push_back(rim);
  d.shapes.push_back(line(edge, {kBlue, 2.0, false}));
  d.shapes.push_back(line({g(-0.25 * copy, 0), g(1.25 * copy, 0)}, {kRed, 1.0, true}));
  const double crease = (op.crease_radius - R) * 1e3;
  if (op.crease_radius < R) {
    d.shapes.push_back(line({g(-0.25 * copy, crease), g(1.25 * copy, crease)}, {kGrey, 1.0, true}));
    d.shapes.push_back(text(g(1.25 * copy, crease).u + 6, g(0, crease).v + 4, "bevel crease", 12));
  }
  d.shapes.push_back(text(g(1.25 * copy, 0).u + 6, g(0, 0).v + 4, "nominal rim", 12));
  for (double s : {0.0, copy}) {
    d.shapes.push_back(line({g(s, 0.25 * depth), g(s, bottom)}, {kGrey, 1.0, true}));
  }
  d.shapes.push_back(
      text(g(0.5 * copy, bottom).u, g(0, bottom).v + 24,
           fmt::format(
               "one copy: {:.2f} mm of arc (stretch {:.4f}){}", copy, op.stretch,
               exaggerate > 1.0 ? fmt::format(", radial scale x{:g}", exaggerate) : std::string()),
           13, true));
  d.shapes.push_back(text(20, 32,
                          fmt::format("opener: profile {} at {:g}x, {} copies round the rim",
                                      op.profile_name, p.magnification, op.repeats),
                          18));
  d.shapes.push_back(
      text(20, 56,
           fmt::format("D {:.1f} mm, t {:.1f} mm, bevel {:.1f} mm to {:.2f} mm edge, "
                       "hub {:.1f} mm; teeth {:.2f} mm deep",
                       p.diameter * 1e3, p.thickness * 1e3, p.bevel_width * 1e3,
                       p.edge_thickness * 1e3, p.hub_diameter * 1e3, op.tooth_depth * 1e3),
           14));
  return d;
}

}  // namespace clod::opener
