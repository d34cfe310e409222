#include "io/scenario_yaml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_set>

#include "geometry/shapes.hpp"
#include "io/geometry_yaml.hpp"
#include "io/particle_csv.hpp"
#include "io/yaml_reader.hpp"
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

void parse_simulation(const YamlValue& v, Scenario& sc) {
  v.expect_map({"duration", "time_step", "gravity", "seed", "skin", "max_speed", "parallel_min",
                "allow_unstable_time_step"});
  sc.simulation.allow_unstable_time_step = v.get_bool("allow_unstable_time_step", false);
  auto duration = v["duration"];
  sc.simulation.duration = duration.as_double();
  if (sc.simulation.duration <= 0.0) {
    duration.fail("must be > 0 (s)");
  }
  if (auto ts = v.optional("time_step")) {
    if (ts->is_map()) {
      ts->expect_map({"rayleigh_fraction"});
      auto f = (*ts)["rayleigh_fraction"];
      sc.simulation.rayleigh_fraction = f.as_double();
      sc.simulation.time_step = 0.0;
      if (sc.simulation.rayleigh_fraction <= 0.0) {
        f.fail("must be > 0");
      }
    } else {
      sc.simulation.time_step = ts->as_double();
      if (sc.simulation.time_step <= 0.0) {
        ts->fail("must be > 0 (s), or {rayleigh_fraction: f}");
      }
    }
  }
  sc.simulation.gravity = v.get_vec3("gravity", sc.simulation.gravity);
  if (auto seed = v.optional("seed")) {
    const std::int64_t s = seed->as_int();
    if (s < 0) {
      seed->fail("must be >= 0");
    }
    sc.simulation.seed = static_cast<std::uint64_t>(s);
  }
  if (auto skin = v.optional("skin")) {
    sc.simulation.skin = skin->as_double();
    if (sc.simulation.skin <= 0.0) {
      skin->fail("must be > 0 (m)");
    }
  }
  if (auto pm = v.optional("parallel_min")) {
    sc.simulation.parallel_min = pm->as_int();
    if (sc.simulation.parallel_min < 1) {
      pm->fail("must be >= 1 (spheres)");
    }
  }
  if (auto speed = v.optional("max_speed")) {
    sc.simulation.max_speed = speed->as_double();
    if (sc.simulation.max_speed <= 0.0) {
      speed->fail("must be > 0 (m/s)");
    }
  }
}

void parse_materials(const YamlValue& v, Scenario& sc) {
  for (auto& [name, m] : v.entries()) {
    m.expect_map({"density", "poisson", "youngs_modulus", "shear_modulus"});
    MaterialSpec spec;
    spec.name = name;
    spec.where = m.where();
    // Ranges are the model's checks (model/validate.hpp); which modulus was given is the text's.
    spec.density = m["density"].as_double();
    spec.poisson = m["poisson"].as_double();
    const auto e = m.optional("youngs_modulus");
    const auto g = m.optional("shear_modulus");
    if (e && g) {
      g->fail("give youngs_modulus or shear_modulus, not both");
    }
    if (!e && !g) {
      m.fail("needs youngs_modulus or shear_modulus (Pa)");
    }
    if (e) {
      spec.youngs_modulus = e->as_double();
      if (spec.youngs_modulus <= 0.0) {
        e->fail("must be > 0 (Pa)");
      }
      spec.shear_modulus = spec.youngs_modulus / (2.0 * (1.0 + spec.poisson));
    } else {
      spec.shear_modulus = g->as_double();
      if (spec.shear_modulus <= 0.0) {
        g->fail("must be > 0 (Pa)");
      }
      spec.youngs_modulus = 2.0 * spec.shear_modulus * (1.0 + spec.poisson);
    }
    sc.materials.push_back(spec);
  }
}

/// `bond:` of an interaction row (MODELS.md section 4).
BondSpec parse_bond(const YamlValue& b, const Scenario& sc, std::vector<std::string>& warnings) {
  b.expect_map({"normal_stiffness", "shear_stiffness", "critical_normal_stress",
                "critical_shear_stress", "radius", "radius_scale", "contact_radius", "form_at",
                "break_on_separation"});
  BondSpec spec;
  auto positive = [&](const char* key, const char* unit) {
    auto v = b[key];
    const double x = v.as_double();
    if (!(x > 0.0)) {
      v.fail(fmt::format("must be > 0 ({})", unit));
    }
    return x;
  };
  spec.normal_stiffness = positive("normal_stiffness", "N/m^3");
  spec.shear_stiffness = positive("shear_stiffness", "N/m^3");
  spec.critical_normal_stress = positive("critical_normal_stress", "Pa");
  spec.critical_shear_stress = positive("critical_shear_stress", "Pa");
  if (b.has("radius") && b.has("radius_scale")) {
    b["radius_scale"].fail("give either radius (m) or radius_scale, not both");
  }
  if (b.has("radius")) {
    spec.radius = positive("radius", "m");
  }
  if (b.has("radius_scale")) {
    spec.radius_scale = positive("radius_scale", "of the smaller sphere");
  }
  if (b.has("contact_radius")) {
    spec.contact_radius = positive("contact_radius", "m");
  }
  if (auto f = b.optional("form_at")) {
    spec.form_at = f->as_double();
    if (spec.form_at < 0.0) {
      f->fail("must be >= 0 (s)");
    }
    if (spec.form_at > sc.simulation.duration) {
      warnings.push_back(format_input_error(
          f->where(), f->path(),
          fmt::format("{:.4g} s is after the end of the run ({:.4g} s): no bond will form",
                      spec.form_at, sc.simulation.duration)));
    }
  }
  spec.break_on_separation = b.get_bool("break_on_separation", true);
  return spec;
}

/// `cohesion: {model: jkr, surface_energy: G}` (MODELS.md section 3).
void parse_cohesion(const YamlValue& c, InteractionSpec& spec) {
  c.expect_map({"model", "surface_energy"});
  auto model = c["model"];
  const std::string name = model.as_string();
  if (name == "jkr") {
    spec.cohesion = CohesionModel::jkr;
  } else if (name == "none") {
    spec.cohesion = CohesionModel::none;
  } else {
    const std::string near = nearest_key(name, {"jkr", "none"});
    model.fail(fmt::format("unknown cohesion model '{}' (known: jkr, none){}", name,
                           near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
  }
  if (auto g = c.optional("surface_energy")) {
    spec.surface_energy = g->as_double();
    if (spec.surface_energy < 0.0) {
      g->fail("must be >= 0 (J/m^2)");
    }
  } else if (spec.cohesion == CohesionModel::jkr) {
    c.fail("the jkr model needs surface_energy (J/m^2)");
  }
}

void parse_interactions(const YamlValue& v, Scenario& sc, std::vector<std::string>& warnings) {
  std::set<std::pair<int, int>> seen;
  for (const YamlValue& row : v.items()) {
    row.expect_map({"pair", "restitution", "friction", "rolling_friction", "rolling_model",
                    "rolling_damping", "clamp_tension", "rolling_limiter", "cohesion", "bond"});
    InteractionSpec spec;
    spec.where = row.where();
    auto pair = row["pair"];
    const auto names = pair.items();
    if (names.size() != 2) {
      pair.fail("expected two material names, e.g. [soil, steel]");
    }
    spec.material_a = material_index(sc, names[0]);
    spec.material_b = material_index(sc, names[1]);
    const auto key = std::minmax(spec.material_a, spec.material_b);
    if (!seen.insert(key).second) {
      pair.fail("this pair is given twice");
    }
    spec.restitution = row["restitution"].as_double();
    spec.friction = row.get_double("friction", spec.friction);
    spec.rolling_friction = row.get_double("rolling_friction", spec.rolling_friction);
    if (auto m = row.optional("rolling_model")) {
      const std::string s = m->as_string();
      if (s == "standard") {
        spec.rolling_model = RollingModel::standard;
      } else if (s == "epsd") {
        spec.rolling_model = RollingModel::epsd;
      } else if (s == "none") {
        spec.rolling_model = RollingModel::none;
      } else {
        const std::string near = nearest_key(s, {"standard", "epsd", "none"});
        m->fail(fmt::format("unknown rolling model '{}' (known: standard, epsd, none){}", s,
                            near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
      }
    }
    if (auto d = row.optional("rolling_damping")) {
      spec.rolling_damping = d->as_double();
      if (spec.rolling_damping < 0.0) {
        d->fail("must be >= 0");
      }
    }
    if (auto c = row.optional("cohesion")) {
      parse_cohesion(*c, spec);
    }
    spec.clamp_tension = row.get_bool("clamp_tension", false);
    if (auto l = row.optional("rolling_limiter")) {
      // true / false as before (true: each contact's torque capped), or `body`.
      const std::string s = l->as_string();
      if (s == "body") {
        spec.rolling_limiter = RollingLimiter::body;
      } else if (s == "contact" || s == "true") {
        spec.rolling_limiter = RollingLimiter::contact;
      } else if (s == "none" || s == "false") {
        spec.rolling_limiter = RollingLimiter::none;
      } else {
        const std::string near = nearest_key(s, {"body", "contact", "none", "true", "false"});
        l->fail(
            fmt::format("unknown rolling limiter '{}' (known: body, contact or true, none or "
                        "false){}",
                        s, near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
      }
    }
    if (auto b = row.optional("bond")) {
      spec.bond = parse_bond(*b, sc, warnings);
    }
    sc.interactions.push_back(spec);
  }
}

void parse_templates(const YamlValue& v, Scenario& sc) {
  for (auto& [name, t] : v.entries()) {
    t.expect_map({"material", "spheres"});
    TemplateSpec spec;
    spec.name = name;
    spec.where = t.where();
    spec.material = material_index(sc, t["material"]);
    auto spheres = t["spheres"];
    const auto list = spheres.items();
    if (list.empty()) {
      spheres.fail("a template needs at least one sphere");
    }
    for (const YamlValue& s : list) {
      s.expect_map({"center", "radius"});
      SphereSpec sp;
      sp.center = s.get_vec3("center", Vec3{});
      auto r = s["radius"];
      sp.radius = r.as_double();
      if (sp.radius <= 0.0) {
        r.fail("must be > 0 (m)");
      }
      spec.spheres.push_back(sp);
    }
    sc.templates.push_back(spec);
  }
}

int template_index(const Scenario& sc, const YamlValue& v) {
  const std::string name = v.as_string();
  std::vector<std::string> names;
  for (std::size_t k = 0; k < sc.templates.size(); ++k) {
    if (sc.templates[k].name == name) {
      return static_cast<int>(k);
    }
    names.push_back(sc.templates[k].name);
  }
  const std::string near = nearest_key(name, names);
  v.fail(fmt::format("unknown template '{}'{}", name,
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

void parse_particle_source(const YamlValue& p, Scenario& sc,
                           std::unordered_set<std::int64_t>& seen) {
  const std::size_t first = sc.particles.size();
  if (p.has("file")) {
    p.expect_map({"file", "template", "only_template", "bonds", "rotate", "translate"});
    const int t = template_index(sc, p["template"]);
    auto file = p["file"];
    const std::string path = resolve_path(sc.source_file, file.as_string());
    const bool only = p.get_bool("only_template", false);
    read_particle_csv(path, t, file.where(), file.path(), sc.particles,
                      only ? &sc.templates[static_cast<std::size_t>(t)].name : nullptr);
    check_new_ids(sc, first, seen, "");
    // The digest says what the run was made from: the files' bytes count too.
    auto digest_file = [&](const std::string& f) {
      std::ifstream in(f, std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      sc.digest = fnv1a_hex(sc.digest + fnv1a_hex(bytes.str()));
      sc.state_digest = fnv1a_hex(sc.state_digest + fnv1a_hex(bytes.str()));
    };
    digest_file(path);
    const std::size_t first_bond = sc.bonds.size();
    if (auto b = p.optional("bonds")) {
      const std::string bonds = resolve_path(sc.source_file, b->as_string());
      read_bond_csv(bonds, b->where(), b->path(), sc, first, sc.bonds);
      digest_file(bonds);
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

void parse_size(const YamlValue& v, SizeSpec& size) {
  v.expect_map({"distribution", "value", "mean", "std", "min", "max", "basis"});
  auto dist = v["distribution"];
  const std::string d = dist.as_string();
  auto need = [&](const char* key) {
    auto x = v[key];
    return x.as_double();
  };
  auto positive = [&](const char* key, double value) {
    if (!(value > 0.0)) {
      v[key].fail("must be > 0");
    }
  };
  if (d == "fixed") {
    v.expect_map({"distribution", "value", "basis"});
    size.distribution = SizeDistribution::fixed;
    size.value = need("value");
    positive("value", size.value);
  } else if (d == "uniform") {
    v.expect_map({"distribution", "min", "max", "basis"});
    size.distribution = SizeDistribution::uniform;
    size.min = need("min");
    size.max = need("max");
    positive("min", size.min);
  } else if (d == "normal" || d == "lognormal") {
    size.distribution = d == "normal" ? SizeDistribution::normal : SizeDistribution::lognormal;
    size.mean = need("mean");
    size.std = need("std");
    positive("mean", size.mean);
    if (size.std < 0.0) {
      v["std"].fail("must be >= 0");
    }
    if (size.distribution == SizeDistribution::normal) {
      // Re-drawing needs a positive lower cap and a window that holds probability.
      size.min = need("min");
      size.max = need("max");
      positive("min", size.min);
    } else {
      size.min = v.get_double("min", 0.0);
      size.max = v.get_double("max", 0.0);
      if (size.min < 0.0) {
        v["min"].fail("must be >= 0 (0 = no lower cap)");
      }
      if (size.max < 0.0) {
        v["max"].fail("must be >= 0 (0 = no upper cap)");
      }
    }
  } else {
    const std::string near = nearest_key(d, {"fixed", "uniform", "normal", "lognormal"});
    dist.fail(fmt::format("unknown distribution '{}' (known: fixed, uniform, normal, lognormal){}",
                          d, near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
  }
  if (size.max > 0.0 && size.min > size.max) {
    v["min"].fail(fmt::format("min {} is greater than max {}", size.min, size.max));
  }
  if (size.distribution == SizeDistribution::normal && size.std > 0.0) {
    // A window many standard deviations from the mean would make re-drawing endless.
    const double lo = (size.min - size.mean) / size.std, hi = (size.max - size.mean) / size.std;
    const double p = 0.5 * (std::erfc(-hi / std::sqrt(2.0)) - std::erfc(-lo / std::sqrt(2.0)));
    if (p < 1e-3) {
      v["min"].fail("the window [min, max] holds less than 0.1 % of the normal");
    }
  }
  if (auto b = v.optional("basis")) {
    const std::string basis = b->as_string();
    if (basis == "mass") {
      size.by_mass = true;
    } else if (basis != "number") {
      b->fail(fmt::format("unknown basis '{}' (known: number, mass)", basis));
    }
    if (size.by_mass && size.distribution == SizeDistribution::normal && size.min <= 0.0) {
      b->fail("a mass basis needs min > 0");
    }
  }
}

void parse_factories(const YamlValue& v, Scenario& sc) {
  std::set<std::string> names;
  for (const YamlValue& f : v.items()) {
    f.expect_map({"name", "region", "templates", "total_mass", "count", "rate", "count_rate",
                  "start", "velocity", "velocity_spread", "orientation", "size", "max_attempts"});
    FactorySpec spec;
    spec.where = f.where();
    spec.name = f.get_string("name", fmt::format("factory{}", sc.factories.size()));
    if (!names.insert(spec.name).second) {
      f["name"].fail("two factories have this name");
    }
    auto region = f["region"];
    const std::string rname = region.as_string();
    std::vector<std::string> gnames;
    for (std::size_t g = 0; g < sc.geometries.size(); ++g) {
      if (sc.geometries[g].name == rname) {
        spec.region = static_cast<int>(g);
      }
      gnames.push_back(sc.geometries[g].name);
    }
    if (spec.region < 0) {
      const std::string near = nearest_key(rname, gnames);
      region.fail(
          fmt::format("unknown geometry '{}'{}", rname,
                      near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
    }
    const ShapeSpec& shape = sc.geometries[static_cast<std::size_t>(spec.region)].shape;
    if (std::holds_alternative<PlaneSpec>(shape)) {
      region.fail("a factory region must be a box, a cylinder or a rectangle, not a plane");
    }
    if (std::holds_alternative<MeshSpec>(shape)) {
      region.fail("a factory region must be an analytic box, cylinder or rectangle, not a mesh");
    }
    if (const auto* c = std::get_if<CylinderSpec>(&shape); c && c->length <= 0.0) {
      region.fail("a cylinder region needs a finite length");
    }
    if (const auto* c = std::get_if<CylinderSpec>(&shape); c && c->outside) {
      region.fail(
          "a solid rod (side: outside) cannot be a factory region: particles stay outside it");
    }
    auto templates = f["templates"];
    double sum = 0.0;
    for (auto& [name, frac] : templates.entries()) {
      int t = -1;
      std::vector<std::string> tnames;
      for (std::size_t k = 0; k < sc.templates.size(); ++k) {
        if (sc.templates[k].name == name) {
          t = static_cast<int>(k);
        }
        tnames.push_back(sc.templates[k].name);
      }
      if (t < 0) {
        const std::string near = nearest_key(name, tnames);
        frac.fail(
            fmt::format("unknown template '{}'{}", name,
                        near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
      }
      spec.templates.push_back(t);
      const double x = frac.as_double();
      if (x < 0.0) {
        frac.fail("a number fraction must be >= 0");
      }
      spec.fractions.push_back(x);
      sum += x;
    }
    if (spec.templates.empty()) {
      templates.fail("give at least one template: {name: fraction}");
    }
    if (std::fabs(sum - 1.0) > 1e-6) {
      templates.fail(fmt::format("the number fractions sum to {:.9g}, not 1", sum));
    }
    if (auto m = f.optional("total_mass")) {
      spec.total_mass = m->as_double();
      if (spec.total_mass <= 0.0) {
        m->fail("must be > 0 (kg)");
      }
    }
    if (auto c = f.optional("count")) {
      spec.count = c->as_int();
      if (spec.count <= 0) {
        c->fail("must be >= 1");
      }
    }
    if (spec.total_mass <= 0.0 && spec.count <= 0) {
      f.fail("give total_mass (kg) or count");
    }
    if (auto r = f.optional("rate")) {
      spec.mass_rate = r->as_double();
      if (spec.mass_rate <= 0.0) {
        r->fail("must be > 0 (kg/s)");
      }
    }
    if (auto r = f.optional("count_rate")) {
      if (spec.mass_rate > 0.0) {
        r->fail("give rate (kg/s) or count_rate (1/s), not both");
      }
      spec.count_rate = r->as_double();
      if (spec.count_rate <= 0.0) {
        r->fail("must be > 0 (1/s)");
      }
    }
    if (auto st = f.optional("start")) {
      spec.start = st->as_double();
      if (spec.start < 0.0) {
        st->fail("must be >= 0 (s)");
      }
    }
    spec.velocity = f.get_vec3("velocity", Vec3{});
    spec.velocity_spread = f.get_vec3("velocity_spread", Vec3{});
    if (spec.velocity_spread.x < 0 || spec.velocity_spread.y < 0 || spec.velocity_spread.z < 0) {
      f["velocity_spread"].fail("components must be >= 0 (m/s)");
    }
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
      const std::int64_t n = a->as_int();
      if (n < 1 || n > 1000000) {
        a->fail("must lie in [1, 1000000]");
      }
      spec.max_attempts = static_cast<int>(n);
    }
    sc.factories.push_back(spec);
  }
}

/// `specimens`: building blocks expanded into geometries and a factory (model/specimen.hpp).
void parse_specimens(const YamlValue& v, Scenario& sc) {
  std::size_t index = 0;
  for (const YamlValue& s : v.items()) {
    s.expect_map({"name", "tube", "template", "material", "base", "packing", "press_speed",
                  "release_at", "max_attempts"});
    TubeSpecimenSpec spec;
    spec.where = s.where();
    spec.name = s.get_string("name", fmt::format("specimen{}", index++));
    auto tube = s["tube"];
    tube.expect_map({"outer_diameter", "inner_diameter", "length"});
    auto length = [&](const char* key) {
      auto x = tube[key];
      const double d = x.as_double();
      if (!(d > 0.0)) {
        x.fail("must be > 0 (m)");
      }
      return d;
    };
    spec.outer_diameter = length("outer_diameter");
    spec.inner_diameter = length("inner_diameter");
    spec.length = length("length");
    auto tmpl = s["template"];
    spec.template_index = template_index(sc, tmpl);
    const TemplateSpec& t = sc.templates[static_cast<std::size_t>(spec.template_index)];
    if (t.spheres.size() != 1) {
      tmpl.fail("a tube is made of one-sphere particles; this template has " +
                std::to_string(t.spheres.size()) + " spheres");
    }
    const double r = t.spheres.front().radius;
    if (spec.inner_diameter >= spec.outer_diameter) {
      tube["inner_diameter"].fail(
          fmt::format("must be less than outer_diameter ({} m)", spec.outer_diameter));
    }
    if (0.5 * (spec.outer_diameter - spec.inner_diameter) < 2.0 * r) {
      tube["inner_diameter"].fail(
          fmt::format("the wall ({} m) is thinner than one particle (diameter {} m)",
                      0.5 * (spec.outer_diameter - spec.inner_diameter), 2.0 * r));
    }
    if (spec.length < 2.0 * r) {
      tube["length"].fail(fmt::format("is shorter than one particle (diameter {} m)", 2.0 * r));
    }
    spec.material = material_index(sc, s["material"]);
    spec.base = s.get_vec3("base", Vec3{});
    if (auto p = s.optional("packing")) {
      spec.packing = p->as_double();
      if (!(spec.packing > 0.0 && spec.packing <= 0.74)) {
        p->fail("must be in (0, 0.74] (solid fraction)");
      }
    }
    if (auto p = s.optional("press_speed")) {
      spec.press_speed = p->as_double();
      if (!(spec.press_speed > 0.0)) {
        p->fail("must be > 0 (m/s)");
      }
    }
    if (auto a = s.optional("max_attempts")) {
      const std::int64_t n = a->as_int();
      if (n < 1 || n > 1000000) {
        a->fail("must be in 1 .. 1000000");
      }
      spec.max_attempts = static_cast<int>(n);
    }
    if (norm(sc.simulation.gravity) == 0.0) {
      s.fail("a tube is made standing against gravity: simulation.gravity must not be zero");
    }
    // The tube is bonded: the particles' material needs a bond with itself.
    const BondSpec* bond = self_bond(sc, t.material);
    if (bond == nullptr) {
      tmpl.fail(
          fmt::format("material '{}' has no bond with itself in the interaction table (a "
                      "tube is bonded: add bond: {{...}} to its pair)",
                      sc.materials[static_cast<std::size_t>(t.material)].name));
    }
    spec.release_at = bond->form_at;
    if (auto a = s.optional("release_at")) {
      spec.release_at = a->as_double();
      if (spec.release_at < bond->form_at) {
        a->fail(fmt::format("is before the bonds form (form_at = {} s): the tube would fall apart",
                            bond->form_at));
      }
    }
    const TubePlan plan = plan_tube(spec, sc);
    if (plan.press_arrival > bond->form_at) {
      (s.has("press_speed") ? s["press_speed"] : s)
          .fail(fmt::format(
              "the press reaches the tube's length at {:.4g} s, after the bonds form (form_at = {} "
              "s): raise press_speed or form_at",
              plan.press_arrival, bond->form_at));
    }
    for (const char* suffix : {"floor", "mould", "core", "press", "fill"}) {
      const std::string g = spec.name + "_" + suffix;
      for (const GeometrySpec& other : sc.geometries) {
        if (other.name == g) {
          s.fail(fmt::format("its geometry '{}' is already defined", g));
        }
      }
    }
    for (const FactorySpec& f : sc.factories) {
      if (f.name == spec.name) {
        s.fail(fmt::format("a factory is already named '{}'", spec.name));
      }
    }
    expand_tube(spec, sc);
  }
}

void parse_output(const YamlValue& v, Scenario& sc) {
  v.expect_map({"timeseries_every", "vtk_every", "checkpoint_every", "checkpoint_keep"});
  auto nonneg = [&](const char* key, double& out, const char* zero) {
    if (auto x = v.optional(key)) {
      out = x->as_double();
      if (out < 0.0) {
        x->fail(fmt::format("must be >= 0 (s; 0 = {})", zero));
      }
    }
  };
  nonneg("timeseries_every", sc.output.timeseries_every, "a hundredth of the duration");
  nonneg("vtk_every", sc.output.vtk_every, "no VTK");
  nonneg("checkpoint_every", sc.output.checkpoint_every, "no checkpoints");
  if (auto k = v.optional("checkpoint_keep")) {
    const std::int64_t keep = k->as_int();
    if (keep < 1 || keep > 1000) {
      k->fail("must be from 1 to 1000 (the newest checkpoints kept)");
    }
    sc.output.checkpoint_keep = static_cast<int>(keep);
  }
}

}  // namespace

int material_index(const Scenario& sc, const YamlValue& v) {
  const std::string name = v.as_string();
  const int k = sc.find_material(name);
  if (k < 0) {
    std::vector<std::string> names;
    for (const auto& m : sc.materials) {
      names.push_back(m.name);
    }
    const std::string near = nearest_key(name, names);
    v.fail(fmt::format("unknown material '{}'{}", name,
                       near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near)));
  }
  return k;
}

ScenarioLoad load_scenario_text(const std::string& text, const std::string& name,
                                const std::vector<std::string>& overrides) {
  YamlDocument doc = YamlDocument::load_string(text, name);
  for (const std::string& o : overrides) {
    doc.apply_override(o);
  }
  ScenarioLoad out;
  Scenario& sc = out.scenario;
  sc.source_file = name;
  sc.digest = fnv1a_hex(doc.resolved_text());
  sc.state_digest = fnv1a_hex(doc.resolved_text_without(
      {"simulation.duration", "output.checkpoint_every", "output.checkpoint_keep"}));
  const YamlValue root = doc.root();
  root.expect_map({"simulation", "materials", "interactions", "templates", "particles",
                   "geometries", "factories", "specimens", "output"});
  parse_simulation(root["simulation"], sc);
  parse_materials(root["materials"], sc);
  if (auto v = root.optional("interactions")) {
    parse_interactions(*v, sc, out.warnings);
  }
  if (auto v = root.optional("templates")) {
    parse_templates(*v, sc);
  }
  if (auto v = root.optional("particles")) {
    std::unordered_set<std::int64_t> seen;
    if (v->is_sequence()) {
      for (const YamlValue& p : v->items()) {
        parse_particle_source(p, sc, seen);
      }
    } else {
      parse_particle_source(*v, sc, seen);
    }
  }
  if (auto v = root.optional("geometries")) {
    parse_geometries(*v, sc);
  }
  if (auto v = root.optional("factories")) {
    parse_factories(*v, sc);
  }
  if (auto v = root.optional("specimens")) {
    parse_specimens(*v, sc);
  }
  if (auto v = root.optional("output")) {
    parse_output(*v, sc);
  }
  sc.locations = doc.locations();
  require_valid(sc);
  return out;
}

ScenarioLoad load_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file);
  if (!in) {
    throw InputError(SourceLocation{file, 0, 0}, "", "cannot open the scenario file");
  }
  std::stringstream text;
  text << in.rdbuf();
  return load_scenario_text(text.str(), file, overrides);
}

}  // namespace clod
