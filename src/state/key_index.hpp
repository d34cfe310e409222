#pragma once
// Stable sphere key -> local index. The engine renumbers spheres when it sorts them for locality;
// whatever keeps state across that (bonds, contact histories) finds its spheres again by key.
#include <cstdint>
#include <utility>
#include <vector>

#include "state/stores.hpp"

namespace clod {

class KeyIndex {
 public:
  /// Keys are id << 8 | component and ids are usually dense, so a table by id of the body's first
  /// sphere answers in constant time (checked per key); sparse ids, and any key the table misses,
  /// fall back to a sorted search, built on first use.
  explicit KeyIndex(const SphereStore& spheres);
  /// The sphere with this key, or -1.
  std::int32_t operator()(std::uint64_t key) const;

 private:
  const SphereStore& spheres_;
  std::vector<std::int32_t> first_;
  mutable std::vector<std::pair<std::uint64_t, std::int32_t>> by_key_;
};

}  // namespace clod
