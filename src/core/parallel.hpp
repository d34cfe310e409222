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
inline constexpr std::int64_t kLightLoopFactor = 4;

}  // namespace clod
