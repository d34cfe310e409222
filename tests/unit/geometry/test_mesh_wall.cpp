#include "geometry/mesh_wall.hpp"

#include <gtest/gtest.h>

#include <map>

#include "geometry/shapes.hpp"

namespace clod {
namespace {

std::vector<MeshHit> contacts(const MeshWall& w, const Vec3& x, double r) {
  std::vector<MeshHit> hits(64);
  int n = 0;
  for (std::size_t t = 0; t < w.triangles.size() && n < 64; ++t) {
    if (mesh_hit(w, static_cast<std::int32_t>(t), x, r, hits[static_cast<std::size_t>(n)])) ++n;
  }
  hits.resize(static_cast<std::size_t>(select_mesh_contacts(w, hits.data(), n, 1e-9 * r)));
  return hits;
}

TEST(MeshWall, ClosestPointRegions) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(closest_on_triangle({0.2, 0.2, 1}, a, b, c).region, TriRegion::face);
  EXPECT_NEAR(norm(closest_on_triangle({0.2, 0.2, 1}, a, b, c).point - Vec3(0.2, 0.2, 0)), 0.0,
              1e-16);
  EXPECT_EQ(closest_on_triangle({-1, -1, 0}, a, b, c).region, TriRegion::vertex0);
  EXPECT_EQ(closest_on_triangle({2, -0.5, 0}, a, b, c).region, TriRegion::vertex1);
  EXPECT_EQ(closest_on_triangle({-0.1, 3, 0}, a, b, c).region, TriRegion::vertex2);
  EXPECT_EQ(closest_on_triangle({0.5, -1, 0.3}, a, b, c).region, TriRegion::edge0);
  EXPECT_EQ(closest_on_triangle({0.5, -1, 0.3}, a, b, c).point, Vec3(0.5, 0, 0));
  EXPECT_EQ(closest_on_triangle({1, 1, 0}, a, b, c).region, TriRegion::edge1);
  EXPECT_EQ(closest_on_triangle({1, 1, 0}, a, b, c).point, Vec3(0.5, 0.5, 0));
  EXPECT_EQ(closest_on_triangle({-1, 0.5, 0}, a, b, c).region, TriRegion::edge2);
}

TEST(MeshWall, EveryEdgeAndVertexHasExactlyOneOwner) {
  const TriMesh m = make_box({0, 0, 0}, {1, 2, 3}, false, 3);
  const MeshWall w = make_mesh_wall(m, 0, 0, {});
  std::map<std::pair<int, int>, int> edge_owners, edge_users;
  std::map<int, int> vertex_owners;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      const auto e = std::minmax(a, b);
      ++edge_users[e];
      if (w.owns[t] & (1u << k)) ++edge_owners[e];
      if (w.owns[t] & (1u << (3 + k))) ++vertex_owners[m.triangles[t][k]];
    }
  }
  for (const auto& [e, users] : edge_users) EXPECT_EQ(edge_owners[e], 1);
  EXPECT_EQ(vertex_owners.size(), m.vertices.size());
  for (const auto& [v, n] : vertex_owners) EXPECT_EQ(n, 1);
}

TEST(MeshWall, FlatMeshGivesOneContactOnEdgesAndVertices) {
  // A 4 x 4 grid of cells: interior edges and vertices are shared by 2 and 6 triangles.
  const MeshWall w =
      make_mesh_wall(make_rectangle({0, 0, 0}, {0.4, 0.4}, {1, 0, 0}, {0, 1, 0}, 4, 4), 0, 0, {});
  const double r = 0.01, h = 0.0099;
  for (const Vec3& x : {Vec3{0.013, 0.027, h}, Vec3{0.0, 0.05, h}, Vec3{0.05, 0.05, h},
                        Vec3{0.0, 0.0, h}, Vec3{0.1, 0.1, h}, Vec3{-0.1, 0.03, h}}) {
    const auto c = contacts(w, x, r);
    ASSERT_EQ(c.size(), 1u) << x.x << " " << x.y;
    EXPECT_NEAR(c[0].gap, h, 1e-15);
    EXPECT_NEAR(c[0].normal.z, 1.0, 1e-15);
  }
  // From below (a mesh is two-sided).
  const auto below = contacts(w, {0.1, 0.1, -h}, r);
  ASSERT_EQ(below.size(), 1u);
  EXPECT_NEAR(below[0].normal.z, -1.0, 1e-15);
}

TEST(MeshWall, ConvexEdgeAndCornerOnceConcaveCornerPerFace) {
  const MeshWall w = make_mesh_wall(make_box({0, 0, 0}, {1, 1, 1}, false, 2), 0, 0, {});
  const double r = 0.1;
  // Outside, over the edge x = 1, z = 1: one contact along the bisector.
  const auto edge = contacts(w, {1.05, 0.3, 1.05}, r);
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_NEAR(edge[0].normal.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(edge[0].normal.z, std::sqrt(0.5), 1e-12);
  // Outside, over the corner (1, 1, 1).
  const auto corner = contacts(w, {1.04, 1.04, 1.04}, r);
  ASSERT_EQ(corner.size(), 1u);
  EXPECT_EQ(corner[0].point, Vec3(1, 1, 1));
  // Inside, in the corner (0, 0, 0): one contact with each of the three faces.
  const auto inside = contacts(w, {0.05, 0.06, 0.07}, r);
  ASSERT_EQ(inside.size(), 3u);
  // Outside, beside a face near the edge (on a grid line of the face, or not): the face only.
  for (double y : {0.5, 0.3}) {
    const auto side = contacts(w, {1.05, y, 0.98}, r);
    ASSERT_EQ(side.size(), 1u) << y;
    EXPECT_NEAR(side[0].normal.x, 1.0, 1e-15);
    EXPECT_NEAR(side[0].gap, 0.05, 1e-15);
  }
}

TEST(MeshWall, MovesRigidlyWithItsKinematics) {
  Kinematics k;
  Translation tr;
  tr.velocity = {1, 0, 0};
  k.translations.push_back(tr);
  Rotation rot;
  rot.axis = {0, 0, 1};
  rot.omega = 2.0;
  k.rotation = rot;
  MeshWall w = make_mesh_wall(make_disk({0, 0, 0}, {0, 0, 1}, 0.5, 12), 0, 0, k);
  w.move_to(0.25);
  EXPECT_NEAR(norm(w.vertices[0] - Vec3(0.25, 0, 0)), 0.0, 1e-15);
  EXPECT_NEAR(norm(w.vertices[1] - w.vertices[0]), 0.5, 1e-15);
  const Vec3 v = w.wall_velocity(w.vertices[1]);
  EXPECT_NEAR(norm(v - (Vec3{1, 0, 0} + cross(Vec3{0, 0, 2}, w.vertices[1] - w.vertices[0]))), 0.0,
              1e-15);
  EXPECT_GE(w.travel(0.0, 0.25), 0.25);
}

}  // namespace
}  // namespace clod
