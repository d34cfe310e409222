#pragma once
// Bond parameters per ordered material pair, bound once at setup from the interaction table
// (MODELS.md section 4). Pairs without a `bond:` block are not bonded.
#include <vector>

#include "contact/bond.hpp"
#include "model/scenario.hpp"

namespace clod {

struct BondLaw {
  BondParams params;
  double form_at = 0.0;  ///< s, when this pair's bonds form
  bool defined = false;
};

class BondTable {
 public:
  BondTable() = default;
  static BondTable build(const Scenario& scenario);

  /// The law of a material pair (defined == false when the pair does not bond).
  const BondLaw& operator()(int a, int b) const {
    return laws_[static_cast<std::size_t>(a) * static_cast<std::size_t>(count_) +
                 static_cast<std::size_t>(b)];
  }
  /// Index of a pair's law in `laws()`, for the bond store.
  int index(int a, int b) const { return a * count_ + b; }
  const std::vector<BondLaw>& laws() const { return laws_; }
  bool any() const { return any_; }
  int material_count() const { return count_; }

 private:
  int count_ = 0;
  bool any_ = false;
  std::vector<BondLaw> laws_;
};

}  // namespace clod
