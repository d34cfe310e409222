#include "core/reduce.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>
#include "../thread_count.hpp"

namespace clod {
namespace {

/// Terms of very different magnitudes and signs, so that any change of summation order shows.
double term(std::size_t k) {
  const double s = (k % 3 == 0) ? -1.0 : 1.0;
  return s * std::exp(static_cast<double>(k % 61) - 30.0) * (1.0 + 1e-3 * static_cast<double>(k));
}

/// The order the header documents: blocks of 2048 summed left to right, then the block sums.
double blocked_reference(std::size_t n) {
  double total = 0.0;
  for (std::size_t b = 0; b * 2048 < n; ++b) {
    double s = 0.0;
    for (std::size_t k = b * 2048; k < std::min(n, (b + 1) * 2048); ++k) s += term(k);
    total += s;
  }
  return total;
}

std::uint64_t bits(double x) {
  std::uint64_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

using test::ThreadCount;

TEST(DeterministicSum, EmptyAndSmall) {
  EXPECT_EQ(deterministic_sum(0, term), 0.0);
  EXPECT_EQ(deterministic_sum(1, term), term(0));
  EXPECT_EQ(deterministic_sum(5, [](std::size_t k) { return static_cast<double>(k); }), 10.0);
}

TEST(DeterministicSum, FollowsTheDocumentedBlockOrder) {
  for (std::size_t n : {std::size_t{1}, std::size_t{2047}, std::size_t{2048}, std::size_t{2049},
                        std::size_t{4096}, std::size_t{100003}}) {
    SCOPED_TRACE(n);
    EXPECT_EQ(bits(deterministic_sum(n, term)), bits(blocked_reference(n)));
  }
}

TEST(DeterministicSum, SameBitsForAnyThreadCount) {
  for (std::size_t n : {std::size_t{2049}, std::size_t{65536}, std::size_t{300001}}) {
    SCOPED_TRACE(n);
    double one = 0.0;
    {
      ThreadCount t(1);
      one = deterministic_sum(n, term, 1);
    }
    EXPECT_EQ(bits(deterministic_sum(n, term, 1 << 30)), bits(one)) << "serial below parallel_min";
    for (int threads : {2, 3, 4, 7}) {
      ThreadCount t(threads);
      // parallel_min = 1: a thread team for any size.
      EXPECT_EQ(bits(deterministic_sum(n, term, 1)), bits(one)) << threads << " threads";
    }
  }
}

TEST(DeterministicSum, IsAccurate) {
  const std::size_t n = 100003;
  long double exact = 0.0L;
  double scale = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    exact += static_cast<long double>(term(k));
    scale += std::fabs(term(k));
  }
  EXPECT_NEAR(deterministic_sum(n, term), static_cast<double>(exact), 1e-14 * scale);
}

}  // namespace
}  // namespace clod
