#include "engine/contact_batch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/eepa.hpp"
#include "contact/hertz_mindlin.hpp"
#include "contact/jkr.hpp"
#include "contact/rolling.hpp"
#include "core/multiversion.hpp"

namespace clod {

/// Per-row law parameters, needed only when the rows' laws differ.
void fill_laws(ContactBatch& b) {
  using F = ContactBatch::Field;
  constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  if (!b.mixed) {
    return;
  }
  for (std::size_t k = 0; k < b.size; ++k) {
    const PairLaw& law = *b.law[k];
    b.f[F::kEStar][k] = law.hertz.e_star;
    b.f[F::kGStar][k] = law.hertz.g_star;
    b.f[F::kDamping][k] = law.hertz.damping;
    b.f[F::kTanRatio][k] = law.hertz.tangential_ratio;
    b.f[F::kFriction][k] = law.hertz.friction;
    b.f[F::kClamp][k] = tension_floor(law.hertz.clamp_tension);
    b.f[F::kMuRoll][k] = law.rolling.model == RollingModel::standard ? law.rolling.friction : 0.0;
    if (b.limiter && !law.rolling.limiter) {
      b.f[F::kLimitI][k] = kNoLimit;
      b.f[F::kLimitJ][k] = kNoLimit;
    }
  }
  if (!b.extended) {
    return;
  }
  for (std::size_t k = 0; k < b.size; ++k) {
    const PairLaw& law = *b.law[k];
    b.f[F::kJkrC][k] = law.cohesive ? law.jkr.c : 0.0;
    b.f[F::kJkrAtt][k] = law.jkr.attraction;
    b.f[F::kJkrCut][k] = law.jkr.cutoff_factor;
    b.f[F::kJkrStart][k] = law.jkr.start_factor;
    b.f[F::kMuRollC][k] = law.rolling.model == RollingModel::epsd ? law.rolling.friction : 0.0;
    b.f[F::kRollDamp][k] = law.rolling.damping;
  }
}

CLOD_MULTIVERSION void batch_pair_geometry(ContactBatch& b) {
  auto& f = b.f;
  const std::size_t n = b.size;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = f[ContactBatch::kDx][k], dy = f[ContactBatch::kDy][k],
                 dz = f[ContactBatch::kDz][k];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = 1.0 / dist;
    f[ContactBatch::kNx][k] = dx * inv;
    f[ContactBatch::kNy][k] = dy * inv;
    f[ContactBatch::kNz][k] = dz * inv;
    const double ri = f[ContactBatch::kRi][k], rj = f[ContactBatch::kRj][k];
    const double rsum = ri + rj;
    const double ov = rsum - dist;
    f[ContactBatch::kOverlap][k] = ov;
    const double li = ri - 0.5 * ov, lj = rj - 0.5 * ov;
    f[ContactBatch::kLeverI][k] = li;
    f[ContactBatch::kLeverJ][k] = lj;
    f[ContactBatch::kRollI][k] = li;
    f[ContactBatch::kRollJ][k] = lj;
    f[ContactBatch::kREff][k] = ri * rj / rsum;
    f[ContactBatch::kMEff][k] = 1.0 / (f[ContactBatch::kInvMi][k] + f[ContactBatch::kInvMj][k]);
  }
}

CLOD_MULTIVERSION void batch_spin_directions(ContactBatch& b) {
  const std::size_t n = b.size;
  auto unit = [&](int w, int s, std::size_t k) {
    const Vec3 dir = spin_direction({b.f[w][k], b.f[w + 1][k], b.f[w + 2][k]});
    b.f[s][k] = dir.x;
    b.f[s + 1][k] = dir.y;
    b.f[s + 2][k] = dir.z;
  };
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    unit(ContactBatch::kWix, ContactBatch::kSix, k);
    unit(ContactBatch::kWjx, ContactBatch::kSjx, k);
  }
}

CLOD_MULTIVERSION void batch_clump_levers(ContactBatch& b) {
  const std::size_t n = b.size;
  auto& f = b.f;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const double nx = f[ContactBatch::kNx][k], ny = f[ContactBatch::kNy][k],
                 nz = f[ContactBatch::kNz][k];
    const double li = f[ContactBatch::kLeverI][k], lj = f[ContactBatch::kLeverJ][k];
    const double ix = f[ContactBatch::kDix][k] - li * nx, iy = f[ContactBatch::kDiy][k] - li * ny,
                 iz = f[ContactBatch::kDiz][k] - li * nz;
    const double jx = f[ContactBatch::kDjx][k] + lj * nx, jy = f[ContactBatch::kDjy][k] + lj * ny,
                 jz = f[ContactBatch::kDjz][k] + lj * nz;
    f[ContactBatch::kRollI][k] = std::sqrt(ix * ix + iy * iy + iz * iz);
    f[ContactBatch::kRollJ][k] = std::sqrt(jx * jx + jy * jy + jz * jz);
  }
}

namespace {

/// The law of a batch whose rows share one (`mixed` unset); a mixed batch reads each row's law
/// from its fields instead (fill_laws). Passed by value: the loop keeps it in registers, where a
/// pointer into the law could alias the batch's stores.
struct UniformLaw {
  double e_star = 0, g_star = 0, damping = 0, tan_ratio = 0, friction = 0;
  double clamp = 0;    ///< lower bound of the normal force: 0 or -inf (tension_floor)
  double mu_roll = 0;  ///< standard rolling mu_r (0 = none)
  double jkr_c = 0, jkr_att = 0, jkr_cut = 0, jkr_start = 0;  ///< JkrParams (c = 0: no cohesion)
  double mu_roll_c = 0, roll_damp = 0;                        ///< type C mu_r (0 = none), eta
};

/// Reads and writes the rows' vector fields (x, y, z are consecutive fields).
[[gnu::always_inline]] inline Vec3 get3(const ContactBatch& b, int field, std::size_t k) {
  return {b.f[field][k], b.f[field + 1][k], b.f[field + 2][k]};
}
[[gnu::always_inline]] inline void put3(ContactBatch& b, int field, std::size_t k, const Vec3& v) {
  b.f[field][k] = v.x;
  b.f[field + 1][k] = v.y;
  b.f[field + 2][k] = v.z;
}

/// The batch's loop over its rows: reads a row's fields, calls the law (contact/hertz_mindlin.hpp,
/// jkr.hpp, rolling.hpp: branch-free, so the loop stays vectorised) and writes the results.
template <bool kMixed, bool kRollingA, bool kLimiter, bool kJkr, bool kEpsd, bool kEepa>
[[gnu::always_inline]] inline void hertz_rows(ContactBatch& b, double hdt, const UniformLaw u) {
  using F = ContactBatch::Field;
  const std::size_t n = b.size;
  constexpr double kInf = std::numeric_limits<double>::infinity();
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    // The row's own law in a mixed batch, else the batch's. (The laws' functions order their
    // selects so that GCC keeps these reads unconditional: a read of the batch sunk under a select
    // would stop the loop's if-conversion, hence its vectorisation.)
    auto law = [&](F field, double uniform) { return kMixed ? b.f[field][k] : uniform; };
    const double damping = law(F::kDamping, u.damping);
    const Vec3 nrm = get3(b, F::kNx, k);
    const double lever_i = b.f[F::kLeverI][k], lever_j = b.f[F::kLeverJ][k];
    const Vec3 wi = get3(b, F::kWix, k), wj = get3(b, F::kWjx, k);
    const NormalSplit v =
        split_normal(contact_velocity(get3(b, F::kDvx, k), wi, wj, nrm, lever_i, lever_j), nrm);
    const double overlap = b.f[F::kOverlap][k], r_eff = b.f[F::kREff][k];
    JkrContact contact{hertz_contact_radius(r_eff, overlap), overlap, 0.0, true};
    if constexpr (kJkr) {  // solved by jkr_radius_passes
      contact = {b.f[F::kJkrRadius][k], b.f[F::kJkrHertzOverlap][k], b.f[F::kJkrPull][k],
                 b.f[F::kActive][k] > 0.0};
    }
    const double a = contact.radius;
    NormalForce fn =
        hertz_normal(law(F::kEStar, u.e_star), damping, law(F::kClamp, u.clamp), a,
                     contact.hertz_overlap, contact.attraction, b.f[F::kMEff][k], v.normal);
    double g_star = law(F::kGStar, u.g_star);
    if constexpr (kEepa) {  // F_h from eepa_pass; stiffness and sqrt(S_n m*) are Hertz's
      const NormalForce fe =
          eepa_normal(law(F::kEStar, u.e_star), damping, law(F::kClamp, u.clamp), a,
                      b.f[F::kEepaForce][k], b.f[F::kEepaRep][k], b.f[F::kMEff][k], v.normal);
      const bool on = b.f[F::kEepaOn][k] > 0.0;
      fn.force = on ? fe.force : fn.force;
      fn.elastic = on ? fe.elastic : fn.elastic;
      g_star *= b.f[F::kEepaTan][k];  // 1 on the other rows: the same bits
    }
    const TangentialForce ft = hertz_tangential(g_star, law(F::kFriction, u.friction), damping,
                                                law(F::kTanRatio, u.tan_ratio), a, fn, nrm,
                                                v.tangential, hdt, get3(b, F::kXix, k));
    // Beyond the JKR cut-off the row is no contact: nothing acts and the springs are cleared.
    const bool touching = contact.touching;
    const Vec3 force = select(touching, fn.force * nrm + ft.force, Vec3{});
    put3(b, F::kXix, k, select(touching, ft.spring, Vec3{}));
    put3(b, F::kFx, k, force);
    if constexpr (kEpsd && !kJkr) {
      b.f[F::kActive][k] = 1.0;  // (with JKR, jkr_radius_passes wrote it)
    }
    // The contact force about each centre, l_i x F = -lever_i (n x F) and l_j x (-F) =
    // -lever_j (n x F), plus the standard rolling torque of each body.
    const Vec3 nxf = cross(nrm, force);
    Vec3 ti = nxf * -lever_i;
    Vec3 tj = nxf * -lever_j;
    double mi = 0.0, mj = 0.0;
    if constexpr (kRollingA) {
      const double mu_roll = law(F::kMuRoll, u.mu_roll);
      mi = rolling_standard_moment(mu_roll, fn.elastic, b.f[F::kRollI][k],
                                   kLimiter ? b.f[F::kLimitI][k] : kInf);
      mj = rolling_standard_moment(mu_roll, fn.elastic, b.f[F::kRollJ][k],
                                   kLimiter ? b.f[F::kLimitJ][k] : kInf);
      ti = ti + get3(b, F::kSix, k) * -mi;
      tj = tj + get3(b, F::kSjx, k) * -mj;
    }
    // The magnitudes, for the cap on their sum per body (rolling_limiter: body).
    b.f[F::kRollMi][k] = touching ? mi : 0.0;
    b.f[F::kRollMj][k] = touching ? mj : 0.0;
    if constexpr (kEpsd) {
      const double mu_c = law(F::kMuRollC, u.mu_roll_c);
      const double inv_ir =
          epsd_inverse_inertia(b.f[F::kInvIi][k], b.f[F::kInvMi][k], b.f[F::kRollI][k],
                               b.f[F::kInvIj][k], b.f[F::kInvMj][k], b.f[F::kRollJ][k]);
      const EpsdTorque m =
          rolling_epsd_torque(mu_c, law(F::kRollDamp, u.roll_damp), fn.stiffness, r_eff, fn.elastic,
                              inv_ir, nrm, wi - wj, hdt, get3(b, F::kMkx, k));
      const bool on = mu_c > 0.0 && touching;  // rows without type C keep no spring
      put3(b, F::kMkx, k, select(on, m.spring, Vec3{}));
      ti = select(on, ti + m.torque, ti);
      tj = select(on, tj - m.torque, tj);
    }
    put3(b, F::kTix, k, select(touching, ti, Vec3{}));
    put3(b, F::kTjx, k, select(touching, tj, Vec3{}));
  }
}

/// Rows without JKR get R*^{1/3} = 0 and rows without type C zero rolling springs and inertias,
/// so that the masked lanes read defined data (JKR rows bring R*^{1/3} in kCbrtR).
void prepare_extended(ContactBatch& b) {
  for (std::size_t k = 0; k < b.size; ++k) {
    if (b.cohesive && !b.law[k]->cohesive) {
      b.f[ContactBatch::kCbrtR][k] = 0.0;
    }
    if (b.law[k]->rolling.model != RollingModel::epsd) {
      b.f[ContactBatch::kMkx][k] = b.f[ContactBatch::kMky][k] = b.f[ContactBatch::kMkz][k] = 0.0;
      b.f[ContactBatch::kInvIi][k] = b.f[ContactBatch::kInvIj][k] = 0.0;
    }
  }
}

/// The JKR contact radius of every row, x = sqrt(a) into kJkrX (MODELS.md section 3, the scalar
/// jkr_sqrt_radius): the start jkr_newton_start on d = max(delta, delta_c), then
/// kJkrNewtonIterations Newton steps, each a pass over all rows: the rows' chains of dependent
/// divisions then overlap instead of waiting on each other.
template <bool kMixed>
[[gnu::always_inline]] inline void jkr_radius_passes(ContactBatch& b, const UniformLaw u) {
  using F = ContactBatch::Field;
  auto& f = b.f;
  const std::size_t n = b.size;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const double r = f[F::kREff][k], cbr = f[F::kCbrtR][k];
    const double d =
        jkr_solved_overlap(kMixed ? f[F::kJkrCut][k] : u.jkr_cut, cbr, f[F::kOverlap][k]);
    f[F::kJkrD][k] = d;
    f[F::kJkrInvR][k] = 1.0 / r;
    f[F::kJkrX][k] = jkr_newton_start(kMixed ? f[F::kJkrStart][k] : u.jkr_start, r, cbr, d);
  }
  for (int it = 0; it < kJkrNewtonIterations; ++it) {
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
      f[F::kJkrX][k] = jkr_newton(f[F::kJkrX][k], f[F::kJkrInvR][k],
                                  kMixed ? f[F::kJkrC][k] : u.jkr_c, f[F::kJkrD][k]);
    }
  }
  // The contact on that radius, in a pass of its own: the law's pass then reads it unconditionally
  // (its selects on the cohesion would otherwise hold the only reads of x, which GCC sinks under
  // them, and a conditional read of the batch stops the loop's vectorisation).
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const double overlap = f[F::kOverlap][k];
    const JkrContact c =
        jkr_contact(kMixed ? f[F::kJkrC][k] : u.jkr_c, kMixed ? f[F::kJkrAtt][k] : u.jkr_att,
                    kMixed ? f[F::kJkrCut][k] : u.jkr_cut, f[F::kCbrtR][k], f[F::kJkrInvR][k],
                    f[F::kJkrX][k], overlap, hertz_contact_radius(f[F::kREff][k], overlap));
    f[F::kJkrRadius][k] = c.radius;
    f[F::kJkrHertzOverlap][k] = c.hertz_overlap;
    f[F::kJkrPull][k] = c.attraction;
    f[F::kActive][k] = c.touching ? 1.0 : 0.0;
  }
}

/// eepa_pass on a batch of one EEPA law at n = chi = 3/2 (the usual soil): the law's constants in
/// registers and no call but square roots, so the loop vectorises.
CLOD_MULTIVERSION void eepa_rows_three_halves(ContactBatch& b, const EepaParams p) {
  using F = ContactBatch::Field;
  auto& f = b.f;
  const std::size_t n = b.size;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const EepaContact c =
        eepa_contact_three_halves(p, f[F::kREff][k], f[F::kOverlap][k], f[F::kEepaMax][k]);
    f[F::kEepaMax][k] = c.max_overlap;
    f[F::kEepaForce][k] = c.force;
    f[F::kEepaRep][k] = c.repulsive;
    f[F::kEepaOn][k] = 1.0;
    f[F::kEepaTan][k] = p.tangential_multiplier;
  }
  if (!b.cohesive) {
    std::fill(f[F::kActive], f[F::kActive] + n, 1.0);
  }
}

/// The EEPA normal state of every row (contact/eepa.hpp eepa_contact), in a pass of its own; a
/// batch of one n = 3/2 law takes eepa_rows_three_halves, any other the scalar loop, where a row
/// may have its own law or none: those rows get the neutral values (no EEPA force, multiplier 1).
/// Without JKR rows the pass marks every row in contact (an EEPA contact ends at zero overlap,
/// where the distance test drops it).
void eepa_pass(ContactBatch& b) {
  using F = ContactBatch::Field;
  auto& f = b.f;
  if (!b.mixed && b.law[0]->eepa && b.law[0]->eepa_params.three_halves) {
    eepa_rows_three_halves(b, b.law[0]->eepa_params);
    return;
  }
  for (std::size_t k = 0; k < b.size; ++k) {
    const PairLaw& law = *b.law[k];
    if (!b.cohesive) {
      f[F::kActive][k] = 1.0;
    }
    if (!law.eepa) {
      f[F::kEepaMax][k] = f[F::kEepaForce][k] = f[F::kEepaRep][k] = f[F::kEepaOn][k] = 0.0;
      f[F::kEepaTan][k] = 1.0;
      continue;
    }
    const EepaContact c =
        eepa_contact(law.eepa_params, f[F::kREff][k], f[F::kOverlap][k], f[F::kEepaMax][k]);
    f[F::kEepaMax][k] = c.max_overlap;
    f[F::kEepaForce][k] = c.force;
    f[F::kEepaRep][k] = c.repulsive;
    f[F::kEepaOn][k] = 1.0;
    f[F::kEepaTan][k] = law.eepa_params.tangential_multiplier;
  }
}

/// Runs hertz_rows with the flags of `which` (bit 4 type A rolling, 3 limiter, 2 JKR, 1 type C,
/// 0 EEPA), a chain of constant tests the compiler folds into a jump. The limiter caps type A
/// moments only: without type A it is never set (dispatch), and not instantiated.
template <bool kMixed, int kWhich = 0>
[[gnu::always_inline]] inline void rows_for(int which, ContactBatch& b, double hdt,
                                            const UniformLaw& u) {
  if constexpr (kWhich < 32) {
    constexpr bool kRollingA = (kWhich & 16) != 0, kLimiter = (kWhich & 8) != 0;
    if constexpr (!kLimiter || kRollingA) {
      if (which == kWhich) {
        hertz_rows<kMixed, kRollingA, kLimiter, (kWhich & 4) != 0, (kWhich & 2) != 0,
                   (kWhich & 1) != 0>(b, hdt, u);
        return;
      }
    }
    rows_for<kMixed, kWhich + 1>(which, b, hdt, u);
  }
}

/// The instantiation for the batch's flags: only the arithmetic some row needs is done.
template <bool kMixed>
[[gnu::always_inline]] inline void dispatch(ContactBatch& b, double hdt, const UniformLaw& u) {
  if (b.cohesive) {
    jkr_radius_passes<kMixed>(b, u);
  }
  if (b.eepa) {
    eepa_pass(b);
  }
  const int which = (b.rolling_a ? 16 : 0) | (b.rolling_a && b.limiter ? 8 : 0) |
                    (b.cohesive ? 4 : 0) | (b.epsd ? 2 : 0) | (b.eepa ? 1 : 0);
  rows_for<kMixed>(which, b, hdt, u);
}

}  // namespace

CLOD_MULTIVERSION void batch_hertz_mindlin(ContactBatch& b, double history_dt) {
  if (b.size == 0) {
    return;
  }
  if (b.extended) {
    prepare_extended(b);
  }
  if (b.mixed) {
    dispatch<true>(b, history_dt, UniformLaw{});
    return;
  }
  const PairLaw& law = *b.law[0];
  UniformLaw u;
  u.e_star = law.hertz.e_star;
  u.g_star = law.hertz.g_star;
  u.damping = law.hertz.damping;
  u.tan_ratio = law.hertz.tangential_ratio;
  u.friction = law.hertz.friction;
  u.clamp = tension_floor(law.hertz.clamp_tension);
  u.mu_roll = law.rolling.model == RollingModel::standard ? law.rolling.friction : 0.0;
  u.jkr_c = law.cohesive ? law.jkr.c : 0.0;
  u.jkr_att = law.jkr.attraction;
  u.jkr_cut = law.jkr.cutoff_factor;
  u.jkr_start = law.jkr.start_factor;
  u.mu_roll_c = law.rolling.model == RollingModel::epsd ? law.rolling.friction : 0.0;
  u.roll_damp = law.rolling.damping;
  dispatch<false>(b, history_dt, u);
}

}  // namespace clod
