#include "model/validate.hpp"

#include <fmt/format.h>

#include <unistd.h>
#include <algorithm>

#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "model/validate_parts.hpp"

namespace clod {
namespace {

/// Every material that particles are made of must meet every other such material and every
/// material of a geometry they can touch: the table must say how (no mixing rules).
void check_pairs(const Scenario& sc, std::vector<Problem>& out) {
  std::set<int> particle_materials, wall_materials;
  for (const TemplateSpec& t : sc.templates) {
    particle_materials.insert(t.material);
  }
  for (const GeometrySpec& g : sc.geometries) {
    if (!g.is_virtual) {
      wall_materials.insert(g.material);
    }
  }
  std::set<std::pair<int, int>> given;
  for (const InteractionSpec& i : sc.interactions) {
    given.insert(std::minmax(i.material_a, i.material_b));
  }
  auto name = [&](int m) { return sc.materials[static_cast<std::size_t>(m)].name; };
  auto require = [&](int a, int b, const char* why) {
    if (given.count(std::minmax(a, b)) == 0) {
      out.push_back({"interactions",
                     fmt::format("no interaction for the pair [{}, {}] ({}); add {{pair: [{}, {}], "
                                 "restitution: ..., friction: ...}}",
                                 name(a), name(b), why, name(a), name(b))});
    }
  };
  for (int a : particle_materials) {
    for (int b : particle_materials) {
      if (a <= b) {
        require(a, b, "particles of both materials exist");
      }
    }
    for (int w : wall_materials) {
      require(a, w, "particles can touch a geometry of the second");
    }
  }
}

/// The time step, the skin and max_speed are 0 when derived ("from the Rayleigh step", "a tenth
/// of the smallest diameter", "from the initial state"): only a negative one is wrong here.
void check_simulation(const SimulationSpec& s, std::vector<Problem>& out) {
  if (!checks::positive(s.duration)) {
    out.push_back({"simulation.duration", "must be > 0 (s)"});
  }
  if (!checks::non_negative(s.time_step)) {
    out.push_back({"simulation.time_step", "must be > 0 (s), or {rayleigh_fraction: f}"});
  }
  if (s.time_step == 0.0 && !checks::positive(s.rayleigh_fraction)) {
    out.push_back({"simulation.time_step.rayleigh_fraction", "must be > 0"});
  }
  if (!checks::non_negative(s.skin)) {
    out.push_back({"simulation.skin", "must be > 0 (m)"});
  }
  if (s.parallel_min < 1) {
    out.push_back({"simulation.parallel_min", "must be >= 1 (spheres)"});
  }
  if (!checks::non_negative(s.max_speed)) {
    out.push_back({"simulation.max_speed", "must be > 0 (m/s)"});
  }
  if (!(s.overlap_warning > 0.0 && s.overlap_warning <= 1.0)) {
    out.push_back({"simulation.overlap_warning",
                   "must be in (0, 1] (a fraction of the smaller radius; the stop is at 1)"});
  }
  if (const QuietStop& q = s.stop_when_quiet; q.on) {
    if (!(q.after >= 0.0 && q.after < s.duration)) {
      out.push_back({"simulation.stop_when_quiet.after",
                     fmt::format("must be in [0, duration) ({:g} s): the rule starts before the "
                                 "longest the run goes",
                                 s.duration)});
    }
    if (!checks::positive(q.quiet_for)) {
      out.push_back({"simulation.stop_when_quiet.quiet_for", "must be > 0 (s)"});
    }
    if (!checks::non_negative(q.speed)) {
      out.push_back({"simulation.stop_when_quiet.speed",
                     "must be > 0 (m/s); leave it out to watch the bonds alone"});
    }
  }
}

void check_output(const OutputSpec& o, std::vector<Problem>& out) {
  for (const auto& [key, value, zero] :
       {std::tuple{"timeseries_every", o.timeseries_every, "a hundredth of the duration"},
        std::tuple{"vtk_every", o.vtk_every, "no VTK"},
        std::tuple{"checkpoint_every", o.checkpoint_every, "no checkpoints"}}) {
    if (!checks::non_negative(value)) {
      out.push_back({std::string("output.") + key, fmt::format("must be >= 0 (s; 0 = {})", zero)});
    }
  }
  if (o.checkpoint_keep < 1 || o.checkpoint_keep > 1000) {
    out.push_back(
        {"output.checkpoint_keep", "must be from 1 to 1000 (the newest checkpoints kept)"});
  }
}

void check_materials(const Scenario& sc, std::vector<Problem>& out) {
  for (const MaterialSpec& m : sc.materials) {
    const std::string k = "materials." + m.name + ".";
    if (!(m.density > 0.0) || !std::isfinite(m.density)) {
      out.push_back({k + "density", "must be > 0 (kg/m^3)"});
    }
    if (!(m.poisson > -1.0 && m.poisson < 0.5)) {
      out.push_back({k + "poisson", "must lie in (-1, 0.5)"});
    }
    if (!checks::positive(m.shear_modulus)) {
      // The model holds both moduli, a file gives one of them: name that one.
      const bool shear =
          sc.locations.count(k + "shear_modulus") > 0 ||
          (checks::positive(m.youngs_modulus) && sc.locations.count(k + "youngs_modulus") == 0);
      out.push_back({k + (shear ? "shear_modulus" : "youngs_modulus"), "must be > 0 (Pa)"});
    }
  }
}

void check_templates(const Scenario& sc, std::vector<Problem>& out) {
  const auto n = static_cast<int>(sc.materials.size());
  for (const TemplateSpec& t : sc.templates) {
    const std::string key = "templates." + t.name;
    if (t.material < 0 || t.material >= n) {
      out.push_back({key + ".material", "names a material that does not exist"});
    }
    if (t.spheres.empty()) {
      out.push_back({key + ".spheres", "a template needs at least one sphere"});
    }
    for (std::size_t s = 0; s < t.spheres.size(); ++s) {
      if (!(t.spheres[s].radius > 0.0) || !std::isfinite(t.spheres[s].radius)) {
        out.push_back({fmt::format("{}.spheres.{}.radius", key, s), "must be > 0 (m)"});
      }
    }
  }
  const auto nt = static_cast<int>(sc.templates.size());
  for (std::size_t k = 0; k < sc.particles.size(); ++k) {
    const ParticleSpec& p = sc.particles[k];
    if (p.template_index < 0 || p.template_index >= nt) {
      out.push_back({"particles", fmt::format("body {} names a template that does not exist", k)});
    } else if (!(p.scale > 0.0) || !std::isfinite(p.scale)) {
      out.push_back({"particles", fmt::format("body {} has a scale {} (must be > 0)", k, p.scale)});
    }
  }
}

/// Mass (kg) of template t at scale 1: its spheres' volumes (overlaps counted twice; an upper
/// bound is what the checks below need) times its material's density.
double template_mass_bound(const Scenario& sc, const TemplateSpec& t) {
  double volume = 0.0;
  for (const SphereSpec& s : t.spheres) {
    volume += 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
  }
  return volume * sc.materials[static_cast<std::size_t>(t.material)].density;
}

/// Numbers valid one by one can be absurd together: a sphere so small or a density so low that
/// its mass or inertia is zero or not finite would turn every later number into garbage.
void check_magnitudes(const Scenario& sc, std::vector<Problem>& out) {
  for (const TemplateSpec& t : sc.templates) {
    const double m = template_mass_bound(sc, t);
    double r_min = t.spheres.front().radius;
    for (const SphereSpec& s : t.spheres) {
      r_min = std::min(r_min, s.radius);
    }
    const double inertia = 0.4 * m * r_min * r_min;
    if (!(m > 0.0) || !std::isfinite(m) || !(inertia > 0.0) || !std::isfinite(inertia)) {
      out.push_back({"templates." + t.name + ".spheres",
                     fmt::format("mass {:.3g} kg and moment of inertia {:.3g} kg m^2 are not "
                                 "positive finite numbers (radius and density out of range)",
                                 m, inertia)});
    }
  }
}

/// Bodies a factory will make at most: its count, or its mass over the lightest body it can make.
double factory_bodies(const Scenario& sc, const FactorySpec& f) {
  if (f.count > 0) {
    return static_cast<double>(f.count);
  }
  double lightest = std::numeric_limits<double>::infinity();
  const double scale = f.size.distribution == SizeDistribution::fixed
                           ? f.size.value
                           : (f.size.min > 0.0 ? f.size.min : 0.0);
  for (int k : f.templates) {
    if (k >= 0 && static_cast<std::size_t>(k) < sc.templates.size()) {
      lightest =
          std::min(lightest, template_mass_bound(sc, sc.templates[static_cast<std::size_t>(k)]) *
                                 scale * scale * scale);
    }
  }
  if (!(lightest > 0.0)) {
    return std::numeric_limits<double>::infinity();  // no lower size bound: no estimate either
  }
  return f.total_mass / lightest;
}

/// A scenario that needs more memory than the machine has is refused with its estimate, instead
/// of being killed by the system after it has written a results folder.
void check_memory(const Scenario& sc, std::vector<Problem>& out) {
  std::size_t spheres_per_body = 1;
  for (const TemplateSpec& t : sc.templates) {
    spheres_per_body = std::max(spheres_per_body, t.spheres.size());
  }
  // Per body and per sphere as the stores hold them (state/stores.hpp), with about 12 candidate
  // pairs of 60 bytes per sphere, and 48 bytes per planned factory particle.
  constexpr double kBody = 300.0, kSphere = 300.0 + 12 * 60.0, kPlanned = 48.0;
  const double available = physical_memory_bytes();
  auto need = [&](double bodies) {
    return bodies * (kBody + kPlanned + kSphere * static_cast<double>(spheres_per_body));
  };
  double total = need(static_cast<double>(sc.particles.size()));
  for (std::size_t k = 0; k < sc.factories.size(); ++k) {
    const FactorySpec& f = sc.factories[k];
    const double n = factory_bodies(sc, f);
    total += need(n);
    if (available > 0.0 && total > 0.8 * available) {
      out.push_back({fmt::format("factories.{}.{}", k, f.count > 0 ? "count" : "total_mass"),
                     fmt::format("about {:.3g} bodies would need about {:.3g} GB of memory; this "
                                 "machine has {:.3g} GB",
                                 n, total / 1e9, available / 1e9)});
      return;
    }
  }
}

}  // namespace

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

std::vector<Problem> validate_values(const Scenario& sc) {
  std::vector<Problem> out;
  check_simulation(sc.simulation, out);
  check_materials(sc, out);
  checks::interactions(sc, out);
  check_templates(sc, out);
  checks::geometries(sc, out);
  checks::factories(sc, out);
  check_output(sc.output, out);
  return out;
}

std::vector<Problem> validate(const Scenario& sc) {
  std::vector<Problem> out = validate_values(sc);
  if (out.empty()) {
    check_pairs(sc, out);
    check_magnitudes(sc, out);
    check_memory(sc, out);
  }
  return out;
}

void require_none(const std::vector<Problem>& problems, const Scenario& sc) {
  if (!problems.empty()) {
    throw InputError(sc.where(problems.front().key), problems.front().key,
                     problems.front().message);
  }
}

void require_valid(const Scenario& sc) { require_none(validate(sc), sc); }

void require_valid_values(const Scenario& sc) { require_none(validate_values(sc), sc); }

}  // namespace clod
