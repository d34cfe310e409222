#include "contact/pair_table.hpp"

#include <algorithm>
#include <cmath>

namespace clod {

double effective_youngs(const MaterialSpec& a, const MaterialSpec& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs_modulus +
                (1.0 - b.poisson * b.poisson) / b.youngs_modulus);
}

double effective_shear(const MaterialSpec& a, const MaterialSpec& b) {
  // 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j, equal to 2(2-nu)(1+nu)/E summed.
  return 1.0 / ((2.0 - a.poisson) / a.shear_modulus + (2.0 - b.poisson) / b.shear_modulus);
}

PairTable PairTable::build(const Scenario& scenario) {
  // Largest sphere of each material: bounds R* of its pairs and of its wall contacts.
  std::vector<double> r_max(scenario.materials.size(), 0.0);
  for (const TemplateSpec& t : scenario.templates) {
    for (const SphereSpec& s : t.spheres) {
      double& r = r_max[static_cast<std::size_t>(t.material)];
      r = std::max(r, s.radius);
    }
  }
  PairTable table;
  table.count_ = static_cast<int>(scenario.materials.size());
  table.laws_.assign(static_cast<std::size_t>(table.count_ * table.count_), PairLaw{});
  for (const InteractionSpec& row : scenario.interactions) {
    const MaterialSpec& a = scenario.materials[static_cast<std::size_t>(row.material_a)];
    const MaterialSpec& b = scenario.materials[static_cast<std::size_t>(row.material_b)];
    PairLaw law;
    law.hertz.e_star = effective_youngs(a, b);
    law.hertz.g_star = effective_shear(a, b);
    law.hertz.damping = hertz_mindlin_damping(row.restitution);
    law.hertz.tangential_ratio = std::sqrt(4.0 * law.hertz.g_star / law.hertz.e_star);
    law.hertz.friction = row.friction;
    law.hertz.clamp_tension = row.clamp_tension;
    law.rolling = row.rolling_friction > 0.0 ? row.rolling_model : RollingModel::none;
    law.rolling_friction = row.rolling_friction;
    law.rolling_limiter = row.rolling_limiter;
    law.rolling_damping = row.rolling_damping;
    law.cohesive = row.cohesion == CohesionModel::jkr;
    law.range = 0.0;
    if (law.cohesive) {
      law.jkr = jkr_params(law.hertz.e_star, row.surface_energy);
      const double r = std::max(r_max[static_cast<std::size_t>(row.material_a)],
                                r_max[static_cast<std::size_t>(row.material_b)]);
      law.range = -jkr_cutoff_overlap(law.jkr, r);
    }
    law.extended = law.cohesive || law.rolling == RollingModel::epsd;
    law.defined = true;
    table.laws_[static_cast<std::size_t>(row.material_a * table.count_ + row.material_b)] = law;
    table.laws_[static_cast<std::size_t>(row.material_b * table.count_ + row.material_a)] = law;
    table.max_range_ = std::max(table.max_range_, law.range);
  }
  return table;
}

}  // namespace clod
