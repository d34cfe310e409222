#pragma once
// Plane polygons for the opener's face mesh: orientation and ear-clipping triangulation.
#include <array>
#include <cstdint>
#include <vector>

namespace clod::opener {

struct Point2 {
  double u = 0.0, v = 0.0;  ///< m
};

/// Twice the signed area of (a, b, c): positive when counter-clockwise.
inline double orient2d(const Point2& a, const Point2& b, const Point2& c) {
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

/// Whether triangle (a, b, c) is counter-clockwise and not a sliver: its doubled area exceeds
/// `rel` times the square of its longest edge (the sine of its smallest angle, roughly).
bool well_oriented(const Point2& a, const Point2& b, const Point2& c, double rel = 1e-10);

/// Triangulates a simple polygon given counter-clockwise (vertex positions `pts`, ids `ids`,
/// same length). Returns triangles of ids, counter-clockwise. Ears are clipped best first: the
/// ear whose smallest angle is largest, which keeps slivers out where the polygon allows.
/// Throws std::logic_error if the polygon is not simple (no ear left).
std::vector<std::array<std::int32_t, 3>> ear_clip(const std::vector<Point2>& pts,
                                                  const std::vector<std::int32_t>& ids);

}  // namespace clod::opener
