#include "io/scenario_yaml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "io/body_yaml.hpp"
#include "io/geometry_yaml.hpp"
#include "io/yaml_reader.hpp"
#include "model/validate.hpp"

namespace clod {
namespace {

void parse_simulation(const YamlValue& v, Scenario& sc) {
  v.expect_map({"duration", "time_step", "gravity", "seed", "skin", "max_speed", "parallel_min",
                "allow_unstable_time_step", "overlap_warning"});
  sc.simulation.allow_unstable_time_step = v.get_bool("allow_unstable_time_step", false);
  sc.simulation.overlap_warning = v.get_double("overlap_warning", sc.simulation.overlap_warning);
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
  std::set<std::pair<int, int>> seen;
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

void parse_output(const YamlValue& v, Scenario& sc) {
  v.expect_map(
      {"timeseries_every", "vtk_every", "checkpoint_every", "checkpoint_keep", "final_checkpoint"});
  sc.output.final_checkpoint = v.get_bool("final_checkpoint", false);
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
  sc.state_digest =
      fnv1a_hex(doc.resolved_text_without({"simulation.duration", "output.checkpoint_every",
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
