#include "study/experiment/experiment.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/provenance.hpp"
#include "io/results.hpp"
#include "study/experiment/experiment_context.hpp"

namespace clod::study {
namespace fs = std::filesystem;

StageOptions Context::stage(const std::string& label, bool last) const {
  StageOptions s;
  s.label = label;
  s.quiet = options.quiet;
  s.command_line = options.command_line;
  s.overrides = model_overrides;
  if (last) {
    s.overrides.insert(s.overrides.end(), run_overrides.begin(), run_overrides.end());
  }
  return s;
}

void Context::figure(const std::string& key, double value, const std::string& unit,
                     const std::string& what) {
  headline.push_back({key, value, unit, what});
}

void Context::warn(const std::string& message) {
  if (!options.quiet) {
    std::fprintf(stderr, "clod: warning: %s\n", message.c_str());
  }
  warnings.push_back(message);
}

void Context::prepared(const std::string& key, const StageResult& stage) {
  json[key] = {{"folder", stage.dir},
               {"digest", stage.digest},
               {"reused", stage.cached},
               {"wall_seconds", stage.wall_seconds},
               {"figures", stage.measures}};
}

void copy_results(const std::string& from, const std::string& to) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    if (e.is_regular_file() && e.path().filename() != "stage.json") {
      fs::copy_file(e.path(), fs::path(to) / e.path().filename(),
                    fs::copy_options::overwrite_existing);
    }
  }
}

namespace {

std::vector<ExperimentDef> make_registry() {
  std::vector<ExperimentDef> all = soil_experiments();
  for (ExperimentDef& d : straw_experiments()) {
    all.push_back(std::move(d));
  }
  for (ExperimentDef& d : calibration_experiments()) {
    all.push_back(std::move(d));
  }
  all.push_back(compress_experiment());
  all.push_back(shear_experiment());
  return all;
}

/// Made once: the traits are looked up per case and per summary row.
const std::vector<ExperimentDef>& registry() {
  static const std::vector<ExperimentDef> all = make_registry();
  return all;
}

const ExperimentDef& find(const std::vector<ExperimentDef>& all, const std::string& name) {
  std::vector<std::string> names;
  for (const ExperimentDef& d : all) {
    if (d.name == name) {
      return d;
    }
    names.push_back(d.name);
  }
  throw InputError(
      SourceLocation{"command line", 0, 0}, "experiment",
      fmt::format("unknown experiment '{}' (one of: {})", name, fmt::join(names, ", ")));
}

bool seeding(const std::string& name) { return experiment_traits(name).takes_speed; }

/// Scenario sections an override may name; the model's go to every stage.
bool model_section(const std::string& key) {
  return key.rfind("materials.", 0) == 0 || key.rfind("interactions.", 0) == 0 ||
         key.rfind("templates.", 0) == 0;
}
bool scenario_section(const std::string& key) {
  for (const char* s :
       {"simulation.", "output.", "geometries.", "factories.", "particles.", "specimens."}) {
    if (key.rfind(s, 0) == 0) {
      return true;
    }
  }
  return model_section(key);
}

}  // namespace

std::vector<std::string> experiment_names() {
  std::vector<std::string> n;
  for (const ExperimentDef& d : registry()) {
    n.push_back(d.name);
  }
  return n;
}

std::vector<ParamDef> experiment_keys(const std::string& name) {
  const auto& all = registry();
  ExperimentOptions o;
  o.name = name;
  o.speed_kmh = seeding(name) ? 5.0 : 0.0;
  return find(all, name).keys(o);
}

const ExperimentTraits& experiment_traits(const std::string& name) {
  static const ExperimentTraits none;
  for (const ExperimentDef& d : registry()) {
    if (d.name == name) {
      return d.traits;
    }
  }
  return none;
}

std::string preparing_experiment(Prepared p) {
  switch (p) {
    case Prepared::soil_bed:
      return "soil-bin";
    case Prepared::straw_tube:
      return "straw-tube";
    case Prepared::nothing:
      break;
  }
  return {};
}

double estimated_wall(const ExperimentOptions& o) {
  const ExperimentTraits& t = experiment_traits(o.name);
  return t.takes_speed && o.speed_kmh > 0.0 ? t.wall_seconds * 5.0 / o.speed_kmh : t.wall_seconds;
}

bool uses_disk(const std::string& name) { return experiment_traits(name).takes_disk; }

namespace {

/// The case's name; `plain_magnification`: the plain disk at the default magnification keeps its
/// "_1000x" (the names before the plain disk lost it).
std::string case_name_of(const ExperimentOptions& o, bool plain_magnification) {
  std::string s;
  s.append(o.name);
  const bool cut = uses_disk(o.name);
  if (cut) {
    if (!o.disk.stl.empty()) {
      s.append("_").append(fs::path(o.disk.stl).stem().string());
    } else if (is_plain_default(o.disk) && !plain_magnification) {
      s += "_" + o.disk.profile;
    } else {
      s += fmt::format("_{}_{:g}x", fs::path(o.disk.profile).stem().string(), o.disk.magnification);
    }
  }
  if (seeding(o.name)) {
    s += fmt::format("_{:g}kmh", o.speed_kmh);
  }
  s.append(fmt::format("_r{}", o.replicate));
  return s;
}

}  // namespace

bool is_plain_default(const DiskChoice& d) {
  // The plain rim has no teeth to magnify; another magnification still makes another mesh (the
  // rim's copies are counted along it), so only the default one goes unnamed.
  return d.stl.empty() && d.profile == "original" && d.magnification == kDefaultMagnification;
}

std::string case_name(const ExperimentOptions& o) { return case_name_of(o, false); }

std::string legacy_case_name(const ExperimentOptions& o) { return case_name_of(o, true); }

namespace {

/// The checks of the options and the `--set` overrides that need no file: the keys get their
/// values and the context its overrides. Throws InputError.
void parse_options(const ExperimentOptions& o, Params& keys, Context& c) {
  if (o.replicate < 1) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--replicate", "must be >= 1");
  }
  if (seeding(o.name) && o.speed_kmh < 0) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--speed", "must be > 0 (km/h)");
  }
  if (seeding(o.name)) {
    keys.set_default("travel_speed", o.speed_kmh / 3.6);
  }
  for (const std::string& s : o.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(SourceLocation{"command line", 0, 0}, "--set",
                       fmt::format("expected KEY=VALUE, got '{}'", s));
    }
    const std::string key = s.substr(0, eq), value = s.substr(eq + 1);
    if (keys.set(key, value)) {
      continue;
    }
    if (scenario_section(key)) {
      (model_section(key) ? c.model_overrides : c.run_overrides).push_back(s);
      continue;
    }
    const std::string near = keys.nearest(key);
    throw InputError(
        SourceLocation{"command line", 0, 0}, "--set " + key,
        fmt::format("{} has no such key{} (its keys: clod experiment {} --keys; "
                    "scenario keys start with a section, e.g. simulation.)",
                    o.name, near.empty() ? "" : "; did you mean '" + near + "'?", o.name));
  }
  if (seeding(o.name) && o.speed_kmh == 0.0 && !keys.given("travel_speed")) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--speed",
                     "a seeding experiment needs --speed 1|3|5 (km/h) or --set travel_speed=...");
  }
}

Context make_context(const ExperimentOptions& o, Params& keys) {
  return Context{o,
                 keys,
                 o.out.empty() ? (fs::path("results") / case_name(o)).string() : o.out,
                 o.cache.empty() ? "results/cache" : o.cache,
                 {},
                 {},
                 {},
                 {},
                 {}};
}

}  // namespace

void check_experiment(const ExperimentOptions& o) {
  const auto& all = registry();
  const ExperimentDef& def = find(all, o.name);
  Params keys(o.name, def.keys(o));
  Context c = make_context(o, keys);
  parse_options(o, keys, c);
  def.check(c);
}

ExperimentOutcome run_experiment(const ExperimentOptions& o) {
  const double start = omp_get_wtime();
  const auto& all = registry();
  const ExperimentDef& def = find(all, o.name);
  Params keys(o.name, def.keys(o));
  Context c = make_context(o, keys);
  parse_options(o, keys, c);
  if (fs::exists(fs::path(c.out) / "experiment.json")) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--out",
                     fmt::format("'{}' holds a finished experiment already; remove it or choose "
                                 "another folder",
                                 c.out));
  }
  def.check(c);
  def.run(c);

  nlohmann::ordered_json j;
  j["experiment"] = o.name;
  add_provenance(j, o.command_line);
  if (uses_disk(o.name)) {
    j["design"] = {{"profile", o.disk.stl.empty() ? o.disk.profile : ""},
                   {"magnification", o.disk.stl.empty() ? o.disk.magnification : 0.0},
                   {"opener_file", o.disk.stl}};
  }
  j["speed_kmh"] = seeding(o.name) ? nlohmann::ordered_json(o.speed_kmh) : nullptr;
  j["replicate"] = o.replicate;
  j["seed"] = c.seed();
  j["threads"] = omp_get_max_threads();
  nlohmann::ordered_json h = nlohmann::ordered_json::object();
  for (const Figure& f : c.headline) {
    h[f.key] = {{"value", f.value}, {"unit", f.unit}, {"what", f.what}};
  }
  j["headline"] = h;
  for (auto& [k, v] : c.json.items()) {
    j[k] = v;
  }
  j["warnings"] = c.warnings;
  j["keys"] = keys.values();
  j["overrides"] = o.sets;
  ExperimentOutcome out;
  out.out = c.out;
  out.headline = c.headline;
  out.wall_seconds = omp_get_wtime() - start;
  j["wall_seconds"] = out.wall_seconds;
  j["finished"] = utc_now();
  const std::string path = (fs::path(c.out) / "experiment.json").string();
  {
    std::ofstream f(path + ".tmp");
    f << j.dump(2) << "\n";
  }
  fs::rename(path + ".tmp", path);
  return out;
}

}  // namespace clod::study
