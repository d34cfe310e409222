#include "opener/disk_opener.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "opener/annulus_mesher.hpp"

namespace clod::opener {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kUm = 1e-6;  // m per um

[[noreturn]] void option_error(const std::string& key, const std::string& message) {
  throw InputError(SourceLocation{}, key, message);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

std::pair<double, double> y_range(const Profile& p) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ProfilePoint& q : p.points) {
    lo = std::min(lo, q.y), hi = std::max(hi, q.y);
  }
  return {lo, hi};
}

double mm(double m) { return m * 1e3; }

}  // namespace

double plain_disk_volume(const DiskParams& p) {
  const double R = 0.5 * p.diameter, rh = 0.5 * p.hub_diameter, t = p.thickness;
  const double w = p.bevel_width, rc = R - w, te = p.edge_thickness;
  const double annulus = std::numbers::pi * (R * R - rh * rh) * t;
  if (w <= 0.0) {
    return annulus;
  }
  return annulus - kTwoPi * (t - te) * w * (0.5 * rc + w / 3.0);
}

double max_magnification(const Profile& profile, const DiskParams& p) {
  const auto [lo, hi] = y_range(profile);
  const double room = 0.5 * p.diameter - 0.5 * p.hub_diameter - p.min_ligament;
  return hi > lo ? room / ((hi - lo) * kUm) : std::numeric_limits<double>::infinity();
}

void validate_disk(const Profile& profile, const DiskParams& p) {
  if (!positive(p.diameter)) {
    option_error("--diameter", "must be > 0 mm");
  }
  if (!positive(p.thickness)) {
    option_error("--thickness", "must be > 0 mm");
  }
  if (!positive(p.hub_diameter) || p.hub_diameter >= p.diameter) {
    option_error("--hub-diameter",
                 fmt::format("must be > 0 and below the diameter ({} mm)", mm(p.diameter)));
  }
  if (!positive(p.edge_thickness) || p.edge_thickness > p.thickness) {
    option_error("--edge-thickness",
                 fmt::format("must be > 0 and at most the thickness ({} mm)", mm(p.thickness)));
  }
  const double R = 0.5 * p.diameter, rh = 0.5 * p.hub_diameter;
  if (!std::isfinite(p.bevel_width) || p.bevel_width < 0.0 || p.bevel_width >= R - rh) {
    option_error("--bevel-width", fmt::format("must be >= 0 and below the radial width of the "
                                              "disk face ({} mm)",
                                              mm(R - rh)));
  }
  if (!std::isfinite(p.min_ligament) || p.min_ligament < 0.0) {
    option_error("--min-ligament", "must be >= 0 mm");
  }
  if (!positive(p.resolution) || p.resolution > 0.05 * R) {
    option_error("--resolution", fmt::format("must be > 0 and at most {} mm", mm(0.05 * R)));
  }
  if (!positive(p.face_size) || p.face_size < p.resolution) {
    option_error("--face-size", "must be at least the resolution");
  }
  if (p.repeats < 0 || p.repeats > 100000) {
    option_error("--repeats", "must be 0 (auto) to 100000");
  }
  if (!positive(p.magnification)) {
    option_error("--magnification", "must be > 0");
  }

  validate_profile(profile, profile.name);
  if (!is_x_monotone(profile)) {
    std::size_t i = 1;
    while (i < profile.points.size() && profile.points[i].x >= profile.points[i - 1].x) {
      ++i;
    }
    option_error("--profile",
                 fmt::format("profile '{}' must run forwards in x (x may stay, for a vertical "
                             "flank, but never decrease: the rim is a function of the angle); it "
                             "goes back at point {}",
                             profile.name, i + 1));
  }
  // Where one copy ends and the next begins, the rim runs radially from the last height to the
  // first; two copies in a row must not cross or fold back there (a vertical end flank followed by
  // a step the other way would make a zero-width spike).
  std::vector<ProfilePoint> two = profile.points;
  for (const ProfilePoint& q : profile.points) {
    const ProfilePoint shifted{q.x + profile.length(), q.y};
    if (shifted.x != two.back().x || shifted.y != two.back().y) {
      two.push_back(shifted);
    }
  }
  if (find_self_crossing(two)) {
    option_error("--profile",
                 fmt::format("copies of profile '{}' would overlap where one ends and the next "
                             "begins (a vertical end flank folding back onto the step to the next "
                             "copy); start or end the profile with a non-vertical segment",
                             profile.name));
  }
  const auto [lo, hi] = y_range(profile);
  const double depth = (hi - lo) * p.magnification * kUm;
  if (R - depth - rh < p.min_ligament) {
    option_error("--magnification",
                 fmt::format("teeth {:.2f} mm deep at {}x would cut past the hub: the deepest "
                             "root at radius {:.2f} mm leaves {:.2f} mm above the {:.2f} mm hub "
                             "hole, at least {:.2f} mm are needed (largest magnification {:.0f})",
                             mm(depth), p.magnification, mm(R - depth), mm(R - depth - rh),
                             mm(2.0 * rh), mm(p.min_ligament), max_magnification(profile, p)));
  }
  const double copy = profile.length() * p.magnification * kUm;
  const double circumference = std::numbers::pi * p.diameter;
  if (p.repeats == 0 && copy > circumference) {
    option_error("--magnification",
                 fmt::format("one copy of the profile is {:.1f} mm long at {}x, longer than the "
                             "circumference ({:.1f} mm); lower the magnification or give --repeats",
                             mm(copy), p.magnification, mm(circumference)));
  }
  const double rim_vertices = circumference / p.resolution +
                              static_cast<double>(profile.points.size()) *
                                  std::max(1.0, p.repeats > 0 ? p.repeats : circumference / copy);
  if (rim_vertices > 2e6) {
    option_error("--resolution", fmt::format("the rim would have {:.0f} vertices; coarsen the "
                                             "resolution or lower the repeats",
                                             rim_vertices));
  }
}

DiskOpener build_disk_opener(const Profile& input, const DiskParams& p) {
  validate_disk(input, p);
  const Profile prof = p.mirror ? mirrored(input) : input;
  const double R = 0.5 * p.diameter, rh = 0.5 * p.hub_diameter, t = p.thickness;
  const double scale = p.magnification * kUm;  // m on the rim per um on the jaw
  const double L = prof.length(), x0 = prof.points.front().x;
  const double y_max = y_range(prof).second;
  const double circumference = kTwoPi * R;
  DiskOpener out;
  out.profile_name = prof.name;
  out.repeats = p.repeats > 0
                    ? p.repeats
                    : std::max(1, static_cast<int>(std::lround(circumference / (L * scale))));
  out.stretch = circumference / (out.repeats * L * scale);
  out.copy_length = circumference / out.repeats;
  const double delta = kTwoPi / out.repeats;

  // One copy as (fraction f of the copy, radius), subdivided so that no rim edge spans more than
  // the resolution along the circumference. The crest (y = y_max) gives r = R exactly.
  std::vector<std::array<double, 2>> local;
  auto fr = [&](const ProfilePoint& q) {
    return std::array<double, 2>{(q.x - x0) / L, R - (y_max - q.y) * scale};
  };
  local.push_back(fr(prof.points.front()));
  for (std::size_t i = 0; i + 1 < prof.points.size(); ++i) {
    const auto a = fr(prof.points[i]), b = fr(prof.points[i + 1]);
    const int k =
        std::max(1, static_cast<int>(std::ceil(R * (b[0] - a[0]) * delta / p.resolution)));
    for (int j = 1; j < k; ++j) {
      const double s = static_cast<double>(j) / k;
      local.push_back({a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])});
    }
    local.push_back(b);
  }
  // The copies; where a copy ends at another height than the next begins, a radial edge.
  const double r_first = local.front()[1], r_last = local.back()[1];
  for (int rep = 0; rep < out.repeats; ++rep) {
    for (std::size_t i = 0; i + 1 < local.size(); ++i) {
      out.rim.push_back({(rep + local[i][0]) * delta, local[i][1]});
    }
    if (r_last != r_first) {
      out.rim.push_back({std::min((rep + 1.0) * delta, kTwoPi), r_last});
    }
  }

  AnnulusInput in;
  in.rim = out.rim;
  in.hub_radius = rh;
  const bool bevel = p.bevel_width > 0.0 && p.edge_thickness < t;
  out.crease_radius = bevel ? R - p.bevel_width : R;
  if (bevel) {
    in.required_levels.push_back(out.crease_radius);
  }
  in.rim_size = p.resolution;
  in.face_size = p.face_size;
  const AnnulusMesh face = mesh_annulus(in);
  out.levels = face.levels;
  out.zipped_pockets = face.zipped_pockets;
  out.ear_clipped_pockets = face.ear_clipped_pockets;

  // Top (+y, chamfered) and bottom (-y, flat) faces share the plane triangulation; the height of
  // the chamfer is linear in r between the crease and the rim, exact at every vertex because the
  // crease is a mesh line.
  const double rc = out.crease_radius;
  auto top_height = [&](double r) {
    if (!bevel || r <= rc) {
      return 0.5 * t;
    }
    return 0.5 * t - (r - rc) / p.bevel_width * (t - p.edge_thickness);
  };
  const auto n = static_cast<std::int32_t>(face.vertices.size());
  TriMesh& mesh = out.mesh;
  mesh.vertices.reserve(2 * face.vertices.size());
  for (const AnnulusVertex& v : face.vertices) {
    mesh.vertices.push_back({v.v, top_height(v.r), v.u});
  }
  for (const AnnulusVertex& v : face.vertices) {
    mesh.vertices.push_back({v.v, -0.5 * t, v.u});
  }
  mesh.triangles.reserve(2 * face.triangles.size() +
                         2 * (face.rim_loop.size() + face.hub_loop.size()));
  for (const auto& tri : face.triangles) {
    mesh.triangles.push_back({tri[0], tri[1], tri[2]});
  }
  for (const auto& tri : face.triangles) {
    mesh.triangles.push_back({tri[0] + n, tri[2] + n, tri[1] + n});
  }
  // Walls: the rim faces outwards, the hub hole towards the axis.
  for (std::size_t i = 0; i < face.rim_loop.size(); ++i) {
    const std::int32_t a = face.rim_loop[i], b = face.rim_loop[(i + 1) % face.rim_loop.size()];
    mesh.triangles.push_back({a, a + n, b + n});
    mesh.triangles.push_back({a, b + n, b});
  }
  for (std::size_t i = 0; i < face.hub_loop.size(); ++i) {
    const std::int32_t a = face.hub_loop[i], b = face.hub_loop[(i + 1) % face.hub_loop.size()];
    mesh.triangles.push_back({a, b + n, a + n});
    mesh.triangles.push_back({a, b, b + n});
  }
  out.max_rim_radius = 0.0;
  out.min_rim_radius = std::numeric_limits<double>::infinity();
  for (std::int32_t id : face.rim_loop) {
    const Vec3& q = mesh.vertices[static_cast<std::size_t>(id)];
    const double r = std::hypot(q.x, q.z);
    out.max_rim_radius = std::max(out.max_rim_radius, r);
    out.min_rim_radius = std::min(out.min_rim_radius, r);
  }
  out.tooth_depth = R - out.min_rim_radius;
  return out;
}

}  // namespace clod::opener
