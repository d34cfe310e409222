#pragma once
// Rolling resistance, MODELS.md section 2. Written once, as branch-free functions that the batched
// force stage (engine/contact_batch.cpp) calls per row inside its vectorised loop;
// `rolling_standard` and `rolling_epsd` are thin scalar wrappers over the same functions.
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/hertz_mindlin.hpp"
#include "core/vec3.hpp"
#include "model/scenario.hpp"

namespace clod {

/// A body's angular velocity as direction and rate, computed once and shared by its contacts.
struct Spin {
  Vec3 direction;     ///< w / |w|, zero when w = 0
  double rate = 0.0;  ///< |w|, rad/s
};

/// The parameters of a pair's rolling sub-model (PairLaw::rolling).
struct RollingParams {
  RollingModel model = RollingModel::none;  ///< none when mu_r = 0, whatever the input says
  double friction = 0.0;                    ///< mu_r
  bool limiter = false;                     ///< each standard rolling torque capped at I |w| / dt
  bool body_limiter = false;                ///< a body's standard rolling torques capped together
  double damping = 0.0;                     ///< eta of the type C dashpot
};

/// A pair's rolling parameters from its interaction's keys (docs/scenario.md `rolling_*`,
/// PairTable::build): a new key is read here and nowhere else in the engine.
inline RollingParams rolling_params(const InteractionSpec& row) {
  RollingParams r;
  r.model = row.rolling_friction > 0.0 ? row.rolling_model : RollingModel::none;
  r.friction = row.rolling_friction;
  r.limiter = row.rolling_limiter == RollingLimiter::contact;
  r.body_limiter = row.rolling_limiter == RollingLimiter::body && r.model == RollingModel::standard;
  r.damping = row.rolling_damping;
  return r;
}

/// The rolling sub-models (contact/submodel.hpp), with RollingParams. None and type A (standard, a
/// torque capped by mu_r R F_ne) keep no history; type A needs the spin directions (a batch
/// without a type A row with mu_r > 0 neither computes them nor its zero moments); type C (EPSD)
/// owns the rolling spring (kMkx.. in and out) and takes the extended arithmetic. The limiter caps
/// each torque (kLimitI/J) or sums them per body (kRollMi/J).
struct RollingNone {
  using Params = RollingParams;
  static constexpr SubmodelTraits traits{};
};
struct RollingStandard {
  using Params = RollingParams;
  static constexpr SubmodelTraits traits{0, 0, kColumnsRollingA};
};
struct RollingEpsd {
  using Params = RollingParams;
  static constexpr SubmodelTraits traits{kHistoryRolling, 3, kColumnsExtended | kColumnsRollingC};
};
struct RollingContactLimiter {
  using Params = RollingParams;
  static constexpr SubmodelTraits traits{0, 0, kColumnsLimiter};
};
struct RollingBodyLimiter {
  using Params = RollingParams;
  static constexpr SubmodelTraits traits{0, 0, kColumnsBodyLimit};
};

/// w / |w|, zero when w = 0 (the division guarded in the lanes the select drops).
[[gnu::always_inline]] inline Vec3 spin_direction(const Vec3& w) {
  const double rate = norm(w);
  const bool spinning = rate > 0.0;
  const double inv = 1.0 / (spinning ? rate : 1.0);
  return select(spinning, w * inv, Vec3{});
}

inline Spin spin_of(const Vec3& w) { return {spin_direction(w), norm(w)}; }

/// The optional anti-chatter limiter's cap I |w| / dt (N m) on a body spinning at `rate` with
/// `inv_inertia` 1/I (1/(kg m^2)): the torque that stops the spin in one step; none when dt = 0.
inline double rolling_limit(double rate, double inv_inertia, double dt) {
  return dt > 0.0 ? rate / (inv_inertia * dt) : std::numeric_limits<double>::infinity();
}

/// Standard (EDEM, Ai et al. 2011 type A) rolling torque on one body:
/// tau = -min(mu_r |F_ne| R, cap) w / |w| with `direction` = w / |w| (spin_direction), R the
/// distance from the body's centre of mass to the contact point; zero when w = 0.
[[gnu::always_inline]] inline double rolling_standard_moment(double mu_r, double fn_elastic,
                                                             double lever, double cap) {
  return std::min(mu_r * fn_elastic * lever, cap);
}
[[gnu::always_inline]] inline Vec3 rolling_standard_torque(double mu_r, double fn_elastic,
                                                           double lever, const Vec3& direction,
                                                           double cap) {
  return direction * -rolling_standard_moment(mu_r, fn_elastic, lever, cap);
}

/// The scalar form: w the body's own absolute angular velocity. With `limit_dt` > 0 the torque is
/// capped at I |w| / dt (rolling_limit; `inv_inertia` in 1/(kg m^2)).
inline Vec3 rolling_standard(double mu_r, double fn_elastic, double lever, const Spin& spin,
                             double inv_inertia = 0.0, double limit_dt = 0.0) {
  return rolling_standard_torque(mu_r, fn_elastic, lever, spin.direction,
                                 rolling_limit(spin.rate, inv_inertia, limit_dt));
}

/// 1/I_r for type C rolling, I_r = [1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)]^-1, from the
/// inverse inertias, inverse masses and levers of the two bodies; a wall (1/I_j = 1/m_j = 0)
/// adds 0.
[[gnu::always_inline]] inline double epsd_inverse_inertia(double inv_ii, double inv_mi,
                                                          double lever_i, double inv_ij,
                                                          double inv_mj, double lever_j) {
  // 1/(I + m r^2) = (1/I) / (1 + (1/I) r^2 / (1/m)), finite for a wall's zeros.
  auto reduced = [](double inv_i, double inv_m, double lever) {
    return inv_i / (1.0 + inv_i * lever * lever / (inv_m > 0.0 ? inv_m : 1.0));
  };
  return reduced(inv_ii, inv_mi, lever_i) + reduced(inv_ij, inv_mj, lever_j);
}

/// The type C torque on body i (body j gets the opposite) and the spring after this step.
struct EpsdTorque {
  Vec3 torque;  ///< N m, on body i
  Vec3 spring;  ///< N m, M_k
};

/// Type C (elastic-plastic spring-dashpot, EPSD; Ai et al. 2011) rolling resistance, MODELS.md
/// section 2: the spring M_k (N m, history in the orientation i -> j) is turned into the current
/// tangent plane keeping its length, then loaded by -k_r w_r dt with w_r = w_i - w_j less its
/// component along n, k_r = 2.25 k_n mu_r^2 R*^2; capped at mu_r R* F_n (then no dashpot), else a
/// dashpot -eta 2 sqrt(I_r k_r) w_r is added. `k_n` (N/m) is 4/3 E* sqrt(R* delta) (JKR: 4/3 E* a,
/// NormalForce::stiffness); `fn` (N) the normal force of the cap, the elastic repulsive part as
/// for sliding friction; `inv_ir` (1/(kg m^2)) is 1/I_r (epsd_inverse_inertia).
[[gnu::always_inline]] inline EpsdTorque rolling_epsd_torque(double mu_r, double eta, double k_n,
                                                             double r_eff, double fn, double inv_ir,
                                                             const Vec3& n, const Vec3& w_rel,
                                                             double dt, const Vec3& spring) {
  const Vec3 w_r = split_normal(w_rel, n).tangential;
  const double k_r = 2.25 * k_n * mu_r * mu_r * r_eff * r_eff;
  const Vec3 loaded = turned_into_tangent_plane(spring, n) - (k_r * dt) * w_r;
  const double cap = mu_r * r_eff * fn;
  const double m2 = norm2(loaded);
  const bool slipping = m2 > cap * cap;
  const double ratio = cap / std::sqrt(slipping ? m2 : 1.0);
  EpsdTorque r;
  r.spring = select(slipping, loaded * ratio, loaded);
  // sqrt(I_r k_r) as sqrt(k_r / (1/I_r)): the batch brings 1/I_r, 0 in the lanes without type C.
  const double dash = eta * 2.0 * std::sqrt(k_r / (inv_ir > 0.0 ? inv_ir : 1.0));
  r.torque = select(slipping, r.spring, r.spring - dash * w_r);
  return r;
}

/// The scalar form: `i_r` (kg m^2) is I_r itself; updates `spring` in place and returns the torque
/// on body i.
inline Vec3 rolling_epsd(double mu_r, double eta, double k_n, double r_eff, double fn, double i_r,
                         const Vec3& n, const Vec3& w_rel, double dt, Vec3& spring) {
  const EpsdTorque t =
      rolling_epsd_torque(mu_r, eta, k_n, r_eff, fn, 1.0 / i_r, n, w_rel, dt, spring);
  spring = t.spring;
  return t.torque;
}

}  // namespace clod
