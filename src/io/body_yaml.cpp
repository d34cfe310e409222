// The bodies of a scenario: the `particles` (templates placed one by one, or read from a CSV
// with its bonds), `factories` and `specimens` sections. Used by io/scenario_yaml.cpp.
#include "io/body_yaml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "geometry/shapes.hpp"
#include "io/geometry_yaml.hpp"
#include "io/particle_csv.hpp"
#include "io/saved_state.hpp"
#include "model/specimen.hpp"
#include "model/validate.hpp"

namespace clod {
namespace {

namespace fs = std::filesystem;

std::string resolve_path(const std::string& scenario_file, const std::string& path) {
  if (fs::path(path).is_absolute() || scenario_file.empty()) {
    return path;
  }
  return (fs::path(scenario_file).parent_path() / path).string();
}

/// The index of the template `name`; `at` (its key or value) fails when there is none.
int template_named(const Scenario& sc, const std::string& name, const YamlValue& at) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < sc.templates.size(); ++k) {
    if (sc.templates[k].name == name) {
      return static_cast<int>(k);
    }
    names.push_back(sc.templates[k].name);
  }
  const std::string near = nearest_key(name, names);
  at.fail(fmt::format("unknown template '{}'{}", name,
                      near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
}

int template_index(const Scenario& sc, const YamlValue& v) {
  return template_named(sc, v.as_string(), v);
}

/// The index of the geometry that `v` names.
int geometry_index(const Scenario& sc, const YamlValue& v) {
  const std::string name = v.as_string();
  std::vector<std::string> names;
  for (std::size_t g = 0; g < sc.geometries.size(); ++g) {
    if (sc.geometries[g].name == name) {
      return static_cast<int>(g);
    }
    names.push_back(sc.geometries[g].name);
  }
  const std::string near = nearest_key(name, names);
  v.fail(fmt::format("unknown geometry '{}'{}", name,
                     near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
}

/// Ids are the bodies' stable global ids (they key the contact history): no two may be equal.
void check_new_ids(Scenario& sc, std::size_t first, std::unordered_set<std::int64_t>& seen,
                   const std::string& explicit_key) {
  for (std::size_t k = first; k < sc.particles.size(); ++k) {
    const ParticleSpec& p = sc.particles[k];
    if (p.id < 0 || seen.insert(p.id).second) {
      continue;
    }
    throw InputError(p.where, explicit_key.empty() ? "id" : explicit_key,
                     fmt::format("particle id {} is used twice; ids must be unique", p.id));
  }
}

/// The digest says what the run was made from: the bytes of the files it reads count too.
void digest_file(Scenario& sc, const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  sc.digest = fnv1a_hex(sc.digest + fnv1a_hex(bytes.str()));
  sc.state_digest = fnv1a_hex(sc.state_digest + fnv1a_hex(bytes.str()));
}

void parse_particle_source(const YamlValue& p, Scenario& sc,
                           std::unordered_set<std::int64_t>& seen) {
  const std::size_t first = sc.particles.size();
  if (p.has("checkpoint")) {
    // A saved state: the bodies of another scenario's checkpoint with their contacts.
    p.expect_map({"checkpoint", "rotate", "translate"});
    auto file = p["checkpoint"];
    const std::string path = resolve_path(sc.source_file, file.as_string());
    read_saved_state(path, {p.get_vec3("rotate", Vec3{}), p.get_vec3("translate", Vec3{})},
                     file.where(), file.path(), sc);
    check_new_ids(sc, first, seen, "");
    digest_file(sc, path);
    return;
  }
  if (p.has("file")) {
    p.expect_map({"file", "template", "only_template", "bonds", "rotate", "translate"});
    const int t = template_index(sc, p["template"]);
    auto file = p["file"];
    const std::string path = resolve_path(sc.source_file, file.as_string());
    const bool only = p.get_bool("only_template", false);
    read_particle_csv(path, t, file.where(), file.path(), sc.particles,
                      only ? &sc.templates[static_cast<std::size_t>(t)].name : nullptr);
    check_new_ids(sc, first, seen, "");
    digest_file(sc, path);
    const std::size_t first_bond = sc.bonds.size();
    if (auto b = p.optional("bonds")) {
      const std::string bonds = resolve_path(sc.source_file, b->as_string());
      read_bond_csv(bonds, b->where(), b->path(), sc, first, sc.bonds);
      digest_file(sc, bonds);
      // The source's first body index names the specimen (unique per source).
      for (std::size_t k = first; k < sc.particles.size(); ++k) {
        sc.particles[k].specimen = static_cast<int>(first);
      }
    }
    // Placement: p' = R p + t; velocities, spins and the bonds' vectors turn with R.
    const Vec3 rot = p.get_vec3("rotate", Vec3{}), shift = p.get_vec3("translate", Vec3{});
    if (rot != Vec3{} || shift != Vec3{}) {
      const Quat q = fixed_axes_rotation(rot);
      auto turn = [&](const Vec3& v) { return rot == Vec3{} ? v : rotate_fixed_axes(v, rot); };
      for (std::size_t k = first; k < sc.particles.size(); ++k) {
        ParticleSpec& s = sc.particles[k];
        s.position = turn(s.position) + shift;
        s.velocity = turn(s.velocity);
        s.angular_velocity = turn(s.angular_velocity);
        if (rot != Vec3{}) {
          s.orientation = normalized(q * s.orientation);
        }
      }
      for (std::size_t k = first_bond; k < sc.bonds.size(); ++k) {
        BondRecord& r = sc.bonds[k];
        r.ft = turn(r.ft);
        r.mt = turn(r.mt);
        r.normal = turn(r.normal);
      }
    }
    return;
  }
  p.expect_map({"template", "position", "velocity", "angular_velocity", "orientation", "id",
                "fixed", "external_force", "external_torque"});
  ParticleSpec spec;
  spec.where = p.where();
  spec.template_index = template_index(sc, p["template"]);
  spec.position = p["position"].as_vec3();
  spec.velocity = p.get_vec3("velocity", Vec3{});
  spec.angular_velocity = p.get_vec3("angular_velocity", Vec3{});
  spec.fixed = p.get_bool("fixed", false);
  spec.external_force = p.get_vec3("external_force", Vec3{});
  spec.external_torque = p.get_vec3("external_torque", Vec3{});
  if (auto q = p.optional("orientation")) {
    const auto c = q->items();
    if (c.size() != 4) {
      q->fail("expected a quaternion [w, x, y, z] (principal frame -> world)");
    }
    const Quat o{c[0].as_double(), c[1].as_double(), c[2].as_double(), c[3].as_double()};
    const double len = std::sqrt(o.w * o.w + o.x * o.x + o.y * o.y + o.z * o.z);
    if (!(len > 0.0)) {
      q->fail("must not be zero");
    }
    spec.orientation = normalized(o);
  }
  if (auto id = p.optional("id")) {
    spec.id = id->as_int();
    if (spec.id < 0) {
      id->fail("must be >= 0");
    }
    spec.where = id->where();
  }
  sc.particles.push_back(spec);
  check_new_ids(sc, first, seen, p.path() + ".id");
}

/// `size:`: the keys each distribution takes (their ranges are model/validate's).
void parse_size(const YamlValue& v, SizeSpec& size) {
  v.expect_map({"distribution", "value", "mean", "std", "min", "max", "basis"});
  auto dist = v["distribution"];
  const std::string d = dist.as_string();
  if (d == "fixed") {
    v.expect_map({"distribution", "value", "basis"});
    size.distribution = SizeDistribution::fixed;
    size.value = v["value"].as_double();
  } else if (d == "uniform") {
    v.expect_map({"distribution", "min", "max", "basis"});
    size.distribution = SizeDistribution::uniform;
    size.min = v["min"].as_double();
    size.max = v["max"].as_double();
  } else if (d == "normal" || d == "lognormal") {
    size.distribution = d == "normal" ? SizeDistribution::normal : SizeDistribution::lognormal;
    size.mean = v["mean"].as_double();
    size.std = v["std"].as_double();
    if (size.distribution == SizeDistribution::normal) {
      // Re-drawing needs a lower and an upper cap.
      size.min = v["min"].as_double();
      size.max = v["max"].as_double();
    } else {
      size.min = v.get_double("min", 0.0);
      size.max = v.get_double("max", 0.0);
    }
  } else {
    const std::string near = nearest_key(d, {"fixed", "uniform", "normal", "lognormal"});
    dist.fail(fmt::format("unknown distribution '{}' (known: fixed, uniform, normal, lognormal){}",
                          d, near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
  }
  if (auto b = v.optional("basis")) {
    const std::string basis = b->as_string();
    if (basis == "mass") {
      size.by_mass = true;
    } else if (basis != "number") {
      b->fail(fmt::format("unknown basis '{}' (known: number, mass)", basis));
    }
  }
}

}  // namespace

void parse_particles(const YamlValue& v, Scenario& sc) {
  std::unordered_set<std::int64_t> seen;
  if (v.is_sequence()) {
    for (const YamlValue& p : v.items()) {
      parse_particle_source(p, sc, seen);
    }
  } else {
    parse_particle_source(v, sc, seen);
  }
}

void parse_factories(const YamlValue& v, Scenario& sc) {
  for (const YamlValue& f : v.items()) {
    f.expect_map({"name", "region", "templates", "total_mass", "count", "rate", "count_rate",
                  "start", "velocity", "velocity_spread", "orientation", "size", "max_attempts"});
    FactorySpec spec;
    spec.where = f.where();
    spec.name = f.get_string("name", fmt::format("factory{}", sc.factories.size()));
    spec.region = geometry_index(sc, f["region"]);
    for (auto& [name, frac] : f["templates"].entries()) {
      spec.templates.push_back(template_named(sc, name, frac));
      spec.fractions.push_back(frac.as_double());
    }
    // 0 is "no limit" or "all at once" (the other ranges are model/validate's).
    spec.total_mass = given_nonzero(f, "total_mass", "must be > 0 (kg)");
    if (given_nonzero(f, "count", "must be >= 1") != 0.0) {
      spec.count = f["count"].as_int();
    }
    spec.mass_rate = given_nonzero(f, "rate", "must be > 0 (kg/s)");
    if (spec.mass_rate > 0.0 && f.has("count_rate")) {
      f["count_rate"].fail("give rate (kg/s) or count_rate (1/s), not both");
    }
    spec.count_rate = given_nonzero(f, "count_rate", "must be > 0 (1/s)");
    spec.start = f.get_double("start", 0.0);
    spec.velocity = f.get_vec3("velocity", Vec3{});
    spec.velocity_spread = f.get_vec3("velocity_spread", Vec3{});
    if (auto o = f.optional("orientation")) {
      const std::string s = o->as_string();
      if (s == "fixed") {
        spec.random_orientation = false;
      } else if (s != "random") {
        o->fail(fmt::format("unknown orientation '{}' (known: random, fixed)", s));
      }
    }
    if (auto size = f.optional("size")) {
      parse_size(*size, spec.size);
    }
    if (auto a = f.optional("max_attempts")) {
      spec.max_attempts = clamped_int(*a, 1, 1000000);
    }
    sc.factories.push_back(spec);
  }
}

namespace {

/// One entry of `specimens:` as the model's spec (the ranges are model/validate's validate_tube).
TubeSpecimenSpec parse_tube(const YamlValue& s, const Scenario& sc, std::size_t index) {
  s.expect_map({"name", "tube", "template", "material", "base", "packing", "press_speed",
                "release_at", "max_attempts"});
  TubeSpecimenSpec spec;
  spec.where = s.where();
  spec.name = s.get_string("name", fmt::format("specimen{}", index));
  auto tube = s["tube"];
  tube.expect_map({"outer_diameter", "inner_diameter", "length"});
  spec.outer_diameter = tube["outer_diameter"].as_double();
  spec.inner_diameter = tube["inner_diameter"].as_double();
  spec.length = tube["length"].as_double();
  spec.template_index = template_index(sc, s["template"]);
  spec.material = material_index(sc, s["material"]);
  spec.base = s.get_vec3("base", Vec3{});
  spec.packing = s.get_double("packing", spec.packing);
  spec.press_speed = s.get_double("press_speed", spec.press_speed);
  if (auto a = s.optional("max_attempts")) {
    spec.max_attempts = clamped_int(*a, 1, 1000000);
  }
  const TemplateSpec& t = sc.templates[static_cast<std::size_t>(spec.template_index)];
  if (const BondSpec* bond = self_bond(sc, t.material)) {
    spec.release_at = bond->form_at;
  }
  spec.release_at = s.get_double("release_at", spec.release_at);
  return spec;
}

}  // namespace

/// `specimens`: building blocks expanded into geometries and a factory (model/specimen.hpp).
void parse_specimens(const YamlValue& v, Scenario& sc) {
  std::size_t index = 0;
  for (const YamlValue& s : v.items()) {
    const TubeSpecimenSpec spec = parse_tube(s, sc, index++);
    sc.locations = s.document().locations();
    require_none(validate_tube(spec, sc, s.path()), sc);
    expand_tube(spec, sc);
  }
}
}  // namespace clod
