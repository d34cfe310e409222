#include "opener/polygon2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace clod::opener {
namespace {

double dist2(const Point2& a, const Point2& b) {
  return (a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v);
}

/// The doubled area over the longest squared edge: 0 for a needle, sqrt(3)/2 for equilateral.
double shape_quality(const Point2& a, const Point2& b, const Point2& c) {
  const double l = std::max({dist2(a, b), dist2(b, c), dist2(c, a)});
  return l > 0.0 ? orient2d(a, b, c) / l : 0.0;
}

/// p inside, on or within rounding of the closed triangle (a, b, c), which is counter-clockwise.
/// The slack matters for points computed to lie on an edge (a level crossing on a radial rim
/// edge): rounding may put them a hair outside, and clipping that ear would leave a flat triangle.
bool in_closed_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  const double eps = -1e-12 * std::max({dist2(a, b), dist2(b, c), dist2(c, a)});
  return orient2d(a, b, p) >= eps && orient2d(b, c, p) >= eps && orient2d(c, a, p) >= eps;
}

bool same_point(const Point2& a, const Point2& b) { return a.u == b.u && a.v == b.v; }

}  // namespace

bool well_oriented(const Point2& a, const Point2& b, const Point2& c, double rel) {
  const double l = std::max({dist2(a, b), dist2(b, c), dist2(c, a)});
  return orient2d(a, b, c) > rel * l;
}

std::vector<std::array<std::int32_t, 3>> ear_clip(const std::vector<Point2>& pts,
                                                  const std::vector<std::int32_t>& ids) {
  std::vector<std::array<std::int32_t, 3>> out;
  const std::size_t n = pts.size();
  if (n < 3) {
    return out;
  }
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<char> alive(n, 1);
  std::vector<double> quality(n, -1.0);  // < 0: not an ear

  auto evaluate = [&](std::size_t i) {
    const std::size_t p = prev[i], q = next[i];
    const Point2 &a = pts[p], &b = pts[i], &c = pts[q];
    quality[i] = -1.0;
    if (!well_oriented(a, b, c, 1e-12)) {
      return;  // reflex or flat corner
    }
    for (std::size_t k = next[q]; k != p; k = next[k]) {
      const Point2& x = pts[k];
      if (same_point(x, a) || same_point(x, b) || same_point(x, c)) {
        continue;
      }
      if (in_closed_triangle(x, a, b, c)) {
        return;  // another vertex in the way
      }
    }
    quality[i] = shape_quality(a, b, c);
  };
  for (std::size_t i = 0; i < n; ++i) {
    evaluate(i);
  }

  std::size_t remaining = n;
  while (remaining > 3) {
    std::size_t best = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (alive[i] && quality[i] >= 0.0 && (best == n || quality[i] > quality[best])) {
        best = i;
      }
    }
    if (best == n) {
      throw std::logic_error("ear_clip: no ear among " + std::to_string(remaining) +
                             " vertices (the polygon is not simple)");
    }
    const std::size_t p = prev[best], q = next[best];
    out.push_back({ids[p], ids[best], ids[q]});
    alive[best] = 0;
    next[p] = q;
    prev[q] = p;
    --remaining;
    evaluate(p);
    evaluate(q);
  }
  std::size_t i = 0;
  while (!alive[i]) {
    ++i;
  }
  if (!well_oriented(pts[prev[i]], pts[i], pts[next[i]], 1e-12)) {
    throw std::logic_error("ear_clip: the last triangle is flat");
  }
  out.push_back({ids[prev[i]], ids[i], ids[next[i]]});
  return out;
}

}  // namespace clod::opener
