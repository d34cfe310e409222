#pragma once
// The histories of the contacts alive before a neighbour rebuild (tangential springs, type C
// rolling springs, a mesh contact's slots), keyed by the stable sphere keys, and put back on the
// rows of the new lists that are the same contacts: a rebuild, with or without the locality sort
// that renumbers the spheres, never resets a spring.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/vec3.hpp"
#include "state/contact_store.hpp"
#include "state/stores.hpp"

namespace clod {

class ContactHistory {
 public:
  struct OldPair {
    std::uint64_t lo, hi;
    ContactHistoryRow history;  ///< in the orientation lo -> hi
  };

  struct OldMesh {
    std::uint64_t key;
    std::int32_t mesh;
    std::uint8_t active[WallPairs::kMeshSlots];
    ContactHistoryRow history[WallPairs::kMeshSlots];
    Vec3 normal[WallPairs::kMeshSlots];
    bool operator<(const OldMesh& o) const {
      return key < o.key || (key == o.key && mesh < o.mesh);
    }
  };

  struct OldWall {
    std::uint64_t key;
    std::int32_t primitive;
    ContactHistoryRow history;
  };

  ContactHistory() = default;
  /// Histories from elsewhere (a saved state handed to another scenario), keyed as save() keys
  /// them; `walls` by this simulation's primitive index.
  ContactHistory(std::vector<OldPair> pairs, std::vector<OldWall> walls)
      : pairs_(std::move(pairs)), walls_(std::move(walls)) {}

  /// The active pairs', analytic walls' and meshes' histories.
  static ContactHistory save(const SphereStore& spheres, const SpherePairs& pairs,
                             const WallPairs& walls);
  /// The meshes' alone (a rebuild of the mesh candidates).
  static ContactHistory save_meshes(const SphereStore& spheres, const WallPairs& walls);
  /// Onto the rebuilt lists (`pairs` may be null when only the mesh rows were rebuilt).
  void restore(const SphereStore& spheres, SpherePairs* pairs, WallPairs& walls) const;

 private:
  std::vector<OldPair> pairs_;
  std::vector<OldWall> walls_;
  std::vector<OldMesh> meshes_;
};

}  // namespace clod
