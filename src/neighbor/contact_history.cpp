#include "neighbor/contact_history.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include "state/key_index.hpp"

namespace clod {
namespace {

/// Items filed under a sphere (CSR): `begin` per sphere, then the items in the order given.
template <class T>
struct BySphere {
  std::vector<std::int32_t> begin;
  std::vector<T> items;
  BySphere(std::size_t n, const std::vector<std::pair<std::int32_t, T>>& filed) {
    begin.assign(n + 1, 0);
    for (const auto& entry : filed) {
      ++begin[static_cast<std::size_t>(entry.first) + 1];
    }
    std::partial_sum(begin.begin(), begin.end(), begin.begin());
    items.resize(filed.size());
    std::vector<std::int32_t> fill(begin.begin(), begin.end() - 1);
    for (const auto& entry : filed) {
      items[static_cast<std::size_t>(fill[static_cast<std::size_t>(entry.first)]++)] = entry.second;
    }
  }
};

/// An old contact's history filed under one of its spheres: the other side (a sphere's new local
/// index, or a wall primitive) and its springs.
struct Filed {
  std::int32_t other = -1;
  ContactHistoryRow history;  ///< sphere pairs: in the orientation lo key -> hi key
};

/// Each new row (CSR `begin` over spheres, its other side in `other`) whose contact was filed
/// under its sphere takes that history: apply(sphere, row, filed).
template <class Apply>
void carry_over(const BySphere<Filed>& by, const std::vector<std::int32_t>& begin,
                const std::vector<std::int32_t>& other, Apply apply) {
  for (std::size_t s = 0; s + 1 < begin.size(); ++s) {
    const std::int32_t f0 = by.begin[s], f1 = by.begin[s + 1];
    for (std::int32_t r = begin[s]; r < begin[s + 1] && f0 != f1; ++r) {
      const auto ru = static_cast<std::size_t>(r);
      for (std::int32_t f = f0; f < f1; ++f) {
        const Filed& o = by.items[static_cast<std::size_t>(f)];
        if (o.other == other[ru]) {
          apply(s, ru, o);
          break;
        }
      }
    }
  }
}

void restore_pair_histories(const SphereStore& spheres, SpherePairs& pairs, const KeyIndex& local,
                            const std::vector<ContactHistory::OldPair>& old_pairs) {
  if (old_pairs.empty()) {
    return;
  }
  std::vector<std::pair<std::int32_t, Filed>> filed;
  filed.reserve(old_pairs.size());
  for (const ContactHistory::OldPair& o : old_pairs) {
    const std::int32_t a = local(o.lo), b = local(o.hi);
    if (a >= 0 && b >= 0) {
      filed.push_back({std::min(a, b), Filed{std::max(a, b), o.history}});
    }
  }
  carry_over(BySphere<Filed>(spheres.size(), filed), pairs.begin, pairs.j,
             [&](std::size_t i, std::size_t p, const Filed& o) {
               // Vector histories are kept lo -> hi: they flip sign with the pair.
               const bool forward =
                   spheres.key[i] < spheres.key[static_cast<std::size_t>(pairs.j[p])];
               pairs.history().set(p, forward ? o.history : o.history.reversed());
               pairs.active[p] = 1;
             });
}

void restore_wall_histories(const SphereStore& spheres, WallPairs& walls, const KeyIndex& local,
                            const std::vector<ContactHistory::OldWall>& old_walls) {
  if (old_walls.empty()) {
    return;
  }
  std::vector<std::pair<std::int32_t, Filed>> filed;
  filed.reserve(old_walls.size());
  for (const ContactHistory::OldWall& o : old_walls) {
    const std::int32_t s = local(o.key);
    if (s >= 0) {
      filed.push_back({s, Filed{o.primitive, o.history}});
    }
  }
  carry_over(BySphere<Filed>(spheres.size(), filed), walls.begin, walls.primitive,
             [&](std::size_t, std::size_t w, const Filed& o) {
               walls.history().set(w, o.history);
               walls.active[w] = 1;
             });
}

/// The histories of the mesh contacts alive now, keyed by stable sphere key and mesh.
std::vector<ContactHistory::OldMesh> save_mesh_histories(const SphereStore& spheres,
                                                         const WallPairs& walls) {
  std::vector<ContactHistory::OldMesh> old_meshes;
  for (std::size_t s = 0; s + 1 < walls.mesh_begin.size(); ++s) {
    for (std::int32_t e = walls.mesh_begin[s]; e < walls.mesh_begin[s + 1]; ++e) {
      const auto row = static_cast<std::size_t>(walls.slot_row(e));
      ContactHistory::OldMesh m{
          spheres.key[s], walls.mesh_index[static_cast<std::size_t>(e)], {}, {}, {}};
      bool any = false;
      for (int k = 0; k < WallPairs::kMeshSlots; ++k) {
        m.active[k] = walls.active[row + k];
        m.history[k] = walls.history(row + k);
        m.normal[k] = walls.normal[row + k];
        any = any || m.active[k];
      }
      if (any) {
        old_meshes.push_back(m);
      }
    }
  }
  std::sort(old_meshes.begin(), old_meshes.end());
  return old_meshes;
}

/// Puts the saved histories back on the (sphere, mesh) entries that are still candidates.
void restore_mesh_histories(const SphereStore& spheres, WallPairs& walls,
                            const std::vector<ContactHistory::OldMesh>& old_meshes) {
  if (!old_meshes.empty()) {
    for (std::size_t s = 0; s + 1 < walls.mesh_begin.size(); ++s) {
      for (std::int32_t e = walls.mesh_begin[s]; e < walls.mesh_begin[s + 1]; ++e) {
        const ContactHistory::OldMesh probe{
            spheres.key[s], walls.mesh_index[static_cast<std::size_t>(e)], {}, {}, {}};
        const auto it = std::lower_bound(old_meshes.begin(), old_meshes.end(), probe);
        if (it == old_meshes.end() || it->key != probe.key || it->mesh != probe.mesh) {
          continue;
        }
        const auto row = static_cast<std::size_t>(walls.slot_row(e));
        for (int k = 0; k < WallPairs::kMeshSlots; ++k) {
          walls.active[row + k] = it->active[k];
          walls.history().set(row + k, it->history[k]);
          walls.normal[row + k] = it->normal[k];
        }
      }
    }
  }
}

}  // namespace

ContactHistory ContactHistory::save(const SphereStore& spheres, const SpherePairs& pairs,
                                    const WallPairs& walls) {
  ContactHistory h = save_meshes(spheres, walls);
  std::vector<OldPair>& old_pairs = h.pairs_;
  for (std::size_t i = 0; i + 1 < pairs.begin.size(); ++i) {
    for (std::int32_t p = pairs.begin[i]; p < pairs.begin[i + 1]; ++p) {
      if (!pairs.active[static_cast<std::size_t>(p)]) {
        continue;
      }
      const std::uint64_t ki = spheres.key[i];
      const std::uint64_t kj =
          spheres.key[static_cast<std::size_t>(pairs.j[static_cast<std::size_t>(p)])];
      // Vector histories are kept in the orientation lo -> hi: they flip sign with the pair.
      const ContactHistoryRow h = pairs.history(static_cast<std::size_t>(p));
      old_pairs.push_back(ki < kj ? OldPair{ki, kj, h} : OldPair{kj, ki, h.reversed()});
    }
  }
  std::vector<OldWall>& old_walls = h.walls_;
  for (std::size_t s = 0; s + 1 < walls.begin.size(); ++s) {
    for (std::int32_t w = walls.begin[s]; w < walls.begin[s + 1]; ++w) {
      if (!walls.active[static_cast<std::size_t>(w)]) {
        continue;
      }
      old_walls.push_back({spheres.key[s], walls.primitive[static_cast<std::size_t>(w)],
                           walls.history(static_cast<std::size_t>(w))});
    }
  }
  return h;
}

ContactHistory ContactHistory::save_meshes(const SphereStore& spheres, const WallPairs& walls) {
  ContactHistory h;
  h.meshes_ = save_mesh_histories(spheres, walls);
  return h;
}

void ContactHistory::restore(const SphereStore& spheres, SpherePairs* pairs,
                             WallPairs& walls) const {
  // Each old contact finds its spheres again by key, is filed under its new first sphere, and
  // each new row looks among the few filed under its sphere.
  if (!pairs_.empty() || !walls_.empty()) {
    const KeyIndex local(spheres);
    if (pairs != nullptr) {
      restore_pair_histories(spheres, *pairs, local, pairs_);
    }
    restore_wall_histories(spheres, walls, local, walls_);
  }
  restore_mesh_histories(spheres, walls, meshes_);
}

}  // namespace clod
