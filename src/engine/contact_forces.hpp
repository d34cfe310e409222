#pragma once
// The force stage: every candidate pair and wall pair evaluated with its material pair's law.
// Pairs are grouped by their first sphere and the spheres into ranges whose pairs reach only the
// next range (SpherePairs::range_begin): the even ranges run at once, then the odd ones, and each
// adds its pairs' loads on i and on j directly to the spheres, in pair order. Every sphere gets its
// loads from at most two ranges, always in the same order: no atomics, no allocation, and the same
// bits for any thread count.
#include <vector>

#include "contact/pair_table.hpp"
#include "engine/contact_batch.hpp"
#include "geometry/mesh_wall.hpp"
#include "geometry/primitives.hpp"
#include "state/contact_store.hpp"
#include "state/stores.hpp"

namespace clod {

/// What the force stage reads and writes: plain views, no back-pointer to the simulation.
struct ForceStage {
  const BodyStore* bodies = nullptr;
  SphereStore* spheres = nullptr;
  SpherePairs* pairs = nullptr;
  WallPairs* walls = nullptr;
  const std::vector<Primitive>* primitives = nullptr;
  const std::vector<Vec3>* primitive_velocity = nullptr;  ///< m/s, translation of each primitive
  const std::vector<MeshWall>* meshes = nullptr;          ///< mesh walls, moved to this step
  const PairTable* laws = nullptr;
  double history_dt = 0.0;      ///< s; 0 evaluates forces without advancing the springs (set-up)
  double dt = 0.0;              ///< s, for the optional rolling limiter
  bool single_spheres = false;  ///< every body is one sphere centred on its centre of mass
  /// Some law caps its rolling per body: the spheres' rolling_moment sums are written.
  bool body_rolling_limit = false;
  std::vector<ContactBatch>* scratch = nullptr;  ///< per-thread batches, reused across steps
  std::int64_t parallel_min = 4096;              ///< fewest spheres worth a thread team
  /// Run by every thread of the stage's team, in the same parallel region, once every load is in
  /// (after a barrier): the body stage's loops on the thread's share of the bodies, with no fork
  /// and join of their own (engine/simulation_team.cpp). `run` null: nothing.
  struct Tail {
    void (*run)(void* context, std::int64_t thread, std::int64_t team) = nullptr;
    void* context = nullptr;
  };
  Tail tail;
};

/// Evaluates all contacts; leaves the contact force and torque of every sphere in
/// spheres.force / spheres.torque.
void evaluate_contacts(const ForceStage& stage);
/// evaluate_contacts in a parallel region of the caller's (engine/simulation_step.cpp): first
/// prepare_contacts on one thread outside the region, then contacts_in_team on every thread t of
/// the team (t, team size), which passes barriers of the region; `max_fn` gets the thread's
/// largest |F.n| of the sphere pairs, to be reduced by max into pairs->max_normal_force.
void prepare_contacts(const ForceStage& stage);
void contacts_in_team(const ForceStage& stage, std::int64_t thread, std::int64_t team,
                      double& max_fn);

/// Sums sphere forces onto their bodies (torque about the centre of mass). Bodies of one sphere
/// each take their spheres' arrays by a swap (the force stage overwrites the spheres' loads).
void reduce_to_bodies(SphereStore& spheres, BodyStore& bodies, bool single_spheres,
                      std::int64_t parallel_min);
/// reduce_to_bodies' sums for bodies [b0, b1) of clumps (any body), on the calling thread.
void reduce_body_range(const SphereStore& spheres, BodyStore& bodies, std::int64_t b0,
                       std::int64_t b1);

}  // namespace clod
