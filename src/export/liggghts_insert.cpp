// The factories of clumps in the LIGGGHTS 3.8 deck (docs/crosscheck.md, "Clumps"): LIGGGHTS reads
// no multisphere bodies from a data file, so the deck makes them itself, like clod's factory does:
// the same templates (clod's principal frame, mass and principal inertia, so that the bodies are
// clod's to the digits written), the same number fractions, region, count or mass, velocity and
// attempts, drawn by LIGGGHTS' own random numbers: a statistical match, not the same start state.
#include <fmt/format.h>

#include <cmath>

#include "engine/simulation.hpp"
#include "export/liggghts_deck.hpp"

namespace clod {
namespace {

std::string vec3(const Vec3& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x, v.y, v.z); }

bool is_prime(int n) {
  for (int d = 2; d * d <= n; ++d) {
    if (n % d == 0) {
      return false;
    }
  }
  return n > 1;
}

/// LIGGGHTS wants a different prime above 10000 for every random fix (fix_insert.cpp's check):
/// the first prime from 10007 + 1000 (seed mod 10^5) + 100 k is one, distinct for k < 10 per
/// seed (prime gaps below 10^9 are under 300) and a fixed function of clod's seed.
int liggghts_seed(std::uint64_t seed, int k) {
  int n = 10007 + 1000 * static_cast<int>(seed % 100000) + 300 * k;
  while (!is_prime(n)) {
    ++n;
  }
  return n;
}

bool inside(const BoxSpec& b, const Vec3& p) {
  return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y && p.z >= b.min.z &&
         p.z <= b.max.z;
}

/// insert/pack's particles_in_region (mass_in_region) counts what the region holds already:
/// clod's count is what the factory makes. They agree when nothing else is in the region at the
/// start: no particle of the data file and no other inserting factory's region overlapping.
void check_region_empty(const Scenario& sc, const Simulation& start, std::size_t k,
                        const BoxSpec& box) {
  const SphereStore& s = start.spheres();
  const BodyStore& b = start.bodies();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto first = static_cast<std::size_t>(b.sphere_begin[i]);
    if (!is_clump_template(sc, b.template_index[i]) && inside(box, s.position[first])) {
      throw InputError(sc.factories[k].where, fmt::format("factories.{}.region", k),
                       "not exported to LIGGGHTS: the region holds particles at the start, which "
                       "insert/pack's particles_in_region would count towards the factory's");
    }
  }
  for (std::size_t j = 0; j < k; ++j) {
    const FactorySpec& o = sc.factories[j];
    if (!inserted_by_liggghts(sc, o)) {
      continue;
    }
    const auto& ob = std::get<BoxSpec>(sc.geometries[static_cast<std::size_t>(o.region)].shape);
    if (ob.min.x < box.max.x && box.min.x < ob.max.x && ob.min.y < box.max.y &&
        box.min.y < ob.max.y && ob.min.z < box.max.z && box.min.z < ob.max.z) {
      throw InputError(sc.factories[k].where, fmt::format("factories.{}.region", k),
                       "not exported to LIGGGHTS: the region overlaps another clump factory's, "
                       "whose bodies insert/pack would count");
    }
  }
}

/// One template at scale s: clod's spheres in its principal frame (centre of mass at the origin),
/// with clod's mass and principal inertia; use_density keeps that mass and takes the volume from
/// it (LIGGGHTS' own Monte Carlo volume then only weighs the spheres for its CFD coupling).
std::string template_fix(const Scenario& sc, const Simulation& start, int t, double s,
                         const std::string& id, int seed, int ms_type) {
  const TemplateSpec& spec = sc.templates[static_cast<std::size_t>(t)];
  const TemplateMass& tm = start.template_masses()[static_cast<std::size_t>(t)];
  const MaterialSpec& m = sc.materials[static_cast<std::size_t>(spec.material)];
  std::string spheres;
  for (std::size_t k = 0; k < spec.spheres.size(); ++k) {
    spheres += fmt::format(" {} {:.17g}", vec3(s * tm.centers[k]), s * spec.spheres[k].radius);
  }
  const double mass = m.density * tm.volume * s * s * s;
  const Vec3 inertia = (m.density * std::pow(s, 5)) * tm.principal;
  return fmt::format(
      "fix {} all particletemplate/multisphere {} atom_type {} density constant {:.17g} "
      "nspheres {} ntry 1000000 spheres{} type {} mass {:.17g} use_density inertia_tensor "
      "{:.17g} 0 0 {:.17g} 0 {:.17g}\n",
      id, seed, spec.material + 1, m.density, spec.spheres.size(), spheres, ms_type, mass,
      inertia.x, inertia.y, inertia.z);
}

}  // namespace

std::string insertion_section(const Scenario& sc, const Simulation& start) {
  std::string text;
  int ms_type = 0, random_fix = 0;
  for (std::size_t k = 0; k < sc.factories.size(); ++k) {
    const FactorySpec& f = sc.factories[k];
    if (!inserted_by_liggghts(sc, f)) {
      continue;
    }
    const auto& box = std::get<BoxSpec>(sc.geometries[static_cast<std::size_t>(f.region)].shape);
    check_region_empty(sc, start, k, box);
    const std::string id = fmt::format("f{}", k);
    text +=
        fmt::format("region r_{} block {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} units box\n",
                    id, box.min.x, box.max.x, box.min.y, box.max.y, box.min.z, box.max.z);
    std::string mix;
    for (std::size_t j = 0; j < f.templates.size(); ++j) {
      const std::string tid = fmt::format("pt_{}_{}", id, j);
      text += template_fix(sc, start, f.templates[j], f.size.value, tid,
                           liggghts_seed(sc.simulation.seed, random_fix++), ++ms_type);
      mix += fmt::format(" {} {:.17g}", tid, f.fractions[j]);
    }
    text += fmt::format("fix pd_{} all particledistribution/discrete/numberbased {} {}{}\n", id,
                        liggghts_seed(sc.simulation.seed, random_fix++), f.templates.size(), mix);
    // The inserted bodies join the group clumps_, so that the single spheres' energy and number
    // can be told from the bodies' (output_section).
    text += fmt::format(
        "fix ins_{} clumps_ insert/pack seed {} distributiontemplate pd_{} maxattempt {} "
        "insert_every once overlapcheck yes all_in yes orientation random vel constant {} "
        "region r_{} {}\n",
        id, liggghts_seed(sc.simulation.seed, random_fix++), id, f.max_attempts, vec3(f.velocity),
        id,
        f.count > 0 ? fmt::format("particles_in_region {}", f.count)
                    : fmt::format("mass_in_region {:.17g}", f.total_mass));
  }
  if (text.empty()) {
    return text;
  }
  // allow_group_and_set: the time series counts the group clumps_ (count(), a group function).
  return "group clumps_ subtract all all\nfix ms all multisphere allow_group_and_set yes\n" + text;
}

}  // namespace clod
