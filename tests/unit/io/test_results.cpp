#include "io/results.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io_fixtures.hpp"

namespace clod {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, sep);) out.push_back(cell);
  return out;
}

std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

class Results : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           (std::string("clod_results_") +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Results, FinalCsvIsSortedByIdWithTheDesignHeader) {
  Simulation sim(test::four_balls());
  sim.run_steps(20);
  ASSERT_NE(sim.bodies().id.front(), 10) << "the fixture should leave the bodies out of id order";
  const fs::path path = dir_ / "final.csv";
  write_final_csv(path.string(), sim);
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "id,template,material,mass,scale,x,y,z,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz");
  const std::vector<std::int64_t> ids{10, 20, 30, 31};  // the unnamed ball gets max + 1
  const BodyStore& b = sim.bodies();
  for (std::size_t r = 0; r < ids.size(); ++r) {
    SCOPED_TRACE(lines[r + 1]);
    const auto cells = split(lines[r + 1]);
    ASSERT_EQ(cells.size(), 18u);
    EXPECT_EQ(std::stoll(cells[0]), ids[r]);
    std::size_t k = 0;
    while (k < b.size() && b.id[k] != ids[r]) ++k;
    ASSERT_LT(k, b.size());
    EXPECT_EQ(cells[1], ids[r] == 20 ? "small" : "ball");
    EXPECT_EQ(cells[2], "glass");
    // %.17g: every number reads back to the same double.
    EXPECT_EQ(num(cells[3]), b.mass[k]);
    EXPECT_EQ(num(cells[4]), 1.0);
    EXPECT_EQ(Vec3(num(cells[5]), num(cells[6]), num(cells[7])), b.position[k]);
    EXPECT_EQ(Vec3(num(cells[8]), num(cells[9]), num(cells[10])), b.velocity[k]);
    EXPECT_EQ(Vec3(num(cells[11]), num(cells[12]), num(cells[13])), b.angular_velocity[k]);
    const Quat q{num(cells[14]), num(cells[15]), num(cells[16]), num(cells[17])};
    EXPECT_EQ(q, b.orientation[k]);
  }
}

TEST_F(Results, WriterLeavesTheResultsFolder) {
  Simulation sim(test::four_balls());
  RunInfo info;
  info.command_line = "clod run four_balls.yaml";
  info.threads = 1;
  info.started = utc_now();
  const fs::path out = dir_ / "run";
  {
    ResultsWriter w(out.string(), sim, info);
    const auto running = nlohmann::json::parse(std::ifstream(out / "run.json"));
    EXPECT_EQ(running["status"], "running");
    for (int k = 0; k < 3; ++k) {
      sim.run_steps(5);
      w.sample(sim);
      w.vtk_frame(sim);
    }
    info.steps = sim.step_count();
    info.finished = utc_now();
    w.finish(sim, info);
  }
  const auto run = nlohmann::json::parse(std::ifstream(out / "run.json"));
  EXPECT_EQ(run["status"], "finished");
  EXPECT_EQ(run["steps"], 15);
  EXPECT_EQ(run["bodies"], 4);
  EXPECT_EQ(run["scenario_digest"], sim.scenario().digest);
  EXPECT_DOUBLE_EQ(run["dt"].get<double>(), sim.dt());

  const auto ts = read_lines(out / "timeseries.csv");
  ASSERT_EQ(ts.size(), 4u);
  const std::string design =
      "time,bodies,spheres,contacts,kinetic_energy,max_overlap,bonds_formed,bonds_intact,bonds_"
      "broken";
  EXPECT_EQ(ts[0].rfind(design, 0), 0u) << ts[0];
  EXPECT_NE(ts[0].find(",floor.fx,floor.fy,floor.fz,floor.f,floor.tx,floor.ty,floor.tz"),
            std::string::npos);
  EXPECT_NE(ts[0].find(",lid.fx"), std::string::npos);
  const std::size_t columns = split(ts[0]).size();
  for (std::size_t r = 1; r < ts.size(); ++r) EXPECT_EQ(split(ts[r]).size(), columns) << ts[r];
  EXPECT_NEAR(num(split(ts[3])[0]), sim.time(), 1e-8 * sim.time());  // written with 9 digits
  EXPECT_EQ(split(ts[3])[1], "4");

  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_TRUE(summary["geometries"].contains("floor"));
  EXPECT_EQ(summary["steps"], 15);
  EXPECT_GT(summary["geometries"]["floor"]["peak_force"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(out / "final.csv"));
  // VTK: a series per non-virtual geometry and for the particles, three frames each.
  for (const char* name : {"particles", "floor", "bin", "drum"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(fs::exists(out / "vtk" / (std::string(name) + ".pvd")));
    EXPECT_TRUE(fs::exists(out / "vtk" / (std::string(name) + "_000002.vtu")));
  }
  EXPECT_FALSE(fs::exists(out / "vtk" / "lid.pvd"));
}

}  // namespace
}  // namespace clod
