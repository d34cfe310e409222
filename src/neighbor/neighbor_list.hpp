#pragma once
// Verlet neighbour lists with a skin, built on a uniform cell grid (Allen & Tildesley, Computer
// Simulation of Liquids, ch. 5). A rebuild also sorts the bodies by cell so that neighbours are
// near in memory, and carries every contact's history over by the stable sphere keys.
#include <cstdint>
#include <vector>

#include "geometry/mesh_wall.hpp"
#include "geometry/primitives.hpp"
#include "state/contact_store.hpp"
#include "state/stores.hpp"

namespace clod {

/// Per material pair, how far beyond touching a pair interacts (m); row-major, count x count.
struct RangeTable {
  int count = 0;
  std::vector<double> range;
  /// Some pair is cohesive (JKR): the lists then carry R*^{1/3} of every pair (SpherePairs).
  bool cohesive = false;
  double operator()(int a, int b) const {
    return range[static_cast<std::size_t>(a) * static_cast<std::size_t>(count) +
                 static_cast<std::size_t>(b)];
  }
  double max() const;
};

struct NeighborStats {
  std::int64_t builds = 0;       ///< full builds (pairs, walls and meshes)
  std::int64_t mesh_builds = 0;  ///< builds of the mesh candidates alone (rebuild_meshes)
  std::size_t pairs = 0;
  std::size_t wall_pairs = 0;
  std::size_t mesh_entries = 0;     ///< (sphere, mesh) entries
  std::size_t mesh_candidates = 0;  ///< candidate triangles over all entries
  std::size_t cells = 0;
  /// Over all full builds: spheres given a displacement bound wider than half the skin (the
  /// fast ones, `NeighborList::widen`).
  std::int64_t widened = 0;
};

/// Sets `pairs.range_begin` from `begin` and `j` (the pairs of a sphere in increasing j):
/// consecutive ranges of at least a few spheres, each ending where the pairs of the range two
/// before it stop reaching, so that range k's pairs have j in range k or k + 1.
void make_ranges(SpherePairs& pairs);

class NeighborList {
 public:
  /// `parallel_min`: the fewest spheres for which builds and checks use the OpenMP team.
  explicit NeighborList(double skin, std::int64_t parallel_min = 4096)
      : skin_(skin), parallel_min_(parallel_min) {}

  double skin() const { return skin_; }
  /// Which lists the spheres' and the meshes' motion since the last builds has made stale.
  enum class Due { nothing, meshes, all };
  /// `all` once any sphere has moved more than its bound since the last full build: half the
  /// skin (a pair of spheres may close the skin between them), or for a fast sphere half its
  /// clearance (`widen`); else `meshes` once a sphere's displacement since the last mesh build
  /// plus `mesh_travel` (m, how far any moving mesh has moved since then) reaches its mesh bound:
  /// the skin, or a fast sphere's clearance from the meshes' boxes (a sphere and a triangle may
  /// close it).
  Due due(const SphereStore& spheres, double mesh_travel = 0.0) const;
  /// due()'s check of spheres [s0, s1) alone, for a thread team that has just moved them (the
  /// step's integration, engine/simulation_team.cpp): bit 2 pairs stale, bit 1 mesh candidates
  /// stale. The bits of all the ranges or'd together, given to due_of, are due()'s answer, for any
  /// split; `checkable` false (the bounds are not of these spheres) makes it Due::all whatever
  /// the bits.
  int displaced(const SphereStore& spheres, std::size_t s0, std::size_t s1,
                double mesh_travel) const;
  bool checkable(const SphereStore& spheres) const;
  static Due due_of(int bits) {
    return (bits & 2) != 0 ? Due::all : (bits & 1) != 0 ? Due::meshes : Due::nothing;
  }
  /// Rebuilds pairs and wall pairs; with `reorder` it first sorts the bodies by cell (which
  /// renumbers bodies and spheres). Histories of pairs still in the list are kept. Mesh
  /// walls are searched through each mesh's own tree, so a sphere tests only the triangles near it.
  void build(BodyStore& bodies, SphereStore& spheres, SpherePairs& pairs, WallPairs& walls,
             const std::vector<Primitive>& primitives, const RangeTable& ranges, bool reorder,
             const std::vector<MeshWall>& meshes = {});
  /// Rebuilds the mesh candidates alone (no reorder; the pair and analytic wall rows stay), the
  /// histories of the mesh contacts alive now carried over: what a moving mesh needs between
  /// the full builds its travel would otherwise force.
  void rebuild_meshes(const SphereStore& spheres, WallPairs& walls,
                      const std::vector<MeshWall>& meshes, const RangeTable& ranges);
  /// What decides the next rebuild and the reported counts (checkpoints); the cell arrays are
  /// scratch of a build.
  template <typename A>
  void visit_state(A& a) {
    a.field("neighbor.reference", reference_);
    a.field("neighbor.mesh_reference", mesh_reference_);
    // A restored mesh reference is not known to be reference_ (set on a save too, which a visit
    // cannot tell apart: the check then reads both references until the next full build).
    mesh_reference_moved_ = true;
    a.field("neighbor.allow2", allow2_);
    a.field("neighbor.mesh_allow", mesh_allow_);
    a.field("neighbor.wide", wide_);
    a.scalar("neighbor.stats", stats_);
  }
  const NeighborStats& stats() const { return stats_; }

 private:
  struct Grid {
    Vec3 lo;
    double cell = 1.0;
    std::int32_t nx = 1, ny = 1, nz = 1;
    std::int32_t index(const Vec3& x) const;
  };
  Grid make_grid(const SphereStore& spheres, double cell) const;
  void sort_bodies(BodyStore& bodies, SphereStore& spheres, const Grid& grid);
  void build_pairs(const SphereStore& spheres, SpherePairs& pairs, const Grid& grid,
                   const RangeTable& ranges);
  void build_walls(const SphereStore& spheres, WallPairs& walls,
                   const std::vector<Primitive>& primitives, const RangeTable& ranges) const;
  void build_mesh_walls(const SphereStore& spheres, WallPairs& walls,
                        const std::vector<MeshWall>& meshes, const RangeTable& ranges);
  /// Keys of the spheres that moved more than a quarter of the skin since the last full build
  /// (the fast ones; at most kMaxWide, the farthest first), in increasing key order.
  std::vector<std::uint64_t> fast_keys(const SphereStore& spheres) const;
  /// The bounds of a full build: half the skin for every sphere, and for the fast spheres (by
  /// key) half their clearance to every sphere and wall not in their lists (neighbor_bounds.cpp).
  void widen(const SphereStore& spheres, const std::vector<Primitive>& primitives,
             const std::vector<MeshWall>& meshes, const RangeTable& ranges, const Grid& grid,
             double r_max, const std::vector<std::uint64_t>& fast);
  /// m: sphere s's clearance (see widen): exact from its block of 3 x 3 x 3 cells when a sphere
  /// there is nearer than any outside can be, else from every sphere.
  double pair_clearance(const SphereStore& spheres, const RangeTable& ranges, const Grid& grid,
                        double r_max, std::size_t s) const;
  /// The fast spheres' mesh bounds: their clearance from each active mesh's box, at least the skin.
  void widen_meshes(const SphereStore& spheres, const std::vector<MeshWall>& meshes,
                    const RangeTable& ranges);

  double skin_;
  std::int64_t parallel_min_;
  std::vector<Vec3> reference_;       ///< sphere positions at the last full build
  std::vector<Vec3> mesh_reference_;  ///< sphere positions at the last build of mesh candidates
  /// The mesh candidates were rebuilt since the last full build (mesh_reference_ may differ from
  /// reference_); false: they are the same positions, and `displaced` skips the mesh test when
  /// the half-skin test implies it.
  bool mesh_reference_moved_ = true;
  /// m^2, per sphere: the squared displacement since the last full build that makes it stale
  std::vector<double> allow2_;
  /// m, per sphere: the displacement since the last mesh build plus the mesh travel that makes
  /// its mesh candidates stale
  std::vector<double> mesh_allow_;
  std::vector<std::int32_t> wide_;  ///< the fast spheres (increasing), until the next full build
  std::vector<std::int32_t> cell_start_, cell_items_, cell_of_;
  std::vector<std::int32_t> tree_hits_;  ///< scratch: one sphere's triangles from a mesh tree
  std::vector<std::vector<std::int32_t>> thread_j_, thread_count_;
  NeighborStats stats_;
};

}  // namespace clod
