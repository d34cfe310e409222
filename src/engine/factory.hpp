#pragma once
// Particle factories (MODELS.md section 8): what each factory will make (planned once, from the
// seed alone) and where it puts it (random tries rejected on overlap with spheres and walls).
// Every random number is a pure function of (seed, factory, particle index, purpose, counter),
// so results depend neither on the thread count nor on the order of insertion.
#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "geometry/primitives.hpp"
#include "model/mass_properties.hpp"
#include "model/scenario.hpp"

namespace clod {

/// One particle a factory is to make, in order.
struct PlannedParticle {
  int template_index = 0;
  double scale = 1.0;
  double mass = 0.0;  ///< kg
};

struct FactoryPlan {
  std::vector<PlannedParticle> particles;
  double mass = 0.0;  ///< kg, sum over the plan
};

/// Streams of the counter-based generator for particle `index` of factory `factory`.
enum class FactoryDraw : std::uint64_t { size = 0, place = 1 };
std::uint64_t factory_stream(int factory, std::int64_t index, FactoryDraw purpose);

/// One scale factor from `size` (re-drawing outside [min, max]; a mass basis turned into numbers by
/// rejection). Advances `rng`.
double draw_scale(const SizeSpec& size, CounterRng& rng);

/// The particles of factory `f` in order: template by number fraction, scale from the size
/// distribution, until the count is reached or the next particle would take the total more than
/// half a particle past total_mass (so |delivered - total_mass| <= half a particle).
FactoryPlan plan_factory(const Scenario& sc, const std::vector<TemplateMass>& masses, int f);

/// A uniform random point for a particle centre of bounding radius `reach` inside the region
/// (box, cylinder) or on it (rectangle), keeping the whole bounding sphere inside; false when the
/// region cannot hold such a sphere. Uses three uniforms u[0..2].
bool region_point(const ShapeSpec& region, double reach, const double u[3], Vec3& out);
/// The largest bounding radius that fits the region.
double region_capacity(const ShapeSpec& region);
/// Axis-aligned bounds of the region.
void region_bounds(const ShapeSpec& region, Vec3& lo, Vec3& hi);

/// A uniform random rotation from three uniforms (Shoemake, Graphics Gems III, 1992).
Quat random_rotation(double u1, double u2, double u3);

/// Hash-free uniform grid of sphere indices over a box, for the placement tests.
class PlacementGrid {
 public:
  void reset(const Vec3& lo, const Vec3& hi, double cell);
  void insert(const Vec3& x, std::int32_t item);
  /// Calls f(item) for every item in the cells that a sphere at x of radius `reach` can touch.
  template <typename F>
  bool any_near(const Vec3& x, double reach, F&& f) const {
    const int i0 = clampi((x.x - reach - lo_.x) / cell_, nx_),
              i1 = clampi((x.x + reach - lo_.x) / cell_, nx_);
    const int j0 = clampi((x.y - reach - lo_.y) / cell_, ny_),
              j1 = clampi((x.y + reach - lo_.y) / cell_, ny_);
    const int k0 = clampi((x.z - reach - lo_.z) / cell_, nz_),
              k1 = clampi((x.z + reach - lo_.z) / cell_, nz_);
    for (int k = k0; k <= k1; ++k) {
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          for (std::int32_t item :
               cells_[(static_cast<std::size_t>(k) * static_cast<std::size_t>(ny_) +
                       static_cast<std::size_t>(j)) *
                          static_cast<std::size_t>(nx_) +
                      static_cast<std::size_t>(i)]) {
            if (f(item)) {
              return true;
            }
          }
        }
      }
    }
    return false;
  }

 private:
  static int clampi(double v, int n);
  Vec3 lo_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::vector<std::int32_t>> cells_;
};

/// Progress of one factory over the run, for summary.json and the console.
struct FactoryReport {
  std::string name;
  std::int64_t planned = 0;
  std::int64_t placed = 0;
  std::int64_t failed = 0;  ///< found no free place in max_attempts tries
  double planned_mass = 0.0;
  double placed_mass = 0.0;
  int max_attempts = 0;
  /// Empty when everything was placed; else how many and why.
  std::string shortfall(double end_time) const;
};

}  // namespace clod
