// study/params, study/cuts, study/disk: the experiments' key tables, the disk's path and the
// window means, against closed forms.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "study/build/disk.hpp"
#include "study/build/params.hpp"
#include "study/experiment/experiment.hpp"
#include "study/experiments/cuts.hpp"
#include "study/sweep/sweep_plan.hpp"
#include "study/sweep/sweep_state.hpp"

namespace clod::study {
namespace {

TEST(Params, SetRangeAndDefaults) {
  Params p("x", {{"depth", 0.02, "m", "depth", 0.0, 0.1}, {"rpm", 0.0, "1/min", "rpm"}});
  EXPECT_DOUBLE_EQ(p["depth"], 0.02);
  EXPECT_TRUE(p.set("depth", "0.03"));
  EXPECT_DOUBLE_EQ(p["depth"], 0.03);
  EXPECT_TRUE(p.given("depth"));
  EXPECT_FALSE(p.set("dpeth", "0.03"));
  EXPECT_EQ(p.nearest("dpeth"), "depth");
  EXPECT_THROW(p.set("depth", "0.5"), InputError);    // outside [0, 0.1]
  EXPECT_THROW(p.set("depth", "abc"), InputError);    // not a number
  EXPECT_THROW(p.set("depth", "0.01x"), InputError);  // trailing text
  p.set_default("rpm", 78);
  EXPECT_DOUBLE_EQ(p["rpm"], 78);
  p.set("rpm", "10");
  p.set_default("rpm", 78);  // a given value wins
  EXPECT_DOUBLE_EQ(p["rpm"], 10);
}

TEST(Params, EveryExperimentHasItsKeysOnce) {
  for (const std::string& name : experiment_names()) {
    const auto keys = experiment_keys(name);
    for (std::size_t a = 0; a < keys.size(); ++a) {
      EXPECT_GE(keys[a].value, keys[a].min) << name << " " << keys[a].key;
      EXPECT_LE(keys[a].value, keys[a].max) << name << " " << keys[a].key;
      for (std::size_t b = a + 1; b < keys.size(); ++b) {
        EXPECT_NE(keys[a].key, keys[b].key) << name;
      }
    }
  }
}

TEST(Cuts, StudyRpm) {
  EXPECT_EQ(study_rpm(1), 15);
  EXPECT_EQ(study_rpm(3), 46);
  EXPECT_EQ(study_rpm(5), 78);
  EXPECT_EQ(study_rpm(4), 0);
  // Rolling without slip: v = omega R gives R = 0.170 .. 0.177 m for the three pairs.
  for (double kmh : {1.0, 3.0, 5.0}) {
    const double r = kmh / 3.6 / (study_rpm(kmh) * M_PI / 30.0);
    EXPECT_GT(r, 0.169);
    EXPECT_LT(r, 0.178);
  }
}

TEST(Cuts, HalfChord) {
  EXPECT_NEAR(half_chord(0.1778, 0.020), std::sqrt(0.1778 * 0.1778 - 0.1578 * 0.1578), 1e-15);
  EXPECT_EQ(half_chord(0.1, 0.0), 0.0);
  EXPECT_NEAR(half_chord(0.1, 0.1), 0.1, 1e-15);
}

TEST(Cuts, DeceleratingPathTravelsHalfOfStartSpeedTimesDuration) {
  DiskPath d;
  d.start_center = {-0.1, 0.025, 0.2};
  d.direction = {1, 0, 0};
  d.start_speed = 1.0;
  d.duration = 0.3;
  d.decelerating = true;
  EXPECT_NEAR(d.center(0.3).x, -0.1 + 0.15, 1e-15);
  EXPECT_NEAR(d.center(1.0).x, -0.1 + 0.15, 1e-15);  // at rest after the end
  EXPECT_NEAR(d.center(0.15).x, -0.1 + 1.0 * (0.15 - 0.15 * 0.15 / 0.6), 1e-15);
  d.decelerating = false;
  EXPECT_NEAR(d.center(0.2).x, 0.1, 1e-15);
}

TEST(Cuts, WindowMeansOverRows) {
  const std::string path = ::testing::TempDir() + "/ts.csv";
  {
    std::ofstream f(path);
    f << "time,bodies,opener.fx,opener.fy,opener.fz,opener.f,opener.tx,opener.ty,opener.tz\n";
    f << "0,1,0,0,0,0,0,0,0\n";
    f << "0.1,1,-3,0,4,5,0,1,0\n";
    f << "0.2,1,-6,0,8,10,0,3,0\n";
    f << "0.3,1,0,0,0,0,0,0,0\n";
  }
  const WindowMeans w = window_means(path, "opener", 0.1, 0.2, {1, 0, 0}, 0.05);
  EXPECT_EQ(w.rows, 2U);
  EXPECT_DOUBLE_EQ(w.force, 7.5);
  EXPECT_DOUBLE_EQ(w.draft, 4.5);
  EXPECT_DOUBLE_EQ(w.vertical, 6.0);
  EXPECT_DOUBLE_EQ(w.torque, 2.0);
  EXPECT_DOUBLE_EQ(w.max_force_before, 0.0);
  EXPECT_DOUBLE_EQ(window_means(path, "opener", 0, 1, {1, 0, 0}, 0.15).max_force_before, 5.0);
  std::remove(path.c_str());
}

TEST(Disk, BadChoicesAreInputErrors) {
  DiskChoice c;
  c.profile = "no7";
  EXPECT_THROW(check_disk_choice(c), InputError);
  c.profile = "no1";
  c.magnification = 0;
  EXPECT_THROW(check_disk_choice(c), InputError);
  c.magnification = 1000;
  EXPECT_NO_THROW(check_disk_choice(c));
  c.stl = "/no/such/file.stl";
  EXPECT_THROW(check_disk_choice(c), InputError);
}

TEST(Experiment, CaseNames) {
  ExperimentOptions o;
  o.name = "soil-seeding";
  o.disk.profile = "no1";
  o.disk.magnification = 1000;
  o.speed_kmh = 5;
  o.replicate = 2;
  EXPECT_EQ(case_name(o), "soil-seeding_no1_1000x_5kmh_r2");
  o.name = "soil-bin";
  EXPECT_EQ(case_name(o), "soil-bin_r2");
}

TEST(Experiment, ThePlainDiskIsNamedWithoutMagnification) {
  ExperimentOptions o;
  o.name = "soil-cutting";
  o.disk.profile = "original";
  o.replicate = 1;
  EXPECT_EQ(case_name(o), "soil-cutting_original_r1");
  EXPECT_EQ(legacy_case_name(o), "soil-cutting_original_1000x_r1");
  o.name = "soil-seeding";
  o.speed_kmh = 3;
  EXPECT_EQ(case_name(o), "soil-seeding_original_3kmh_r1");
  // Another magnification makes another mesh: it stays in the name.
  o.disk.magnification = 500;
  EXPECT_EQ(case_name(o), "soil-seeding_original_500x_3kmh_r1");
  EXPECT_EQ(legacy_case_name(o), case_name(o));
  o.disk.profile = "no1";
  o.disk.magnification = 1000;
  EXPECT_EQ(legacy_case_name(o), case_name(o));
}

TEST(Experiment, AnOldSweepFolderIsReadAndRenamed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("clod_legacy_{}", ::getpid());
  fs::remove_all(dir);
  ExperimentOptions o;
  o.name = "soil-cutting";
  o.disk.profile = "original";
  const SweepCase c = make_sweep_case(o, "original");
  fs::create_directories(dir / "cases" / "soil-cutting_original_1000x_r1");
  EXPECT_EQ(case_dir(dir.string(), c), dir / "cases" / "soil-cutting_original_1000x_r1");
  SweepPlan plan;
  plan.cases.push_back(c);
  rename_legacy_cases(dir.string(), plan);
  EXPECT_TRUE(fs::is_directory(dir / "cases" / "soil-cutting_original_r1"));
  EXPECT_FALSE(fs::exists(dir / "cases" / "soil-cutting_original_1000x_r1"));
  EXPECT_EQ(case_dir(dir.string(), c), dir / "cases" / "soil-cutting_original_r1");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod::study
