// study/experiment: the traits each experiment states (study/experiments/) as the rooms above
// read them (uses_disk, the case names, the cost model, the report's order and the paper's
// figures), and the defaults for a name that is not an experiment.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "study/experiment/experiment.hpp"
#include "study/report/paper_values.hpp"
#include "study/sweep/sweep_plan.hpp"

namespace clod::study {
namespace {

TEST(ExperimentTraits, TheCutsTakeADiskAndTheSeedingsASpeed) {
  std::vector<std::string> disk, speed;
  for (const std::string& n : experiment_names()) {
    if (experiment_traits(n).takes_disk) {
      disk.push_back(n);
    }
    if (experiment_traits(n).takes_speed) {
      speed.push_back(n);
    }
    EXPECT_EQ(uses_disk(n), experiment_traits(n).takes_disk) << n;
  }
  EXPECT_EQ(disk, (std::vector<std::string>{"soil-cutting", "soil-seeding", "straw-cutting",
                                            "straw-seeding"}));
  EXPECT_EQ(speed, (std::vector<std::string>{"soil-seeding", "straw-seeding"}));
  EXPECT_TRUE(experiment_traits("repose").takes_method);
  EXPECT_FALSE(experiment_traits("cone").takes_method);
}

TEST(ExperimentTraits, UnknownNameGetsTheDefaults) {
  const ExperimentTraits& t = experiment_traits("no-such-experiment");
  EXPECT_FALSE(t.takes_disk);
  EXPECT_FALSE(t.takes_speed);
  EXPECT_EQ(t.prepares, Prepared::nothing);
  EXPECT_EQ(t.order, kUnordered);
  EXPECT_TRUE(t.primary.key.empty());
  EXPECT_FALSE(uses_disk("no-such-experiment"));
}

TEST(ExperimentTraits, PreparedStatesAreMadeByTheirOwnExperiments) {
  EXPECT_EQ(preparing_experiment(experiment_traits("soil-cutting").prepares), "soil-bin");
  EXPECT_EQ(preparing_experiment(experiment_traits("straw-seeding").prepares), "straw-tube");
  EXPECT_EQ(preparing_experiment(experiment_traits("cone").prepares), "soil-bin");
  EXPECT_TRUE(preparing_experiment(experiment_traits("soil-bin").prepares).empty());
  const auto names = experiment_names();
  for (const Prepared p : {Prepared::soil_bed, Prepared::straw_tube}) {
    EXPECT_NE(std::find(names.begin(), names.end(), preparing_experiment(p)), names.end());
  }
}

TEST(ExperimentTraits, CostGoesAsOneOverSpeedForTheSeedings) {
  ExperimentOptions o;
  o.name = "straw-seeding";
  o.speed_kmh = 5.0;
  const double at5 = estimated_wall(o);
  EXPECT_GT(at5, 0.0);
  o.speed_kmh = 1.0;
  EXPECT_DOUBLE_EQ(estimated_wall(o), 5.0 * at5);  // a fixed length cut at a fifth of the speed
  o.speed_kmh = 0.0;                               // not given: the time at 5 km/h
  EXPECT_DOUBLE_EQ(estimated_wall(o), at5);
  o.name = "soil-cutting";
  o.speed_kmh = 1.0;  // no speed: the speed changes nothing
  const double cut = estimated_wall(o);
  o.speed_kmh = 3.0;
  EXPECT_DOUBLE_EQ(estimated_wall(o), cut);
  o.name = "drop";
  EXPECT_EQ(estimated_wall(o), 0.0);  // not measured
}

TEST(ExperimentTraits, ThePapersOrderAndFigures) {
  EXPECT_LT(experiment_traits("soil-cutting").order, experiment_traits("soil-seeding").order);
  EXPECT_LT(experiment_traits("soil-seeding").order, experiment_traits("straw-cutting").order);
  EXPECT_LT(experiment_traits("straw-cutting").order, experiment_traits("straw-seeding").order);
  EXPECT_LT(experiment_traits("straw-seeding").order, experiment_traits("cone").order);
  EXPECT_EQ(paper_figure("soil-cutting"), "Figure 12");
  EXPECT_EQ(paper_figure("straw-seeding"), "Figure 15");
  EXPECT_EQ(primary_figure("soil-seeding").key, "peak_force");
  EXPECT_EQ(primary_figure("straw-cutting").key, "broken_percent");
  EXPECT_TRUE(primary_figure("straw-cutting").larger_is_better);
  EXPECT_TRUE(primary_figure("shear").key.empty());
}

}  // namespace
}  // namespace clod::study
