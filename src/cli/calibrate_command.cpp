// `clod calibrate PLAN.yaml [--out DIR] [--cache DIR] [--jobs N] [--threads T] [--quiet]`
// (docs/calibration.md).
#include <memory>

#include "cli/commands.hpp"
#include "study/calibrate/calibrate.hpp"

namespace clod::cli {

void add_calibrate_command(CLI::App& app, CommandContext& ctx) {
  auto o = std::make_shared<study::CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Fits parameters to measured targets (bisection, brent, response surface)");
  cmd->add_option("plan", o->plan, "The plan file (examples/calibration/)")->required();
  cmd->add_option("--out", o->out, "Calibration folder (default: results/calibrate-<name>)");
  cmd->add_option("--cache", o->cache, "Prepared beds (default: DIR/cache)");
  cmd->add_option("--jobs,-j", o->jobs, "Runs at once (default: 1, on every core)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--threads", o->threads, "OpenMP threads per run (default: cores / jobs)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--quiet", o->quiet, "No progress output");
  cmd->callback([o, &ctx] {
    o->command_line = "clod calibrate " + o->plan;
    ctx.exit_code = study::run_calibration(*o);
  });
}

}  // namespace clod::cli
