#pragma once
// When a loop is worth an OpenMP team. Forking and joining costs microseconds, and on a machine
// whose cores are shared a join can wait a whole scheduler slice for a descheduled thread, so
// small systems run serially. Results do not depend on this: every loop gives the same bits in
// any split.
#include <cstdint>

namespace clod {

/// The default of `simulation.parallel_min`: the fewest spheres for which a loop of about a
/// hundred nanoseconds per sphere (contacts, neighbour lists) runs on a thread team.
inline constexpr std::int64_t kDefaultParallelMin = 4096;
/// Loops of a few nanoseconds per element (integration, copies, sums) need this many times more.
/// 1: once the heavy loops run on a team, the light ones must too, or the serial thread pulls
/// every array the other threads just wrote across the cores (measured on the 10,313-sphere
/// straw tube on 2 threads: integration 1.4 s -> 0.7 s per 3,000 steps with the light loops on
/// the team; a factor of 4 kept them serial up to 16,384 spheres).
inline constexpr std::int64_t kLightLoopFactor = 1;

/// Thread t of `team` takes items [share_begin(n, t, team), share_begin(n, t + 1, team)): the
/// force stage's ranges and the one-sphere integration split the spheres alike, so that a
/// sphere's cache lines stay on one core from one stage to the next.
constexpr std::int64_t share_begin(std::int64_t n, std::int64_t t, std::int64_t team) {
  return n * t / team;
}

}  // namespace clod
