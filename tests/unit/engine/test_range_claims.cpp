// RangeClaims (engine/contact_forces.hpp): the force stage's ranges of each phase handed out to a
// team. Every range of a phase must be run exactly once, by some thread, whatever the threads'
// speeds; a thread takes its own share's ranges first, in order.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"
#include "engine/contact_forces.hpp"

namespace clod {
namespace {

/// range_begin of `ranges` ranges of `size` spheres each over n spheres (the last one shorter).
std::vector<std::int32_t> uniform_ranges(std::int32_t n, std::int32_t size) {
  std::vector<std::int32_t> rb{0};
  while (rb.back() < n) {
    rb.push_back(std::min(n, rb.back() + size));
  }
  return rb;
}

/// The ranges of `phase` (r % 2 == phase), in order.
std::vector<std::int64_t> phase_ranges(std::int64_t ranges, int phase) {
  std::vector<std::int64_t> out;
  for (std::int64_t r = phase; r < ranges; r += 2) {
    out.push_back(r);
  }
  return out;
}

TEST(RangeClaims, OneThreadAloneTakesItsShareInOrderThenTheOthersNearestFirst) {
  const std::vector<std::int32_t> rb = uniform_ranges(1200, 100);  // 12 ranges
  const auto ranges = static_cast<std::int64_t>(rb.size()) - 1;
  RangeClaims claims;
  claims.reset(rb.data(), ranges, 1200, 3);  // shares of 400 spheres: ranges 0-3, 4-7, 8-11
  ASSERT_EQ(claims.team(), 3);
  // Thread 1 runs alone: its even ranges 4, 6; then the nearest of the others': thread 0's from
  // its back (2, 0), then thread 2's from its front (8, 10).
  std::vector<std::int64_t> got;
  for (std::int64_t r = claims.next(0, 1); r >= 0; r = claims.next(0, 1)) {
    got.push_back(r);
  }
  EXPECT_EQ(got, (std::vector<std::int64_t>{4, 6, 2, 0, 8, 10}));
  // The odd phase is untouched by the even one, and thread 0 alone takes 1, 3, then 5, 7, 9, 11.
  got.clear();
  for (std::int64_t r = claims.next(1, 0); r >= 0; r = claims.next(1, 0)) {
    got.push_back(r);
  }
  EXPECT_EQ(got, (std::vector<std::int64_t>{1, 3, 5, 7, 9, 11}));
  EXPECT_EQ(claims.next(1, 2), -1);
}

TEST(RangeClaims, EveryRangeOnceOnAnyTeam) {
  const int saved = omp_get_max_threads();
  for (const std::int32_t n : {0, 50, 130, 1000, 25000}) {
    for (const std::int32_t size : {7, 128, 300}) {
      const std::vector<std::int32_t> rb = uniform_ranges(n, size);
      const auto ranges = static_cast<std::int64_t>(rb.size()) - 1;
      for (int team = 2; team <= 6; ++team) {
        omp_set_num_threads(team);
        RangeClaims claims;
        claims.reset(rb.data(), ranges, n, team);
        std::vector<std::vector<std::int64_t>> taken(static_cast<std::size_t>(team));
#pragma omp parallel num_threads(team)
        {
          const int t = omp_get_thread_num();
          for (int phase = 0; phase < 2; ++phase) {
            for (std::int64_t r = claims.next(phase, t); r >= 0; r = claims.next(phase, t)) {
              taken[static_cast<std::size_t>(t)].push_back(r);
              if (t == 0) {  // a slow thread: the others take part of its share
                volatile double sink = 0.0;
                for (int k = 0; k < 20000; ++k) {
                  sink = sink + 1.0;
                }
              }
            }
#pragma omp barrier
          }
        }
        for (int phase = 0; phase < 2; ++phase) {
          std::vector<std::int64_t> all;
          for (const auto& mine : taken) {
            for (const std::int64_t r : mine) {
              if (r % 2 == phase) {
                all.push_back(r);
              }
            }
          }
          std::sort(all.begin(), all.end());
          EXPECT_EQ(all, phase_ranges(ranges, phase))
              << "n " << n << ", ranges of " << size << ", team " << team << ", phase " << phase;
        }
      }
    }
  }
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace clod
