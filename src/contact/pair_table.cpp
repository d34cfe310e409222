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

namespace {

/// The largest size factor any particle can have: explicit particles' scales and the factories'
/// size distributions (an untruncated normal or lognormal one counted to its mean + 10 sd).
double largest_scale(const Scenario& scenario) {
  double m = 1.0;
  for (const ParticleSpec& p : scenario.particles) {
    m = std::max(m, p.scale);
  }
  for (const FactorySpec& f : scenario.factories) {
    const SizeSpec& z = f.size;
    switch (z.distribution) {
      case SizeDistribution::fixed:
        m = std::max(m, z.value);
        break;
      case SizeDistribution::uniform:
        m = std::max(m, z.max);
        break;
      case SizeDistribution::normal:
      case SizeDistribution::lognormal:
        m = std::max(m, z.max > 0.0 ? z.max : z.mean + 10.0 * z.std);
        break;
    }
  }
  return m;
}

}  // namespace

PairTable PairTable::build(const Scenario& scenario) {
  // Largest sphere of each material: bounds R* of its pairs and of its wall contacts.
  std::vector<double> r_max(scenario.materials.size(), 0.0);
  const double scale = largest_scale(scenario);
  for (const TemplateSpec& t : scenario.templates) {
    for (const SphereSpec& s : t.spheres) {
      double& r = r_max[static_cast<std::size_t>(t.material)];
      r = std::max(r, s.radius * scale);
    }
  }
  PairTable table;
  table.count_ = static_cast<int>(scenario.materials.size());
  table.laws_.assign(
      static_cast<std::size_t>(table.count_) * static_cast<std::size_t>(table.count_), PairLaw{});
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
    law.rolling = rolling_params(row);
    law.cohesive = row.cohesion == CohesionModel::jkr;
    law.range = 0.0;
    if (law.cohesive) {
      law.jkr = jkr_params(row, law.hertz.e_star);
      const double r = std::max(r_max[static_cast<std::size_t>(row.material_a)],
                                r_max[static_cast<std::size_t>(row.material_b)]);
      law.range = -jkr_cutoff_overlap(law.jkr, r);
    }
    law.eepa = row.normal_model == NormalModel::eepa;
    if (law.eepa) {
      law.eepa_params = eepa_params(row.eepa, law.hertz.e_star);
    }
    derive_pair_law(law);
    law.defined = true;
    table.laws_[static_cast<std::size_t>(row.material_a) * static_cast<std::size_t>(table.count_) +
                static_cast<std::size_t>(row.material_b)] = law;
    table.laws_[static_cast<std::size_t>(row.material_b) * static_cast<std::size_t>(table.count_) +
                static_cast<std::size_t>(row.material_a)] = law;
    table.max_range_ = std::max(table.max_range_, law.range);
  }
  return table;
}

std::vector<CohesionScale> cohesion_scales(const Scenario& scenario) {
  std::vector<CohesionScale> out;
  const double g = norm(scenario.simulation.gravity);
  for (std::size_t row = 0; row < scenario.interactions.size(); ++row) {
    const InteractionSpec& spec = scenario.interactions[row];
    if (spec.cohesion != CohesionModel::jkr) {
      continue;
    }
    // The spheres of the pair's materials, and whether both materials make particles.
    bool has_a = false, has_b = false;
    double r_min = 0.0, r_max = 0.0;
    int mat_min = spec.material_a, mat_max = spec.material_a;
    for (const TemplateSpec& t : scenario.templates) {
      if (t.material != spec.material_a && t.material != spec.material_b) {
        continue;
      }
      has_a = has_a || t.material == spec.material_a;
      has_b = has_b || t.material == spec.material_b;
      for (const SphereSpec& s : t.spheres) {
        if (r_min == 0.0 || s.radius < r_min) {
          r_min = s.radius;
          mat_min = t.material;
        }
        if (s.radius > r_max) {
          r_max = s.radius;
          mat_max = t.material;
        }
      }
    }
    if (r_max == 0.0) {
      continue;  // no particle of either material
    }
    bool on_wall = false;
    for (const GeometrySpec& geo : scenario.geometries) {
      on_wall = on_wall || (!geo.is_virtual && ((geo.material == spec.material_a && has_b) ||
                                                (geo.material == spec.material_b && has_a)));
    }
    const JkrParams jkr = jkr_params(
        spec, effective_youngs(scenario.materials[static_cast<std::size_t>(spec.material_a)],
                               scenario.materials[static_cast<std::size_t>(spec.material_b)]));
    auto size = [&](double r, int material, bool wall) {
      CohesionScale::Size s;
      s.radius = r;
      s.r_eff = wall ? r : 0.5 * r;
      s.pull_off = jkr_pull_off_force(spec.surface_energy, s.r_eff);
      s.cutoff = jkr_cutoff_overlap(jkr, s.r_eff);
      const double mass = scenario.materials[static_cast<std::size_t>(material)].density * 4.0 /
                          3.0 * M_PI * r * r * r;
      s.bond = g > 0.0 ? s.pull_off / (mass * g) : 0.0;
      return s;
    };
    for (const bool wall : {false, true}) {
      if (wall ? !on_wall : !(has_a && has_b)) {
        continue;
      }
      CohesionScale c;
      c.interaction = static_cast<int>(row);
      c.wall = wall;
      c.smallest = size(r_min, mat_min, wall);
      c.largest = size(r_max, mat_max, wall);
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace clod
