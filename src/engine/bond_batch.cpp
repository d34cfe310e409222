#include "engine/bond_batch.hpp"

#include <cmath>

#include "contact/bond.hpp"
#include "core/multiversion.hpp"

namespace clod {

namespace {
using F = BondBatch::Field;
}  // namespace

CLOD_MULTIVERSION void batch_bond_update(BondBatch& b, double dt) {
  auto& f = b.f;
  const std::size_t n = b.size;
  auto v3 = [&](int x, std::size_t k) { return Vec3{f[x][k], f[x + 1][k], f[x + 2][k]}; };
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
    const BondSection section = bond_section(f[F::kRadius][k]);
    BondLoads loads{f[F::kFn][k], v3(F::kFtx, k), f[F::kMn][k], v3(F::kMtx, k), v3(F::kNx, k)};
    const double twist = bond_twist(kin.wi, kin.wj, kin.normal, dt);
    const BondResult r = bond_update<true>(p, section, kin, dt, loads);
    f[F::kApart][k] = dist >= f[F::kReach][k] ? 1.0 : 0.0;
    f[F::kBigTwist][k] = std::fabs(twist) < 1e-2 ? 0.0 : 1.0;
    // bond_breakage, tension first, then shear; a set-up evaluation (dt = 0) breaks nothing.
    const double end = r.sigma >= f[F::kCritN][k] ? static_cast<double>(BondEnd::tension)
                       : r.tau >= f[F::kCritS][k] ? static_cast<double>(BondEnd::shear)
                                                  : 0.0;
    f[F::kEnd][k] = dt > 0.0 ? end : 0.0;
    f[F::kFn][k] = loads.fn;
    f[F::kFtx][k] = loads.ft.x;
    f[F::kFty][k] = loads.ft.y;
    f[F::kFtz][k] = loads.ft.z;
    f[F::kMn][k] = loads.mn;
    f[F::kMtx][k] = loads.mt.x;
    f[F::kMty][k] = loads.mt.y;
    f[F::kMtz][k] = loads.mt.z;
    f[F::kNx][k] = loads.normal.x;
    f[F::kNy][k] = loads.normal.y;
    f[F::kNz][k] = loads.normal.z;
    f[F::kForceX][k] = r.force.x;
    f[F::kForceY][k] = r.force.y;
    f[F::kForceZ][k] = r.force.z;
    f[F::kTix][k] = r.torque_i.x;
    f[F::kTiy][k] = r.torque_i.y;
    f[F::kTiz][k] = r.torque_i.z;
    f[F::kTjx][k] = r.torque_j.x;
    f[F::kTjy][k] = r.torque_j.y;
    f[F::kTjz][k] = r.torque_j.z;
    f[F::kSigma][k] = r.sigma;
    f[F::kTau][k] = r.tau;
  }
}

}  // namespace clod
