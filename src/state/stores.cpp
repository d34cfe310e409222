#include "state/stores.hpp"

namespace clod {
namespace {

template <typename T>
void permute(std::vector<T>& values, const std::vector<std::int32_t>& order) {
  std::vector<T> out(values.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    out[k] = values[static_cast<std::size_t>(order[k])];
  }
  values.swap(out);
}

}  // namespace

void reorder_bodies(BodyStore& bodies, SphereStore& spheres,
                    const std::vector<std::int32_t>& order) {
  const std::size_t n = bodies.size();
  // Sphere order follows body order.
  std::vector<std::int32_t> sphere_order;
  sphere_order.reserve(spheres.size());
  std::vector<std::int32_t> begin(n + 1, 0);
  for (std::size_t b = 0; b < n; ++b) {
    const auto old = static_cast<std::size_t>(order[b]);
    begin[b] = static_cast<std::int32_t>(sphere_order.size());
    for (std::int32_t s = bodies.sphere_begin[old]; s < bodies.sphere_begin[old + 1]; ++s) {
      sphere_order.push_back(s);
    }
  }
  begin[n] = static_cast<std::int32_t>(sphere_order.size());

  permute(bodies.position, order);
  permute(bodies.velocity, order);
  permute(bodies.angular_velocity, order);
  permute(bodies.angular_momentum, order);
  permute(bodies.force, order);
  permute(bodies.torque, order);
  permute(bodies.orientation, order);
  permute(bodies.inv_mass, order);
  permute(bodies.inv_inertia, order);
  permute(bodies.mass, order);
  permute(bodies.inertia, order);
  permute(bodies.scale, order);
  permute(bodies.template_index, order);
  permute(bodies.id, order);
  bodies.sphere_begin.swap(begin);

  permute(spheres.position, sphere_order);
  permute(spheres.offset, sphere_order);
  permute(spheres.local_offset, sphere_order);
  permute(spheres.radius, sphere_order);
  permute(spheres.material, sphere_order);
  permute(spheres.key, sphere_order);
  permute(spheres.force, sphere_order);
  permute(spheres.torque, sphere_order);
  // Body indices of spheres: new body of each sphere.
  for (std::size_t b = 0; b < n; ++b) {
    for (std::int32_t s = bodies.sphere_begin[b]; s < bodies.sphere_begin[b + 1]; ++s) {
      spheres.body[static_cast<std::size_t>(s)] = static_cast<std::int32_t>(b);
    }
  }
}

}  // namespace clod
