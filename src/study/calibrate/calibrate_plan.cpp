// Reading a calibration plan (docs/calibration.md, "The plan file").
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "io/yaml_reader.hpp"
#include "study/calibrate/calibrate_plan.hpp"
#include "study/experiment/experiment.hpp"

namespace clod::study {

namespace fs = std::filesystem;

namespace {

CalibrationMethod read_method(const YamlValue& v) {
  const std::string m = v.as_string();
  if (m == "bisection") {
    return CalibrationMethod::bisection;
  }
  if (m == "brent") {
    return CalibrationMethod::brent;
  }
  if (m == "response-surface") {
    return CalibrationMethod::response_surface;
  }
  v.fail(fmt::format("unknown method '{}' (bisection, brent or response-surface)", m));
}

std::vector<std::string> read_sets(const YamlValue& v) {
  std::vector<std::string> out;
  for (const auto& [key, value] : v.entries()) {
    if (!value.is_scalar()) {
      value.fail("expected a value (write nested keys with dots: a.b.c: value)");
    }
    out.push_back(key + "=" + value.node().Scalar());
  }
  return out;
}

/// `clod experiment`'s own checks of a run at the parameters' given values; an error is
/// reported at `where`, one about an unknown key at `key_where` when given.
void check_run(const CalibrationPlan& plan, const std::vector<std::string>& extra,
               const YamlValue& where, const YamlValue* key_where = nullptr) {
  ExperimentOptions o;
  o.name = plan.experiment;
  o.sets = plan.sets;
  o.sets.insert(o.sets.end(), extra.begin(), extra.end());
  o.quiet = true;
  try {
    check_experiment(o);
  } catch (const InputError& e) {
    if (key_where != nullptr && e.message().find("no such key") != std::string::npos) {
      key_where->fail(e.message());
    }
    where.fail(fmt::format("{}{}", e.key().empty() ? "" : e.key() + ": ", e.message()));
  }
}

void read_targets(const YamlValue& list, CalibrationPlan& plan) {
  for (const YamlValue& t : list.items()) {
    t.expect_map({"response", "value", "weight", "tolerance"});
    CalibrationTarget c;
    c.response = t["response"].as_string();
    c.value = t["value"].as_double();
    c.weight = t.get_double("weight", 1.0);
    c.tolerance = t.get_double("tolerance", 0.02 * std::abs(c.value));
    if (!(c.weight > 0)) {
      t["weight"].fail("must be > 0");
    }
    if (!(c.tolerance >= 0)) {
      t["tolerance"].fail("must be >= 0");
    }
    plan.targets.push_back(c);
  }
  if (plan.targets.empty()) {
    list.fail("give at least one target");
  }
}

void read_parameters(const YamlValue& list, CalibrationPlan& plan) {
  for (const YamlValue& v : list.items()) {
    v.expect_map({"key", "min", "max"});
    CalibrationParameter p;
    p.key = v["key"].as_string();
    p.min = v["min"].as_double();
    p.max = v["max"].as_double();
    if (!(p.max > p.min)) {
      v["max"].fail(fmt::format("must be greater than min ({:g})", p.min));
    }
    for (const CalibrationParameter& q : plan.parameters) {
      if (q.key == p.key) {
        v["key"].fail("is given twice");
      }
    }
    const YamlValue key = v["key"];
    check_run(plan, {fmt::format("{}={:.17g}", p.key, p.min)}, v["min"], &key);
    check_run(plan, {fmt::format("{}={:.17g}", p.key, p.max)}, v["max"]);
    plan.parameters.push_back(p);
  }
  if (plan.parameters.empty()) {
    list.fail("give at least one parameter");
  }
}

void read_options(const YamlValue& root, CalibrationPlan& plan) {
  plan.max_evaluations =
      static_cast<int>(root.has("max_evaluations") ? root["max_evaluations"].as_int() : 20);
  if (plan.max_evaluations < 3 || plan.max_evaluations > 1000) {
    root["max_evaluations"].fail("expected 3 to 1000");
  }
  plan.parameter_tolerance = root.get_double("parameter_tolerance", 0.0);
  plan.screening = root.get_bool("screening", true);
  plan.significance = root.get_double("significance", 0.1);
  if (!(plan.significance > 0 && plan.significance < 1)) {
    root["significance"].fail("expected a probability in (0, 1)");
  }
  plan.steepest_steps =
      static_cast<int>(root.has("steepest_steps") ? root["steepest_steps"].as_int() : 4);
  if (plan.steepest_steps < 1 || plan.steepest_steps > 50) {
    root["steepest_steps"].fail("expected 1 to 50");
  }
  plan.centre_points =
      static_cast<int>(root.has("centre_points") ? root["centre_points"].as_int() : 0);
  if (plan.centre_points < 0 || plan.centre_points > 20) {
    root["centre_points"].fail("expected 0 (the published number) to 20");
  }
  plan.confirmation_replicates = static_cast<int>(
      root.has("confirmation_replicates") ? root["confirmation_replicates"].as_int() : 3);
  if (plan.confirmation_replicates < 1 || plan.confirmation_replicates > 100) {
    root["confirmation_replicates"].fail("expected 1 to 100");
  }
}

}  // namespace

CalibrationPlan load_calibration_plan(const std::string& file) {
  if (!fs::is_regular_file(file)) {
    throw InputError(SourceLocation{file, 0, 0}, "", "no such plan file");
  }
  const YamlDocument doc = YamlDocument::load_file(file);
  const YamlValue root = doc.root();
  root.expect_map({"name", "experiment", "set", "replicates", "method", "targets", "parameters",
                   "max_evaluations", "parameter_tolerance", "screening", "significance",
                   "steepest_steps", "centre_points", "confirmation_replicates"});
  CalibrationPlan plan;
  plan.file = file;
  plan.name = root.get_string("name", fs::path(file).stem().string());
  plan.experiment = root["experiment"].as_string();
  const auto known = experiment_names();
  if (std::find(known.begin(), known.end(), plan.experiment) == known.end()) {
    root["experiment"].fail(
        fmt::format("no experiment '{}' (one of: {})", plan.experiment, fmt::join(known, ", ")));
  }
  if (uses_disk(plan.experiment)) {
    root["experiment"].fail(
        "calibrate the soil or the straw with their calibration experiments "
        "(drop, incline, repose, cone, soil-bin, straw-tube), not a cut");
  }
  if (root.has("set")) {
    plan.sets = read_sets(root["set"]);
    check_run(plan, {}, root["set"]);
  }
  plan.replicates = static_cast<int>(root.has("replicates") ? root["replicates"].as_int() : 1);
  if (plan.replicates < 1 || plan.replicates > 100) {
    root["replicates"].fail("expected 1 to 100");
  }
  plan.method = read_method(root["method"]);
  read_targets(root["targets"], plan);
  read_parameters(root["parameters"], plan);
  read_options(root, plan);
  if (plan.method != CalibrationMethod::response_surface) {
    if (plan.parameters.size() != 1 || plan.targets.size() != 1) {
      root["method"].fail(
          "bisection and brent fit one parameter to one target: use "
          "response-surface for more");
    }
  }
  return plan;
}

}  // namespace clod::study
