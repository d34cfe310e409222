#include "engine/bond_batch.hpp"

#include <cmath>

#include "contact/bond.hpp"
#include "core/multiversion.hpp"

namespace clod {

namespace {
using F = BondBatch::Field;
}  // namespace

CLOD_MULTIVERSION void batch_bond_update(BondBatch& b, const BondRows& rows, double dt) {
  auto& f = b.f;
  const std::size_t n = b.size;
  auto v3 = [&](int x, std::size_t k) { return Vec3{f[x][k], f[x + 1][k], f[x + 2][k]}; };
  auto put = [&](int x, std::size_t k, const Vec3& v) {
    f[x][k] = v.x;
    f[x + 1][k] = v.y;
    f[x + 2][k] = v.z;
  };
  auto pick = [](bool keep, const Vec3& old, const Vec3& now) {
    return Vec3{keep ? old.x : now.x, keep ? old.y : now.y, keep ? old.z : now.z};
  };
  const bool advance = dt > 0.0;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    // As evaluate_bonds' scalar loop and bond_update, operation for operation.
    const Vec3 d = v3(F::kDx, k);
    const double dist = std::sqrt(norm2(d));
    const double ri = f[F::kRi][k], rj = f[F::kRj][k];
    BondKinematics kin;
    kin.normal = d * (1.0 / dist);
    const double overlap = ri + rj - dist;
    kin.lever_i = ri - 0.5 * overlap;
    kin.lever_j = rj - 0.5 * overlap;
    kin.vi = v3(F::kVix, k);
    kin.vj = v3(F::kVjx, k);
    kin.wi = v3(F::kWix, k);
    kin.wj = v3(F::kWjx, k);
    BondParams p;
    p.normal_stiffness = f[F::kSn][k];
    p.shear_stiffness = f[F::kSt][k];
    const BondSection section = bond_section(rows.radius[k]);
    const BondLoads old{rows.fn[k], rows.ft[k], rows.mn[k], rows.mt[k], rows.normal[k]};
    BondLoads loads = old;
    const double twist = bond_twist(kin.wi, kin.wj, kin.normal, dt);
    const BondResult r = bond_update<true>(p, section, kin, dt, loads);
    const bool apart = dist >= f[F::kReach][k];
    const bool big_twist = !(std::fabs(twist) < 1e-2);
    f[F::kApart][k] = apart ? 1.0 : 0.0;
    f[F::kBigTwist][k] = big_twist ? 1.0 : 0.0;
    // bond_breakage, tension first, then shear; a set-up evaluation (dt = 0) breaks nothing.
    const double end = r.sigma >= f[F::kCritN][k] ? static_cast<double>(BondEnd::tension)
                       : r.tau >= f[F::kCritS][k] ? static_cast<double>(BondEnd::shear)
                                                  : 0.0;
    f[F::kEnd][k] = advance ? end : 0.0;
    // What the caller does not take from this row keeps its value (a select, not a branch).
    // (`|`, not `||`: no branch in the loop, or GCC does not vectorise it)
    const bool skip = (f[F::kLive][k] == 0.0) | apart | big_twist;
    const double acts = skip ? 0.0 : 1.0;
    f[F::kPlain][k] = end * static_cast<double>(advance) == 0.0 ? acts : 0.0;
    const bool keep = skip | !advance;
    const double old_sigma = rows.sigma[k];
    rows.sigma[k] = skip ? old_sigma : r.sigma;
    rows.fn[k] = keep ? old.fn : loads.fn;
    rows.ft[k] = pick(keep, old.ft, loads.ft);
    rows.mn[k] = keep ? old.mn : loads.mn;
    rows.mt[k] = pick(keep, old.mt, loads.mt);
    rows.normal[k] = pick(keep, old.normal, loads.normal);
    put(F::kForceX, k, r.force);
    put(F::kTix, k, r.torque_i);
    put(F::kTjx, k, r.torque_j);
  }
}

}  // namespace clod
