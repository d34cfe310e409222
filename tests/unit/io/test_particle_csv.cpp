#include "io/particle_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace clod {
namespace {

namespace fs = std::filesystem;

class ParticleCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::path(testing::TempDir()) /
        (std::string("clod_csv_") + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) {
    const std::string path = (dir_ / "particles.csv").string();
    std::ofstream(path) << text;
    return path;
  }
  /// Reads `text`; expects an InputError.
  InputError error(const std::string& text) {
    std::vector<ParticleSpec> out;
    const std::string path = write(text);
    try {
      read_particle_csv(path, 0, SourceLocation{"s.yaml", 9, 3}, "particles.file", out);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path);
      return e;
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return InputError({}, "", "");
  }

  fs::path dir_;
};

TEST_F(ParticleCsv, HeaderInAnyOrderWithExtraColumns) {
  const std::string path = write(
      "# exported by a script\n"
      "\n"
      "note, z ,id,vy,x,y,wz,radius\n"
      "a,3.0,7,0.5,1.0,2.0,9.0,0.002\n"
      "\n"
      "# a comment between rows\n"
      "b,-3e-2,8,0,1e-2,2.5e-2,0,0.002\r\n");
  std::vector<ParticleSpec> out;
  out.emplace_back();  // appends, keeps what is there
  read_particle_csv(path, 2, {}, "k", out);
  ASSERT_EQ(out.size(), 3u);
  const ParticleSpec& a = out[1];
  EXPECT_EQ(a.id, 7);
  EXPECT_EQ(a.template_index, 2);
  EXPECT_EQ(a.position, Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(a.velocity, Vec3(0.0, 0.5, 0.0));  // vx, vz absent: zero
  EXPECT_EQ(a.angular_velocity, Vec3(0.0, 0.0, 9.0));
  EXPECT_EQ(a.where.file, path);
  EXPECT_EQ(a.where.line, 4);
  const ParticleSpec& b = out[2];
  EXPECT_EQ(b.id, 8);
  EXPECT_EQ(b.position, Vec3(1e-2, 2.5e-2, -3e-2));
  EXPECT_EQ(b.where.line, 7);
}

TEST_F(ParticleCsv, MissingColumnsAreNamed) {
  const InputError no_y = error("id,x,z\n1,0,0\n");
  EXPECT_EQ(no_y.key(), "y");
  EXPECT_EQ(no_y.where().line, 1);
  const InputError no_id = error("\n# header below\nx,y,z\n0,0,0\n");
  EXPECT_EQ(no_id.key(), "id");
  EXPECT_EQ(no_id.where().line, 3);
  EXPECT_EQ(error("").key(), "id");  // empty file
  // A short row.
  const InputError short_row = error("id,x,y,z\n1,0,0,0\n2,0,0\n");
  EXPECT_EQ(short_row.key(), "z");
  EXPECT_EQ(short_row.where().line, 3);
}

TEST_F(ParticleCsv, NonNumericCellGivesLineAndColumn) {
  const InputError e = error("id,x,y,z,vx\n1,0,0,0,0\n\n2,0.1,abc,0,0\n");
  EXPECT_EQ(e.key(), "y");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_NE(e.message().find("'abc'"), std::string::npos) << e.what();
  EXPECT_EQ(error("id,x,y,z\n1,0,0,1.5m\n").key(), "z");
  EXPECT_EQ(error("id,x,y,z\n1,0,,0\n").key(), "y");  // empty cell
  EXPECT_EQ(error("id,x,y,z\n1,nan,0,0\n").key(), "x");
  EXPECT_EQ(error("id,x,y,z,vx\n1,0,0,0,\n").key(), "vx");  // trailing empty cell
  EXPECT_EQ(error("id,x,y,z\n1.5,0,0,0\n").key(), "id");    // not a whole number
  EXPECT_EQ(error("id,x,y,z\n-1,0,0,0\n").key(), "id");
}

TEST_F(ParticleCsv, SubnormalValuesReadBackExactly) {
  // A final.csv can hold a decayed spin such as 8.98e-317 (subnormal: strtod flags it ERANGE,
  // std::stod throws); it must read back, bit for bit. Overflow is still an error.
  const std::string path = write("id,x,y,z,wz\n1,0,0,0,8.9841386164761654e-317\n");
  std::vector<ParticleSpec> out;
  read_particle_csv(path, 0, {}, "k", out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].angular_velocity.z, 8.9841386164761654e-317);
  EXPECT_GT(out[0].angular_velocity.z, 0.0);
  EXPECT_EQ(error("id,x,y,z\n1,0,0,1e999\n").key(), "z");
}

TEST_F(ParticleCsv, MissingFileIsReportedAtTheScenarioKey) {
  std::vector<ParticleSpec> out;
  try {
    read_particle_csv((dir_ / "absent.csv").string(), 0, SourceLocation{"s.yaml", 9, 3},
                      "particles.file", out);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "particles.file");
    EXPECT_EQ(e.where().file, "s.yaml");
    EXPECT_EQ(e.where().line, 9);
    EXPECT_NE(e.message().find("absent.csv"), std::string::npos);
  }
  EXPECT_TRUE(out.empty());
}

// bonds.csv read back: rows in key order, a row given the other way round turns its vectors, a
// broken row is skipped, and the pair must have a bond law.
TEST_F(ParticleCsv, BondRowsAreKeyOrderedAndBrokenOnesSkipped) {
  Scenario sc;
  sc.materials.push_back(MaterialSpec{"straw", 470, 0.4, 4.76e6, 1.7e6, {}});
  InteractionSpec row;
  row.bond = BondSpec{};
  sc.interactions.push_back(row);
  TemplateSpec pair;
  pair.name = "pair";
  pair.spheres = {SphereSpec{{-1e-3, 0, 0}, 1e-3}, SphereSpec{{1e-3, 0, 0}, 1e-3}};
  sc.templates.push_back(pair);
  sc.particles.resize(3);
  sc.particles[0].id = 99;  // an earlier source's body
  sc.particles[1].id = 4;
  sc.particles[2].id = 2;
  const std::string path = (dir_ / "bonds.csv").string();
  std::ofstream(path) << "id_i,sphere_i,id_j,sphere_j,intact,cause,radius,fn,ftx,fty,ftz,mn,mtx,"
                         "mty,mtz,nx,ny,nz\n"
                         "4,1,2,0,1,intact,0.001,1.5,0.25,0,0,-0.125,0,0.5,0,0,0,1\n"
                         "2,1,4,0,0,tension,0.001,1,0,0,0,0,0,0,0,1,0,0\n";
  std::vector<BondRecord> out;
  read_bond_csv(path, {}, "particles.bonds", sc, 1, out);
  ASSERT_EQ(out.size(), 1u);
  const BondRecord& b = out[0];
  EXPECT_EQ(b.id_i, 2);
  EXPECT_EQ(b.sphere_i, 0);
  EXPECT_EQ(b.id_j, 4);
  EXPECT_EQ(b.sphere_j, 1);
  EXPECT_EQ(b.radius, 1e-3);
  EXPECT_EQ(b.fn, 1.5);     // scalars stay
  EXPECT_EQ(b.mn, -0.125);  // the twist about n on i is the twist about -n on j
  EXPECT_EQ(b.ft, (Vec3{-0.25, 0, 0}));
  EXPECT_EQ(b.mt, (Vec3{0, -0.5, 0}));
  EXPECT_EQ(b.normal, (Vec3{0, 0, -1}));
  EXPECT_EQ(b.where.line, 2);
  // Body 99 belongs to another source.
  std::ofstream(path, std::ios::app) << "99,0,2,0,1,intact,0.001,1,0,0,0,0,0,0,0,1,0,0\n";
  out.clear();
  try {
    read_bond_csv(path, {}, "particles.bonds", sc, 1, out);
    ADD_FAILURE() << "accepted a body of another source";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "id_i");
    EXPECT_EQ(e.where().line, 4);
  }
  // Without a bond law for the pair.
  sc.interactions[0].bond.reset();
  out.clear();
  EXPECT_THROW(read_bond_csv(path, {}, "particles.bonds", sc, 1, out), InputError);
}

}  // namespace
}  // namespace clod
