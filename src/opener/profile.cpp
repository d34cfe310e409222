#include "opener/profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/error.hpp"

namespace clod::opener {
namespace {

[[noreturn]] void option_error(const std::string& key, const std::string& message) {
  throw InputError(SourceLocation{}, key, message);
}

double orient2d(const ProfilePoint& a, const ProfilePoint& b, const ProfilePoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

int sign_with(double v, double eps) { return v > eps ? 1 : (v < -eps ? -1 : 0); }

bool on_segment(const ProfilePoint& p, const ProfilePoint& a, const ProfilePoint& b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Closed segments [a, b] and [c, d] have a common point (orientation test with tolerance eps).
bool segments_meet(const ProfilePoint& a, const ProfilePoint& b, const ProfilePoint& c,
                   const ProfilePoint& d, double eps) {
  const int o1 = sign_with(orient2d(a, b, c), eps), o2 = sign_with(orient2d(a, b, d), eps);
  const int o3 = sign_with(orient2d(c, d, a), eps), o4 = sign_with(orient2d(c, d, b), eps);
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    return true;
  }
  return (o1 == 0 && on_segment(c, a, b)) || (o2 == 0 && on_segment(d, a, b)) ||
         (o3 == 0 && on_segment(a, c, d)) || (o4 == 0 && on_segment(b, c, d));
}

void push_point(std::vector<ProfilePoint>& pts, double x, double y) {
  if (!pts.empty() && std::fabs(pts.back().x - x) <= 1e-12 * (1.0 + std::fabs(x)) &&
      std::fabs(pts.back().y - y) <= 1e-12 * (1.0 + std::fabs(y))) {
    return;
  }
  pts.push_back({x, y});
}

}  // namespace

double Profile::length() const {
  return points.size() < 2 ? 0.0 : points.back().x - points.front().x;
}

double Profile::height() const {
  if (points.empty()) {
    return 0.0;
  }
  const auto [lo, hi] =
      std::minmax_element(points.begin(), points.end(),
                          [](const ProfilePoint& a, const ProfilePoint& b) { return a.y < b.y; });
  return hi->y - lo->y;
}

std::vector<std::pair<double, double>> Profile::segment_ranges() const {
  std::vector<std::pair<double, double>> out;
  if (points.size() < 2) {
    return out;
  }
  std::vector<double> cuts{points.front().x};
  for (double m : marks) {
    if (m > points.front().x && m < points.back().x) {
      cuts.push_back(m);
    }
  }
  cuts.push_back(points.back().x);
  std::sort(cuts.begin() + 1, cuts.end() - 1);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] > cuts[i]) {
      out.emplace_back(cuts[i], cuts[i + 1]);
    }
  }
  return out;
}

void ToothRowOverrides::apply(ToothRowParams& p) const {
  if (teeth) {
    p.teeth = *teeth;
  }
  if (height) {
    p.height = *height;
  }
  if (pitch) {
    p.pitch = *pitch;
  }
  if (land) {
    p.land = *land;
  }
  if (margin) {
    p.margin = *margin;
  }
  if (crest) {
    p.crest = *crest;
  }
  if (flank) {
    p.flank = *flank;
  }
  if (samples_per_tooth) {
    p.samples_per_tooth = *samples_per_tooth;
  }
}

std::vector<std::string> builtin_profile_names() { return {"original", "no1", "no2", "no3"}; }

bool is_builtin_profile(const std::string& name) {
  const auto names = builtin_profile_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

ToothRowParams builtin_params(const std::string& name) {
  // Our reading (the paper prints no coordinates): depths at 1000x of 8, 12 and 4 mm, lengths of
  // 56-60 um so that about 20 copies fit round a 355.6 mm disk at 1000x.
  ToothRowParams p;
  if (name == "original") {
    p.teeth = 0, p.height = 0.0, p.pitch = 0.0, p.land = 0.0, p.margin = 28.0;
  } else if (name == "no1") {
    p.teeth = 3, p.height = 8.0, p.pitch = 16.0, p.land = 4.0, p.margin = 6.0;
  } else if (name == "no2") {
    p.teeth = 2, p.height = 12.0, p.pitch = 26.0, p.land = 4.0, p.margin = 6.0;
  } else if (name == "no3") {
    p.teeth = 5, p.height = 4.0, p.pitch = 12.0, p.land = 0.0, p.margin = 0.0;
  } else {
    option_error("--profile", fmt::format("unknown profile '{}' (built in: original, no1, no2, "
                                          "no3; or the path of a profile CSV)",
                                          name));
  }
  return p;
}

std::string builtin_description(const std::string& name) {
  if (name == "original") {
    return "plain rim, no teeth (the control)";
  }
  if (name == "no1") {
    return "anterior segment: three raised teeth";
  }
  if (name == "no2") {
    return "middle segment: two raised teeth";
  }
  if (name == "no3") {
    return "caudal segment: wavy line";
  }
  return "";
}

Profile make_tooth_row(const std::string& name, const std::string& description,
                       const ToothRowParams& p) {
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (p.teeth < 0 || p.teeth > 10000) {
    option_error("--teeth", "must be between 0 and 10000");
  }
  if (!finite_nonneg(p.margin)) {
    option_error("--margin", "must be >= 0 um");
  }
  if (p.teeth > 0) {
    if (!(std::isfinite(p.height) && p.height > 0.0)) {
      option_error("--tooth-height", "must be > 0 um");
    }
    if (!finite_nonneg(p.land)) {
      option_error("--land", "must be >= 0 um");
    }
    if (!(std::isfinite(p.pitch) && p.pitch > p.land)) {
      option_error("--pitch", fmt::format("must exceed the land ({} um): a tooth is pitch - land "
                                          "wide",
                                          p.land));
    }
    if (!(p.crest > 0.0 && p.crest < 1.0)) {
      option_error("--crest", "must lie strictly in (0, 1)");
    }
    if (p.samples_per_tooth < 2 || p.samples_per_tooth > 100000) {
      option_error("--samples-per-tooth", "must be between 2 and 100000");
    }
  }
  const double length = p.teeth > 0 ? 2.0 * p.margin + p.teeth * p.pitch - p.land : 2.0 * p.margin;
  if (!(length > 0.0)) {
    option_error("--margin", "a profile without teeth needs a margin > 0 um");
  }

  Profile prof;
  prof.name = name;
  prof.description = description;
  std::vector<ProfilePoint>& pts = prof.points;
  push_point(pts, 0.0, 0.0);
  const double width = p.pitch - p.land;
  const int rise = std::clamp(static_cast<int>(std::lround(p.samples_per_tooth * p.crest)), 1,
                              p.samples_per_tooth - 1);
  const int fall = p.samples_per_tooth - rise;
  auto shape = [&](double s) {  // 0 at the root, 1 at the crest
    return p.flank == FlankShape::cosine ? 0.5 * (1.0 - std::cos(std::numbers::pi * s)) : s;
  };
  for (int t = 0; t < p.teeth; ++t) {
    const double start = p.margin + t * p.pitch;
    const double crest_x = start + p.crest * width;
    push_point(pts, start, 0.0);
    for (int j = 1; j <= rise; ++j) {
      const double s = static_cast<double>(j) / rise;
      push_point(pts, start + s * (crest_x - start), p.height * shape(s));
    }
    for (int j = 1; j <= fall; ++j) {
      const double s = static_cast<double>(j) / fall;
      // The crest is a sample (j = rise above), so the highest point is a vertex of the polyline.
      push_point(pts, crest_x + s * (start + width - crest_x), p.height * shape(1.0 - s));
    }
  }
  push_point(pts, length, 0.0);
  prof.source_lines.assign(pts.size(), 0);
  return prof;
}

Profile builtin_profile(const std::string& name, const ToothRowOverrides& overrides) {
  ToothRowParams p = builtin_params(name);
  overrides.apply(p);
  return make_tooth_row(name, builtin_description(name), p);
}

std::optional<std::pair<std::size_t, std::size_t>> find_self_crossing(
    const std::vector<ProfilePoint>& pts) {
  if (pts.size() < 3) {
    return std::nullopt;
  }
  const std::size_t n = pts.size() - 1;  // segments
  double scale = 0.0;
  for (const ProfilePoint& p : pts) {
    scale = std::max({scale, std::fabs(p.x), std::fabs(p.y)});
  }
  const double eps = 1e-12 * std::max(scale * scale, 1e-300);
  // Sweep over x: segments sorted by their left end, each compared with those that start before
  // it ends.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto xmin = [&](std::size_t i) { return std::min(pts[i].x, pts[i + 1].x); };
  auto xmax = [&](std::size_t i) { return std::max(pts[i].x, pts[i + 1].x); };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return xmin(a) < xmin(b); });
  for (std::size_t u = 0; u < n; ++u) {
    const std::size_t i = order[u];
    for (std::size_t w = u + 1; w < n && xmin(order[w]) <= xmax(i); ++w) {
      const std::size_t j = order[w];
      const std::size_t lo = std::min(i, j), hi = std::max(i, j);
      const ProfilePoint &a = pts[lo], &b = pts[lo + 1], &c = pts[hi], &d = pts[hi + 1];
      if (hi == lo + 1) {
        // Neighbours share b == c; they are wrong only if they fold back onto each other.
        const bool collinear = sign_with(orient2d(a, b, d), eps) == 0;
        const double along = (b.x - a.x) * (d.x - b.x) + (b.y - a.y) * (d.y - b.y);
        if (collinear && along < 0.0) {
          return std::make_pair(lo, hi);
        }
        continue;
      }
      if (segments_meet(a, b, c, d, eps)) {
        return std::make_pair(lo, hi);
      }
    }
  }
  return std::nullopt;
}

void validate_profile(const Profile& profile, const std::string& source) {
  const auto& pts = profile.points;
  auto line_of = [&](std::size_t i) {
    return i < profile.source_lines.size() ? profile.source_lines[i] : 0;
  };
  if (pts.empty()) {
    throw InputError(SourceLocation{source, 0, 0}, "", "the profile has no points");
  }
  if (pts.size() < 2) {
    throw InputError(SourceLocation{source, line_of(0), 0}, "",
                     "the profile has a single point; a polyline needs at least two");
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y)) {
      throw InputError(SourceLocation{source, line_of(i), 0}, "", "non-finite coordinate");
    }
    if (i > 0 && pts[i].x == pts[i - 1].x && pts[i].y == pts[i - 1].y) {
      throw InputError(SourceLocation{source, line_of(i), 0}, "",
                       fmt::format("point {} repeats the previous point", i + 1));
    }
  }
  if (const auto hit = find_self_crossing(pts)) {
    const auto [i, j] = *hit;
    const int li = line_of(i), lj = line_of(j);
    const std::string where =
        li > 0 ? fmt::format("the segment from line {} crosses the segment from line {}", li, lj)
               : fmt::format("segment {} crosses segment {}", i + 1, j + 1);
    throw InputError(SourceLocation{source, lj, 0}, "",
                     "the profile polyline crosses itself: " + where);
  }
}

bool is_x_monotone(const Profile& profile) {
  const auto& pts = profile.points;
  if (pts.size() < 2 || !(pts.back().x > pts.front().x)) {
    return false;
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].x < pts[i - 1].x) {
      return false;
    }
  }
  return true;
}

std::vector<Profile> cut_profile(const Profile& profile,
                                 const std::vector<std::pair<double, double>>& ranges) {
  const auto& pts = profile.points;
  if (!is_x_monotone(profile)) {
    option_error("--segment", "cutting at x ranges needs a profile whose x never decreases");
  }
  // Height at x on the first segment that spans x with a non-zero width.
  auto point_at = [&](double x) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const ProfilePoint &p = pts[i], &q = pts[i + 1];
      if (q.x > p.x && p.x <= x && x <= q.x) {
        return ProfilePoint{x, p.y + (x - p.x) / (q.x - p.x) * (q.y - p.y)};
      }
    }
    return x <= pts.front().x ? pts.front() : pts.back();
  };
  std::vector<Profile> out;
  int k = 0;
  for (const auto& [a, b] : ranges) {
    ++k;
    if (!(a < b) || a < pts.front().x || b > pts.back().x) {
      option_error("--segment", fmt::format("range {}:{} um must satisfy {} <= a < b <= {}", a, b,
                                            pts.front().x, pts.back().x));
    }
    Profile seg;
    seg.name = fmt::format("{}_seg{}", profile.name, k);
    seg.description = fmt::format("{}, x from {} to {} um", profile.name, a, b);
    seg.points.push_back(point_at(a));
    for (const ProfilePoint& p : pts) {
      if (p.x > a && p.x < b) {
        seg.points.push_back(p);
      }
    }
    seg.points.push_back(point_at(b));
    seg.source_lines.assign(seg.points.size(), 0);
    out.push_back(std::move(seg));
  }
  return out;
}

Profile mirrored(const Profile& profile) {
  Profile m = profile;
  if (profile.points.empty()) {
    return m;
  }
  const double s = profile.points.front().x + profile.points.back().x;
  std::reverse(m.points.begin(), m.points.end());
  std::reverse(m.source_lines.begin(), m.source_lines.end());
  for (ProfilePoint& p : m.points) {
    p.x = s - p.x;
  }
  for (double& x : m.marks) {
    x = s - x;
  }
  std::sort(m.marks.begin(), m.marks.end());
  return m;
}

std::string flank_name(FlankShape f) { return f == FlankShape::cosine ? "cosine" : "triangle"; }

FlankShape parse_flank(const std::string& text) {
  if (text == "cosine") {
    return FlankShape::cosine;
  }
  if (text == "triangle") {
    return FlankShape::triangle;
  }
  option_error("--flank", fmt::format("'{}' is not a flank shape (cosine, triangle)", text));
}

}  // namespace clod::opener
