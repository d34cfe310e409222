// The checks of a straw tube before it is expanded into geometries and a factory
// (model/specimen.hpp), by key path under "specimens.K": its sizes against its particle, its
// bond, the press's timing, and names that its parts would take.
#include <fmt/format.h>

#include "model/specimen.hpp"
#include "model/validate_parts.hpp"

namespace clod {
namespace {

using checks::positive;

/// The sizes and counts that need nothing but the spec and its template.
void tube_sizes(const TubeSpecimenSpec& spec, const TemplateSpec& t, const std::string& key,
                std::vector<Problem>& out) {
  for (const auto& [name, value] :
       {std::pair{"outer_diameter", spec.outer_diameter},
        std::pair{"inner_diameter", spec.inner_diameter}, std::pair{"length", spec.length}}) {
    if (!positive(value)) {
      out.push_back({key + ".tube." + name, "must be > 0 (m)"});
    }
  }
  if (!out.empty()) {
    return;
  }
  if (t.spheres.size() != 1) {
    out.push_back({key + ".template", "a tube is made of one-sphere particles; this template has " +
                                          std::to_string(t.spheres.size()) + " spheres"});
    return;
  }
  const double r = t.spheres.front().radius;
  if (spec.inner_diameter >= spec.outer_diameter) {
    out.push_back({key + ".tube.inner_diameter",
                   fmt::format("must be less than outer_diameter ({} m)", spec.outer_diameter)});
  } else if (0.5 * (spec.outer_diameter - spec.inner_diameter) < 2.0 * r) {
    out.push_back({key + ".tube.inner_diameter",
                   fmt::format("the wall ({} m) is thinner than one particle (diameter {} m)",
                               0.5 * (spec.outer_diameter - spec.inner_diameter), 2.0 * r)});
  } else if (spec.length < 2.0 * r) {
    out.push_back({key + ".tube.length",
                   fmt::format("is shorter than one particle (diameter {} m)", 2.0 * r)});
  }
}

void tube_making(const TubeSpecimenSpec& spec, const Scenario& sc, const std::string& key,
                 std::vector<Problem>& out) {
  if (!(spec.packing > 0.0 && spec.packing <= 0.74)) {
    out.push_back({key + ".packing", "must be in (0, 0.74] (solid fraction)"});
  }
  if (!positive(spec.press_speed)) {
    out.push_back({key + ".press_speed", "must be > 0 (m/s)"});
  }
  if (spec.max_attempts < 1 || spec.max_attempts > 1000000) {
    out.push_back({key + ".max_attempts", "must be in 1 .. 1000000"});
  }
  if (norm(sc.simulation.gravity) == 0.0) {
    out.push_back(
        {key, "a tube is made standing against gravity: simulation.gravity must not be zero"});
  }
}

/// The tube is bonded: its particles' material needs a bond with itself, formed before the core
/// is released and after the press has given the tube its length.
void tube_bond(const TubeSpecimenSpec& spec, const Scenario& sc, const std::string& key,
               std::vector<Problem>& out) {
  const int material = sc.templates[static_cast<std::size_t>(spec.template_index)].material;
  const BondSpec* bond = self_bond(sc, material);
  if (bond == nullptr) {
    out.push_back(
        {key + ".template",
         fmt::format("material '{}' has no bond with itself in the interaction table (a tube is "
                     "bonded: add bond: {{...}} to its pair)",
                     sc.materials[static_cast<std::size_t>(material)].name)});
    return;
  }
  // A negative release_at is "when the bonds form", unless a file gave it.
  const bool release_given = sc.locations.count(key + ".release_at") > 0;
  if ((spec.release_at >= 0.0 || release_given) && spec.release_at < bond->form_at) {
    out.push_back(
        {key + ".release_at",
         fmt::format("is before the bonds form (form_at = {} s): the tube would fall apart",
                     bond->form_at)});
    return;
  }
  const TubePlan plan = plan_tube(spec, sc);
  if (plan.press_arrival > bond->form_at) {
    const bool speed_given = sc.locations.count(key + ".press_speed") > 0;
    out.push_back({speed_given ? key + ".press_speed" : key,
                   fmt::format("the press reaches the tube's length at {:.4g} s, after the bonds "
                               "form (form_at = {} s): raise press_speed or form_at",
                               plan.press_arrival, bond->form_at)});
  }
}

/// The names the expansion takes (NAME_floor, ..., the factory NAME) must be free.
void tube_names(const TubeSpecimenSpec& spec, const Scenario& sc, const std::string& key,
                std::vector<Problem>& out) {
  for (const char* suffix : {"floor", "mould", "core", "press", "fill"}) {
    const std::string g = spec.name + "_" + suffix;
    for (const GeometrySpec& other : sc.geometries) {
      if (other.name == g) {
        out.push_back({key, fmt::format("its geometry '{}' is already defined", g)});
        return;
      }
    }
  }
  for (const FactorySpec& f : sc.factories) {
    if (f.name == spec.name) {
      out.push_back({key, fmt::format("a factory is already named '{}'", spec.name)});
      return;
    }
  }
}

}  // namespace

std::vector<Problem> validate_tube(const TubeSpecimenSpec& spec, const Scenario& sc,
                                   const std::string& key) {
  std::vector<Problem> out;
  if (spec.template_index < 0 ||
      static_cast<std::size_t>(spec.template_index) >= sc.templates.size()) {
    out.push_back({key + ".template", "names a template that does not exist"});
    return out;
  }
  if (spec.material < 0 || static_cast<std::size_t>(spec.material) >= sc.materials.size()) {
    out.push_back({key + ".material", "names a material that does not exist"});
    return out;
  }
  tube_sizes(spec, sc.templates[static_cast<std::size_t>(spec.template_index)], key, out);
  if (out.empty()) {
    tube_making(spec, sc, key, out);
  }
  if (out.empty()) {
    tube_bond(spec, sc, key, out);
  }
  if (out.empty()) {
    tube_names(spec, sc, key, out);
  }
  return out;
}

}  // namespace clod
