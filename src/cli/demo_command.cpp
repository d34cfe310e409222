// `clod demo [--out DIR] [--particles N] [--duration S]`: the embedded default study.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "study/demo.hpp"

namespace clod::cli {

void add_demo_command(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string out = "results/demo";
    DemoOptions demo;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("demo", "Run the embedded default (minutes on 2 cores)");
  cmd->add_option("--out", args->out, "Results folder")->capture_default_str();
  cmd->add_option("--particles", args->demo.particles, "Number of spheres")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--duration", args->demo.duration, "Simulated time (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->callback([args, &ctx] {
    std::fprintf(
        stderr,
        "clod demo: %d soil spheres (r = 2 mm) poured into the study's 300 x 50 x 100 mm bin\n",
        args->demo.particles);
    ctx.exit_code = run_and_report(demo_scenario(args->demo), {}, args->out, args->quiet,
                                   "clod demo --out " + args->out);
    if (ctx.exit_code == 0) {
      std::printf("results:    %s/ (run.json, timeseries.csv, summary.json, final.csv)\n",
                  args->out.c_str());
      std::printf("ParaView:   paraview %s/vtk/particles.pvd  (and %s/vtk/bin.pvd for the bin)\n",
                  args->out.c_str(), args->out.c_str());
    }
  });
}

}  // namespace clod::cli
