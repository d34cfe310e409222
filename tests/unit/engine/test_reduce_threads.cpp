// deterministic_sum (core/reduce.hpp) as the engine runs it, with OpenMP on: the bits must not
// depend on the thread count. (tests/unit/core checks its order and accuracy.)
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/reduce.hpp"

namespace clod {
namespace {

TEST(DeterministicSumThreads, SameBitsOnOneToEightThreads) {
  auto term = [](std::size_t k) {
    return std::sin(static_cast<double>(k)) * std::exp(static_cast<double>(k % 50) - 25.0);
  };
  const std::size_t n = 250001;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const double one = deterministic_sum(n, term, 1);
  for (int threads = 2; threads <= 8; ++threads) {
    omp_set_num_threads(threads);
    const double many = deterministic_sum(n, term, 1);  // always a team
    EXPECT_EQ(std::memcmp(&one, &many, sizeof one), 0) << threads << " threads";
  }
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace clod
