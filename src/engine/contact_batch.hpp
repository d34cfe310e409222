#pragma once
// The arithmetic of the force stage over a batch of contacts, struct of arrays and branch-free, so
// that the compiler vectorises it (SSE2, and AVX2 through function multi-versioning where the CPU
// has it). IEEE add, multiply, divide and square root are correctly rounded in every ISA and the
// build does not contract to FMA, so every version gives the same bits.
#include <cstddef>
#include <cstdint>

#include "contact/pair_table.hpp"

namespace clod {

/// A fixed-capacity batch of sphere-sphere or sphere-wall contacts, one array per scalar. The
/// capacity is a compile-time constant so that every field is a constant offset from one base:
/// filling a row is one store per value. About 30 KiB, so that it stays in the L1 cache.
struct ContactBatch {
  static constexpr std::size_t kCapacity = 128;
  enum Field : int {
    // pairs: dx = x_i - x_j and dist2 in; the normal, overlap and levers are derived.
    // walls: the normal, overlap, levers, R* and m* are given directly.
    kDx,
    kDy,
    kDz,
    kDist2,
    kRi,
    kRj,
    kInvMi,
    kInvMj,
    kNx,
    kNy,
    kNz,
    kOverlap,
    kLeverI,
    kLeverJ,
    kRollI,
    kRollJ,
    kREff,
    kMEff,
    kDvx,
    kDvy,
    kDvz,
    kWix,
    kWiy,
    kWiz,
    kWjx,
    kWjy,
    kWjz,
    kSix,
    kSiy,
    kSiz,
    kSjx,
    kSjy,
    kSjz,
    kLimitI,
    kLimitJ,
    kXix,
    kXiy,
    kXiz,  // tangential spring, in and out
    kFx,
    kFy,
    kFz,
    kTix,
    kTiy,
    kTiz,
    kTjx,
    kTjy,
    kTjz,
    // per-contact law (filled only when the batch mixes material pairs)
    kEStar,
    kGStar,
    kDamping,
    kTanRatio,
    kFriction,
    kClamp,
    kMuRoll,
    kFieldCount
  };
  alignas(64) double f[kFieldCount][kCapacity];
  std::int32_t index[kCapacity];  ///< pair (or wall-pair) index of each row
  std::int32_t owner[kCapacity];  ///< sphere i of each row
  const PairLaw* law[kCapacity];  ///< the row's law
  std::size_t size = 0;
  bool mixed = false;    ///< rows have different laws (then the law fields are filled)
  bool limiter = false;  ///< some row uses the rolling limiter (then kLimitI/J are filled)
};

/// Pairs only: normal, overlap, levers r - delta/2 (also set as the rolling levers, right for
/// bodies of one sphere), R* and m* from dx, dist2, radii and inverse masses.
void batch_pair_geometry(ContactBatch& b);
/// Hertz-Mindlin with the tangential spring and standard rolling resistance (MODELS.md 1-2) on
/// every row; `history_dt` advances the springs (0 = set-up evaluation).
void batch_hertz_mindlin(ContactBatch& b, double history_dt);

}  // namespace clod
