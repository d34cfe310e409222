#pragma once
// The arithmetic of the bond stage over a batch of bonds, struct of arrays and branch-free, so
// that the compiler vectorises it (SSE2, and AVX2 through function multi-versioning), like the
// contact batch (engine/contact_batch.hpp). Each row runs exactly the operations of the scalar
// `bond_update` (contact/bond.hpp) with the small-twist form of the follow rotation, so a row
// gives the same bits as the scalar law; rows whose twist is not small are flagged and redone by
// the caller with the scalar law.
#include <cstddef>
#include <cstdint>

namespace clod {

struct BondBatch {
  static constexpr std::size_t kCapacity = 64;
  enum Field : int {
    // in: the pair (d = x_i - x_j), radii, motion, the bond's law and stored loads
    kDx,
    kDy,
    kDz,
    kRi,
    kRj,
    kVix,
    kViy,
    kViz,
    kVjx,
    kVjy,
    kVjz,
    kWix,
    kWiy,
    kWiz,
    kWjx,
    kWjy,
    kWjz,
    kRadius,  ///< R_B
    kSn,
    kSt,
    kReach,  ///< sum of the contact radii
    kCritN,  ///< sigma_c, Pa
    kCritS,  ///< tau_c, Pa
    kFn,
    kFtx,
    kFty,
    kFtz,
    kMn,
    kMtx,
    kMty,
    kMtz,
    kNx,
    kNy,
    kNz,  // in and out (the new loads)
    // out
    kForceX,
    kForceY,
    kForceZ,
    kTix,
    kTiy,
    kTiz,
    kTjx,
    kTjy,
    kTjz,
    kSigma,
    kTau,
    kApart,     ///< 1 when the contact spheres no longer overlap (dist >= reach)
    kBigTwist,  ///< 1 when |twist| >= 1e-2: the row must be redone with the scalar law
    kEnd,       ///< the breakage criteria of the new loads (dt > 0): a BondEnd, 0 = intact
    kFieldCount
  };
  alignas(64) double f[kFieldCount][kCapacity];
  std::int32_t index[kCapacity];  ///< bond of each row
  std::size_t size = 0;
};

/// Updates every row's loads by one step of length dt (> 0) and computes its force, torques and
/// stresses; dt = 0 evaluates the current loads (set-up) without advancing them.
void batch_bond_update(BondBatch& b, double dt);

}  // namespace clod
