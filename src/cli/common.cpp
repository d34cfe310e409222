#include "cli/common.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cstdio>

#include "engine/simulation.hpp"
#include "io/run_driver.hpp"
#include "model/validate.hpp"

namespace clod::cli {

void print_warning(const std::string& message) {
  std::fprintf(stderr, "clod: warning: %s\n", message.c_str());
}

std::string command_line_of(const std::string& command, const std::string& scenario,
                            const std::vector<std::string>& overrides, const std::string& out,
                            int threads, bool quiet) {
  std::string s = "clod " + command + " " + scenario;
  for (const auto& o : overrides) {
    s += " --set " + o;
  }
  s += " --out " + out;
  if (threads > 0) {
    s += fmt::format(" --threads {}", threads);
  }
  if (quiet) {
    s += " --quiet";
  }
  return s;
}

int run_and_report(const Scenario& scenario, const std::vector<std::string>& warnings,
                   const std::string& out_dir, bool quiet, const std::string& command_line) {
  require_valid(scenario);  // a scenario built in C++ gets the checks of a file
  Simulation sim(scenario);
  for (const auto& w : warnings) {
    print_warning(w);
  }
  for (const auto& w : sim.warnings()) {
    print_warning(w);
  }
  const auto steps = static_cast<long long>(std::llround(scenario.simulation.duration / sim.dt()));
  if (!quiet) {
    std::fprintf(
        stderr,
        "clod: %zu bodies, %zu geometries, dt %.4g s (%.3f of Rayleigh), %lld steps, %d threads -> "
        "%s\n",
        sim.bodies().size(), scenario.geometries.size(), sim.dt(),
        sim.time_step_report().rayleigh > 0 ? sim.dt() / sim.time_step_report().rayleigh : 0.0,
        steps, omp_get_max_threads(), out_dir.c_str());
  }
  RunOptions opt;
  opt.out_dir = out_dir;
  opt.quiet = quiet;
  opt.command_line = command_line;
  const RunReport rep = run_to_end(sim, opt);
  // A factory that could not place all its particles says so, also with --quiet.
  for (const FactoryReport& f : sim.factory_reports()) {
    const std::string why = f.shortfall(sim.time());
    if (!why.empty()) {
      print_warning(why);
    }
  }
  if (!quiet) {
    std::fprintf(stderr, "clod: done, %lld steps in %.2f s (%.3g body-steps/s); results in %s\n",
                 static_cast<long long>(rep.steps), rep.wall_seconds, rep.body_steps_per_second,
                 out_dir.c_str());
  }
  return 0;
}

}  // namespace clod::cli
