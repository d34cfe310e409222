#pragma once
// The per-body and per-sphere state, struct of arrays. Indices are local and change when the
// engine reorders for locality; `id` (bodies) and `key` (spheres) are stable and global.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/quat.hpp"
#include "core/vec3.hpp"

namespace clod {

/// Rigid bodies: a single sphere or (later) a clump. Hot fields first.
struct BodyStore {
  std::vector<Vec3> position;          ///< m, centre of mass
  std::vector<Vec3> velocity;          ///< m/s
  std::vector<Vec3> angular_velocity;  ///< rad/s, world frame
  std::vector<Vec3> angular_momentum;  ///< kg m^2/s, world frame (integrated for clumps)
  std::vector<Vec3> force;             ///< N, total contact force this step
  std::vector<Vec3> torque;            ///< N m, about the centre of mass, world frame
  std::vector<Quat> orientation;       ///< body -> world
  std::vector<double> inv_mass;        ///< 1/kg
  std::vector<Vec3> inv_inertia;       ///< 1/(kg m^2), principal, body frame
  std::vector<double> mass;            ///< kg
  std::vector<Vec3> inertia;           ///< kg m^2, principal, body frame
  std::vector<double> scale;           ///< size factor applied to the template
  std::vector<std::int32_t> template_index;
  std::vector<std::int64_t> id;            ///< global id, stable for the whole run
  std::vector<std::int32_t> sphere_begin;  ///< CSR: spheres of body b are [sphere_begin[b], [b+1])

  std::size_t size() const { return position.size(); }
};

/// What the force stage reads of a sphere as the second partner of a pair, packed into one cache
/// line and refreshed from the stores once per step (one random access per neighbour instead of
/// one per array): all that the distance test needs, and the velocity.
struct alignas(64) SphereHot {
  Vec3 position;        ///< m
  double radius = 0.0;  ///< m
  Vec3 velocity;        ///< m/s, of the sphere's centre
  std::int32_t material = 0;
  std::int32_t body = 0;
};
static_assert(sizeof(SphereHot) == 64, "SphereHot is meant to fill one cache line");

/// The rest of what a contact reads of a sphere, half a cache line beside SphereHot (read only for
/// pairs in contact). The spin direction w/|w| is derived in the force stage's batches.
struct alignas(32) SphereSpin {
  Vec3 angular_velocity;  ///< rad/s, of its body
  double inv_mass = 0.0;  ///< 1/kg, of its body
};
static_assert(sizeof(SphereSpin) == 32, "SphereSpin is meant to fill half a cache line");

/// The spheres that make up the bodies, ordered by body.
struct SphereStore {
  std::vector<Vec3> position;      ///< m, world
  std::vector<Vec3> offset;        ///< m, d = centre - body centre of mass, world frame
  std::vector<Vec3> local_offset;  ///< m, the same in the body frame
  std::vector<double> radius;      ///< m
  std::vector<std::int32_t> body;
  std::vector<std::int32_t> material;
  std::vector<std::uint64_t> key;  ///< (body id << 8) | component: stable contact-history key
  std::vector<Vec3> force;         ///< N, contact force on the sphere this step
  std::vector<Vec3> torque;        ///< N m, contact torque about the sphere's centre
  /// N m: the sum of the magnitudes of the standard rolling torques in `torque` whose law caps
  /// them per body (rolling_limiter: body); derived per step, sized by the force stage.
  std::vector<double> rolling_moment;
  std::vector<SphereHot> hot;    ///< packed copy for the force stage (derived, per step)
  std::vector<SphereSpin> spin;  ///< packed copy for the force stage (derived, per step)

  std::size_t size() const { return position.size(); }
  /// The material of every sphere, or -1 when they differ (or there are none).
  std::int32_t common_material() const {
    const std::int32_t first = material.empty() ? -1 : material.front();
    return std::all_of(material.begin(), material.end(),
                       [first](std::int32_t m) { return m == first; })
               ? first
               : -1;
  }
};

inline std::uint64_t sphere_key(std::int64_t body_id, int component) {
  return (static_cast<std::uint64_t>(body_id) << 8) | static_cast<std::uint64_t>(component);
}

/// The one list of a body's arrays, each with its checkpoint name, in checkpoint order: the
/// checkpoint (visit_state), the reorder and the appends (append_body) all follow it, so a new
/// per-body array is declared above and named here only. `sphere_begin` (the CSR over the
/// spheres, one longer) is kept apart.
template <class Store, class F>
void for_each_body_field(Store& b, F&& f) {
  f("body.position", b.position);
  f("body.velocity", b.velocity);
  f("body.angular_velocity", b.angular_velocity);
  f("body.angular_momentum", b.angular_momentum);
  f("body.force", b.force);
  f("body.torque", b.torque);
  f("body.orientation", b.orientation);
  f("body.inv_mass", b.inv_mass);
  f("body.inv_inertia", b.inv_inertia);
  f("body.mass", b.mass);
  f("body.inertia", b.inertia);
  f("body.scale", b.scale);
  f("body.template_index", b.template_index);
  f("body.id", b.id);
}

/// The same for a sphere's own arrays (the packed copies and the rolling sums, derived per step,
/// are not in it).
template <class Store, class F>
void for_each_sphere_field(Store& s, F&& f) {
  f("sphere.position", s.position);
  f("sphere.offset", s.offset);
  f("sphere.local_offset", s.local_offset);
  f("sphere.radius", s.radius);
  f("sphere.body", s.body);
  f("sphere.material", s.material);
  f("sphere.key", s.key);
  f("sphere.force", s.force);
  f("sphere.torque", s.torque);
}

/// Appends one value-initialised row to every array of for_each_body_field (the caller sets the
/// row's values); gives its index.
inline std::size_t append_body(BodyStore& b) {
  for_each_body_field(b, [](const char*, auto& v) { v.emplace_back(); });
  return b.size() - 1;
}

/// The same for a sphere.
inline std::size_t append_sphere(SphereStore& s) {
  for_each_sphere_field(s, [](const char*, auto& v) { v.emplace_back(); });
  return s.size() - 1;
}

/// The stores' fields for checkpoints (engine/state_archive.hpp): every array, the packed copies
/// too (they are refreshed within a step, but a restored step must find what the saved one left).
template <typename A>
void visit_state(A& a, BodyStore& b) {
  for_each_body_field(b, [&](const char* name, auto& v) { a.field(name, v); });
  a.field("body.sphere_begin", b.sphere_begin);
}

template <typename A>
void visit_state(A& a, SphereStore& s) {
  for_each_sphere_field(s, [&](const char* name, auto& v) { a.field(name, v); });
  a.field("sphere.hot", s.hot);
  a.field("sphere.spin", s.spin);
}

/// Reorders every array of the stores so that new body b is old body order[b]; spheres follow
/// their bodies. `order` is a permutation of [0, bodies.size()).
void reorder_bodies(BodyStore& bodies, SphereStore& spheres,
                    const std::vector<std::int32_t>& order);

}  // namespace clod
