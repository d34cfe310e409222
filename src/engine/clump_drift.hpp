#pragma once
// The drift of rigid clumps (MODELS.md section 5): the half kick of the translation and of the
// world angular momentum, then the torque-free rotation over the step by the implicit midpoint
// rule. Bodies are taken in blocks and each stage of the rule runs as one pass over the block, so
// that the bodies' chains of dependent operations overlap (and vectorise) instead of waiting on
// one another; a body gives the same bits in any block, so any thread count gives the same bits.
#include <cstdint>

#include "core/quat.hpp"
#include "core/vec3.hpp"

namespace clod {

/// The body arrays the drift reads and writes.
struct ClumpDrift {
  Vec3* x;
  Vec3* v;
  Vec3* w;
  Vec3* angular_momentum;
  Quat* q;
  const Vec3* force;
  const Vec3* torque;
  const double* inv_mass;
  const Vec3* inv_inertia;  ///< principal, body frame
};

/// Bodies [k0, k1): v += (F/m + g) h, x += v dt, L += T h, then the orientation over dt with L
/// constant, and w from the new orientation. h = dt/2.
void drift_clumps(const ClumpDrift& a, std::int64_t k0, std::int64_t k1, double h, double dt,
                  Vec3 g);

/// One body by the same rule with the exact exponential map at every angle: the reference the
/// blocks reproduce (to round-off) and the path of a body that turns 0.01 rad or more in a step,
/// where the blocks' series would lose accuracy. Its L has had the half kick.
void drift_clump_exact(const ClumpDrift& a, std::int64_t k, double h, double dt);

}  // namespace clod
