#pragma once
// The parsed and validated input of one run: plain structs in SI units, no strings in the hot path
// (names are kept for output and messages only). Built by io/scenario_yaml.cpp from a YAML file, or
// directly in C++ by the study commands and tests.
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/quat.hpp"
#include "core/vec3.hpp"
#include "geometry/kinematics.hpp"
#include "geometry/trimesh.hpp"

namespace clod {

/// Rolling resistance model of a material pair (MODELS.md section 2).
enum class RollingModel : std::uint8_t { none, standard, epsd };

/// How the standard (type A) rolling torque is kept from reversing a spin within a step
/// (MODELS.md section 2, docs/scenario.md `rolling_limiter`): not at all, each contact's torque
/// capped at I |w| / dt, or the sum of a body's standard rolling torques capped at what stops its
/// spin in the step.
enum class RollingLimiter : std::uint8_t { none, contact, body };

/// Cohesion model of a material pair (MODELS.md section 3).
enum class CohesionModel : std::uint8_t { none, jkr };

/// Normal contact model of a material pair: Hertz (MODELS.md section 1) or the Edinburgh
/// elasto-plastic adhesion model (docs/contact-models.md).
enum class NormalModel : std::uint8_t { hertz, eepa };

/// The EEPA parameters of a material pair (docs/contact-models.md, docs/scenario.md `eepa:`).
struct EepaSpec {
  double plasticity_ratio = 0.0;   ///< lambda_p = 1 - k1/k2, in [0, 1)
  double slope_exponent = 1.5;     ///< n of the loading and unloading branches, in [1, 2]
  double pull_off_force = 0.0;     ///< N, f0 >= 0: the constant attraction
  double surface_energy = 0.0;     ///< J/m^2, gamma of the adhesive branch, >= 0
  double adhesion_exponent = 1.5;  ///< chi of the adhesive branch, in [1, 3]
  double tangential_stiffness_multiplier = 1.0;  ///< S_t = multiplier x 8 G* a, > 0
};

struct MaterialSpec {
  std::string name;
  double density = 0.0;         ///< kg/m^3
  double poisson = 0.0;         ///< Poisson's ratio, in (-1, 0.5)
  double youngs_modulus = 0.0;  ///< Pa; E = 2 G (1 + nu)
  double shear_modulus = 0.0;   ///< Pa
  SourceLocation where;
};

/// Parallel-bond parameters of a material pair (MODELS.md section 4), SI.
struct BondSpec {
  double normal_stiffness = 0.0;        ///< S_n, N/m^3
  double shear_stiffness = 0.0;         ///< S_t, N/m^3
  double critical_normal_stress = 0.0;  ///< sigma_c, Pa
  double critical_shear_stress = 0.0;   ///< tau_c, Pa
  double radius = 0.0;                  ///< R_B, m; 0 = radius_scale x min(R_i, R_j)
  double radius_scale = 1.0;
  double contact_radius = 0.0;  ///< m, of each sphere; 0 = the physical radius
  double form_at = 0.0;         ///< s, when the bonds form
  bool break_on_separation = true;
};

/// One row of the symmetric interaction table (MODELS.md section 0). Every pair that can meet
/// must be given; nothing is averaged.
struct InteractionSpec {
  int material_a = 0;
  int material_b = 0;
  double restitution = 0.5;       ///< coefficient of restitution e, in (0, 1]
  double friction = 0.0;          ///< static (sliding) friction coefficient mu_s
  double rolling_friction = 0.0;  ///< rolling friction coefficient mu_r
  RollingModel rolling_model = RollingModel::standard;
  bool clamp_tension = false;  ///< forbid a tensile normal force (changes the achieved e)
  RollingLimiter rolling_limiter = RollingLimiter::none;
  double rolling_damping = 0.3;  ///< eta of the type C (EPSD) rolling dashpot, >= 0
  CohesionModel cohesion = CohesionModel::none;
  double surface_energy = 0.0;  ///< J/m^2, JKR gamma (EDEM's "surface energy"), >= 0
  NormalModel normal_model = NormalModel::hertz;
  EepaSpec eepa;                 ///< read when normal_model is eepa
  std::optional<BondSpec> bond;  ///< bonded pair (Hertz-Mindlin with bonding) when present
  SourceLocation where;
};

struct SphereSpec {
  Vec3 center;          ///< m, in the template's frame
  double radius = 0.0;  ///< m
};

struct TemplateSpec {
  std::string name;
  int material = 0;
  std::vector<SphereSpec> spheres;
  SourceLocation where;
};

struct ParticleSpec {
  int template_index = 0;
  std::int64_t id = -1;   ///< global id; -1 = assigned in order
  Vec3 position;          ///< m, centre of mass
  Vec3 velocity;          ///< m/s
  Vec3 angular_velocity;  ///< rad/s, world frame
  Quat orientation;       ///< principal frame -> world
  double scale = 1.0;     ///< size factor applied to the template
  bool fixed = false;     ///< moves only with its initial velocity and spin (clamped when zero)
  Vec3 external_force;    ///< N, applied every step at the centre of mass
  Vec3 external_torque;   ///< N m, world frame
  /// Saved specimen (a file source with `bonds`) the body belongs to, -1 for none: overlaps
  /// within one specimen are its state, not a placement mistake (no start-overlap warning).
  int specimen = -1;
  SourceLocation where;
};

/// A bond read back from a bonds.csv (a particle file source's `bonds`, DESIGN.md "bonds.csv"):
/// its two spheres by body id and component (i before j in key order), R_B and the stored loads
/// of the bond store (MODELS.md section 4), placed like the bodies of the source.
struct BondRecord {
  std::int64_t id_i = 0, id_j = 0;
  int sphere_i = 0, sphere_j = 0;
  double radius = 0.0;  ///< m, R_B
  double fn = 0.0;      ///< N, compression positive
  Vec3 ft;              ///< N, shear force on i
  double mn = 0.0;      ///< N m, twisting moment on i
  Vec3 mt;              ///< N m, bending moment on i
  Vec3 normal;          ///< unit, j -> i
  SourceLocation where;
};

/// The contact histories of a saved state (a `checkpoint` particle source, docs/checkpoints.md
/// "Handing a state on"), put on the same contacts of this run when it is set up: a bed made by
/// one scenario keeps its tangential (and type C rolling) springs in the next.
struct SavedContacts {
  /// A sphere pair by the spheres' stable keys (body id << 8 | component), lo < hi.
  struct Pair {
    std::uint64_t lo = 0, hi = 0;
    Vec3 tangential;           ///< m, in the orientation lo -> hi
    Vec3 rolling;              ///< N m, type C spring, in the orientation lo -> hi
    double max_overlap = 0.0;  ///< m, the EEPA history (a scalar: no orientation)
  };
  /// A sphere on an analytic wall: the part-th wall primitive of geometry `walls[wall]`.
  struct Wall {
    std::uint64_t key = 0;
    std::int32_t wall = 0;
    std::int32_t part = 0;
    Vec3 tangential;           ///< m
    Vec3 rolling;              ///< N m
    double max_overlap = 0.0;  ///< m, the EEPA history
  };
  std::vector<std::string> walls;  ///< the saved state's geometry names, for `Wall::wall`
  std::vector<Pair> pairs;
  std::vector<Wall> wall_contacts;
  bool empty() const { return pairs.empty() && wall_contacts.empty(); }
};

struct PlaneSpec {
  Vec3 point;
  Vec3 normal{0, 0, 1};  ///< unit, towards the particles
};
struct BoxSpec {
  Vec3 min, max;
  bool open_top = false;  ///< no face at z = max.z
};
/// Inside wall of a cylinder (no caps), centred at `center`; infinite when length <= 0.
struct CylinderSpec {
  Vec3 center;
  Vec3 axis{0, 0, 1};    ///< unit
  double radius = 0.0;   ///< m
  double length = 0.0;   ///< m
  bool outside = false;  ///< a solid rod: spheres are pushed away from the axis (analytic only)
};
/// A finite rectangle (used as a virtual factory region): centre, side lengths along its in-plane
/// axes u and v, and its normal; u is the world axis most perpendicular to the normal, projected.
struct RectangleSpec {
  Vec3 center;
  double size_u = 0.0, size_v = 0.0;  ///< m
  Vec3 normal{0, 0, 1};               ///< unit
};
/// The rectangle's in-plane unit axes (u x v = normal), a fixed function of the normal.
void rectangle_axes(const RectangleSpec& r, Vec3& u, Vec3& v);
/// A triangle-mesh wall: from an STL file (`file`), or a shape tessellated at setup (disk, cone,
/// or a plane, box, cylinder or rectangle with `as_mesh`). `mesh` is placed in the world at t = 0.
struct MeshSpec {
  std::string file;  ///< empty for a generated shape
  TriMesh mesh;
};
using ShapeSpec = std::variant<PlaneSpec, BoxSpec, CylinderSpec, RectangleSpec, MeshSpec>;

struct GeometrySpec {
  std::string name;
  ShapeSpec shape;
  int material = -1;         ///< -1 only for a virtual geometry
  bool is_virtual = false;   ///< no contact; serves factories and measurements
  Vec3 torque_point;         ///< m; loads' torque is taken about this point (at t = 0; it
                             ///< travels with the translation of a moving geometry)
  Kinematics motion;         ///< prescribed motion (meshes only)
  double active_from = 0.0;  ///< s; the geometry acts for active_from <= t < active_until
  double active_until = std::numeric_limits<double>::infinity();  ///< s
  std::vector<std::string> notes;  ///< what the mesh checks found, for the run's warnings
  SourceLocation where;
};

/// Size scale factor of a factory's particles (MODELS.md section 8).
enum class SizeDistribution : std::uint8_t { fixed, uniform, normal, lognormal };
struct SizeSpec {
  SizeDistribution distribution = SizeDistribution::fixed;
  double value = 1.0;    ///< fixed
  double mean = 1.0;     ///< normal, lognormal: mean of the scale
  double std = 0.0;      ///< normal, lognormal: standard deviation of the scale
  double min = 0.0;      ///< uniform bounds; normal/lognormal truncation (re-drawn); 0 = none
  double max = 0.0;      ///< 0 = none (normal, lognormal)
  bool by_mass = false;  ///< the distribution is of mass fractions, not of numbers
};

/// A particle factory (MODELS.md section 8, DESIGN.md "factories").
struct FactorySpec {
  std::string name;
  int region = -1;                ///< geometry index: box, cylinder or rectangle
  std::vector<int> templates;     ///< template indices
  std::vector<double> fractions;  ///< number fractions, sum 1
  double total_mass = 0.0;        ///< kg; 0 = no mass limit
  std::int64_t count = 0;         ///< 0 = no count limit
  double mass_rate = 0.0;         ///< kg/s; dynamic when mass_rate or count_rate > 0
  double count_rate = 0.0;        ///< 1/s
  double start = 0.0;             ///< s
  Vec3 velocity;                  ///< m/s, fixed part
  Vec3 velocity_spread;           ///< m/s, uniform in velocity +- spread per component
  bool random_orientation = true;
  SizeSpec size;
  int max_attempts = 100;  ///< tries per particle
  SourceLocation where;
  bool dynamic() const { return mass_rate > 0.0 || count_rate > 0.0; }
};

/// `simulation.stop_when_quiet`: the run ends before `duration` once nothing changes any more
/// (docs/scenario.md): from `after` on, at the quiet checks (every kQuietEvery steps), no bond
/// has broken since the check before (and, with a `speed`, no body moves faster), for `quiet_for`.
struct QuietStop {
  bool on = false;
  double after = 0.0;       ///< s, not before (e.g. an opener clear of the specimen)
  double quiet_for = 0.05;  ///< s
  double speed = 0.0;       ///< m/s, every body's translational speed below it; 0: not checked
};

struct SimulationSpec {
  double duration = 0.0;           ///< s, the longest the run goes (QuietStop may end it sooner)
  double time_step = 0.0;          ///< s; 0 = use rayleigh_fraction
  double rayleigh_fraction = 0.2;  ///< dt = f T_R when time_step == 0
  /// A step above the Rayleigh limit is a warning instead of an error (to see a blow-up stopped).
  bool allow_unstable_time_step = false;
  Vec3 gravity{0, 0, -9.81};  ///< m/s^2
  std::uint64_t seed = 1;
  double skin = 0.0;       ///< m, neighbour-list skin; 0 = a tenth of the smallest diameter
  double max_speed = 0.0;  ///< m/s for the Hertz contact-time check; 0 = from initial state
  std::int64_t parallel_min = kDefaultParallelMin;  ///< fewest spheres for an OpenMP team
  /// The deepest overlap / smaller radius that draws a warning (once per run; the stop is at 1).
  double overlap_warning = 0.25;
  /// One-sphere bodies' orientations integrated (EDEM keeps them; LIGGGHTS' spheres have none).
  /// Output only: an isotropic sphere's motion does not depend on it, so false changes no other
  /// bit and leaves each orientation at its initial value, the fixed spheres' too. Only while
  /// every body is one sphere: with clumps, every body takes the clump path, which integrates.
  bool sphere_orientation = true;
  QuietStop stop_when_quiet;
};

struct OutputSpec {
  double timeseries_every = 0.0;  ///< s between timeseries rows; 0 = a hundredth of the duration
  double vtk_every = 0.0;         ///< s; 0 = no VTK
  double checkpoint_every = 0.0;  ///< s; 0 = no checkpoints
  int checkpoint_keep = 2;        ///< the newest checkpoints kept
  /// A checkpoint of the last step too: the state another scenario starts from (a
  /// `checkpoint` particle source; the study's prepared beds and tubes).
  bool final_checkpoint = false;
};

struct Scenario {
  std::string source_file;  ///< the YAML file, for messages and run.json
  std::string digest;       ///< hex digest of the resolved input (after --set overrides)
  /// The same without the keys a restart may change (simulation.duration, output.checkpoint_*):
  /// a checkpoint fits every scenario of its state digest.
  std::string state_digest;
  SimulationSpec simulation;
  OutputSpec output;
  std::vector<MaterialSpec> materials;
  std::vector<InteractionSpec> interactions;
  std::vector<TemplateSpec> templates;
  std::vector<ParticleSpec> particles;
  std::vector<BondRecord> bonds;  ///< intact bonds read with the particle files (`bonds`)
  SavedContacts saved_contacts;   ///< read with the `checkpoint` particle sources
  std::vector<GeometrySpec> geometries;
  std::vector<FactorySpec> factories;
  /// Where each parsed key stood ("simulation.time_step" -> file:line), for later messages.
  std::map<std::string, SourceLocation> locations;

  SourceLocation where(const std::string& key) const;
  int find_material(const std::string& name) const;  ///< -1 if absent
};

}  // namespace clod
