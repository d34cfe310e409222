#include "study/sweep/sweep_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "io/yaml_reader.hpp"

namespace clod::study {

namespace fs = std::filesystem;

namespace {

struct Design {
  std::string label;
  DiskChoice disk;
};

bool compares_designs(const std::string& experiment) { return uses_disk(experiment); }

bool is_seeding(const std::string& experiment) { return experiment_traits(experiment).takes_speed; }

/// A path of the study file, relative to the study file's folder.
std::string beside(const std::string& study, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() ? path : (fs::path(study).parent_path() / p).lexically_normal().string();
}

std::string file_bytes_digest(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return f ? fnv1a_hex(s.str()) : "missing";
}

/// A `set:` map as KEY=VALUE strings, values in YAML (flow style for lists).
std::vector<std::string> read_sets(const YamlValue& v) {
  std::vector<std::string> out;
  for (const auto& [key, value] : v.entries()) {
    if (value.is_map()) {
      value.fail("expected a value or a list (write nested keys with dots: a.b.c: value)");
    }
    if (value.is_scalar()) {
      out.push_back(key + "=" + value.node().Scalar());
      continue;
    }
    YAML::Emitter e;
    e << YAML::Flow << value.node();
    out.push_back(key + "=" + e.c_str());
  }
  return out;
}

std::vector<double> numbers(const YamlValue& v) {
  std::vector<double> out;
  if (v.is_sequence()) {
    for (const YamlValue& x : v.items()) {
      out.push_back(x.as_double());
    }
  } else {
    out.push_back(v.as_double());
  }
  if (out.empty()) {
    v.fail("expected at least one value");
  }
  return out;
}

/// `replicates: N` (1..N) or a list of replicate numbers.
std::vector<int> replicates(const YamlValue& v) {
  std::vector<int> out;
  if (v.is_sequence()) {
    for (const YamlValue& x : v.items()) {
      out.push_back(static_cast<int>(x.as_int()));
    }
  } else {
    const std::int64_t n = v.as_int();
    if (n < 1 || n > 1000) {
      v.fail("expected a number of replicates from 1 to 1000, or a list of replicate numbers");
    }
    for (int k = 1; k <= n; ++k) {
      out.push_back(k);
    }
  }
  for (const int k : out) {
    if (k < 1) {
      v.fail("replicate numbers start at 1");
    }
  }
  return out;
}

std::vector<Design> read_design(const std::string& study, const YamlValue& v) {
  if (v.is_scalar()) {
    return {{v.as_string(), DiskChoice{v.as_string(), 1000.0, {}}}};
  }
  v.expect_map({"profile", "magnification", "opener", "label"});
  if (v.has("opener")) {
    if (v.has("profile") || v.has("magnification")) {
      v.fail("an opener file replaces profile and magnification: give one or the other");
    }
    const std::string stl = beside(study, v["opener"].as_string());
    const std::string label = v.get_string("label", fs::path(stl).stem().string());
    return {{label, DiskChoice{"original", 1000.0, stl}}};
  }
  std::string profile = v["profile"].as_string();
  if (profile.size() > 4 && profile.substr(profile.size() - 4) == ".csv") {
    profile = beside(study, profile);
  }
  if (profile == "original" && !v.has("magnification")) {
    return {{v.get_string("label", "original"), DiskChoice{profile, 1000.0, {}}}};
  }
  if (!v.has("magnification")) {
    v.fail(fmt::format("profile '{}' needs a magnification (or a list of them)", profile));
  }
  std::vector<Design> out;
  const std::string stem = fs::path(profile).stem().string();
  for (const double m : numbers(v["magnification"])) {
    if (!(m > 0.0)) {
      v["magnification"].fail("must be > 0");
    }
    out.push_back({v.has("label") ? v.get_string("label", "") + fmt::format("-{:g}x", m)
                                  : fmt::format("{}-{:g}x", stem, m),
                   DiskChoice{profile, m, {}}});
  }
  return out;
}

std::string case_digest(const SweepCase& c) {
  const ExperimentOptions& o = c.options;
  std::string text =
      fmt::format("experiment={}\nspeed={:.17g}\nreplicate={}\n", o.name, o.speed_kmh, o.replicate);
  if (compares_designs(o.name)) {
    text +=
        fmt::format("profile={}\nmagnification={:.17g}\n", o.disk.profile, o.disk.magnification);
    if (fs::path(o.disk.profile).extension() == ".csv") {
      text += "profile_bytes=" + file_bytes_digest(o.disk.profile) + "\n";
    }
    if (!o.disk.stl.empty()) {
      text += "opener=" + o.disk.stl + " " + file_bytes_digest(o.disk.stl) + "\n";
    }
  }
  for (const std::string& s : o.sets) {
    text += "set " + s + "\n";
  }
  return fnv1a_hex(text);
}

/// Runs `clod experiment`'s own checks on a case; an error about an override is reported at
/// the override's line in the study file, any other at the experiment's entry.
void check_case(const SweepCase& c, const YamlValue& entry,
                const std::optional<YamlValue>& common) {
  try {
    check_experiment(c.options);
  } catch (const InputError& e) {
    const std::string prefix = "--set ";
    if (e.key().rfind(prefix, 0) == 0) {
      const std::string key = e.key().substr(prefix.size());
      if (entry.has("set") && entry["set"].has(key)) {
        entry["set"][key].fail(e.message());
      }
      if (common && common->has(key)) {
        (*common)[key].fail(e.message());
      }
    }
    entry.fail(fmt::format("{}{}", e.key().empty() ? "" : e.key() + ": ", e.message()));
  }
}

struct Defaults {
  std::vector<int> replicates{1};
  std::vector<double> speeds{1.0, 3.0, 5.0};
  std::vector<std::string> sets;
  std::optional<YamlValue> set_node;
  std::vector<Design> designs;
};

void expand_experiment(const YamlValue& entry, const Defaults& d, SweepPlan& plan) {
  entry.expect_map({"name", "set", "speeds", "replicates"});
  const std::string name = entry["name"].as_string();
  const auto known = experiment_names();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    entry["name"].fail(fmt::format("no experiment '{}' (clod experiment --help lists them)", name));
  }
  std::vector<std::string> sets = d.sets;
  if (entry.has("set")) {
    for (std::string& s : read_sets(entry["set"])) {
      sets.push_back(std::move(s));
    }
  }
  const std::vector<double> speeds =
      is_seeding(name) ? (entry.has("speeds") ? numbers(entry["speeds"]) : d.speeds)
                       : std::vector<double>{0.0};
  const std::vector<int> reps =
      entry.has("replicates") ? replicates(entry["replicates"]) : d.replicates;
  const std::vector<Design> designs =
      compares_designs(name) ? d.designs : std::vector<Design>{{"-", DiskChoice{}}};
  for (const double speed : speeds) {
    for (const Design& design : designs) {
      for (std::size_t r = 0; r < reps.size(); ++r) {
        SweepCase c;
        c.design = design.label;
        c.options.name = name;
        c.options.disk = design.disk;
        c.options.speed_kmh = speed;
        c.options.replicate = reps[r];
        c.options.sets = sets;
        c.options.quiet = true;
        c.name = case_name(c.options);
        c.digest = case_digest(c);
        c.line = entry.where().line;
        if (r == 0) {
          check_case(c, entry, d.set_node);  // the replicates differ only in their seed
        }
        plan.cases.push_back(std::move(c));
      }
    }
  }
}

/// `ranking: {EXPERIMENT: highest | lowest, ...}`: which end of each experiment's primary figure
/// ranks first.
std::map<std::string, bool> read_ranking(const YamlValue& v) {
  if (!v.is_map()) {
    v.fail("expected a map of experiment: highest | lowest");
  }
  std::map<std::string, bool> out;
  for (const auto& [name, order] : v.entries()) {
    const PrimaryFigure f = primary_figure(name);
    if (f.key.empty()) {
      const auto known = experiment_names();
      order.fail(std::find(known.begin(), known.end(), name) == known.end()
                     ? fmt::format("no experiment '{}' (clod experiment --help lists them)", name)
                     : fmt::format("{} compares no designs: there is nothing to rank", name));
    }
    const std::string word = order.is_scalar() ? order.as_string() : std::string();
    if (word != "highest" && word != "lowest") {
      order.fail(fmt::format("expected highest or lowest (which {} ranks first)", f.key));
    }
    out[name] = word == "highest";
  }
  return out;
}

}  // namespace

SweepCase make_sweep_case(const ExperimentOptions& options, const std::string& design) {
  SweepCase c;
  c.design = design;
  c.options = options;
  c.options.quiet = true;
  c.name = case_name(c.options);
  c.digest = case_digest(c);
  return c;
}

void finish_plan(SweepPlan& plan) {
  std::string all;
  for (const SweepCase& c : plan.cases) {
    all += c.name + " " + c.digest + "\n";
  }
  plan.digest = fnv1a_hex(all);
}

SweepPlan load_sweep_plan(const std::string& file) {
  if (!fs::is_regular_file(file)) {
    throw InputError(SourceLocation{file, 0, 0}, "", "no such study file");
  }
  const YamlDocument doc = YamlDocument::load_file(file);
  const YamlValue root = doc.root();
  root.expect_map({"name", "replicates", "speeds", "designs", "set", "experiments", "ranking"});
  SweepPlan plan;
  plan.file = file;
  plan.name = root.get_string("name", fs::path(file).stem().string());
  if (root.has("ranking")) {
    plan.highest_first = read_ranking(root["ranking"]);
  }
  Defaults d;
  if (root.has("replicates")) {
    d.replicates = replicates(root["replicates"]);
  }
  if (root.has("speeds")) {
    d.speeds = numbers(root["speeds"]);
  }
  if (root.has("set")) {
    d.set_node = root["set"];
    d.sets = read_sets(root["set"]);
  }
  if (root.has("designs")) {
    for (const YamlValue& v : root["designs"].items()) {
      for (Design& x : read_design(file, v)) {
        d.designs.push_back(std::move(x));
      }
    }
  } else {
    d.designs.push_back({"original", DiskChoice{}});
  }
  const std::vector<YamlValue> experiments = root["experiments"].items();
  if (experiments.empty()) {
    root["experiments"].fail("expected at least one experiment");
  }
  for (const YamlValue& e : experiments) {
    expand_experiment(e, d, plan);
  }
  std::vector<std::string> seen;
  for (const SweepCase& c : plan.cases) {
    if (std::find(seen.begin(), seen.end(), c.name) != seen.end()) {
      throw InputError(
          SourceLocation{file, c.line, 0}, "experiments",
          fmt::format("case {} is listed twice (a design, speed or replicate repeats)", c.name));
    }
    seen.push_back(c.name);
  }
  finish_plan(plan);
  return plan;
}

std::vector<SweepCase> shard_cases(const SweepPlan& plan, int shard_k, int shard_n) {
  std::vector<SweepCase> out;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard_n)) == shard_k) {
      out.push_back(plan.cases[i]);
    }
  }
  return out;
}

PrimaryFigure primary_figure(const std::string& experiment) {
  return experiment_traits(experiment).primary;
}

bool ranks_highest_first(const SweepPlan& plan, const std::string& experiment) {
  const auto it = plan.highest_first.find(experiment);
  return it != plan.highest_first.end() ? it->second : primary_figure(experiment).larger_is_better;
}

const char* rank_order_word(bool highest_first) { return highest_first ? "highest" : "lowest"; }

}  // namespace clod::study
