#include "engine/contact_batch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    b.f[F::kClamp][k] = law.hertz.clamp_tension ? 0.0 : -kNoLimit;
    b.f[F::kMuRoll][k] = law.rolling == RollingModel::standard ? law.rolling_friction : 0.0;
    if (b.limiter && !law.rolling_limiter) {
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
    b.f[F::kMuRollC][k] = law.rolling == RollingModel::epsd ? law.rolling_friction : 0.0;
    b.f[F::kRollDamp][k] = law.rolling_damping;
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
  auto& f = b.f;
  const std::size_t n = b.size;
  // spin_of: rate = |w| = sqrt((x x + y y) + z z), direction w (1 / rate), zero when w = 0.
  auto unit = [&](int w, int s, std::size_t k) {
    const double x = f[w][k], y = f[w + 1][k], z = f[w + 2][k];
    const double rate = std::sqrt(x * x + y * y + z * z);
    const bool spinning = rate > 0.0;
    const double inv = 1.0 / (spinning ? rate : 1.0);
    f[s][k] = spinning ? x * inv : 0.0;
    f[s + 1][k] = spinning ? y * inv : 0.0;
    f[s + 2][k] = spinning ? z * inv : 0.0;
  };
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    unit(ContactBatch::kWix, ContactBatch::kSix, k);
    unit(ContactBatch::kWjx, ContactBatch::kSjx, k);
  }
}

namespace {

/// The law's parameters either as one value for the whole batch or per row.
struct LawView {
  const double* e_star;
  const double* g_star;
  const double* damping;
  const double* tan_ratio;
  const double* friction;
  const double* clamp;  ///< lower bound of the normal force: 0 or -inf
  const double* mu_roll;
  // extended rows
  const double* jkr_c;
  const double* jkr_att;
  const double* jkr_cut;
  const double* jkr_start;
  const double* mu_roll_c;
  const double* roll_damp;
};

/// One Newton step on f(x) = x^4/R* - c x - delta for x = sqrt(a) (MODELS.md section 3).
[[gnu::always_inline]] inline double jkr_newton(double x, double inv_r, double c, double d) {
  const double x2 = x * x;
  const double f = x2 * x2 * inv_r - c * x - d;
  const double df = 4.0 * x2 * x * inv_r - c;
  return x - f / df;
}

template <bool kMixed, bool kLimiter, bool kJkr, bool kEpsd>
[[gnu::always_inline]] inline void hertz_rows(ContactBatch& b, double hdt, const LawView& lv) {
  auto& f = b.f;
  const std::size_t n = b.size;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // A uniform law is read into registers before the loop (stores to the batch could alias it).
  const double e0 = lv.e_star[0], g0 = lv.g_star[0], d0 = lv.damping[0], t0 = lv.tan_ratio[0],
               mu0 = lv.friction[0], c0 = lv.clamp[0], r0 = lv.mu_roll[0];
  [[maybe_unused]] double jc0 = 0, ja0 = 0, jx0 = 0, rc0 = 0, rd0 = 0;
  if constexpr (kJkr || kEpsd) {
    jc0 = lv.jkr_c[0];
    ja0 = lv.jkr_att[0];
    jx0 = lv.jkr_cut[0];
    rc0 = lv.mu_roll_c[0];
    rd0 = lv.roll_damp[0];
  }
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const double e_star = kMixed ? lv.e_star[k] : e0;
    const double g_star = kMixed ? lv.g_star[k] : g0;
    const double damping = kMixed ? lv.damping[k] : d0;
    const double ex = f[ContactBatch::kNx][k], ey = f[ContactBatch::kNy][k],
                 ez = f[ContactBatch::kNz][k];
    const double a = f[ContactBatch::kLeverI][k], c = f[ContactBatch::kLeverJ][k];
    // Relative velocity at the contact point: v_i + w_i x l_i - v_j - w_j x l_j with
    // l_i = -a n, l_j = c n, i.e. dv - (a w_i + c w_j) x n.
    const double sx = a * f[ContactBatch::kWix][k] + c * f[ContactBatch::kWjx][k];
    const double sy = a * f[ContactBatch::kWiy][k] + c * f[ContactBatch::kWjy][k];
    const double sz = a * f[ContactBatch::kWiz][k] + c * f[ContactBatch::kWjz][k];
    const double vx = f[ContactBatch::kDvx][k] - (sy * ez - sz * ey);
    const double vy = f[ContactBatch::kDvy][k] - (sz * ex - sx * ez);
    const double vz = f[ContactBatch::kDvz][k] - (sx * ey - sy * ex);

    // Normal (MODELS.md 1): Hertz spring and EDEM damping.
    const double ov = f[ContactBatch::kOverlap][k];
    double root = std::sqrt(f[ContactBatch::kREff][k] * ov);
    double fne = (4.0 / 3.0) * e_star * root * ov;
    [[maybe_unused]] bool touching = true;
    [[maybe_unused]] double fatt = 0.0;
    if constexpr (kJkr) {
      // JKR (MODELS.md 3): the contact radius a = x^2 by Newton from above onto the stable root,
      // the repulsive part 4 E* a^3/(3 R*) = 4/3 E* a (a^2/R*) and the attraction 2 c E* a^{3/2}.
      // With c = 0 the row keeps a = sqrt(R* delta), the repulsive part is Hertz's to the bit and
      // the attraction is zero.
      const double jc = kMixed ? f[ContactBatch::kJkrC][k] : jc0;
      const double cbr = f[ContactBatch::kCbrtR][k];
      const double dcut = (kMixed ? f[ContactBatch::kJkrCut][k] : jx0) * cbr;
      const bool cohesive = jc > 0.0;
      const double inv_r = f[ContactBatch::kJkrInvR][k];
      const double x = f[ContactBatch::kJkrX][k];  // solved by jkr_radius_passes
      const double radius = cohesive ? x * x : root;
      const double hertz_overlap = cohesive ? radius * radius * inv_r : ov;
      root = radius;
      fne = (4.0 / 3.0) * e_star * root * hertz_overlap;
      fatt = cohesive ? (kMixed ? f[ContactBatch::kJkrAtt][k] : ja0) * (x * x * x) : 0.0;
      touching = !cohesive || ov >= dcut;
    }
    const double s_n = 2.0 * e_star * root;
    const double sqrt_sm = std::sqrt(s_n * f[ContactBatch::kMEff][k]);
    const double vn = vx * ex + vy * ey + vz * ez;
    double fn;
    if constexpr (kJkr) {
      fn = (fne - fatt) - damping * sqrt_sm * vn;
    } else {
      fn = fne - damping * sqrt_sm * vn;
    }
    fn = std::max(fn, kMixed ? lv.clamp[k] : c0);  // the floor is 0 with clamp_tension, else -inf

    // Tangential: the spring turned into the tangent plane keeping its length, then incremented.
    const double vtx = vx - vn * ex, vty = vy - vn * ey, vtz = vz - vn * ez;
    const double qx = f[ContactBatch::kXix][k], qy = f[ContactBatch::kXiy][k],
                 qz = f[ContactBatch::kXiz][k];
    const double q_len2 = qx * qx + qy * qy + qz * qz;
    const double q_n = qx * ex + qy * ey + qz * ez;
    const double px = qx - q_n * ex, py = qy - q_n * ey, pz = qz - q_n * ez;
    const double p_len2 = px * px + py * py + pz * pz;
    const double scale = p_len2 > 0.0 ? std::sqrt(q_len2 / (p_len2 > 0.0 ? p_len2 : 1.0)) : 0.0;
    double zx = px * scale + vtx * hdt, zy = py * scale + vty * hdt, zz = pz * scale + vtz * hdt;
    const double s_t = 8.0 * g_star * root;
    const double ftex = -s_t * zx, ftey = -s_t * zy, ftez = -s_t * zz;
    const double ft_max = (kMixed ? lv.friction[k] : mu0) * fne;
    const double ft_len2 = ftex * ftex + ftey * ftey + ftez * ftez;
    const bool sliding = ft_len2 > ft_max * ft_max;
    // Sliding: on the Coulomb cone, the spring reset to match, no tangential damping.
    const double ratio = ft_max / std::sqrt(sliding ? ft_len2 : 1.0);
    const double damp_t = damping * (kMixed ? lv.tan_ratio[k] : t0) * sqrt_sm;
    const double ftx = sliding ? ftex * ratio : ftex - damp_t * vtx;
    const double fty = sliding ? ftey * ratio : ftey - damp_t * vty;
    const double ftz = sliding ? ftez * ratio : ftez - damp_t * vtz;
    const double inv_st = -1.0 / (s_t > 0.0 ? s_t : 1.0);
    const double xix = sliding ? ftx * inv_st : zx;
    const double xiy = sliding ? fty * inv_st : zy;
    const double xiz = sliding ? ftz * inv_st : zz;

    double Fx = fn * ex + ftx, Fy = fn * ey + fty, Fz = fn * ez + ftz;
    if constexpr (kJkr) {
      // Beyond the JKR cut-off the row is no contact: nothing acts and the springs are cleared.
      f[ContactBatch::kXix][k] = touching ? xix : 0.0;
      f[ContactBatch::kXiy][k] = touching ? xiy : 0.0;
      f[ContactBatch::kXiz][k] = touching ? xiz : 0.0;
      Fx = touching ? Fx : 0.0;
      Fy = touching ? Fy : 0.0;
      Fz = touching ? Fz : 0.0;
      f[ContactBatch::kActive][k] = touching ? 1.0 : 0.0;
    } else {
      f[ContactBatch::kXix][k] = xix;
      f[ContactBatch::kXiy][k] = xiy;
      f[ContactBatch::kXiz][k] = xiz;
      if constexpr (kEpsd) {
        f[ContactBatch::kActive][k] = 1.0;
      }
    }
    f[ContactBatch::kFx][k] = Fx;
    f[ContactBatch::kFy][k] = Fy;
    f[ContactBatch::kFz][k] = Fz;
    // Torques of the contact force about each centre: l_i x F = -a (n x F), l_j x (-F) = -c (n x
    // F).
    const double cx = ey * Fz - ez * Fy, cy = ez * Fx - ex * Fz, cz = ex * Fy - ey * Fx;
    // Standard rolling resistance (type A): -mu_r |F_ne| R w/|w| on each body, optionally capped.
    const double roll = (kMixed ? lv.mu_roll[k] : r0) * fne;
    const double mi =
        std::min(roll * f[ContactBatch::kRollI][k], kLimiter ? f[ContactBatch::kLimitI][k] : kInf);
    const double mj =
        std::min(roll * f[ContactBatch::kRollJ][k], kLimiter ? f[ContactBatch::kLimitJ][k] : kInf);
    // The magnitudes, for a cap on the sum per body (rolling_limiter: body); none past the cut-off.
    f[ContactBatch::kRollMi][k] = touching ? mi : 0.0;
    f[ContactBatch::kRollMj][k] = touching ? mj : 0.0;
    double tix = -a * cx - mi * f[ContactBatch::kSix][k];
    double tiy = -a * cy - mi * f[ContactBatch::kSiy][k];
    double tiz = -a * cz - mi * f[ContactBatch::kSiz][k];
    double tjx = -c * cx - mj * f[ContactBatch::kSjx][k];
    double tjy = -c * cy - mj * f[ContactBatch::kSjy][k];
    double tjz = -c * cz - mj * f[ContactBatch::kSjz][k];
    if constexpr (kEpsd) {
      // Type C rolling (MODELS.md 2): relative rolling rate without its twist part, the spring
      // turned into the tangent plane keeping its length and loaded, capped at mu_r R* F_ne.
      const double mur = kMixed ? f[ContactBatch::kMuRollC][k] : rc0;
      const bool epsd = mur > 0.0;
      const double r = f[ContactBatch::kREff][k];
      const double wrx0 = f[ContactBatch::kWix][k] - f[ContactBatch::kWjx][k];
      const double wry0 = f[ContactBatch::kWiy][k] - f[ContactBatch::kWjy][k];
      const double wrz0 = f[ContactBatch::kWiz][k] - f[ContactBatch::kWjz][k];
      const double wn = wrx0 * ex + wry0 * ey + wrz0 * ez;
      const double wrx = wrx0 - wn * ex, wry = wry0 - wn * ey, wrz = wrz0 - wn * ez;
      const double mx = f[ContactBatch::kMkx][k], my = f[ContactBatch::kMky][k],
                   mz = f[ContactBatch::kMkz][k];
      const double m_len2 = mx * mx + my * my + mz * mz;
      const double m_n = mx * ex + my * ey + mz * ez;
      const double ux = mx - m_n * ex, uy = my - m_n * ey, uz = mz - m_n * ez;
      const double u_len2 = ux * ux + uy * uy + uz * uz;
      const double m_scale = u_len2 > 0.0 ? std::sqrt(m_len2 / (u_len2 > 0.0 ? u_len2 : 1.0)) : 0.0;
      const double k_r = 2.25 * ((4.0 / 3.0) * e_star * root) * mur * mur * r * r;
      const double kdt = k_r * hdt;
      double mkx = ux * m_scale - kdt * wrx, mky = uy * m_scale - kdt * wry,
             mkz = uz * m_scale - kdt * wrz;
      const double cap = mur * r * fne;
      const double mk_len2 = mkx * mkx + mky * mky + mkz * mkz;
      const bool rolling_slip = mk_len2 > cap * cap;
      const double cap_ratio = cap / std::sqrt(rolling_slip ? mk_len2 : 1.0);
      // I_r = [1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)]^-1; a wall (1/I_j = 1/m_j = 0) adds 0.
      auto reduced = [](double inv_i, double inv_m, double lever) {
        return inv_i / (1.0 + inv_i * lever * lever / (inv_m > 0.0 ? inv_m : 1.0));
      };
      const double inv_ir = reduced(f[ContactBatch::kInvIi][k], f[ContactBatch::kInvMi][k],
                                    f[ContactBatch::kRollI][k]) +
                            reduced(f[ContactBatch::kInvIj][k], f[ContactBatch::kInvMj][k],
                                    f[ContactBatch::kRollJ][k]);
      const double dash = (kMixed ? f[ContactBatch::kRollDamp][k] : rd0) * 2.0 *
                          std::sqrt(k_r / (inv_ir > 0.0 ? inv_ir : 1.0));
      mkx = rolling_slip ? mkx * cap_ratio : mkx;
      mky = rolling_slip ? mky * cap_ratio : mky;
      mkz = rolling_slip ? mkz * cap_ratio : mkz;
      const double mrx = rolling_slip ? mkx : mkx - dash * wrx;
      const double mry = rolling_slip ? mky : mky - dash * wry;
      const double mrz = rolling_slip ? mkz : mkz - dash * wrz;
      const bool on = epsd && touching;
      f[ContactBatch::kMkx][k] = on ? mkx : 0.0;
      f[ContactBatch::kMky][k] = on ? mky : 0.0;
      f[ContactBatch::kMkz][k] = on ? mkz : 0.0;
      tix = on ? tix + mrx : tix;
      tiy = on ? tiy + mry : tiy;
      tiz = on ? tiz + mrz : tiz;
      tjx = on ? tjx - mrx : tjx;
      tjy = on ? tjy - mry : tjy;
      tjz = on ? tjz - mrz : tjz;
    }
    if constexpr (kJkr) {
      tix = touching ? tix : 0.0;
      tiy = touching ? tiy : 0.0;
      tiz = touching ? tiz : 0.0;
      tjx = touching ? tjx : 0.0;
      tjy = touching ? tjy : 0.0;
      tjz = touching ? tjz : 0.0;
    }
    f[ContactBatch::kTix][k] = tix;
    f[ContactBatch::kTiy][k] = tiy;
    f[ContactBatch::kTiz][k] = tiz;
    f[ContactBatch::kTjx][k] = tjx;
    f[ContactBatch::kTjy][k] = tjy;
    f[ContactBatch::kTjz][k] = tjz;
  }
}

/// Rows without JKR get R*^{1/3} = 0 and rows without type C zero rolling springs and inertias,
/// so that the masked lanes read defined data (JKR rows bring R*^{1/3} in kCbrtR).
void prepare_extended(ContactBatch& b) {
  for (std::size_t k = 0; k < b.size; ++k) {
    if (b.cohesive && !b.law[k]->cohesive) {
      b.f[ContactBatch::kCbrtR][k] = 0.0;
    }
    if (b.law[k]->rolling != RollingModel::epsd) {
      b.f[ContactBatch::kMkx][k] = b.f[ContactBatch::kMky][k] = b.f[ContactBatch::kMkz][k] = 0.0;
      b.f[ContactBatch::kInvIi][k] = b.f[ContactBatch::kInvIj][k] = 0.0;
    }
  }
}

/// The JKR contact radius of every row, x = sqrt(a) into kJkrX (MODELS.md section 3): the start
/// x0 = max((2 c R*)^{1/3}, (2 R* max(d, 0))^{1/4}) with d = max(delta, delta_c), then
/// kJkrNewtonIterations Newton steps, each a pass over all rows: the rows' chains of dependent
/// divisions then overlap instead of waiting on each other.
template <bool kMixed>
[[gnu::always_inline]] inline void jkr_radius_passes(ContactBatch& b, const LawView& lv) {
  auto& f = b.f;
  const std::size_t n = b.size;
  const double jc0 = lv.jkr_c[0], jx0 = lv.jkr_cut[0], js0 = lv.jkr_start[0];
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const double r = f[ContactBatch::kREff][k];
    const double cbr = f[ContactBatch::kCbrtR][k];
    const double dcut = (kMixed ? f[ContactBatch::kJkrCut][k] : jx0) * cbr;
    const double d = std::max(f[ContactBatch::kOverlap][k], dcut);
    f[ContactBatch::kJkrD][k] = d;
    f[ContactBatch::kJkrInvR][k] = 1.0 / r;
    f[ContactBatch::kJkrX][k] = std::max((kMixed ? f[ContactBatch::kJkrStart][k] : js0) * cbr,
                                         std::sqrt(std::sqrt(2.0 * r * std::max(d, 0.0))));
  }
  for (int it = 0; it < kJkrNewtonIterations; ++it) {
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
      f[ContactBatch::kJkrX][k] =
          jkr_newton(f[ContactBatch::kJkrX][k], f[ContactBatch::kJkrInvR][k],
                     kMixed ? f[ContactBatch::kJkrC][k] : jc0, f[ContactBatch::kJkrD][k]);
    }
  }
}

/// The instantiation for the batch's flags: only the arithmetic some row needs is done.
template <bool kMixed>
[[gnu::always_inline]] inline void dispatch(ContactBatch& b, double hdt, const LawView& lv) {
  if (b.cohesive) {
    jkr_radius_passes<kMixed>(b, lv);
  }
  const int which = (b.limiter ? 4 : 0) | (b.cohesive ? 2 : 0) | (b.epsd ? 1 : 0);
  switch (which) {
    case 0:
      hertz_rows<kMixed, false, false, false>(b, hdt, lv);
      break;
    case 1:
      hertz_rows<kMixed, false, false, true>(b, hdt, lv);
      break;
    case 2:
      hertz_rows<kMixed, false, true, false>(b, hdt, lv);
      break;
    case 3:
      hertz_rows<kMixed, false, true, true>(b, hdt, lv);
      break;
    case 4:
      hertz_rows<kMixed, true, false, false>(b, hdt, lv);
      break;
    case 5:
      hertz_rows<kMixed, true, false, true>(b, hdt, lv);
      break;
    case 6:
      hertz_rows<kMixed, true, true, false>(b, hdt, lv);
      break;
    default:
      hertz_rows<kMixed, true, true, true>(b, hdt, lv);
      break;
  }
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
    const LawView lv{
        b.f[ContactBatch::kEStar],    b.f[ContactBatch::kGStar],    b.f[ContactBatch::kDamping],
        b.f[ContactBatch::kTanRatio], b.f[ContactBatch::kFriction], b.f[ContactBatch::kClamp],
        b.f[ContactBatch::kMuRoll],   b.f[ContactBatch::kJkrC],     b.f[ContactBatch::kJkrAtt],
        b.f[ContactBatch::kJkrCut],   b.f[ContactBatch::kJkrStart], b.f[ContactBatch::kMuRollC],
        b.f[ContactBatch::kRollDamp]};
    dispatch<true>(b, history_dt, lv);
    return;
  }
  const PairLaw& law = *b.law[0];
  const double clamp = law.hertz.clamp_tension ? 0.0 : -std::numeric_limits<double>::infinity();
  const double mu_roll = law.rolling == RollingModel::standard ? law.rolling_friction : 0.0;
  const double mu_roll_c = law.rolling == RollingModel::epsd ? law.rolling_friction : 0.0;
  const double jkr_c = law.cohesive ? law.jkr.c : 0.0;
  const LawView lv{&law.hertz.e_star,
                   &law.hertz.g_star,
                   &law.hertz.damping,
                   &law.hertz.tangential_ratio,
                   &law.hertz.friction,
                   &clamp,
                   &mu_roll,
                   &jkr_c,
                   &law.jkr.attraction,
                   &law.jkr.cutoff_factor,
                   &law.jkr.start_factor,
                   &mu_roll_c,
                   &law.rolling_damping};
  dispatch<false>(b, history_dt, lv);
}

}  // namespace clod
