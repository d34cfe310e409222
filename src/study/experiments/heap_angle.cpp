#include "study/experiments/heap_angle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

namespace clod::study {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// A profile: bin index -> the highest sphere in the bin: its distance from the axis and its top
/// above the plate (m). The grain itself is the surface point, not the bin's centre: a bin's
/// highest grain can lie anywhere in it.
using Profile = std::map<int, std::pair<double, double>>;

void raise(Profile& p, double width, double distance, double top) {
  const auto [it, added] = p.emplace(static_cast<int>(distance / width), std::pair{distance, top});
  if (!added && top > it->second.second) {
    it->second = {distance, top};
  }
}

/// Least squares of the flank points of a profile, h against the distance s from the axis.
FlankFit fit_flank(const Profile& p, double lo, double hi) {
  std::vector<double> s, h;
  for (const auto& [bin, point] : p) {
    if (point.second >= lo && point.second <= hi) {
      s.push_back(point.first);
      h.push_back(point.second);
    }
  }
  FlankFit f;
  f.points = static_cast<int>(s.size());
  if (f.points < 3) {
    f.angle = f.slope = f.r_squared = kNan;
    return f;
  }
  const double n = static_cast<double>(s.size());
  double ms = 0, mh = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    ms += s[k] / n;
    mh += h[k] / n;
  }
  double sss = 0, ssh = 0, shh = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    sss += (s[k] - ms) * (s[k] - ms);
    ssh += (s[k] - ms) * (h[k] - mh);
    shh += (h[k] - mh) * (h[k] - mh);
  }
  f.slope = sss > 0 ? ssh / sss : kNan;
  f.r_squared = sss > 0 && shh > 0 ? ssh * ssh / (sss * shh) : kNan;
  f.angle = std::atan(-f.slope) * 180.0 / std::numbers::pi;
  return f;
}

}  // namespace

HeapAngle measure_heap_angle(const std::vector<Vec3>& centers, const std::vector<double>& radii,
                             const HeapAngleOptions& o) {
  if (centers.size() != radii.size()) {
    throw std::invalid_argument("measure_heap_angle: as many radii as centres");
  }
  if (o.sectors < 1 || !(o.bin_width > 0) || !(o.lower_fraction >= 0) ||
      !(o.upper_fraction > o.lower_fraction) || !(o.upper_fraction <= 1) ||
      !(o.section_half_width > 0)) {
    throw std::invalid_argument("measure_heap_angle: bad options");
  }
  const auto n = static_cast<std::size_t>(o.sectors);
  std::vector<Profile> sector(n);
  Profile left, right;
  HeapAngle a;
  for (std::size_t k = 0; k < centers.size(); ++k) {
    const Vec3& c = centers[k];
    const double top = c.z + radii[k] - o.base_z;
    if (c.z < o.base_z) {
      continue;
    }
    a.height = std::max(a.height, top);
    const double dx = c.x - o.axis_x, dy = c.y - o.axis_y;
    const double rho = std::hypot(dx, dy);
    double phi = std::atan2(dy, dx);
    if (phi < 0) {
      phi += 2.0 * std::numbers::pi;
    }
    const auto s = std::min(
        n - 1, static_cast<std::size_t>(phi / (2.0 * std::numbers::pi) * static_cast<double>(n)));
    raise(sector[s], o.bin_width, rho, top);
    if (std::abs(dy) <= o.section_half_width) {
      raise(dx < 0 ? left : right, o.bin_width, std::abs(dx), top);
    }
  }
  const double lo = o.lower_fraction * a.height, hi = o.upper_fraction * a.height;
  std::vector<double> fitted;
  for (const Profile& p : sector) {
    a.sector.push_back(fit_flank(p, lo, hi));
    if (std::isfinite(a.sector.back().angle)) {
      fitted.push_back(a.sector.back().angle);
    }
  }
  a.fitted_sectors = static_cast<int>(fitted.size());
  const double m = static_cast<double>(fitted.size());
  double mean = 0.0, ss = 0.0;
  for (const double v : fitted) {
    mean += v / m;
  }
  for (const double v : fitted) {
    ss += (v - mean) * (v - mean);
  }
  a.mean = m > 0 ? mean : kNan;
  a.sd = m > 1 ? std::sqrt(ss / (m - 1)) : kNan;
  // Both sides as distances from the axis: the left flank falls away from it too.
  a.left = fit_flank(left, lo, hi);
  a.right = fit_flank(right, lo, hi);
  a.section_mean = 0.5 * (a.left.angle + a.right.angle);
  return a;
}

}  // namespace clod::study
