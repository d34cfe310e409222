// The interaction table's ranges (MODELS.md sections 0-4, docs/contact-models.md), by key path
// "interactions.K.KEY": a row built in C++ gets the same checks as a row read from a file.
#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "model/validate_parts.hpp"

namespace clod::checks {
namespace {

/// The EEPA keys' ranges (docs/contact-models.md): lambda_p in [0, 1) (k2 = k1/(1 - lambda_p) is
/// finite), n in [1, 2] and chi in [1, 3] (below 1 a branch's stiffness is infinite at zero
/// overlap, so no time step resolves it), forces and energies >= 0.
void eepa(const InteractionSpec& i, const std::string& key, std::vector<Problem>& out) {
  const EepaSpec& e = i.eepa;
  const std::string k = key + "eepa.";
  if (!(e.plasticity_ratio >= 0.0 && e.plasticity_ratio < 1.0)) {
    out.push_back(
        {k + "plasticity_ratio",
         fmt::format("{:g} must lie in [0, 1) (lambda_p = 1 - k1/k2)", e.plasticity_ratio)});
  }
  if (!(e.slope_exponent >= 1.0 && e.slope_exponent <= 2.0)) {
    out.push_back({k + "slope_exponent", fmt::format("{:g} must lie in [1, 2]", e.slope_exponent)});
  }
  if (!(e.adhesion_exponent >= 1.0 && e.adhesion_exponent <= 3.0)) {
    out.push_back(
        {k + "adhesion_exponent", fmt::format("{:g} must lie in [1, 3]", e.adhesion_exponent)});
  }
  if (!non_negative(e.pull_off_force)) {
    out.push_back(
        {k + "pull_off_force",
         fmt::format("{:g} must be >= 0 (N; the attraction f0 it names)", e.pull_off_force)});
  }
  if (!non_negative(e.surface_energy)) {
    out.push_back(
        {k + "surface_energy", fmt::format("{:g} must be >= 0 (J/m^2)", e.surface_energy)});
  }
  if (!positive(e.tangential_stiffness_multiplier)) {
    out.push_back({k + "tangential_stiffness_multiplier",
                   fmt::format("{:g} must be > 0", e.tangential_stiffness_multiplier)});
  }
  if (i.cohesion == CohesionModel::jkr) {
    out.push_back({key + "cohesion",
                   "JKR cohesion and the EEPA normal model exclude each other: EEPA has its own "
                   "adhesion (eepa.surface_energy, eepa.pull_off_force)"});
  }
}

/// A bond's stiffnesses and strengths are > 0; its radii are > 0 where given (0 = derived from
/// the spheres, so only a negative one is wrong here); it forms at t >= 0 (MODELS.md section 4).
void bond(const BondSpec& b, const std::string& key, std::vector<Problem>& out) {
  const std::string k = key + "bond.";
  for (const auto& [name, value, unit] :
       {std::tuple{"normal_stiffness", b.normal_stiffness, "N/m^3"},
        std::tuple{"shear_stiffness", b.shear_stiffness, "N/m^3"},
        std::tuple{"critical_normal_stress", b.critical_normal_stress, "Pa"},
        std::tuple{"critical_shear_stress", b.critical_shear_stress, "Pa"}}) {
    if (!positive(value)) {
      out.push_back({k + name, fmt::format("must be > 0 ({})", unit)});
    }
  }
  if (!non_negative(b.radius)) {
    out.push_back({k + "radius", "must be > 0 (m)"});
  }
  if (!positive(b.radius_scale)) {
    out.push_back({k + "radius_scale", "must be > 0 (of the smaller sphere)"});
  }
  if (!non_negative(b.contact_radius)) {
    out.push_back({k + "contact_radius", "must be > 0 (m)"});
  }
  if (!non_negative(b.form_at)) {
    out.push_back({k + "form_at", "must be >= 0 (s)"});
  }
}

}  // namespace

void interactions(const Scenario& sc, std::vector<Problem>& out) {
  const auto n = static_cast<int>(sc.materials.size());
  std::set<std::pair<int, int>> seen;
  for (std::size_t k = 0; k < sc.interactions.size(); ++k) {
    const InteractionSpec& i = sc.interactions[k];
    const std::string key = fmt::format("interactions.{}.", k);
    if (i.material_a < 0 || i.material_a >= n || i.material_b < 0 || i.material_b >= n) {
      out.push_back({key + "pair", "names a material that does not exist"});
      continue;
    }
    if (!seen.insert(std::minmax(i.material_a, i.material_b)).second) {
      out.push_back({key + "pair", "this pair is given twice"});
    }
    if (!(i.restitution > 0.0 && i.restitution <= 1.0)) {
      out.push_back({key + "restitution", "must lie in (0, 1]"});
    }
    if (!non_negative(i.friction)) {
      out.push_back({key + "friction", "must be >= 0"});
    }
    if (!non_negative(i.rolling_friction)) {
      out.push_back({key + "rolling_friction", "must be >= 0"});
    }
    if (!non_negative(i.rolling_damping)) {
      out.push_back({key + "rolling_damping", "must be >= 0"});
    }
    if (!non_negative(i.surface_energy)) {
      out.push_back({key + "cohesion.surface_energy", "must be >= 0 (J/m^2)"});
    }
    if (i.normal_model == NormalModel::eepa) {
      eepa(i, key, out);
    }
    if (i.bond) {
      bond(*i.bond, key, out);
    }
  }
}

}  // namespace clod::checks
