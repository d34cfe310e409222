#pragma once
// The arithmetic of the bond stage over a batch of consecutive bonds, branch-free, so that the
// compiler vectorises it (SSE2, and AVX2 and AVX-512 through function multi-versioning), like the
// contact batch (engine/contact_batch.hpp). Each row runs exactly the operations of the scalar
// `bond_update` (contact/bond.hpp) with the small-twist form of the follow rotation, so a row
// gives the same bits as the scalar law; rows whose twist is not small are flagged and redone by
// the caller with the scalar law. Row k is bond b0 + k: the pair's motion and the law's constants
// come in columns (gathered through the sphere indices), the bond's stored loads are read and
// written in the bond store's own arrays, so they are neither copied in nor out.
#include <cstddef>
#include <cstdint>

#include "core/vec3.hpp"

namespace clod {

struct BondBatch {
  static constexpr std::size_t kCapacity = 64;
  enum Field : int {
    // in: the pair (d = x_i - x_j), radii, motion and the bond's law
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
    kSn,
    kSt,
    kReach,  ///< sum of the contact radii
    kCritN,  ///< sigma_c, Pa
    kCritS,  ///< tau_c, Pa
    kLive,   ///< 1 when the bond is intact at the start of the step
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
    kApart,     ///< 1 when the contact spheres no longer overlap (dist >= reach)
    kBigTwist,  ///< 1 when |twist| >= 1e-2: the row must be redone with the scalar law
    kEnd,       ///< the breakage criteria of the new loads (dt > 0): a BondEnd, 0 = intact
    kPlain,     ///< 1 when the row is live, holds together and is not redone: its load acts
    kFieldCount
  };
  alignas(64) double f[kFieldCount][kCapacity];
  std::size_t size = 0;
};

/// The bond store's per-bond arrays from the batch's first bond on (row k is element k).
struct BondRows {
  const double* radius;  ///< R_B
  double* fn;
  Vec3* ft;
  double* mn;
  Vec3* mt;
  Vec3* normal;
  double* sigma;
};

/// Updates every live row's loads by one step of length dt (> 0) and computes its force, torques
/// and stresses; dt = 0 evaluates the current loads (set-up) without advancing them. A row's new
/// loads are stored when dt > 0 and its stress always, unless it is not live, its spheres are
/// apart or its twist is big: those keep what they hold.
void batch_bond_update(BondBatch& b, const BondRows& rows, double dt);

}  // namespace clod
