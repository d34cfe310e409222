#include "opener/disk_opener.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "core/error.hpp"
#include "geometry/trimesh.hpp"

namespace clod::opener {
namespace {

/// Every face normal points away from the solid: just outside a face the winding number is 0,
/// just inside it is 1 (checked on an even sample of faces, the rim and hub walls included).
void expect_outward_normals(const TriMesh& mesh, std::size_t samples) {
  const std::size_t step = std::max<std::size_t>(1, mesh.triangles.size() / samples);
  for (std::size_t i = 0; i < mesh.triangles.size(); i += step) {
    const Triangle& t = mesh.triangles[i];
    const Vec3 c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    const Vec3 nrm = triangle_normal(mesh, i);
    EXPECT_NEAR(winding_number(mesh, c + 1e-6 * nrm), 0.0, 1e-6) << "face " << i;
    EXPECT_NEAR(winding_number(mesh, c - 1e-6 * nrm), 1.0, 1e-6) << "face " << i;
  }
}

class EveryOpener : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(EveryOpener, IsAClosedOrientedGenusOneSolidWithTheCrestsOnTheRim) {
  const auto& [name, magnification] = GetParam();
  DiskParams p;
  p.magnification = magnification;
  const Profile prof = builtin_profile(name);
  const DiskOpener d = build_disk_opener(prof, p);
  const MeshReport r = check_mesh(d.mesh);
  EXPECT_TRUE(r.closed_manifold()) << describe(r);
  EXPECT_EQ(r.misoriented_edges, 0u);
  EXPECT_EQ(r.euler_characteristic, 0) << describe(r);  // V - E + F of a solid ring
  EXPECT_GT(r.signed_volume, 0.0);
  EXPECT_NEAR(d.max_rim_radius, 0.5 * p.diameter, 1e-9);
  // The deepest root is the profile height magnified.
  EXPECT_NEAR(d.tooth_depth, prof.height() * magnification * 1e-6, 1e-12);
  const auto t0 = std::chrono::steady_clock::now();
  const auto hits = self_intersections(d.mesh, 5);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(hits.empty()) << hits.size() << " pairs, first " << hits.front().first << " "
                            << hits.front().second;
  expect_outward_normals(d.mesh, 60);
  std::printf(
      "%-8s %6.0fx: repeats %3d stretch %.4f depth %6.3f mm, V %d F %d, vol %.4e m^3, "
      "zipped %d ear-clipped %d, self-intersection %.3f s\n",
      name.c_str(), magnification, d.repeats, d.stretch, d.tooth_depth * 1e3,
      static_cast<int>(r.vertices), static_cast<int>(r.triangles), r.signed_volume,
      d.zipped_pockets, d.ear_clipped_pockets, sec);
}

INSTANTIATE_TEST_SUITE_P(ProfilesAndMagnifications, EveryOpener,
                         ::testing::Combine(::testing::Values("original", "no1", "no2", "no3"),
                                            ::testing::Values(500.0, 1000.0, 2000.0)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" +
                                  std::to_string(static_cast<int>(std::get<1>(info.param)));
                         });

TEST(DiskOpener, PlainDiskVolumeMatchesTheClosedForm) {
  DiskParams p;
  const DiskOpener d = build_disk_opener(builtin_profile("original"), p);
  const double exact = plain_disk_volume(p);
  const double rel = std::fabs(signed_volume(d.mesh) / exact - 1.0);
  std::printf("plain disk: volume %.9e m^3, closed form %.9e m^3, relative error %.2e\n",
              signed_volume(d.mesh), exact, rel);
  EXPECT_LT(rel, 1e-3);
  // The closed form itself, by hand for the defaults (R 177.8, hub 25, t 4, w 10, te 0.5 mm).
  const double R = 0.1778, rh = 0.025, t = 0.004, w = 0.010, te = 0.0005;
  const double by_hand = std::numbers::pi * (R * R - rh * rh) * t -
                         2.0 * std::numbers::pi * (t - te) * w * ((R - w) / 2.0 + w / 3.0);
  EXPECT_NEAR(exact, by_hand, 1e-15);
  // Without a chamfer the disk is a flat annulus.
  p.bevel_width = 0.0;
  const DiskOpener flat = build_disk_opener(builtin_profile("original"), p);
  EXPECT_NEAR(signed_volume(flat.mesh) / (std::numbers::pi * (R * R - rh * rh) * t), 1.0, 1e-3);
}

TEST(DiskOpener, ToothDepthScalesLinearlyWithMagnification) {
  for (const std::string name : {"no1", "no2", "no3"}) {
    std::map<double, double> depth;
    for (double m : {500.0, 1000.0, 2000.0}) {
      DiskParams p;
      p.magnification = m;
      depth[m] = build_disk_opener(builtin_profile(name), p).tooth_depth;
    }
    EXPECT_NEAR(depth[1000.0] / depth[500.0], 2.0, 1e-9) << name;
    EXPECT_NEAR(depth[2000.0] / depth[1000.0], 2.0, 1e-9) << name;
    EXPECT_GT(depth[1000.0], 2e-3) << name;  // "a few millimetres to about 15 mm" at 1000x
    EXPECT_LT(depth[1000.0], 16e-3) << name;
  }
}

TEST(DiskOpener, RepeatsFollowTheScaledLengthOrAreGiven) {
  DiskParams p;
  const Profile no1 = builtin_profile("no1");  // 56 um -> 56 mm at 1000x
  const DiskOpener d = build_disk_opener(no1, p);
  EXPECT_EQ(d.repeats, static_cast<int>(std::lround(std::numbers::pi * 355.6 / 56.0)));
  EXPECT_NEAR(d.stretch * d.repeats * 0.056, std::numbers::pi * 0.3556, 1e-12);
  p.repeats = 7;
  const DiskOpener seven = build_disk_opener(no1, p);
  EXPECT_EQ(seven.repeats, 7);
  EXPECT_TRUE(check_mesh(seven.mesh).closed_manifold());
  p.mirror = true;
  EXPECT_TRUE(check_mesh(build_disk_opener(no1, p).mesh).closed_manifold());
}

TEST(DiskOpener, ProfilesWithVerticalFlanksAndStepsMeshCleanly) {
  // Square teeth (vertical flanks) and a copy that ends higher than it starts (a radial step).
  Profile sq;
  sq.name = "square";
  sq.points = {{0, 0}, {5, 0}, {5, 6}, {12, 6}, {12, 0}, {20, 0}, {20, 3}, {26, 3}};
  DiskParams p;
  const DiskOpener d = build_disk_opener(sq, p);
  const MeshReport r = check_mesh(d.mesh);
  EXPECT_TRUE(r.closed_manifold()) << describe(r);
  EXPECT_EQ(r.euler_characteristic, 0);
  EXPECT_TRUE(self_intersections(d.mesh, 1).empty());
  EXPECT_NEAR(d.max_rim_radius, 0.1778, 1e-9);
  EXPECT_NEAR(d.tooth_depth, 6e-3, 1e-12);
}

std::string error_key(const Profile& prof, const DiskParams& p) {
  try {
    build_disk_opener(prof, p);
  } catch (const InputError& e) {
    return e.key() + ": " + e.message();
  }
  return "";
}

TEST(DiskOpener, BadInputGivesClearErrors) {
  const Profile no2 = builtin_profile("no2");
  DiskParams p;
  p.magnification = 0.0;
  EXPECT_EQ(error_key(no2, p).rfind("--magnification: must be > 0", 0), 0u) << error_key(no2, p);
  p.magnification = -5.0;
  EXPECT_EQ(error_key(no2, p).rfind("--magnification", 0), 0u);
  p.magnification = 13000.0;  // 12 um * 13000 = 156 mm deep on a 177.8 mm radius, hub 25 mm
  const std::string hub = error_key(no2, p);
  EXPECT_NE(hub.find("cut past the hub"), std::string::npos) << hub;
  EXPECT_LT(max_magnification(no2, p), 13000.0);
  p.magnification = 1000.0;
  p.hub_diameter = 0.4;
  EXPECT_EQ(error_key(no2, p).rfind("--hub-diameter", 0), 0u);
  p = DiskParams{};
  p.edge_thickness = 0.005;
  EXPECT_EQ(error_key(no2, p).rfind("--edge-thickness", 0), 0u);
  Profile back;
  back.name = "back";
  back.points = {{0, 0}, {10, 5}, {8, 7}, {20, 0}};
  EXPECT_NE(error_key(back, DiskParams{}).find("never decrease"), std::string::npos);
}

}  // namespace
}  // namespace clod::opener
