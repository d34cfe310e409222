// `clod run SCENARIO.yaml [--out DIR] [--set KEY=VALUE ...] [--threads N] [--quiet]`
#include <fmt/format.h>
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "engine/simulation.hpp"
#include "io/run_driver.hpp"
#include "io/scenario_yaml.hpp"

namespace clod::cli {

void add_run_command(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string scenario, out, restart, resume;
    std::vector<std::string> overrides;
    int threads = 0;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario file and write a results folder");
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "Results folder (default: results/<scenario name>)");
  cmd->add_option("--set", args->overrides,
                  "Override a scenario key, e.g. simulation.duration=0.02")
      ->take_all();
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--restart", args->restart,
                  "Continue from a checkpoint file of this scenario (docs/checkpoints.md)");
  cmd->add_option("--resume", args->resume,
                  "Continue a results folder from its newest valid checkpoint")
      ->excludes("--restart");
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->callback([args, &ctx] {
    if (args->threads > 0) {
      omp_set_num_threads(args->threads);
    }
    const ScenarioLoad load = load_scenario(args->scenario, args->overrides);
    // A resumed folder is its own output; a restart from a file writes into the folder the
    // checkpoint belongs to unless --out says otherwise.
    std::string out_given = args->out;
    if (!args->resume.empty()) {
      if (!out_given.empty() &&
          std::filesystem::path(out_given) != std::filesystem::path(args->resume)) {
        throw InputError(SourceLocation{}, "--out",
                         "--resume continues its own folder; leave --out out");
      }
      out_given = args->resume;
    } else if (!args->restart.empty() && out_given.empty()) {
      out_given = std::filesystem::path(args->restart).parent_path().parent_path().string();
    }
    const std::string out =
        out_given.empty()
            ? (std::filesystem::path("results") / std::filesystem::path(args->scenario).stem())
                  .string()
            : out_given;
    ctx.exit_code = run_and_report(
        load.scenario, load.warnings, out, args->quiet,
        command_line_of("run", args->scenario, args->overrides, out, args->threads, args->quiet),
        RestartChoice{args->restart, args->resume});
  });
}

}  // namespace clod::cli
