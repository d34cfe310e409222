#include "geometry/stl.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "mesh_fixtures.hpp"

namespace clod {
namespace {

std::vector<Vec3> sorted(std::vector<Vec3> v) {
  std::sort(v.begin(), v.end(), [](const Vec3& a, const Vec3& b) {
    return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z);
  });
  return v;
}

std::string message_of(std::string_view bytes) {
  try {
    parse_stl(bytes, "t.stl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Stl, BinaryRoundTripKeepsTopologyAndFloatPrecision) {
  const TriMesh torus = test::torus_mesh(0.17, 0.01, 40, 12);
  const std::string bytes = stl_bytes(torus, StlFormat::binary);
  EXPECT_EQ(bytes.size(), 84u + 50u * torus.triangles.size());
  EXPECT_NE(bytes.substr(0, 5), "solid");
  const TriMesh back = parse_stl(bytes, "mem");
  EXPECT_EQ(back.vertices.size(), torus.vertices.size());
  EXPECT_EQ(back.triangles.size(), torus.triangles.size());
  EXPECT_TRUE(check_mesh(back).closed_manifold());
  EXPECT_NEAR(signed_volume(back), signed_volume(torus), 1e-6 * signed_volume(torus));
  // The reader numbers vertices in order of first use: match each to its nearest original.
  for (const Vec3& p : back.vertices) {
    double best = 1e300;
    for (const Vec3& q : torus.vertices) best = std::min(best, norm(p - q));
    EXPECT_LT(best, 3e-8);  // float32 resolution at 0.18 m
  }
}

TEST(Stl, AsciiRoundTripIsExact) {
  const TriMesh cube = test::box_mesh({0.1, 0.2, 0.3}, {0.4, 0.7, 1.0 / 3.0 + 0.3});
  const std::string text = stl_bytes(cube, StlFormat::ascii, "cube");
  EXPECT_EQ(text.substr(0, 10), "solid cube");
  const TriMesh back = parse_stl(text, "mem");
  ASSERT_EQ(back.vertices.size(), 8u);
  EXPECT_EQ(sorted(back.vertices), sorted(cube.vertices));
  EXPECT_EQ(signed_volume(back), signed_volume(cube));
}

TEST(Stl, FormatIsDetectedFromContentNotName) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "clod_stl_test";
  fs::create_directories(dir);
  const TriMesh cube = test::box_mesh({0, 0, 0}, {1, 1, 1});
  // ASCII under a binary-sounding name, binary whose header starts with "solid".
  write_stl(cube, (dir / "ascii.bin").string(), StlFormat::ascii);
  EXPECT_EQ(read_stl((dir / "ascii.bin").string()).triangles.size(), 12u);
  std::string bin = stl_bytes(cube, StlFormat::binary);
  std::memcpy(bin.data(), "solid trap", 10);
  EXPECT_EQ(parse_stl(bin, "trap.stl").triangles.size(), 12u);
  fs::remove_all(dir);
}

TEST(Stl, AsciiAndBinaryOfOneMeshGiveIdenticalTriangles) {
  // Coordinates that float32 holds exactly, so that both formats carry the same numbers.
  const TriMesh cube = test::box_mesh({0.125, -0.5, 0.0}, {0.625, 0.25, 1.5});
  const TriMesh a = parse_stl(stl_bytes(cube, StlFormat::ascii), "a.stl");
  const TriMesh b = parse_stl(stl_bytes(cube, StlFormat::binary), "b.stl");
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a.vertices[static_cast<std::size_t>(a.triangles[t][k])],
                cube.vertices[static_cast<std::size_t>(cube.triangles[t][k])]);
    }
  }
}

TEST(Stl, BadFilesGiveClearErrors) {
  EXPECT_NE(message_of("").find("empty"), std::string::npos);
  const TriMesh cube = test::box_mesh({0, 0, 0}, {1, 1, 1});
  const std::string bin = stl_bytes(cube, StlFormat::binary);
  EXPECT_NE(message_of(bin.substr(0, bin.size() - 7)).find("truncated"), std::string::npos);
  EXPECT_NE(message_of(bin.substr(0, 40)).find("truncated"), std::string::npos);
  std::string zero = bin.substr(0, 84);
  std::memset(zero.data() + 80, 0, 4);
  EXPECT_NE(message_of(zero).find("no triangles"), std::string::npos);
  std::string nan = bin;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 84 + 50 * 3 + 12 + 4, &q, 4);
  EXPECT_NE(message_of(nan).find("triangle 4 has a non-finite"), std::string::npos);

  const std::string ascii = stl_bytes(cube, StlFormat::ascii);
  EXPECT_NE(message_of(ascii.substr(0, ascii.size() / 2)).find("truncated"), std::string::npos);
  EXPECT_NE(message_of("solid x\nendsolid x\n").find("no triangles"), std::string::npos);
  const std::string bad_number =
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 nan\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid x\n";
  const std::string m = message_of(bad_number);
  EXPECT_NE(m.find("t.stl:5:"), std::string::npos) << m;
  EXPECT_NE(m.find("non-finite"), std::string::npos) << m;
  EXPECT_NE(message_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n").find("t.stl:4:"),
            std::string::npos);
  EXPECT_THROW(read_stl("/nonexistent/file.stl"), InputError);
}

}  // namespace
}  // namespace clod
