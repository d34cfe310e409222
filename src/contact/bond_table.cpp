#include "contact/bond_table.hpp"

#include <algorithm>

namespace clod {

BondTable BondTable::build(const Scenario& scenario) {
  BondTable table;
  table.count_ = static_cast<int>(scenario.materials.size());
  table.laws_.assign(
      static_cast<std::size_t>(table.count_) * static_cast<std::size_t>(table.count_), BondLaw{});
  for (const InteractionSpec& row : scenario.interactions) {
    if (!row.bond) {
      continue;
    }
    const BondSpec& spec = *row.bond;
    BondLaw law;
    law.params.normal_stiffness = spec.normal_stiffness;
    law.params.shear_stiffness = spec.shear_stiffness;
    law.params.critical_normal_stress = spec.critical_normal_stress;
    law.params.critical_shear_stress = spec.critical_shear_stress;
    law.params.radius = spec.radius;
    law.params.radius_scale = spec.radius_scale;
    law.params.contact_radius = spec.contact_radius;
    law.params.break_on_separation = spec.break_on_separation;
    law.form_at = spec.form_at;
    law.defined = true;
    table.laws_[static_cast<std::size_t>(row.material_a) * static_cast<std::size_t>(table.count_) +
                static_cast<std::size_t>(row.material_b)] = law;
    table.laws_[static_cast<std::size_t>(row.material_b) * static_cast<std::size_t>(table.count_) +
                static_cast<std::size_t>(row.material_a)] = law;
    table.any_ = true;
  }
  return table;
}

}  // namespace clod
