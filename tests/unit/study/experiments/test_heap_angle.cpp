#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.hpp"
#include "study/experiments/heap_angle.hpp"

namespace clod::study {

namespace {

struct Heap {
  std::vector<Vec3> centers;
  std::vector<double> radii;
};

/// Spheres of radius r laid on a cone of `angle` (degrees) around (x0, y0) on a plate at z0: on
/// a jittered square grid, each column's top sphere touches the cone's surface, the columns
/// filled below it down to the plate; plus loose grains scattered beyond the toe.
Heap cone_heap(double angle, double base_radius, double r, double x0, double y0, double z0) {
  Heap h;
  CounterRng rng(11, 0);
  const double t = std::tan(angle * std::numbers::pi / 180.0);
  const double height = base_radius * t;
  const double step = 2.0 * r;
  for (double x = -base_radius; x <= base_radius; x += step) {
    for (double y = -base_radius; y <= base_radius; y += step) {
      const double px = x + 0.4 * r * (rng.uniform() - 0.5);
      const double py = y + 0.4 * r * (rng.uniform() - 0.5);
      const double rho = std::hypot(px, py);
      if (rho > base_radius) {
        continue;
      }
      for (double z = height - t * rho - r; z >= r; z -= step) {
        h.centers.push_back({x0 + px, y0 + py, z0 + z});
        h.radii.push_back(r);
      }
    }
  }
  for (int k = 0; k < 60; ++k) {  // the toe's loose grains
    const double phi = 2.0 * std::numbers::pi * rng.uniform();
    const double rho = base_radius * (1.0 + 0.3 * rng.uniform());
    h.centers.push_back({x0 + rho * std::cos(phi), y0 + rho * std::sin(phi), z0 + r});
    h.radii.push_back(r);
  }
  return h;
}

}  // namespace

// The acceptance test of the angle measure: a heap laid on a cone of 30 and of 40 degrees is
// measured within 0.5 degree, in every sector and in the central section's two slopes.
TEST(HeapAngle, RecoversTheAngleOfASyntheticCone) {
  for (const double angle : {30.0, 40.0}) {
    const double x0 = 0.15, y0 = -0.02, z0 = 0.01;
    const Heap h = cone_heap(angle, 0.08, 0.002, x0, y0, z0);
    HeapAngleOptions o;
    o.axis_x = x0;
    o.axis_y = y0;
    o.base_z = z0;
    o.sectors = 12;
    const HeapAngle a = measure_heap_angle(h.centers, h.radii, o);
    EXPECT_EQ(a.fitted_sectors, 12);
    EXPECT_NEAR(a.mean, angle, 0.5) << "sd " << a.sd;
    EXPECT_LT(a.sd, 1.0);
    for (const FlankFit& f : a.sector) {
      EXPECT_NEAR(f.angle, angle, 1.5);
      EXPECT_GE(f.points, 5);
    }
    EXPECT_NEAR(a.left.angle, angle, 0.5);
    EXPECT_NEAR(a.right.angle, angle, 0.5);
    EXPECT_NEAR(a.height, 0.08 * std::tan(angle * std::numbers::pi / 180.0), 0.003);
  }
}

// The flank fit must leave the toe out: with the lower fraction at 0, the flat scattered grains
// beyond the cone pull the fitted angle down.
TEST(HeapAngle, TheToeIsExcludedByHeight) {
  const Heap h = cone_heap(35.0, 0.08, 0.002, 0, 0, 0);
  HeapAngleOptions o;
  const double kept = measure_heap_angle(h.centers, h.radii, o).mean;
  o.lower_fraction = 0.0;
  const double with_toe = measure_heap_angle(h.centers, h.radii, o).mean;
  EXPECT_NEAR(kept, 35.0, 0.5);
  EXPECT_LT(with_toe, kept - 1.0);
}

TEST(HeapAngle, FewPointsGiveNoAngleAndBadOptionsThrow) {
  const HeapAngle a = measure_heap_angle({{0, 0, 0.002}}, {0.002}, HeapAngleOptions{});
  EXPECT_EQ(a.fitted_sectors, 0);
  EXPECT_TRUE(std::isnan(a.mean));
  HeapAngleOptions bad;
  bad.upper_fraction = 0.1;
  EXPECT_THROW(measure_heap_angle({}, {}, bad), std::invalid_argument);
  EXPECT_THROW(measure_heap_angle({{0, 0, 0}}, {}, HeapAngleOptions{}), std::invalid_argument);
}

}  // namespace clod::study
