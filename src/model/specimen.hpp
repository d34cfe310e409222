#pragma once
// Scenario building blocks that expand into ordinary geometries and factories. The straw tube
// (STUDY.md section 4, "our reading"): a hollow cylinder of bonded one-sphere particles, made as
// in the study's EDEM model. It stands on its axis, pointing against gravity:
//   - NAME_floor (plane) and NAME_mould (the inside of a cylinder of the outer radius) hold it;
//   - NAME_core, a solid rod of the inner radius, keeps the cavity free;
//   - the factory NAME fills the annulus between them (the virtual region NAME_fill, taller than
//     the tube) at t = 0 with count = packing x tube volume / particle volume particles;
//   - they settle under gravity while the disk NAME_press comes down at press_speed and stops at
//     the tube's length, so the tube has its length and a flat end; halfway from then to the
//     bonding the press is lifted off (removed), so the bonds form in a pack that carries only
//     its weight (bonds formed under the press's load would tear when it goes);
//   - the bonds form at the material's own bond `form_at` (interaction table); at `release_at`
//     the core is removed (an activity window), and the tube stands in the mould, bonded.
// The expansion adds nothing that a scenario could not say itself: the generated geometries show
// in timeseries.csv, summary.json and the VTK files under their names.
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/vec3.hpp"

namespace clod {

struct Scenario;
struct BondSpec;

/// The bond of a material with itself in the interaction table, or null.
const BondSpec* self_bond(const Scenario& sc, int material);

struct TubeSpecimenSpec {
  std::string name;
  double outer_diameter = 0.060;  ///< m
  double inner_diameter = 0.040;  ///< m
  double length = 0.050;          ///< m
  int template_index = -1;        ///< a one-sphere template: its radius is the particle radius
  int material = -1;              ///< of the mould, core, floor and press
  Vec3 base;                      ///< m, centre of the tube's lower end
  double packing = 0.55;          ///< target solid fraction of the tube
  double press_speed = 0.25;      ///< m/s
  double release_at = -1.0;       ///< s; < 0: the template material's own bond form_at
  int max_attempts = 1000;        ///< factory tries per particle
  SourceLocation where;
};

/// The numbers the expansion derives, for checks and for `clod check`.
struct TubePlan {
  Vec3 axis;               ///< unit, against gravity
  double particle_radius;  ///< m
  std::int64_t count;      ///< particles
  double fill_height;      ///< m, height of the factory region above the base
  double press_start;      ///< m, press height above the base at t = 0
  double press_arrival;    ///< s, when the press reaches the tube's length
  double press_lift;       ///< s, when the press is removed (before the bonds form)
};

/// Fraction of a region that random placement fills with `max_attempts` tries (the tube is filled
/// at this fraction first, then settles to `packing`).
inline constexpr double kTubeFillFraction = 0.22;

TubePlan plan_tube(const TubeSpecimenSpec& spec, const Scenario& sc);

/// Appends the tube's geometries and factory to the scenario (spec already validated).
void expand_tube(const TubeSpecimenSpec& spec, Scenario& sc);

}  // namespace clod
