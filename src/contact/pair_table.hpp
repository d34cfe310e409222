#pragma once
// The interaction table bound to contact laws: one PairLaw per ordered material pair, built once at
// setup from the Scenario. The hot loop indexes it by (material_i, material_j) and sees plain data.
#include <vector>

#include "contact/eepa.hpp"
#include "contact/hertz_mindlin.hpp"
#include "contact/jkr.hpp"
#include "contact/rolling.hpp"
#include "contact/submodel.hpp"
#include "model/scenario.hpp"

namespace clod {

struct PairLaw {
  HertzMindlinParams hertz;
  RollingParams rolling;
  bool cohesive = false;  ///< JKR cohesion (gamma may be 0: then exactly Hertz-Mindlin)
  JkrParams jkr;
  bool eepa = false;  ///< the EEPA normal model (history: the largest overlap)
  EepaParams eepa_params;
  /// The declarations of the sub-models above, combined (derive_pair_law): the history the pair
  /// carries and the batch columns its rows fill.
  SubmodelTraits traits;
  /// JKR, type C or EEPA: the pair's rows take the extended arithmetic of the force stage (derived
  /// from `traits`).
  bool extended = false;
  double range = 0.0;  ///< m: the pair interacts while the gap is below this (0 = when touching)
  bool defined = false;
};

/// The declarations of a law's sub-models combined: the Hertz normal force (with JKR cohesion on
/// it, or EEPA instead), its damping, the Mindlin tangential spring, and the rolling model with
/// its limiter.
constexpr SubmodelTraits pair_law_traits(const PairLaw& law) {
  return HertzNormal::traits | ViscoelasticDamping::traits | MindlinTangential::traits |
         when(law.cohesive, JkrNormal::traits) | when(law.eepa, EepaNormal::traits) |
         when(law.rolling.model == RollingModel::standard && law.rolling.friction > 0.0,
              RollingStandard::traits) |
         when(law.rolling.model == RollingModel::epsd, RollingEpsd::traits) |
         when(law.rolling.limiter, RollingContactLimiter::traits) |
         when(law.rolling.body_limiter, RollingBodyLimiter::traits);
}

/// Sets what a law derives from its sub-models (`traits`, `extended`), once its sub-models and
/// their parameters are chosen.
constexpr void derive_pair_law(PairLaw& law) {
  law.traits = pair_law_traits(law);
  law.extended = law.traits.needs(kColumnsExtended);
}

class PairTable {
 public:
  PairTable() = default;
  /// Every material is a row; pairs absent from the scenario stay undefined (defined == false).
  /// A cohesive pair's `range` is -delta_c at the largest R* its spheres can have (the largest
  /// template sphere of either material times the largest size factor of any particle or
  /// factory, the R* of a sphere on a wall).
  static PairTable build(const Scenario& scenario);

  const PairLaw& operator()(int a, int b) const { return laws_[a * count_ + b]; }
  int material_count() const { return count_; }
  /// The laws row-major, count x count: (a, b) is data()[a * material_count() + b].
  const PairLaw* data() const { return laws_.data(); }
  /// Largest `range` of any defined pair (m).
  double max_range() const { return max_range_; }

 private:
  int count_ = 0;
  double max_range_ = 0.0;
  std::vector<PairLaw> laws_;
};

/// The scales of one cohesive (JKR) pair for `clod check`, at the smallest and the largest sphere
/// that the pair can involve, for two equal spheres (R* = r/2) where both materials make
/// particles, and for a sphere on a wall (R* = r) where a geometry is made of one of them.
struct CohesionScale {
  int interaction = 0;  ///< row of Scenario::interactions
  bool wall = false;    ///< a sphere on a wall (else two spheres)
  struct Size {
    double radius = 0.0;    ///< m, of the sphere
    double r_eff = 0.0;     ///< m, R*
    double pull_off = 0.0;  ///< N, 3 pi gamma R*
    double cutoff = 0.0;    ///< m, delta_c (negative: a gap)
    double bond = 0.0;      ///< 3 pi gamma R* / (m g) with the sphere's weight; 0 without gravity
  } smallest, largest;
};
std::vector<CohesionScale> cohesion_scales(const Scenario& scenario);

/// Effective moduli of two materials, MODELS.md section 0.
double effective_youngs(const MaterialSpec& a, const MaterialSpec& b);
double effective_shear(const MaterialSpec& a, const MaterialSpec& b);

}  // namespace clod
