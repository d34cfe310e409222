// The motion stages of a step (MODELS.md sections 5-6): the half kicks and the drift of one-sphere
// bodies and of clumps, the per-body cap of standard rolling, and the spheres placed on their
// bodies for the force stage.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/multiversion.hpp"
#include "core/parallel.hpp"
#include "engine/clump_drift.hpp"
#include "engine/simulation.hpp"

namespace clod {
namespace {

/// A sphere of body k, packed for the force stage: its position and velocity, the body's spin.
[[gnu::always_inline]] inline void pack_sphere(SphereHot& hot, SphereSpin& spin, const Vec3& x,
                                               double radius, const Vec3& v, std::int32_t material,
                                               std::int64_t k, const Vec3& w, double inv_mass) {
  store3(hot.position, x);  // by fields: see store3
  hot.radius = radius;
  store3(hot.velocity, v);
  hot.material = material;
  hot.body = static_cast<std::int32_t>(k);
  store3(spin.angular_velocity, w);
  spin.inv_mass = inv_mass;
}

/// The arrays of one-sphere bodies that kick_drift_spheres reads and writes.
struct SphereKickDrift {
  Vec3* x;
  Vec3* v;
  Vec3* w;
  Quat* q;  ///< null: the orientations are not integrated (simulation.sphere_orientation)
  const Vec3* f;
  const Vec3* t;
  const double* inv_m;
  const Vec3* inv_i;
  const double* radius;
  const std::int32_t* material;
  Vec3* sphere_x;
  SphereHot* hot;
  SphereSpin* spin;
};

/// Spheres per block of kick_drift_spheres: its eight arrays of the block (4 KiB) stay in L1.
constexpr std::int64_t kSphereBlock = 64;

/// The orientations of one block, q <- exp(phi) q by the small-rotation series (renormalised when
/// kRenormalise), one pass over the block: the chains of the quaternion products of different
/// spheres overlap and vectorise (one sphere's waited on its divisions and shuffles). Each lane
/// does the scalar expressions of from_rotation_vector's series branch, so the bits are theirs;
/// a2 keeps |phi|^2 for the spheres the series does not cover.
template <bool kRenormalise>
[[gnu::always_inline]] inline void rotate_block(std::int64_t n, const double* px, const double* py,
                                                const double* pz, double* qw, double* qx,
                                                double* qy, double* qz, double* a2) {
#pragma GCC ivdep
  for (std::int64_t r = 0; r < n; ++r) {
    const Vec3 phi{px[r], py[r], pz[r]};
    const double phi2 = norm2(phi);
    const Quat q1 = from_small_rotation_vector(phi, phi2) * Quat{qw[r], qx[r], qy[r], qz[r]};
    const Quat q = kRenormalise ? normalized(q1) : q1;
    qw[r] = q.w;
    qx[r] = q.x;
    qy[r] = q.y;
    qz[r] = q.z;
    a2[r] = phi2;
  }
}

/// The first half kick and the drift of one-sphere bodies [k0, k1) (velocity Verlet; dw/dt = T / I
/// for an isotropic body), their spheres packed while the bodies are in cache. Local restrict
/// pointers: through the struct's, GCC may reload each pointer after every store (the stores
/// could alias the struct).
[[gnu::always_inline]] inline void kick_drift_block(const SphereKickDrift& a, std::int64_t k0,
                                                    std::int64_t k1, double h, double dt,
                                                    const Vec3 g) {
  Vec3* __restrict x = a.x;
  Vec3* __restrict v = a.v;
  Vec3* __restrict w = a.w;
  const Vec3* __restrict f = a.f;
  const Vec3* __restrict t = a.t;
  const double* __restrict inv_m = a.inv_m;
  const Vec3* __restrict inv_i = a.inv_i;
  const double* __restrict radius = a.radius;
  const std::int32_t* __restrict material = a.material;
  Vec3* __restrict sphere_x = a.sphere_x;
  SphereHot* __restrict hot = a.hot;
  SphereSpin* __restrict spin = a.spin;
  for (std::int64_t k = k0; k < k1; ++k) {
    const Vec3 vk = v[k] + (f[k] * inv_m[k] + g) * h;
    store3(v[k], vk);
    const Vec3 xk = x[k] + vk * dt;
    store3(x[k], xk);
    const Vec3 wk = w[k] + cmul(t[k], inv_i[k]) * h;
    store3(w[k], wk);
    store3(sphere_x[k], xk);
    pack_sphere(hot[k], spin[k], xk, radius[k], vk, material[k], k, wk, inv_m[k]);
  }
}

/// The orientations of one-sphere bodies [base, base + n), n <= kSphereBlock, following w over
/// the step: gathered by component, turned in a pass of their own (rotate_block), and a sphere
/// that turns 0.01 rad or more in a step by the exact map.
[[gnu::always_inline]] inline void turn_block(Quat* __restrict q, const Vec3* __restrict w,
                                              std::int64_t base, std::int64_t n, double dt,
                                              bool renormalise) {
  alignas(64) double px[kSphereBlock], py[kSphereBlock], pz[kSphereBlock];  // w dt
  alignas(64) double qw[kSphereBlock], qx[kSphereBlock], qy[kSphereBlock], qz[kSphereBlock];
  alignas(64) double a2[kSphereBlock];
  for (std::int64_t r = 0; r < n; ++r) {
    const std::int64_t k = base + r;
    const Vec3 phi = w[k] * dt;
    px[r] = phi.x;
    py[r] = phi.y;
    pz[r] = phi.z;
    qw[r] = q[k].w;
    qx[r] = q[k].x;
    qy[r] = q[k].y;
    qz[r] = q[k].z;
  }
  if (renormalise) {
    rotate_block<true>(n, px, py, pz, qw, qx, qy, qz, a2);
  } else {
    rotate_block<false>(n, px, py, pz, qw, qx, qy, qz, a2);
  }
  for (std::int64_t r = 0; r < n; ++r) {
    const std::int64_t k = base + r;
    if (a2[r] >= kSmallRotation2) {  // beyond the series: the exact map
      const Quat qk = from_rotation_vector(Vec3{px[r], py[r], pz[r]}) * q[k];
      store4(q[k], renormalise ? normalized(qk) : qk);
      continue;
    }
    store4(q[k], Quat{qw[r], qx[r], qy[r], qz[r]});
  }
}

/// One-sphere bodies [k0, k1): kick_drift_block, then turn_block (unless the orientations are not
/// integrated), a block at a time so that the orientation pass finds w in L1. A function of its
/// own so that it gets an AVX2 version (CLOD_MULTIVERSION_AVX2: not the AVX-512 one, see there).
CLOD_MULTIVERSION_AVX2 void kick_drift_spheres(const SphereKickDrift& a, std::int64_t k0,
                                               std::int64_t k1, double h, double dt, const Vec3 g,
                                               bool renormalise) {
  for (std::int64_t base = k0; base < k1; base += kSphereBlock) {
    const std::int64_t end = std::min(base + kSphereBlock, k1);
    kick_drift_block(a, base, end, h, dt, g);
    if (a.q != nullptr) {
      turn_block(a.q, a.w, base, end - base, dt, renormalise);
    }
  }
}

/// What the per-body rolling law (limit_rolling_range) reads and writes.
struct RollingLaw {
  const std::int32_t* sphere_begin;
  const double* moment;  ///< per sphere: its contacts' mu_r |F_ne| R
  const Vec3* w;
  const Vec3* inv_i;
  const Quat* q;  ///< null: one-sphere bodies (isotropic: I = 1 / inv_i.x)
  Vec3* torque;
  double dt;
};

/// Bodies per block of the rolling law: the block's sums first, then the law.
constexpr std::int64_t kRollingBlock = 64;

/// The rolling law of bodies [base, base + n): first the block's sums M of its spheres' moments
/// (the loop of varying length on its own), then the law, each body the scalar expressions of the
/// law with its branches as selects (the same bits: a lane's unused side is computed from safe
/// operands and dropped). perf on the EEPA bed (7,770 clumps at rest before the press) put 11.6 %
/// of the step in the law's loop when each body ran its sums, its stick-or-roll branch and its
/// chain of roots and divisions in turn (the branches on the sphere count and on sticking
/// mispredicted).
template <bool kSingle>
[[gnu::always_inline]] inline void rolling_law_block(const RollingLaw& a, std::int64_t base,
                                                     std::int64_t n) {
  constexpr std::int64_t B = kRollingBlock;
  alignas(64) double sm[B], wx[B], wy[B], wz[B], ix[B], iy[B], iz[B], tx[B], ty[B], tz[B];
  alignas(64) double qw[B], qx[B], qy[B], qz[B];
  for (std::int64_t r = 0; r < n; ++r) {
    const std::int64_t k = base + r;
    double m = 0.0;
    for (std::int32_t s = a.sphere_begin[k]; s < a.sphere_begin[k + 1]; ++s) {
      m += a.moment[s];
    }
    sm[r] = m;
    wx[r] = a.w[k].x, wy[r] = a.w[k].y, wz[r] = a.w[k].z;
    ix[r] = a.inv_i[k].x, iy[r] = a.inv_i[k].y, iz[r] = a.inv_i[k].z;
    tx[r] = a.torque[k].x, ty[r] = a.torque[k].y, tz[r] = a.torque[k].z;
    if constexpr (!kSingle) {
      qw[r] = a.q[k].w, qx[r] = a.q[k].x, qy[r] = a.q[k].y, qz[r] = a.q[k].z;
    }
  }
  const double minus_inv_dt = -1.0 / a.dt;
#pragma GCC ivdep
  for (std::int64_t r = 0; r < n; ++r) {
    const double m = sm[r];
    const Vec3 w{wx[r], wy[r], wz[r]}, inv_i{ix[r], iy[r], iz[r]}, t{tx[r], ty[r], tz[r]};
    // No standard rolling here, or a body that nothing turns: its torque stays.
    const bool active = (m > 0.0) & (inv_i.x > 0.0) & (inv_i.y > 0.0) & (inv_i.z > 0.0);
    const double rate = norm(w);
    const double inv_rate = 1.0 / (rate > 0.0 ? rate : 1.0);
    const double ur = rate > 0.0 ? inv_rate : 0.0;  // u = w / |w|, or 0
    const Vec3 u{rate > 0.0 ? w.x * ur : 0.0, rate > 0.0 ? w.y * ur : 0.0,
                 rate > 0.0 ? w.z * ur : 0.0};
    const Vec3 other = t + u * m;
    Vec3 stop;  // -I w / dt, I in the world frame
    if constexpr (kSingle) {
      stop = w * (-1.0 / (inv_i.x * a.dt));
    } else {
      const Quat q{qw[r], qx[r], qy[r], qz[r]};
      const Vec3 wb = rotate_inverse(q, w);
      stop = rotate(q, Vec3{wb.x / inv_i.x, wb.y / inv_i.y, wb.z / inv_i.z} * minus_inv_dt);
    }
    const Vec3 need = stop - other;
    const double need2 = norm2(need);
    const double f = m / std::sqrt(need2 > 0.0 ? need2 : 1.0);
    const bool sticks = need2 <= m * m;
    const Vec3 roll = other + need * f;
    tx[r] = active ? (sticks ? stop.x : roll.x) : t.x;
    ty[r] = active ? (sticks ? stop.y : roll.y) : t.y;
    tz[r] = active ? (sticks ? stop.z : roll.z) : t.z;
  }
  for (std::int64_t r = 0; r < n; ++r) {
    store3(a.torque[base + r], Vec3{tx[r], ty[r], tz[r]});
  }
}

CLOD_MULTIVERSION_AVX2 void rolling_law(const RollingLaw& a, std::int64_t k0, std::int64_t k1) {
  for (std::int64_t base = k0; base < k1; base += kRollingBlock) {
    const std::int64_t n = std::min(kRollingBlock, k1 - base);
    if (a.q == nullptr) {
      rolling_law_block<true>(a, base, n);
    } else {
      rolling_law_block<false>(a, base, n);
    }
  }
}

}  // namespace

NeighborList::Due Simulation::kick_drift() {
  const auto n = static_cast<std::int64_t>(bodies_.size());
  spheres_.hot.resize(spheres_.size());  // a factory may have added bodies this step
  spheres_.spin.resize(spheres_.size());
  const bool check = neighbors_.checkable(spheres_);
  const double travel = mesh_travel();
  int exceeded = 0;
  // Each thread its share of the bodies, the share of its ranges in the force stage; the share's
  // spheres are checked against the neighbour list's bounds while they are in cache, and the
  // bits or'd at the join. (Most steps do this in step_in_one_region instead.)
#pragma omp parallel if (n >= light_min_) reduction(| : exceeded)
  {
    const auto team = static_cast<std::int64_t>(omp_get_num_threads());
    const auto th = static_cast<std::int64_t>(omp_get_thread_num());
    exceeded |=
        kick_drift_range(share_begin(n, th, team), share_begin(n, th + 1, team), check, travel);
  }
  return check ? NeighborList::due_of(exceeded) : NeighborList::Due::all;
}

int Simulation::kick_drift_range(std::int64_t k0, std::int64_t k1, bool check, double mesh_travel) {
  const double h = 0.5 * dt_, dt = dt_;
  const Vec3 g = scenario_.simulation.gravity;
  BodyStore& b = bodies_;
  hold_prescribed(Hold::before_drift, k0, k1);
  if (single_spheres_) {
    const SphereKickDrift a{
        b.position.data(),
        b.velocity.data(),
        b.angular_velocity.data(),
        scenario_.simulation.sphere_orientation ? b.orientation.data() : nullptr,
        b.force.data(),
        b.torque.data(),
        b.inv_mass.data(),
        b.inv_inertia.data(),
        spheres_.radius.data(),
        spheres_.material.data(),
        spheres_.position.data(),
        spheres_.hot.data(),
        spheres_.spin.data()};
    // The exponential map keeps |q| = 1 to round-off; renormalising every 64 steps bounds the
    // drift.
    kick_drift_spheres(a, k0, k1, h, dt, g, (step_ & 63) == 0);
  } else {
    // Rigid bodies of any shape (MODELS.md section 5): velocity Verlet for the translation; the
    // world angular momentum gets the half kick and the orientation the torque-free motion over
    // the drift by the implicit midpoint rule (engine/clump_drift.cpp). It is symmetric in time;
    // |L| is kept exactly and the kinetic energy L.w/2 to O((|w| dt)^2) without drift.
    const ClumpDrift a{b.position.data(),         b.velocity.data(),    b.angular_velocity.data(),
                       b.angular_momentum.data(), b.orientation.data(), b.force.data(),
                       b.torque.data(),           b.inv_mass.data(),    b.inv_inertia.data()};
    drift_clumps(a, k0, k1, h, dt, g);
  }
  hold_prescribed(Hold::after_drift, k0, k1);
  if (!single_spheres_) {
    update_sphere_range(k0, k1);
  }
  if (!check) {
    return 0;
  }
  const auto s0 = static_cast<std::size_t>(single_spheres_ ? k0 : b.sphere_begin[k0]);
  const auto s1 = static_cast<std::size_t>(single_spheres_ ? k1 : b.sphere_begin[k1]);
  return neighbors_.displaced(spheres_, s0, s1, mesh_travel);
}

void Simulation::limit_body_rolling() {
  if (!body_rolling_limit_ || !(dt_ > 0.0)) {
    return;
  }
  const auto n = static_cast<std::int64_t>(bodies_.size());
#pragma omp parallel if (n >= light_min_)
  {
    const auto team = static_cast<std::int64_t>(omp_get_num_threads());
    const auto th = static_cast<std::int64_t>(omp_get_thread_num());
    limit_rolling_range(share_begin(n, th, team), share_begin(n, th + 1, team),
                        bodies_.torque.data());
  }
}

void Simulation::limit_rolling_range(std::int64_t k0, std::int64_t k1, Vec3* torque) {
  if (!body_rolling_limit_ || !(dt_ > 0.0)) {
    return;
  }
  // The standard rolling torque as a friction law (MODELS.md section 2; docs/scenario.md): a
  // body's contacts can resist its rotation with at most M = sum mu_r |F_ne| R. The force stage
  // put -M u (u = w/|w|) into the body's torque; here it becomes the torque that brings w to
  // rest over the step, -I w / dt less the body's other torques, when that needs no more than M
  // (the body sticks, and stays at rest under a torque it can resist), else M against that
  // tendency (it rolls: -M u to round-off while I w / dt dominates, as EDEM's standard model).
  const BodyStore& b = bodies_;
  const RollingLaw a{b.sphere_begin.data(),
                     spheres_.rolling_moment.data(),
                     b.angular_velocity.data(),
                     b.inv_inertia.data(),
                     single_spheres_ ? nullptr : b.orientation.data(),
                     torque,
                     dt_};
  rolling_law(a, k0, k1);
}

bool Simulation::kick_range(std::int64_t k0, std::int64_t k1, const Vec3* __restrict f,
                            const Vec3* __restrict t) {
  const double h = 0.5 * dt_;
  const Vec3 g = scenario_.simulation.gravity;
  BodyStore& b = bodies_;
  Vec3* __restrict v = b.velocity.data();
  Vec3* __restrict w = b.angular_velocity.data();
  const double* __restrict inv_m = b.inv_mass.data();
  const Vec3* __restrict inv_i = b.inv_inertia.data();
  // The blow-up check's first look (check_motion), where the velocities are in registers anyway.
  const double limit2 = speed_limit_ > 0.0 ? speed_limit_ * speed_limit_ : HUGE_VAL;
  int bad = 0;
  if (!single_spheres_) {
    // Clumps: kick the world angular momentum, then w = R I^-1 R^T L.
    Vec3* __restrict am = b.angular_momentum.data();
    const Quat* __restrict q = b.orientation.data();
    for (std::int64_t k = k0; k < k1; ++k) {
      const Vec3 vk = v[k] + (f[k] * inv_m[k] + g) * h;
      store3(v[k], vk);
      bad |= static_cast<int>(!(norm2(vk) <= limit2));
      const Vec3 L = am[k] + t[k] * h;
      store3(am[k], L);
      store3(w[k], rotate(q[k], cmul(inv_i[k], rotate_inverse(q[k], L))));
    }
    return bad != 0;
  }
  for (std::int64_t k = k0; k < k1; ++k) {
    const Vec3 vk = v[k] + (f[k] * inv_m[k] + g) * h;
    store3(v[k], vk);
    bad |= static_cast<int>(!(norm2(vk) <= limit2));  // also true for NaN
    store3(w[k], w[k] + cmul(t[k], inv_i[k]) * h);
  }
  return bad != 0;
}

bool Simulation::body_range(std::int64_t k0, std::int64_t k1, Vec3* f, Vec3* t) {
  add_external_loads(k0, k1, f, t);
  limit_rolling_range(k0, k1, t);
  const bool bad = kick_range(k0, k1, f, t);
  hold_prescribed(Hold::after_kick, k0, k1);
  return bad;
}

void Simulation::pack_single_sphere(std::size_t k) {
  // One-sphere bodies: the sphere's position is the body's (the neighbour list reads it); its
  // velocity lives only in the packed copy.
  spheres_.position[k] = bodies_.position[k];
  pack_sphere(spheres_.hot[k], spheres_.spin[k], bodies_.position[k], spheres_.radius[k],
              bodies_.velocity[k], spheres_.material[k], static_cast<std::int64_t>(k),
              bodies_.angular_velocity[k], bodies_.inv_mass[k]);
}

void Simulation::update_spheres() {
  const auto n = static_cast<std::int64_t>(bodies_.size());
  spheres_.hot.resize(spheres_.size());
  spheres_.spin.resize(spheres_.size());
  if (single_spheres_) {
#pragma omp parallel for schedule(static) if (n >= light_min_)
    for (std::int64_t k = 0; k < n; ++k) {
      pack_single_sphere(static_cast<std::size_t>(k));
    }
    return;
  }
#pragma omp parallel if (n >= light_min_)
  {
    const auto team = static_cast<std::int64_t>(omp_get_num_threads());
    const auto th = static_cast<std::int64_t>(omp_get_thread_num());
    update_sphere_range(share_begin(n, th, team), share_begin(n, th + 1, team));
  }
}

void Simulation::update_sphere_range(std::int64_t k0, std::int64_t k1) {
  // Local pointers (with the members' arrays GCC reloaded every pointer after each store), and
  // each value stored by fields (store3: half of this loop's time was a store-forwarding stall).
  SphereHot* __restrict hot = spheres_.hot.data();
  SphereSpin* __restrict spin = spheres_.spin.data();
  Vec3* __restrict offset_out = spheres_.offset.data();
  Vec3* __restrict position_out = spheres_.position.data();
  const Vec3* __restrict local = spheres_.local_offset.data();
  const double* __restrict radius = spheres_.radius.data();
  const std::int32_t* __restrict material = spheres_.material.data();
  const std::int32_t* __restrict first = bodies_.sphere_begin.data();
  const BodyStore& b = bodies_;
  for (std::int64_t k = k0; k < k1; ++k) {
    const Quat q = b.orientation[k];
    const Vec3 xb = b.position[k], vb = b.velocity[k], wb = b.angular_velocity[k];
    const double inv_m = b.inv_mass[k];
    for (std::int32_t s = first[k]; s < first[k + 1]; ++s) {
      const Vec3 d = rotate(q, local[s]);
      const Vec3 x = xb + d;
      const Vec3 v = vb + cross(wb, d);
      store3(offset_out[s], d);
      store3(position_out[s], x);
      pack_sphere(hot[s], spin[s], x, radius[s], v, material[s], k, wb, inv_m);
    }
  }
}

void Simulation::set_mesh_velocity(int geometry, const Vec3& velocity) {
  if (geometry < 0 || static_cast<std::size_t>(geometry) >= scenario_.geometries.size() ||
      mesh_of(geometry) < 0) {
    throw std::invalid_argument("geometry " + std::to_string(geometry) +
                                " is not a mesh that moves");
  }
  auto retarget = [&](Kinematics& k) {
    if (!k.translations.empty() && k.translations.back().start == time_ &&
        k.translations.back().profile.empty()) {
      k.translations.back().velocity = velocity;  // set twice between two steps
      return;
    }
    for (Translation& t : k.translations) {
      t.end = std::min(t.end, time_);
    }
    Translation now;
    now.velocity = velocity;
    now.start = time_;
    k.translations.push_back(now);
  };
  retarget(scenario_.geometries[static_cast<std::size_t>(geometry)].motion);
  retarget(meshes_[static_cast<std::size_t>(mesh_of(geometry))].motion);
  // The blow-up check's limit follows the fastest motion asked for (it never shrinks).
  speed_limit_ = std::max(speed_limit_, kSpeedFactor * reference_speed());
}

}  // namespace clod
