#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace clod {

TEST(CounterRng, SameKeysSameValues) {
  EXPECT_EQ(random_bits(1, 2, 3), random_bits(1, 2, 3));
  EXPECT_NE(random_bits(1, 2, 3), random_bits(1, 2, 4));
  EXPECT_NE(random_bits(1, 2, 3), random_bits(1, 3, 3));
  EXPECT_NE(random_bits(1, 2, 3), random_bits(2, 2, 3));
}

TEST(CounterRng, UniformMomentsAndRange) {
  CounterRng rng(42, 7);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 3e-3);  // sigma of the mean: 0.29/sqrt(n) = 6.5e-4
  EXPECT_NEAR(var, 1.0 / 12.0, 1.5e-3);
}

TEST(CounterRng, NormalMoments) {
  CounterRng rng(3, 1);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double g = rng.normal();
    sum += g;
    sum2 += g * g;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
}

}  // namespace clod
