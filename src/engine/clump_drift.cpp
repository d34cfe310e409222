#include "engine/clump_drift.hpp"

#include <algorithm>

#include "core/multiversion.hpp"

namespace clod {
namespace {

/// Fixed-point iterations of the midpoint rule: each gains a factor |w| dt, and a fixed count
/// gives the same bits every time.
constexpr int kMidpointIterations = 4;

/// Bodies per block: the passes' arrays (a few KiB) stay in L1.
constexpr std::int64_t kBlock = 32;

/// At or above this |phi|^2, for phi = w_b dt/2 in the iteration or w_b dt in the step, the
/// series are not exact to round-off and the body is redone by drift_clump_exact: it turns 0.01
/// rad or more in a step (w = 2,500 rad/s at dt = 4 us).
constexpr double kSeriesLimit = kSmallRotation2;

}  // namespace

void drift_clump_exact(const ClumpDrift& a, std::int64_t k, double h, double dt) {
  const Vec3 L = a.angular_momentum[k];
  const Vec3 inv_i = a.inv_inertia[k];
  const Quat q0 = a.q[k];
  Vec3 wb = cmul(inv_i, rotate_inverse(q0, L));
  for (int it = 0; it < kMidpointIterations; ++it) {
    const Quat qm = q0 * from_rotation_vector(wb * h);
    wb = cmul(inv_i, rotate_inverse(qm, L));
  }
  const Quat q1 = normalized(q0 * from_rotation_vector(wb * dt));
  a.q[k] = q1;
  a.w[k] = rotate(q1, cmul(inv_i, rotate_inverse(q1, L)));
}

// The rule (MODELS.md section 5): over the drift L is constant in the world frame and
//   q_mid = q0 exp(w_b(q_mid) dt/2),  q1 = q0 exp(w_b(q_mid) dt),  w_b(q) = I^-1 R(q)^T L.
// Since R(q0 e)^T L = R(e)^T (R(q0)^T L), the iteration needs L in the body frame at q0 once and
// then only the small rotation R(e)^T = R(-phi), phi = w_b dt/2, by Rodrigues' formula
//   R(-phi) u = u - s (phi x u) + c (phi x (phi x u)),
//   s = sin|phi|/|phi| = 1 - a/6 + a^2/120,  c = (1 - cos|phi|)/|phi|^2 = 1/2 - a/24 + a^2/720,
// a = |phi|^2 (the next terms, a^3/5040 and a^3/40320, are below 2.5e-16 for a < 1e-4).
CLOD_MULTIVERSION_AVX2 void drift_clumps(const ClumpDrift& a, std::int64_t k0, std::int64_t k1,
                                         double h, double dt, const Vec3 g) {
  alignas(64) double lx[kBlock], ly[kBlock], lz[kBlock];              // L in the body frame at q0
  alignas(64) double ix[kBlock], iy[kBlock], iz[kBlock];              // I^-1, principal
  alignas(64) double wx[kBlock], wy[kBlock], wz[kBlock];              // w_b, iterated
  alignas(64) double gx[kBlock], gy[kBlock], gz[kBlock];              // L in the world frame
  alignas(64) double qw[kBlock], qx[kBlock], qy[kBlock], qz[kBlock];  // q0, then q1
  alignas(64) double worst[kBlock];                                   // largest |phi|^2 seen
  for (std::int64_t base = k0; base < k1; base += kBlock) {
    const std::int64_t n = std::min(kBlock, k1 - base);
    for (std::int64_t r = 0; r < n; ++r) {
      const std::int64_t k = base + r;
      const Vec3 vk = a.v[k] + (a.force[k] * a.inv_mass[k] + g) * h;
      a.v[k] = vk;
      a.x[k] += vk * dt;
      const Vec3 L = a.angular_momentum[k] + a.torque[k] * h;
      a.angular_momentum[k] = L;
      const Quat q0 = a.q[k];
      const Vec3 lb = rotate_inverse(q0, L);
      gx[r] = L.x;
      gy[r] = L.y;
      gz[r] = L.z;
      qw[r] = q0.w;
      qx[r] = q0.x;
      qy[r] = q0.y;
      qz[r] = q0.z;
      const Vec3 inv_i = a.inv_inertia[k];
      lx[r] = lb.x;
      ly[r] = lb.y;
      lz[r] = lb.z;
      ix[r] = inv_i.x;
      iy[r] = inv_i.y;
      iz[r] = inv_i.z;
      wx[r] = inv_i.x * lb.x;
      wy[r] = inv_i.y * lb.y;
      wz[r] = inv_i.z * lb.z;
      worst[r] = 0.0;
    }
    // A block whose iterates all repeat exactly stops: the map is a fixed function of w, so every
    // later iterate would be the same bits, and the result is the full count's. (Slow bodies,
    // most of a settled bed, and bodies that do not turn, reach it in one to three iterations.)
    for (int it = 0; it < kMidpointIterations; ++it) {
      int moved = 0;
#pragma GCC ivdep
      for (std::int64_t r = 0; r < n; ++r) {
        const double px = wx[r] * h, py = wy[r] * h, pz = wz[r] * h;
        const double a2 = px * px + py * py + pz * pz;
        worst[r] = std::max(worst[r], a2);
        const double s = 1.0 - a2 * (1.0 / 6.0) + a2 * a2 * (1.0 / 120.0);
        const double c = 0.5 - a2 * (1.0 / 24.0) + a2 * a2 * (1.0 / 720.0);
        const double ux = lx[r], uy = ly[r], uz = lz[r];
        const double cx = py * uz - pz * uy, cy = pz * ux - px * uz, cz = px * uy - py * ux;
        const double dx = py * cz - pz * cy, dy = pz * cx - px * cz, dz = px * cy - py * cx;
        const double nx = ix[r] * ((ux - s * cx) + c * dx);
        const double ny = iy[r] * ((uy - s * cy) + c * dy);
        const double nz = iz[r] * ((uz - s * cz) + c * dz);
        moved |= static_cast<int>(nx != wx[r]) | static_cast<int>(ny != wy[r]) |
                 static_cast<int>(nz != wz[r]);
        wx[r] = nx;
        wy[r] = ny;
        wz[r] = nz;
      }
      if (moved == 0) {
        break;
      }
    }
    // The step q1 = q0 exp(w_b dt) by the small-rotation series, then normalised, and
    // w = R(q1) I^-1 R(q1)^T L: a pass over the block, vectorised.
#pragma GCC ivdep
    for (std::int64_t r = 0; r < n; ++r) {
      const Vec3 phi{wx[r] * dt, wy[r] * dt, wz[r] * dt};
      const double a2 = norm2(phi);
      worst[r] = std::max(worst[r], a2);
      const Quat q0{qw[r], qx[r], qy[r], qz[r]};
      const Quat q1 = normalized(q0 * from_small_rotation_vector(phi, a2));
      const Vec3 L{gx[r], gy[r], gz[r]};
      const Vec3 wk = rotate(q1, cmul(Vec3{ix[r], iy[r], iz[r]}, rotate_inverse(q1, L)));
      qw[r] = q1.w;
      qx[r] = q1.x;
      qy[r] = q1.y;
      qz[r] = q1.z;
      wx[r] = wk.x;
      wy[r] = wk.y;
      wz[r] = wk.z;
    }
    for (std::int64_t r = 0; r < n; ++r) {
      const std::int64_t k = base + r;
      if (worst[r] >= kSeriesLimit) {
        drift_clump_exact(a, k, h, dt);
        continue;
      }
      a.q[k] = Quat{qw[r], qx[r], qy[r], qz[r]};
      a.w[k] = Vec3{wx[r], wy[r], wz[r]};
    }
  }
}

}  // namespace clod
