#include "io/vtk.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "io_fixtures.hpp"

namespace clod {
namespace {

namespace fs = std::filesystem;

struct ArrayTag {
  std::string type, name;
  int components = 0;
  std::uint64_t offset = 0;
};

struct Vtu {
  std::string bytes;
  std::size_t points = 0, cells = 0;
  std::vector<ArrayTag> arrays;  ///< in the order of the XML
  std::size_t data_start = 0;    ///< first byte after the '_' of AppendedData
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Vtu parse(const fs::path& p) {
  Vtu v;
  v.bytes = read_all(p);
  const std::string marker = "<AppendedData encoding=\"raw\">\n_";
  const auto at = v.bytes.find(marker);
  EXPECT_NE(at, std::string::npos);
  v.data_start = at + marker.size();
  const std::string xml = v.bytes.substr(0, at);
  std::smatch m;
  const std::regex piece(R"re(<Piece NumberOfPoints="(\d+)" NumberOfCells="(\d+)">)re");
  EXPECT_TRUE(std::regex_search(xml, m, piece));
  v.points = std::stoul(m[1]);
  v.cells = std::stoul(m[2]);
  const std::regex tag(
      R"re(<DataArray type="(\w+)" Name="(\w+)" NumberOfComponents="(\d+)" format="appended" offset="(\d+)"/>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator();
       ++it) {
    v.arrays.push_back({(*it)[1], (*it)[2], std::stoi((*it)[3]), std::stoull((*it)[4])});
  }
  return v;
}

std::size_t type_size(const std::string& t) {
  if (t == "Float64" || t == "Int64") return 8;
  if (t == "UInt8") return 1;
  ADD_FAILURE() << "unexpected type " << t;
  return 0;
}

/// The appended block: each array is a UInt64 byte count and the bytes, back to back, at the
/// offsets the XML gives, and nothing else before the closing tags.
void check_appended(const Vtu& v) {
  std::vector<ArrayTag> by_offset = v.arrays;
  std::sort(by_offset.begin(), by_offset.end(),
            [](const ArrayTag& a, const ArrayTag& b) { return a.offset < b.offset; });
  std::uint64_t expected_offset = 0;
  for (const ArrayTag& a : by_offset) {
    SCOPED_TRACE(a.name);
    ASSERT_EQ(a.offset, expected_offset);
    ASSERT_LE(v.data_start + a.offset + 8, v.bytes.size());
    std::uint64_t n = 0;
    std::memcpy(&n, v.bytes.data() + v.data_start + a.offset, sizeof n);
    const bool per_cell = a.name == "connectivity" || a.name == "offsets" || a.name == "types" ||
                          a.name == "pressure";  // a mesh's cell data
    if (a.name != "connectivity") {
      const std::size_t tuples = per_cell ? v.cells : v.points;
      EXPECT_EQ(n, tuples * static_cast<std::size_t>(a.components) * type_size(a.type));
    }
    expected_offset += 8 + n;
  }
  EXPECT_EQ(v.bytes.substr(v.data_start + expected_offset), "\n</AppendedData>\n</VTKFile>\n");
}

template <typename T>
std::vector<T> array_data(const Vtu& v, const std::string& name) {
  for (const ArrayTag& a : v.arrays) {
    if (a.name != name) continue;
    std::uint64_t n = 0;
    std::memcpy(&n, v.bytes.data() + v.data_start + a.offset, sizeof n);
    std::vector<T> out(n / sizeof(T));
    std::memcpy(out.data(), v.bytes.data() + v.data_start + a.offset + 8, n);
    return out;
  }
  ADD_FAILURE() << "no array " << name;
  return {};
}

class Vtk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::path(testing::TempDir()) /
        (std::string("clod_vtk_") + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Vtk, ParticlesFileIsValidAndItsByteCountsAddUp) {
  Simulation sim(test::four_balls());
  sim.run_steps(10);
  const fs::path path = dir_ / "particles_000000.vtu";
  write_particles_vtu(path.string(), sim);
  const Vtu v = parse(path);
  EXPECT_EQ(
      v.bytes.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n",
                    0),
      0u);
  EXPECT_EQ(v.points, 4u);
  EXPECT_EQ(v.cells, 4u);
  ASSERT_EQ(v.arrays.size(), 9u);  // with `component`, the sphere's index in its template
  check_appended(v);
  EXPECT_EQ(array_data<std::int64_t>(v, "component"), std::vector<std::int64_t>(4, 0));
  // The payload is the state.
  const auto points = array_data<double>(v, "Points");
  ASSERT_EQ(points.size(), 12u);
  for (std::size_t s = 0; s < 4; ++s) {
    EXPECT_EQ(Vec3(points[3 * s], points[3 * s + 1], points[3 * s + 2]), sim.spheres().position[s]);
  }
  // Velocities are the bodies' at the end of the step (one-sphere bodies: no w x d term).
  const auto velocity = array_data<double>(v, "velocity");
  ASSERT_EQ(velocity.size(), 12u);
  for (std::size_t s = 0; s < 4; ++s) {
    const Vec3 vb = sim.bodies().velocity[static_cast<std::size_t>(sim.spheres().body[s])];
    EXPECT_EQ(Vec3(velocity[3 * s], velocity[3 * s + 1], velocity[3 * s + 2]), vb);
  }
  const auto radius = array_data<double>(v, "radius");
  EXPECT_EQ(radius, sim.spheres().radius);
  const auto id = array_data<std::int64_t>(v, "id");
  EXPECT_EQ(id, sim.bodies().id);
  EXPECT_EQ(array_data<std::int64_t>(v, "offsets"), (std::vector<std::int64_t>{1, 2, 3, 4}));
  EXPECT_EQ(array_data<std::uint8_t>(v, "types"), std::vector<std::uint8_t>(4, 1));
  // The time is in the field data.
  EXPECT_NE(v.bytes.find("Name=\"TimeValue\""), std::string::npos);
}

TEST_F(Vtk, GeometryFilesAreValid) {
  Simulation sim(test::four_balls());
  struct Expect {
    int geometry;
    std::size_t quads;
  };
  // floor: one square; bin: an open box, five faces; drum: 48 facets.
  for (const Expect& e : {Expect{0, 1}, Expect{1, 5}, Expect{2, 48}}) {
    SCOPED_TRACE(e.geometry);
    const fs::path path = dir_ / fs::path(std::to_string(e.geometry)).replace_extension(".vtu");
    write_geometry_vtu(path.string(), sim, e.geometry);
    const Vtu v = parse(path);
    EXPECT_EQ(v.bytes.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"", 0), 0u);
    EXPECT_EQ(v.cells, e.quads);
    EXPECT_EQ(v.points, 4 * e.quads);
    check_appended(v);
    const auto conn = array_data<std::int64_t>(v, "connectivity");
    ASSERT_EQ(conn.size(), 4 * e.quads);
    for (std::size_t k = 0; k < conn.size(); ++k) EXPECT_EQ(conn[k], static_cast<std::int64_t>(k));
    EXPECT_EQ(array_data<std::uint8_t>(v, "types"), std::vector<std::uint8_t>(e.quads, 9));
    EXPECT_NE(v.bytes.find("Name=\"force\""), std::string::npos);
  }
}

TEST_F(Vtk, RemovedGeometriesAreWrittenWithoutCells) {
  // A core (analytic rod, 48 facets) and a press (mesh disk, 12 triangles) that go at t = 2 ms:
  // their frames have their cells before and none after, so ParaView shows them gone.
  const char* text = R"(simulation: {duration: 0.01, time_step: 1.0e-4, gravity: [0, 0, -9.81]}
materials: {glass: {density: 2500, poisson: 0.3, youngs_modulus: 1.0e7}}
interactions: [{pair: [glass, glass], restitution: 0.5, friction: 0.3}]
templates: {ball: {material: glass, spheres: [{radius: 0.01}]}}
particles: [{template: ball, position: [0.5, 0, 0.5]}]
geometries:
  core: {cylinder: {center: [0, 0, 0], radius: 0.1, length: 0.4, side: outside}, material: glass,
         active_until: 0.002}
  press: {disk: {center: [0, 0, 0.3], radius: 0.2, segments: 12}, material: glass,
          active_until: 0.002}
)";
  Simulation sim(load_scenario_text(text, "removed.yaml").scenario);
  auto cells = [&](int g, const char* name) {
    const fs::path path = dir_ / name;
    write_geometry_vtu(path.string(), sim, g);
    const Vtu v = parse(path);
    check_appended(v);
    return v.cells;
  };
  EXPECT_EQ(cells(0, "core0.vtu"), 48u);
  EXPECT_EQ(cells(1, "press0.vtu"), 12u);
  while (sim.time() < 0.0025) sim.step();
  EXPECT_EQ(cells(0, "core1.vtu"), 0u);
  EXPECT_EQ(cells(1, "press1.vtu"), 0u);
}

TEST_F(Vtk, SeriesIndexListsEveryFrame) {
  VtkSeries series(dir_.string(), "particles");
  series.add(0.0, "particles_000000.vtu");
  series.add(1.5e-3, "particles_000001.vtu");
  const std::string pvd = read_all(dir_ / "particles.pvd");
  EXPECT_EQ(pvd.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"", 0), 0u);
  EXPECT_NE(pvd.find("<DataSet timestep=\"0\" part=\"0\" file=\"particles_000000.vtu\"/>"),
            std::string::npos);
  EXPECT_NE(pvd.find("<DataSet timestep=\"0.0015\" part=\"0\" file=\"particles_000001.vtu\"/>"),
            std::string::npos);
  EXPECT_NE(pvd.find("</Collection>\n</VTKFile>"), std::string::npos);
}

}  // namespace
}  // namespace clod
