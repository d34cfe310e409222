#include "study/calibrate/calibrate.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "io/provenance.hpp"
#include "io/results.hpp"
#include "study/calibrate/calibrate_runs.hpp"
#include "study/sweep/sweep_state.hpp"

namespace clod::study {

namespace fs = std::filesystem;

int run_calibration(const CalibrateOptions& o) {
  const CalibrationPlan plan = load_calibration_plan(o.plan);
  const std::string dir =
      o.out.empty() ? (fs::path("results") / ("calibrate-" + plan.name)).string() : o.out;
  fs::create_directories(dir);
  Evaluator ev(plan, o, dir);
  nlohmann::ordered_json j;
  add_provenance(j, o.command_line);
  j["plan"] = plan_json(plan);
  nlohmann::ordered_json result;
  bool ok = false;
  std::string failure;
  try {
    ok = plan.method == CalibrationMethod::response_surface
             ? solve_response_surface(plan, ev, result)
             : solve_one_parameter(plan, ev, result);
  } catch (const std::runtime_error& e) {
    failure = e.what();
    result["status"] = "failed";
    result["message"] = failure;
  }
  for (auto& [k, v] : result.items()) {
    j[k] = v;
  }
  j["runs"] = nlohmann::ordered_json::array();
  for (const PointResult& r : ev.history()) {
    j["runs"].push_back(point_json(plan, r));
  }
  j["finished"] = utc_now();
  write_calibration_csv(plan, ev);
  std::vector<double> estimate;
  if (result.contains("estimate")) {
    estimate = result["estimate"].get<std::vector<double>>();
  }
  write_calibration_figure(plan, ev, estimate);
  write_json_file(fs::path(dir) / "calibration.json", j);
  const std::string message = result.value("message", "");
  if (!o.quiet || !ok) {
    std::fprintf(ok ? stdout : stderr, "calibrate: %s: %s\n", result.value("status", "").c_str(),
                 message.c_str());
  }
  if (ok) {
    std::printf("calibrate: %zu points, %s\n", ev.history().size(),
                (fs::path(dir) / "calibration.json").string().c_str());
  }
  return ok ? 0 : 1;
}

}  // namespace clod::study
