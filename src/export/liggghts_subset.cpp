// What `clod export liggghts` refuses, and why (docs/crosscheck.md "What is refused"): every
// refusal names the scenario key and the reason, so that a user knows what to change or that the
// case must stay in clod. A law that LIGGGHTS 3.8 has only in a different form is refused rather
// than approximated.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "export/liggghts_deck.hpp"

namespace clod {
namespace {

[[noreturn]] void refuse(const Scenario& sc, const std::string& key, const std::string& why) {
  // A key left at its default has no line of its own: point at the nearest enclosing key.
  std::string at = key;
  while (!at.empty() && sc.locations.find(at) == sc.locations.end()) {
    const std::size_t dot = at.rfind('.');
    at = dot == std::string::npos ? std::string() : at.substr(0, dot);
  }
  throw InputError(sc.where(at.empty() ? key : at), key,
                   fmt::format("not exported to LIGGGHTS: {}", why));
}

void check_interactions(const Scenario& sc) {
  for (std::size_t k = 0; k < sc.interactions.size(); ++k) {
    const InteractionSpec& i = sc.interactions[k];
    const std::string key = fmt::format("interactions.{}.", k);
    if (i.cohesion != CohesionModel::none) {
      refuse(sc, key + "cohesion",
             "JKR cohesion with EDEM's cut-off has no LIGGGHTS 3.8 model (sjkr and sjkr2 are "
             "other laws)");
    }
    if (i.normal_model == NormalModel::eepa) {
      refuse(sc, key + "normal_model",
             "EEPA: LIGGGHTS' edinburgh model differs in its damping (a constant coefficient), "
             "its reloading from the adhesive branch and its walls' contact circle "
             "(docs/contact-models.md); tests/liggghts/ holds hand-written edinburgh decks");
    }
    if (i.bond) {
      refuse(sc, key + "bond", "bonds (Potyondy-Cundall parallel bonds) are not in LIGGGHTS 3.8");
    }
    if (i.rolling_friction > 0.0 && i.rolling_model == RollingModel::standard) {
      refuse(sc, key + "rolling_model",
             "type A (standard) rolling: LIGGGHTS' cdt puts one equal and opposite torque "
             "mu_r F_ne R* along the relative spin, not -mu_r F_ne R_i along each body's own "
             "spin; set rolling_model: none or rolling_friction: 0");
    }
    if (i.rolling_friction > 0.0 && i.rolling_model == RollingModel::epsd) {
      refuse(sc, key + "rolling_model",
             "type C rolling: LIGGGHTS' epsd2 has the stiffness k_t R*^2 (not 2.25 k_n mu_r^2 "
             "R*^2) and no dashpot, and epsd3 caps the torque on the damped normal force");
    }
  }
}

void check_clump_factory(const Scenario& sc, std::size_t k) {
  const FactorySpec& f = sc.factories[k];
  const std::string key = fmt::format("factories.{}.", k);
  for (int t : f.templates) {
    if (!is_clump_template(sc, t)) {
      refuse(sc, key + "templates",
             "a factory of clumps and single spheres together: give the single spheres a "
             "factory of their own");
    }
  }
  if (f.dynamic() || f.start > 0.0) {
    refuse(sc, key.substr(0, key.size() - 1),
           "a dynamic or delayed factory of clumps: only a static one, filled at the start "
           "(insert/pack insert_every once), is exported");
  }
  if (f.size.distribution != SizeDistribution::fixed) {
    refuse(sc, key + "size",
           "a size distribution: a LIGGGHTS multisphere template has one size, and a discrete "
           "set of templates would only approximate the distribution; give size: {distribution: "
           "fixed, value: S}");
  }
  if (!f.random_orientation) {
    refuse(sc, key + "orientation",
           "clod's unrotated principal frame is not LIGGGHTS' orientation template (its own "
           "eigenvectors)");
  }
  if (norm(f.velocity_spread) > 0.0) {
    refuse(sc, key + "velocity_spread",
           "a velocity spread: insert/pack's vel uniform is not known to draw clod's uniform "
           "v +- spread");
  }
  if (!std::holds_alternative<BoxSpec>(sc.geometries[static_cast<std::size_t>(f.region)].shape)) {
    refuse(sc, key + "region", "a region other than a box (insert/pack into a block region)");
  }
  if ((f.count > 0) == (f.total_mass > 0.0)) {
    refuse(sc, key + "count",
           "insert/pack fills to one limit: give count or total_mass, not both or neither");
  }
}

void check_bodies(const Scenario& sc) {
  for (const ParticleSpec& p : sc.particles) {
    if (is_clump_template(sc, p.template_index)) {
      const TemplateSpec& spec = sc.templates[static_cast<std::size_t>(p.template_index)];
      refuse(sc, "templates." + spec.name + ".spheres",
             "a clump read from a file or a list: LIGGGHTS reads no multisphere bodies from a "
             "data file (clumps are exported through a static factory only: insert/pack)");
    }
  }
  for (const ParticleSpec& p : sc.particles) {
    if (p.fixed) {
      throw InputError(p.where, "particles.fixed",
                       "not exported to LIGGGHTS: a fixed particle (freeze) is not mapped");
    }
    if (norm(p.external_force) > 0.0 || norm(p.external_torque) > 0.0) {
      throw InputError(p.where, "particles.external_force",
                       "not exported to LIGGGHTS: external loads on particles are not mapped");
    }
  }
  if (!sc.bonds.empty()) {
    refuse(sc, "particles.bonds", "bonds (Potyondy-Cundall parallel bonds) are not in LIGGGHTS");
  }
  for (std::size_t k = 0; k < sc.factories.size(); ++k) {
    const FactorySpec& f = sc.factories[k];
    if (inserted_by_liggghts(sc, f)) {
      check_clump_factory(sc, k);
    } else if (f.dynamic() || f.start > 0.0) {
      refuse(sc, fmt::format("factories.{}", k),
             "a dynamic or delayed factory of spheres: only a static one, whose particles clod "
             "places at t = 0 and the deck reads as its starting state, is exported");
    }
  }
}

bool whole_run(double start, double end) {
  return start <= 0.0 && end == std::numeric_limits<double>::infinity();
}

void check_geometries(const Scenario& sc) {
  for (const GeometrySpec& g : sc.geometries) {
    const std::string key = "geometries." + g.name;
    if (g.is_virtual) {
      continue;  // no contact: the deck does not need it
    }
    if (const auto* c = std::get_if<CylinderSpec>(&g.shape)) {
      refuse(sc, key + (c->outside ? ".cylinder.outside" : ".cylinder"),
             "an analytic cylinder is smooth and a mesh faceted: set as_mesh: true to export its "
             "mesh (the same as clod then runs)");
    }
    if (!whole_run(g.active_from, g.active_until)) {
      refuse(sc, key + ".active_from",
             "an activity window (LIGGGHTS meshes cannot be switched off within one run)");
    }
    for (const Translation& t : g.motion.translations) {
      if (!t.profile.empty()) {
        refuse(sc, key + ".motion",
               "a velocity profile: move/mesh linear is one constant velocity");
      }
      if (!whole_run(t.start, t.end)) {
        refuse(sc, key + ".motion",
               "a translation with start or end: move/mesh acts for the whole run");
      }
    }
    if (g.motion.rotation && !whole_run(g.motion.rotation->start, g.motion.rotation->end)) {
      refuse(sc, key + ".motion", "a rotation with start or end: move/mesh acts for the whole run");
    }
    if (g.motion.rotation && g.motion.rotation->omega == 0.0) {
      refuse(sc, key + ".motion", "a rotation at rate 0 (move/mesh rotate needs a period)");
    }
  }
}

}  // namespace

bool is_clump_template(const Scenario& sc, int t) {
  return sc.templates[static_cast<std::size_t>(t)].spheres.size() != 1;
}

bool inserted_by_liggghts(const Scenario& sc, const FactorySpec& f) {
  return std::any_of(f.templates.begin(), f.templates.end(),
                     [&](int t) { return is_clump_template(sc, t); });
}

void check_liggghts_subset(const Scenario& sc) {
  check_interactions(sc);
  check_bodies(sc);
  check_geometries(sc);
}

}  // namespace clod
