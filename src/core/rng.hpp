#pragma once
// Counter-based random numbers: a value is a pure function of (seed, stream, counter), so results
// never depend on thread count or on the order in which draws are made. The mixer is SplitMix64's
// finaliser (Steele, Lea, Flood 2014), applied to a combination of the three keys.
#include <cmath>
#include <cstdint>

namespace clod {

constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// A 64-bit random word for (seed, stream, counter).
constexpr std::uint64_t random_bits(std::uint64_t seed, std::uint64_t stream,
                                    std::uint64_t counter) {
  return mix64(mix64(mix64(seed + 0x9e3779b97f4a7c15ULL) ^ (stream * 0xd1b54a32d192ed03ULL)) ^
               (counter * 0x8cb92ba72f3d8dd7ULL + 0x632be59bd9b4e019ULL));
}

/// Uniform double in [0, 1) with 53 random bits.
constexpr double random_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  return static_cast<double>(random_bits(seed, stream, counter) >> 11) * 0x1.0p-53;
}

/// A sequential view on one stream: draw() advances the counter. Cheap to copy.
class CounterRng {
 public:
  constexpr CounterRng(std::uint64_t seed, std::uint64_t stream, std::uint64_t start = 0)
      : seed_(seed), stream_(stream), counter_(start) {}
  constexpr double uniform() { return random_uniform(seed_, stream_, counter_++); }
  /// Standard normal by Box-Muller (uses two uniforms; the second value is discarded for purity).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  constexpr std::uint64_t counter() const { return counter_; }

 private:
  std::uint64_t seed_, stream_, counter_;
};

}  // namespace clod
