#include "state/stores.hpp"

#include "state/permute.hpp"

namespace clod {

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

  for_each_body_field(bodies, [&](const char*, auto& v) { permute(v, order); });
  bodies.sphere_begin.swap(begin);
  // (sphere.body is permuted too, then set to the new body of each sphere.)
  for_each_sphere_field(spheres, [&](const char*, auto& v) { permute(v, sphere_order); });
  // Body indices of spheres: new body of each sphere.
  for (std::size_t b = 0; b < n; ++b) {
    for (std::int32_t s = bodies.sphere_begin[b]; s < bodies.sphere_begin[b + 1]; ++s) {
      spheres.body[static_cast<std::size_t>(s)] = static_cast<std::int32_t>(b);
    }
  }
}

}  // namespace clod
