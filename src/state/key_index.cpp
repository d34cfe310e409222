#include "state/key_index.hpp"

#include <algorithm>

namespace clod {

KeyIndex::KeyIndex(const SphereStore& spheres) : spheres_(spheres) {
  const std::size_t ns = spheres.size();
  std::uint64_t max_id = 0;
  for (std::size_t s = 0; s < ns; ++s) {
    max_id = std::max(max_id, spheres.key[s] >> 8);
  }
  if (max_id < 4 * static_cast<std::uint64_t>(ns) + 1024) {
    first_.assign(static_cast<std::size_t>(max_id) + 1, -1);
    for (std::size_t s = ns; s-- > 0;) {
      first_[spheres.key[s] >> 8] = static_cast<std::int32_t>(s);
    }
  }
}

std::int32_t KeyIndex::operator()(std::uint64_t key) const {
  const std::size_t ns = spheres_.size();
  if (!first_.empty() && (key >> 8) < first_.size()) {
    const std::int32_t f = first_[key >> 8];
    const auto s = static_cast<std::size_t>(f) + (key & 0xFFu);
    if (f >= 0 && s < ns && spheres_.key[s] == key) {
      return static_cast<std::int32_t>(s);
    }
  }
  if (by_key_.empty()) {
    by_key_.resize(ns);
    for (std::size_t t = 0; t < ns; ++t) {
      by_key_[t] = {spheres_.key[t], static_cast<std::int32_t>(t)};
    }
    std::sort(by_key_.begin(), by_key_.end());
  }
  const auto it = std::lower_bound(by_key_.begin(), by_key_.end(),
                                   std::pair<std::uint64_t, std::int32_t>{key, -1});
  return (it != by_key_.end() && it->first == key) ? it->second : -1;
}

}  // namespace clod
