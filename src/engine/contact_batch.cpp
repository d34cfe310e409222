#include "engine/contact_batch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clod {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CLOD_MULTIVERSION __attribute__((target_clones("avx2", "default")))
#else
#define CLOD_MULTIVERSION
#endif

CLOD_MULTIVERSION void batch_pair_geometry(ContactBatch& b) {
  auto& f = b.f;
  const std::size_t n = b.size;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const double dist = std::sqrt(f[ContactBatch::kDist2][k]);
    const double inv = 1.0 / dist;
    f[ContactBatch::kNx][k] = f[ContactBatch::kDx][k] * inv;
    f[ContactBatch::kNy][k] = f[ContactBatch::kDy][k] * inv;
    f[ContactBatch::kNz][k] = f[ContactBatch::kDz][k] * inv;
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
};

template <bool kMixed, bool kLimiter>
[[gnu::always_inline]] inline void hertz_rows(ContactBatch& b, double hdt, const LawView& lv) {
  auto& f = b.f;
  const std::size_t n = b.size;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // A uniform law is read into registers before the loop (stores to the batch could alias it).
  const double e0 = lv.e_star[0], g0 = lv.g_star[0], d0 = lv.damping[0], t0 = lv.tan_ratio[0],
               mu0 = lv.friction[0], c0 = lv.clamp[0], r0 = lv.mu_roll[0];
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
    const double root = std::sqrt(f[ContactBatch::kREff][k] * ov);
    const double fne = (4.0 / 3.0) * e_star * root * ov;
    const double s_n = 2.0 * e_star * root;
    const double sqrt_sm = std::sqrt(s_n * f[ContactBatch::kMEff][k]);
    const double vn = vx * ex + vy * ey + vz * ez;
    double fn = fne - damping * sqrt_sm * vn;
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
    f[ContactBatch::kXix][k] = sliding ? ftx * inv_st : zx;
    f[ContactBatch::kXiy][k] = sliding ? fty * inv_st : zy;
    f[ContactBatch::kXiz][k] = sliding ? ftz * inv_st : zz;

    const double Fx = fn * ex + ftx, Fy = fn * ey + fty, Fz = fn * ez + ftz;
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
    f[ContactBatch::kTix][k] = -a * cx - mi * f[ContactBatch::kSix][k];
    f[ContactBatch::kTiy][k] = -a * cy - mi * f[ContactBatch::kSiy][k];
    f[ContactBatch::kTiz][k] = -a * cz - mi * f[ContactBatch::kSiz][k];
    f[ContactBatch::kTjx][k] = -c * cx - mj * f[ContactBatch::kSjx][k];
    f[ContactBatch::kTjy][k] = -c * cy - mj * f[ContactBatch::kSjy][k];
    f[ContactBatch::kTjz][k] = -c * cz - mj * f[ContactBatch::kSjz][k];
  }
}

}  // namespace

CLOD_MULTIVERSION void batch_hertz_mindlin(ContactBatch& b, double history_dt) {
  if (b.size == 0) return;
  if (b.mixed) {
    const LawView lv{b.f[ContactBatch::kEStar],    b.f[ContactBatch::kGStar],
                     b.f[ContactBatch::kDamping],  b.f[ContactBatch::kTanRatio],
                     b.f[ContactBatch::kFriction], b.f[ContactBatch::kClamp],
                     b.f[ContactBatch::kMuRoll]};
    if (b.limiter) {
      hertz_rows<true, true>(b, history_dt, lv);
    } else {
      hertz_rows<true, false>(b, history_dt, lv);
    }
    return;
  }
  const PairLaw& law = *b.law[0];
  const double clamp = law.hertz.clamp_tension ? 0.0 : -std::numeric_limits<double>::infinity();
  const double mu_roll = law.rolling == RollingModel::standard ? law.rolling_friction : 0.0;
  const LawView lv{&law.hertz.e_star,
                   &law.hertz.g_star,
                   &law.hertz.damping,
                   &law.hertz.tangential_ratio,
                   &law.hertz.friction,
                   &clamp,
                   &mu_roll};
  if (b.limiter) {
    hertz_rows<false, true>(b, history_dt, lv);
  } else {
    hertz_rows<false, false>(b, history_dt, lv);
  }
}

#undef CLOD_MULTIVERSION

}  // namespace clod
