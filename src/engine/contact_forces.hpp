#pragma once
// The force stage: every candidate pair and wall pair evaluated with its material pair's law.
// Pairs are grouped by their first sphere and the spheres into ranges whose pairs reach only the
// next range (SpherePairs::range_begin): the even ranges run at once, then the odd ones, and each
// adds its pairs' loads on i and on j directly to the spheres, in pair order. Every sphere gets its
// loads from at most two ranges, always in the same order: no atomics, no allocation, and the same
// bits for any thread count.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "contact/pair_table.hpp"
#include "engine/contact_batch.hpp"
#include "geometry/mesh_wall.hpp"
#include "geometry/primitives.hpp"
#include "state/contact_store.hpp"
#include "state/stores.hpp"

namespace clod {

/// The ranges of each phase handed out to a team. Thread t first takes, from the front, the ranges
/// that start in its share of the spheres (share_begin: the share the one-sphere integration gives
/// it, so that their lines stay in its core's cache); a thread that has run out then takes the
/// ranges of the others' shares nearest its own (from the back of a lower share, the front of a
/// higher one), so that no thread waits at the phase's barrier for the other's extra pairs (perf,
/// reference bed on 2 threads: thread 0 busy 13 % longer than thread 1, 3.4 % more pairs). Any
/// hand-out gives the same bits: the ranges of one phase write disjoint spheres.
class RangeClaims {
 public:
  /// Before the team's region, on one thread: each thread's ranges of both phases, of the
  /// `ranges` ranges (range_begin) of n spheres.
  void reset(const std::int32_t* range_begin, std::int64_t ranges, std::int64_t n, int team);
  /// The team size reset was given (0: none).
  int team() const { return team_; }
  /// Thread t's next range of `phase` (0 even, 1 odd), or -1 when every range of it is taken.
  std::int64_t next(int phase, int t);

 private:
  struct alignas(64) Slot {
    std::atomic<std::uint64_t> span{0};  ///< (front << 32) | back, phase indices still to take
  };
  /// Takes one phase index of `slot` from its front or back: false when it is empty.
  static bool take(Slot& slot, bool front, std::int64_t& index);
  std::unique_ptr<Slot[]> slots_;  ///< [phase * team + t]
  int capacity_ = 0, team_ = 0;
};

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
  RangeClaims* claims = nullptr;                 ///< the phases' hand-out to the team (scratch)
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
