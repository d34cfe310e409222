#include "io/scenario_yaml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "io/body_yaml.hpp"
#include "io/geometry_yaml.hpp"
#include "io/yaml_reader.hpp"
#include "model/validate.hpp"

namespace clod {
namespace {

/// `simulation:`. In the model a time step, skin or max_speed of 0 means "derived"; a file that
/// names the key gives a value, so 0 is wrong there (the other ranges are model/validate's).
void parse_simulation(const YamlValue& v, Scenario& sc) {
  v.expect_map({"duration", "time_step", "gravity", "seed", "skin", "max_speed", "parallel_min",
                "allow_unstable_time_step", "overlap_warning", "sphere_orientation",
                "stop_when_quiet"});
  SimulationSpec& s = sc.simulation;
  s.allow_unstable_time_step = v.get_bool("allow_unstable_time_step", false);
  s.overlap_warning = v.get_double("overlap_warning", s.overlap_warning);
  s.sphere_orientation = v.get_bool("sphere_orientation", s.sphere_orientation);
  s.duration = v["duration"].as_double();
  if (auto ts = v.optional("time_step"); ts && ts->is_map()) {
    ts->expect_map({"rayleigh_fraction"});
    s.rayleigh_fraction = (*ts)["rayleigh_fraction"].as_double();
  } else {
    s.time_step = given_nonzero(v, "time_step", "must be > 0 (s), or {rayleigh_fraction: f}");
  }
  s.gravity = v.get_vec3("gravity", s.gravity);
  if (auto seed = v.optional("seed")) {
    const std::int64_t n = seed->as_int();
    if (n < 0) {
      seed->fail("must be >= 0");  // the seed is unsigned
    }
    s.seed = static_cast<std::uint64_t>(n);
  }
  s.skin = given_nonzero(v, "skin", "must be > 0 (m)");
  if (auto pm = v.optional("parallel_min")) {
    s.parallel_min = pm->as_int();
  }
  s.max_speed = given_nonzero(v, "max_speed", "must be > 0 (m/s)");
  if (auto q = v.optional("stop_when_quiet")) {
    q->expect_map({"after", "quiet_for", "speed"});
    QuietStop& stop = s.stop_when_quiet;
    stop.on = true;
    stop.after = (*q)["after"].as_double();
    stop.quiet_for = q->get_double("quiet_for", stop.quiet_for);
    stop.speed =
        given_nonzero(*q, "speed", "must be > 0 (m/s); leave it out to watch the bonds alone");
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
      spec.shear_modulus = spec.youngs_modulus / (2.0 * (1.0 + spec.poisson));
    } else {
      spec.shear_modulus = g->as_double();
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
  spec.normal_stiffness = b["normal_stiffness"].as_double();
  spec.shear_stiffness = b["shear_stiffness"].as_double();
  spec.critical_normal_stress = b["critical_normal_stress"].as_double();
  spec.critical_shear_stress = b["critical_shear_stress"].as_double();
  if (b.has("radius") && b.has("radius_scale")) {
    b["radius_scale"].fail("give either radius (m) or radius_scale, not both");
  }
  // A radius of 0 is "derived from the spheres" (the other ranges are model/validate's).
  spec.radius = given_nonzero(b, "radius", "must be > 0 (m)");
  spec.radius_scale = b.get_double("radius_scale", spec.radius_scale);
  spec.contact_radius = given_nonzero(b, "contact_radius", "must be > 0 (m)");
  if (auto f = b.optional("form_at")) {
    spec.form_at = f->as_double();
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
  } else if (spec.cohesion == CohesionModel::jkr) {
    c.fail("the jkr model needs surface_energy (J/m^2)");
  }
}

/// `normal_model: hertz | eepa` and `eepa: {plasticity_ratio: L, ...}` (docs/contact-models.md);
/// the ranges are model/validate.cpp's, by key path, so that a scenario built in C++ has them too.
void parse_normal_model(const YamlValue& row, InteractionSpec& spec) {
  if (auto m = row.optional("normal_model")) {
    const std::string s = m->as_string();
    if (s == "hertz") {
      spec.normal_model = NormalModel::hertz;
    } else if (s == "eepa") {
      spec.normal_model = NormalModel::eepa;
    } else {
      const std::string near = nearest_key(s, {"hertz", "eepa"});
      m->fail(fmt::format("unknown normal model '{}' (known: hertz, eepa){}", s,
                          near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
    }
  }
  auto e = row.optional("eepa");
  if (!e) {
    if (spec.normal_model == NormalModel::eepa) {
      row.fail("normal_model: eepa needs an `eepa: {plasticity_ratio: ...}` block");
    }
    return;
  }
  if (spec.normal_model != NormalModel::eepa) {
    e->fail("an `eepa` block needs normal_model: eepa");
  }
  e->expect_map({"plasticity_ratio", "slope_exponent", "pull_off_force", "surface_energy",
                 "adhesion_exponent", "tangential_stiffness_multiplier"});
  EepaSpec& q = spec.eepa;
  q.plasticity_ratio = (*e)["plasticity_ratio"].as_double();
  q.slope_exponent = e->get_double("slope_exponent", q.slope_exponent);
  q.pull_off_force = e->get_double("pull_off_force", q.pull_off_force);
  q.surface_energy = e->get_double("surface_energy", q.surface_energy);
  q.adhesion_exponent = e->get_double("adhesion_exponent", q.adhesion_exponent);
  q.tangential_stiffness_multiplier =
      e->get_double("tangential_stiffness_multiplier", q.tangential_stiffness_multiplier);
}

void parse_interactions(const YamlValue& v, Scenario& sc, std::vector<std::string>& warnings) {
  for (const YamlValue& row : v.items()) {
    row.expect_map({"pair", "restitution", "friction", "rolling_friction", "rolling_model",
                    "rolling_damping", "clamp_tension", "rolling_limiter", "cohesion", "bond",
                    "normal_model", "eepa"});
    InteractionSpec spec;
    spec.where = row.where();
    auto pair = row["pair"];
    const auto names = pair.items();
    if (names.size() != 2) {
      pair.fail("expected two material names, e.g. [soil, steel]");
    }
    spec.material_a = material_index(sc, names[0]);
    spec.material_b = material_index(sc, names[1]);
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
    spec.rolling_damping = row.get_double("rolling_damping", spec.rolling_damping);
    if (auto c = row.optional("cohesion")) {
      parse_cohesion(*c, spec);
    }
    parse_normal_model(row, spec);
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
    for (const YamlValue& s : spheres.items()) {
      s.expect_map({"center", "radius"});
      SphereSpec sp;
      sp.center = s.get_vec3("center", Vec3{});
      sp.radius = s["radius"].as_double();
      spec.spheres.push_back(sp);
    }
    sc.templates.push_back(spec);
  }
}

void parse_output(const YamlValue& v, Scenario& sc) {
  v.expect_map(
      {"timeseries_every", "vtk_every", "checkpoint_every", "checkpoint_keep", "final_checkpoint"});
  OutputSpec& o = sc.output;
  o.final_checkpoint = v.get_bool("final_checkpoint", false);
  o.timeseries_every = v.get_double("timeseries_every", o.timeseries_every);
  o.vtk_every = v.get_double("vtk_every", o.vtk_every);
  o.checkpoint_every = v.get_double("checkpoint_every", o.checkpoint_every);
  if (auto k = v.optional("checkpoint_keep")) {
    o.checkpoint_keep = clamped_int(*k, 1, 1000);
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
      {"simulation.duration", "simulation.stop_when_quiet", "output.checkpoint_every",
       "output.checkpoint_keep", "output.final_checkpoint"}));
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
  // The sections below build on these values (a particle file's bonds on the templates' spheres,
  // a specimen on its template's radius): their ranges are checked first.
  sc.locations = doc.locations();
  require_valid_values(sc);
  if (auto v = root.optional("particles")) {
    parse_particles(*v, sc);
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
