#include "opener/polygon2d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "opener/annulus_mesher.hpp"

namespace clod::opener {
namespace {

double polygon_area(const std::vector<Point2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.u * v.v - v.u * u.v;
  }
  return 0.5 * a;
}

void expect_triangulates(const std::vector<Point2>& pts) {
  std::vector<std::int32_t> ids(pts.size());
  std::iota(ids.begin(), ids.end(), 0);
  const auto tris = ear_clip(pts, ids);
  ASSERT_EQ(tris.size(), pts.size() - 2);
  double area = 0.0;
  for (const auto& t : tris) {
    const double a2 = orient2d(pts[t[0]], pts[t[1]], pts[t[2]]);
    EXPECT_GT(a2, 0.0);  // counter-clockwise, not flat
    area += 0.5 * a2;
  }
  EXPECT_NEAR(area, polygon_area(pts), 1e-12 * std::fabs(polygon_area(pts)));
}

TEST(Polygon2d, EarClippingOfNonConvexPolygons) {
  // A comb with three deep slots, and the same comb with collinear points along its base.
  expect_triangulates({{0, 0},
                       {7, 0},
                       {7, 5},
                       {6, 5},
                       {6, 1},
                       {5, 1},
                       {5, 5},
                       {4, 5},
                       {4, 1},
                       {3, 1},
                       {3, 5},
                       {2, 5},
                       {2, 1},
                       {1, 1},
                       {1, 5},
                       {0, 5}});
  expect_triangulates({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3}, {2, 1}, {1, 3}, {0, 3}, {0, 2}});
  // A sector whose radial side carries points computed on it, as level crossings are.
  std::vector<Point2> radial{{1, 0}, {2.3, 0}};
  for (double r : {2.3, 2.2, 2.1, 1.0}) radial.push_back({r * std::cos(0.3), r * std::sin(0.3)});
  expect_triangulates(radial);
}

TEST(Polygon2d, ClockwiseOrCrossedPolygonsAreRefused) {
  std::vector<Point2> cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_THROW(ear_clip(cw, {0, 1, 2, 3}), std::logic_error);
}

TEST(AnnulusMesher, BadInputIsRefusedAndAPlainRingHasItsArea) {
  AnnulusInput in;
  in.hub_radius = 0.3;
  in.rim_size = 0.02;
  in.face_size = 0.1;
  for (int i = 0; i < 360; ++i) in.rim.push_back({i * 2.0 * std::acos(-1.0) / 360, 1.0});
  const AnnulusMesh m = mesh_annulus(in);
  double area = 0.0;
  for (const auto& t : m.triangles) {
    const auto& a = m.vertices[t[0]];
    const auto& b = m.vertices[t[1]];
    const auto& c = m.vertices[t[2]];
    const double a2 = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
    EXPECT_GT(a2, 0.0);
    area += 0.5 * a2;
  }
  // Inscribed polygons: 360 sides on the rim, at least 96 on the hub.
  const double n_hub = static_cast<double>(m.hub_loop.size());
  const double expected = 0.5 * 360 * std::sin(2 * std::acos(-1.0) / 360) -
                          0.5 * n_hub * 0.09 * std::sin(2 * std::acos(-1.0) / n_hub);
  EXPECT_NEAR(area, expected, 1e-12);
  EXPECT_EQ(m.rim_loop.size(), 360u);
  in.hub_radius = 1.5;
  EXPECT_THROW(mesh_annulus(in), std::invalid_argument);
  in.hub_radius = 0.3;
  std::swap(in.rim[3], in.rim[4]);  // angles no longer increase
  EXPECT_THROW(mesh_annulus(in), std::invalid_argument);
}

}  // namespace
}  // namespace clod::opener
