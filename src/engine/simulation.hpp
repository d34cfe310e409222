#pragma once
// The simulation: owns every store (no globals), sets itself up from a validated Scenario and
// advances by a named pipeline of stages (DESIGN.md "Data flow"):
//   kick+drift -> spheres from bodies -> neighbour update (if needed) -> contacts -> bodies -> kick
//   -> loads. Output happens only between steps, by observers reading the stores.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "contact/bond_table.hpp"
#include "contact/pair_table.hpp"
#include "engine/contact_batch.hpp"
#include "engine/contact_forces.hpp"
#include "engine/factory.hpp"
#include "engine/state_archive.hpp"
#include "engine/time_step.hpp"
#include "geometry/mesh_wall.hpp"
#include "geometry/primitives.hpp"
#include "model/mass_properties.hpp"
#include "model/scenario.hpp"
#include "neighbor/neighbor_audit.hpp"
#include "neighbor/neighbor_list.hpp"
#include "state/bond_store.hpp"
#include "state/contact_store.hpp"
#include "state/stores.hpp"

namespace clod {

/// Force and torque that the particles exert on one geometry.
struct GeometryLoad {
  Vec3 force;   ///< N
  Vec3 torque;  ///< N m about the geometry's torque point
};

/// Peak and mean of |F| on one geometry, over every step (not only the sampled ones).
struct LoadStats {
  double peak = 0.0;       ///< N
  double peak_time = 0.0;  ///< s
  GeometryLoad peak_load;  ///< force and torque at the peak step
  double sum = 0.0;        ///< N, sum of |F| over the steps with |F| > 0
  std::int64_t active_steps = 0;
  double mean() const { return active_steps > 0 ? sum / static_cast<double>(active_steps) : 0.0; }
};

/// What the blow-up checks saw (docs/checkpoints.md "Blow-ups"): the first body found.
struct HealthIssue {
  enum class Kind {
    none,
    non_finite,
    too_fast,
    overlap,
    mesh_too_fast,
    stiff_step
  } kind = Kind::none;
  std::int64_t body_id = -1;
  double value = 0.0;  ///< the speed (m/s), the overlap / radius, a mesh's travel per step /
                       ///< radius, or dt x the stiffest body's contact frequency bound
  double limit = 0.0;
  int mesh_geometry = -1;  ///< an overlap with this mesh geometry (-1: another contact)
  explicit operator bool() const { return kind != Kind::none; }
};

enum class Stage : int { integrate, neighbor, contacts, bonds, bodies, loads, count };
const char* stage_name(Stage s);

class Simulation {
 public:
  /// A body this many times faster than anything the scenario moves has blown up.
  static constexpr double kSpeedFactor = 100.0;

  /// Builds the stores from a validated scenario. Throws InputError for a bad time step.
  explicit Simulation(const Scenario& scenario);
  /// The step's context points into the simulation's own stores: neither copied nor moved.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void step();
  void run_steps(std::int64_t steps) {
    for (std::int64_t k = 0; k < steps; ++k) {
      step();
    }
  }

  /// From now on mesh geometry g translates at `velocity` (m/s) instead of its translations
  /// (a user's own control loop, between steps): every earlier translation ends now, so the
  /// position, their closed-form integral, is continuous. A rotation goes on unchanged. Each call
  /// adds one segment to the motion; the scenario (and a checkpoint's restart) keeps the file's.
  /// Throws std::invalid_argument when g is not a mesh geometry.
  void set_mesh_velocity(int geometry, const Vec3& velocity);

  /// Evaluates the contacts again at the current state without advancing any history (for
  /// benchmarks and diagnostics); forces and loads are refreshed.
  void recompute_contacts();

  double time() const { return time_; }
  std::int64_t step_count() const { return step_; }
  double dt() const { return dt_; }
  const TimeStepReport& time_step_report() const { return time_report_; }
  const Scenario& scenario() const { return scenario_; }

  const BodyStore& bodies() const { return bodies_; }
  const SphereStore& spheres() const { return spheres_; }
  const SpherePairs& pairs() const { return pairs_; }
  const WallPairs& wall_pairs() const { return walls_; }
  const std::vector<Primitive>& primitives() const { return primitives_; }
  /// Mesh walls at the current time (vertices moved by their kinematics).
  const std::vector<MeshWall>& meshes() const { return meshes_; }
  /// Index into meshes() of geometry g, or -1 when g is not a mesh (or is virtual).
  int mesh_of(int geometry) const { return mesh_of_[static_cast<std::size_t>(geometry)]; }
  /// The point about which geometry g's torque is reported now (it travels with the geometry's
  /// translation).
  Vec3 torque_point(int geometry) const;
  const PairTable& laws() const { return laws_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const BondStore& bonds() const { return bonds_; }
  const BondTable& bond_table() const { return bond_table_; }
  /// Bonds formed, intact and broken (by cause) so far.
  BondCounts bond_counts() const;

  const std::vector<GeometryLoad>& loads() const { return loads_; }
  const std::vector<LoadStats>& load_stats() const { return load_stats_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Mass properties of every template (scale 1, per unit density) in its principal frame.
  const std::vector<TemplateMass>& template_masses() const { return template_mass_; }
  /// What each factory has placed so far.
  const std::vector<FactoryReport>& factory_reports() const { return factory_reports_; }
  /// Wall-clock seconds spent in each stage so far.
  const std::array<double, static_cast<int>(Stage::count)>& stage_seconds() const {
    return stage_seconds_;
  }

  /// The cheap check of every step: a body with a non-finite or a far too high speed (above
  /// speed_limit()). The kick flags it on the way; only then are the bodies searched.
  HealthIssue check_motion() const;
  /// A mesh in contact with particles that moves more than `ratio` of the smallest sphere radius
  /// in one step (it can pass through them between two steps). A pass over the mesh contacts.
  HealthIssue check_meshes(double ratio) const;
  /// The deepest contact relative to the smaller radius, when it is above `ratio` (a pass over
  /// the contacts: called every few steps).
  HealthIssue check_overlaps(double ratio) const;
  /// The time step against the stiffness the contacts have reached: dt x omega_max above
  /// `ratio`, where omega_max^2 bounds the largest normal-mode frequency of the contacts' springs
  /// (Gershgorin over each body's row: twice the tangent normal stiffnesses of its pair contacts
  /// plus those of its wall contacts, over its mass). Velocity Verlet is stable below 2; the
  /// Rayleigh step assumes small overlaps, this follows the overlaps reached (a pressed bed).
  HealthIssue check_step(double ratio) const;
  /// m/s: kSpeedFactor times the largest speed the scenario gives anything (factories, moving
  /// geometries, prescribed bodies) or that a fall through the domain would reach.
  double speed_limit() const { return speed_limit_; }
  /// The likely cause of an issue, for its message.
  std::string likely_cause(const HealthIssue& issue) const;

  // Diagnostics, computed on demand from the current state (deterministic sums).
  double kinetic_energy() const;
  /// m/s, the fastest body's translational speed (0 without bodies).
  double max_body_speed() const;
  /// Elastic energy of the normal Hertz springs (J).
  double elastic_energy() const;
  /// The lists of the last step checked by brute force against every touching pair (tests).
  NeighborAudit audit_neighbors() const;
  std::int64_t contact_count() const;
  double max_overlap() const;
  /// Largest normal force of any contact, sphere or wall (N).
  double max_normal_force() const;
  /// dt x the largest contact frequency bound of any body (check_step): velocity Verlet is
  /// unstable above 2 for the contact springs alone (0 without contacts).
  double step_ratio() const;

  /// Everything that decides the later bits of the run (checkpoints, docs/checkpoints.md).
  void save_state(StateWriter& out) const;
  /// Continues from a state that save_state wrote for a Simulation of the same scenario (built
  /// anew from it): afterwards every step gives the bits the saved run would have given.
  /// Throws StateMismatch when the state does not fit (the simulation is then unusable). Reads
  /// only its own fields: the stream may go on with others.
  void restore_state(StateReader& in);

 private:
  /// The one list of the fields of the state, for both directions.
  template <typename A>
  void visit_state(A& a);
  void setup_bodies();
  /// Appends one body of template t scaled by s (centre of mass x, orientation q body -> world).
  void add_body(int t, double s, std::int64_t id, const Vec3& x, const Vec3& v, const Vec3& w,
                const Quat& q);
  /// Places the particles that are due at time_ (advance: add one step's rate to the budgets).
  void run_factories(bool advance);
  void place_particles(std::size_t f, std::int64_t due);
  void setup_geometries();
  /// Explicitly placed spheres that overlap at the start (not of one saved specimen, not a
  /// contact carried over from a saved state): one warning naming the first few.
  void warn_start_overlaps();
  /// The first half kick and the drift of every body, its spheres placed, and the neighbour
  /// list's displacement check of those spheres, all in one parallel region: each thread its
  /// share of the bodies (engine/simulation_motion.cpp). Returns what the check found.
  NeighborList::Due kick_drift();
  /// kick_drift's work on bodies [k0, k1) (one thread's share); returns the check's bits.
  int kick_drift_range(std::int64_t k0, std::int64_t k1, bool check, double mesh_travel);
  /// rolling_limiter: body: a body's standard rolling torques act as one friction law of
  /// capacity sum mu_r |F_ne| R: they hold its spin at rest when that suffices, else act in full
  /// against the rotation (engine/simulation.cpp).
  void limit_body_rolling();
  /// limit_body_rolling's cap for bodies [k0, k1), on torques `t` (the bodies' or, before the
  /// swap of one-sphere bodies' loads, the spheres').
  void limit_rolling_range(std::int64_t k0, std::int64_t k1, Vec3* t);
  /// The closing half kick of bodies [k0, k1) from loads `f`, `t`; true if a speed is above the
  /// limit (or not finite).
  bool kick_range(std::int64_t k0, std::int64_t k1, const Vec3* f, const Vec3* t);
  /// The body stage's work on bodies [k0, k1) once their loads are summed in `f`, `t`: external
  /// loads, the rolling cap, the half kick, the prescribed velocities. True: a speed is suspect.
  bool body_range(std::int64_t k0, std::int64_t k1, Vec3* f, Vec3* t);
  /// Spheres of bodies [k0, k1) of clumps placed and packed from their bodies.
  void update_sphere_range(std::int64_t k0, std::int64_t k1);
  void update_spheres();
  /// One-sphere body k: its sphere's position and packed SphereHot / SphereSpin from the body.
  void pack_single_sphere(std::size_t k);
  void rebuild_neighbors();
  /// Puts the contact histories of a saved state (scenario().saved_contacts) on the same
  /// contacts of the first neighbour lists.
  void restore_saved_contacts();
  /// Contact forces (springs advanced by `history_dt`) and bond forces (loads advanced by
  /// `bond_dt`; 0 = the current loads, as at set-up).
  void compute_contacts(double history_dt, double bond_dt);
  void form_due_bonds(double at_time);
  /// The bonds read with the particle files (scenario.bonds), with their stored loads; their
  /// material pairs count as formed (their form_at is not used).
  void load_bonds();
  void resolve_special_bodies();
  /// When in the step a prescribed body is held to its motion.
  enum class Hold {
    before_drift,  ///< its pose is saved
    after_drift,   ///< its pose advanced exactly, its velocities set (and its sphere packed)
    after_kick     ///< its velocities set again
  };
  /// The one place the prescribed bodies are patched (prescribed_, at the three points of Hold).
  void hold_prescribed(Hold when);
  /// The same for the prescribed bodies in [k0, k1) alone (a thread's share of the bodies).
  void hold_prescribed(Hold when, std::int64_t k0, std::int64_t k1);
  /// The context of every step, built once at set-up (after the stores exist).
  void build_step_context();
  // The stages of one step, in order (step()): each a named function over the context.
  /// Factories, meshes, walls switched, kick + drift, prescribed bodies, spheres; true when the
  /// rest of the step ran in the drift's parallel region too (step_in_one_region).
  bool integrate_stage();
  void neighbor_stage();  ///< walls switched on or off, the lists rebuilt when due
  void contact_stage();   ///< bonds due, contact forces, bond forces, then the body stage
  void body_stage();      ///< loads onto bodies, the closing half kick, the clock
  /// Without bonds: the contact forces and the body stage in one parallel region (the body
  /// loops as the force stage's tail), timed apart on thread 0.
  void contacts_and_bodies();
  /// The whole step after its serial start in one parallel region when the neighbour lists are
  /// not due: kick + drift + displacement check, a barrier, the contact forces, the body stage.
  /// False (and the lists' answer in drift_due_) if they are due: the drift is done, the rest
  /// of the step is for the neighbour and contact stages.
  bool step_in_one_region();
  /// What the body stage's tail (ForceStage::Tail) works on, and what it hands back.
  struct BodyTail {
    Simulation* sim;
    Vec3* f;
    Vec3* t;
    std::atomic<bool> bad{false};
    double split = 0.0;  ///< thread 0's clock when every load was in
  };
  ForceStage::Tail body_tail(BodyTail& tail);
  /// After a region with the body tail: the one-sphere loads swapped in, the clock, the
  /// contact and body stages' times (the contacts from `contacts_from`, thread 0's clock).
  void finish_body_tail(const BodyTail& tail, double contacts_from);
  /// The body stage can run as the force stage's tail (no bonds between them).
  bool bodies_in_tail() const;
  ForceStage force_stage_now() const;
  /// A bond law forms its bonds by time t (form_due_bonds would add some).
  bool bonds_due_by(double t) const;
  void advance_clock();
  void load_stage();  ///< the geometries' loads and their statistics
  void add_external_loads();
  void add_external_loads(std::int64_t k0, std::int64_t k1, Vec3* f, Vec3* t);
  void hold_angular_momentum(std::size_t body);
  void accumulate_loads();
  void move_meshes(double t);
  /// Sets which walls act at time t (the geometries' activity windows); true if any changed.
  bool update_activity(double t);
  /// Calls f(row) for every active mesh contact row of sphere i.
  template <typename F>
  void for_mesh_rows(std::size_t i, F&& f) const {
    if (walls_.mesh_begin.size() <= i + 1) {
      return;
    }
    for (std::int32_t e = walls_.mesh_begin[i]; e < walls_.mesh_begin[i + 1]; ++e) {
      const auto row = static_cast<std::size_t>(walls_.slot_row(e));
      for (std::size_t k = 0; k < static_cast<std::size_t>(WallPairs::kMeshSlots); ++k) {
        if (walls_.active[row + k]) {
          f(row + k);
        }
      }
    }
  }
  double mesh_travel() const;
  double reference_speed() const;
  /// One active contact as the post-step walk sees it (for_each_contact).
  static constexpr std::size_t kNoSphere = static_cast<std::size_t>(-1);
  struct ContactSample {
    std::size_t i = 0;          ///< its sphere (the first of a pair)
    std::size_t j = kNoSphere;  ///< the pair's other sphere (kNoSphere for a wall)
    double overlap = 0.0;       ///< m (negative for a JKR pair beyond touching)
    double radius = 0.0;        ///< m: the smaller of a pair's, the sphere's for a wall
    double r_eff = 0.0;         ///< m, R* of the Hertz energy
    int material = 0;           ///< the other side's material
    int mesh_geometry = -1;     ///< a mesh slot's geometry, else -1
    double normal_force = -1;   ///< N, |F.n| on a wall (-1 for a pair: the force stage has it)
  };
  /// Calls f(sample) for every active contact of the spheres [i0, i1), in sphere order: its
  /// sphere pairs, its analytic walls (the wall distance computed once), its mesh slots. The one
  /// walk behind contact_summary().
  template <typename F>
  void for_each_contact(std::size_t i0, std::size_t i1, F&& f) const;
  /// The diagnostics and the overlap check of the current state, from one walk (cached until
  /// the contacts are evaluated again or a state is restored).
  struct ContactSummary {
    double max_overlap = 0.0;       ///< m
    double elastic_energy = 0.0;    ///< J
    double max_normal_force = 0.0;  ///< N
    double deepest = 0.0;           ///< the largest overlap / radius (first in walk order)
    std::int64_t deepest_body = -1;
    int deepest_mesh = -1;
    double step_ratio = 0.0;  ///< dt x omega_max (check_step)
    std::int64_t stiffest_body = -1;
  };
  const ContactSummary& contact_summary() const;
  /// What the walk of one range of spheres finds (contact_summary combines them in range order).
  struct SummaryPart {
    double max_overlap = 0.0;  ///< m
    double max_normal_force = 0.0;
    double deepest = -std::numeric_limits<double>::infinity();  ///< first in walk order
    std::size_t deepest_sphere = 0;
    int deepest_mesh = -1;
  };
  /// The walk of the spheres [i0, i1): their energies and stiffnesses into the per-sphere
  /// scratch, the rest into part.
  void summarise_spheres(std::size_t i0, std::size_t i1, SummaryPart& part) const;
  /// Every sphere's walk, by the pair list's ranges in parallel (summary_parts_, one per range).
  void summarise_ranges() const;
  /// One contact's tangent normal stiffness into sphere_stiffness_ (contact_summary).
  void add_contact_stiffness(const ContactSample& c, const PairLaw& law) const;

  Scenario scenario_;
  std::vector<TemplateMass> template_mass_;  ///< before time_report_: the step depends on them
  std::vector<FactoryPlan> plans_;
  TimeStepReport time_report_;
  double dt_ = 0.0;
  double time_ = 0.0;
  std::int64_t step_ = 0;
  bool single_spheres_ = true;
  bool body_rolling_limit_ = false;  ///< some pair's law caps its rolling torques per body

  PairTable laws_;
  RangeTable ranges_;
  BodyStore bodies_;
  SphereStore spheres_;
  SpherePairs pairs_;
  WallPairs walls_;
  std::vector<Primitive> primitives_;
  std::vector<Vec3> primitive_velocity_;
  std::vector<MeshWall> meshes_;
  std::vector<int> mesh_of_;      ///< per geometry: index into meshes_, -1 if none
  double mesh_time_ = 0.0;        ///< s, the time the meshes are at
  double build_mesh_time_ = 0.0;  ///< s, the meshes' time at the last neighbour build
  NeighborList neighbors_;
  std::int64_t heavy_min_;             ///< fewest spheres for a parallel contact loop
  std::int64_t light_min_;             ///< fewest elements for a parallel light loop
  std::vector<ContactBatch> batches_;  ///< scratch of the force stage, reused
  RangeClaims claims_;                 ///< scratch of the force stage: its ranges' hand-out

  BondTable bond_table_;
  BondStore bonds_;
  std::vector<std::uint8_t> bonds_due_;  ///< per bond law: still to form

  /// Bodies with a prescribed motion or an applied load, by stable id; `local` is refreshed
  /// after each reorder.
  struct SpecialBody {
    std::int64_t id = 0;
    std::int32_t local = 0;
    bool fixed = false;
    Vec3 velocity, angular_velocity;  ///< prescribed (fixed bodies)
    Vec3 force, torque;               ///< applied every step
    Vec3 saved_position;
    Quat saved_orientation;
  };
  std::vector<SpecialBody> special_;
  /// The prescribed bodies (special_ entries with `fixed`): an index set into special_, which
  /// holds their state (prescribed velocities, the pose saved before the drift).
  std::vector<std::int32_t> prescribed_;
  /// What every stage of a step reads besides the simulation's scalars, built once at set-up
  /// (as Box2D v3's b2StepContext): the force stage's views of the stores (pointers to members,
  /// stable: a Simulation is neither copied nor moved).
  struct StepContext {
    ForceStage force;
  };
  StepContext context_;
  struct FactoryState {
    std::int64_t next = 0;  ///< next planned particle
    double budget = 0.0;    ///< kg or particles carried over between steps (dynamic)
    PlacementGrid grid;
  };
  std::vector<FactoryState> factory_state_;
  std::vector<FactoryReport> factory_reports_;
  bool factories_pending_ = false;
  std::int64_t next_id_ = 1;

  std::vector<GeometryLoad> loads_;
  std::vector<Vec3> load_points_;  ///< scratch: torque point of each geometry this step
  std::vector<LoadStats> load_stats_;
  std::vector<std::string> warnings_;
  double speed_limit_ = 0.0;
  /// Set by the integration, read by the neighbour stage: the displacement check's answer.
  NeighborList::Due drift_due_ = NeighborList::Due::all;
  bool switched_ = false;        ///< a wall's activity changed this step (its lists are stale)
  std::vector<int> team_bits_;   ///< step_in_one_region: each thread's displacement bits
  bool motion_suspect_ = false;  ///< the last kick saw a speed above the limit (or not finite)
  mutable ContactSummary summary_;
  mutable bool summary_valid_ = false;              ///< summary_ is that of the current contacts
  mutable std::vector<double> sphere_energy_;       ///< scratch of contact_summary()
  mutable std::vector<double> body_stiffness_;      ///< scratch of contact_summary(), N/m
  mutable std::vector<double> sphere_stiffness_;    ///< scratch of contact_summary(), N/m
  mutable std::vector<SummaryPart> summary_parts_;  ///< scratch of contact_summary()
  std::array<double, static_cast<int>(Stage::count)> stage_seconds_{};
};

}  // namespace clod
