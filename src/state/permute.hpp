#pragma once
// Reordering a struct-of-arrays store row by row: the one gather every store's reorder uses (the
// bodies and spheres by locality, state/stores.cpp; the bonds in sphere order,
// engine/bond_formation.cpp).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace clod {

/// values[k] <- values[order[k]] for k < order.size() (order: a permutation of the rows).
template <typename T>
void permute(std::vector<T>& values, const std::vector<std::int32_t>& order) {
  std::vector<T> out(values.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    out[k] = values[static_cast<std::size_t>(order[k])];
  }
  values.swap(out);
}

}  // namespace clod
