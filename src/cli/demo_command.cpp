// `clod demo [--out DIR] [--threads N] [--quiet]`: the embedded short study (docs/experiments.md);
// `clod demo --pour [--particles N] [--duration S]`: the first demo, spheres poured into the bin.
#include <fmt/format.h>
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "core/error.hpp"
#include "study/experiments/demo.hpp"

namespace clod::cli {

void add_demo_command(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string out = "results/demo";
    DemoOptions demo;
    bool pour = false, quiet = false;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("demo", "The embedded short study: soil and straw cutting (minutes)");
  cmd->add_option("--out", args->out, "Results folder")->capture_default_str();
  cmd->add_flag("--pour", args->pour, "The first demo: spheres poured into the study's bin");
  cmd->add_option("--particles", args->demo.particles, "--pour: number of spheres")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--duration", args->demo.duration, "--pour: simulated time (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->callback([args, &ctx] {
    if (args->threads > 0) {
      omp_set_num_threads(args->threads);
    }
    if (args->pour) {
      std::fprintf(
          stderr,
          "clod demo: %d soil spheres (r = 2 mm) poured into the study's 300 x 50 x 100 mm bin\n",
          args->demo.particles);
      ctx.exit_code = run_and_report(demo_scenario(args->demo), {}, args->out, args->quiet,
                                     "clod demo --pour --out " + args->out);
      return;
    }
    // A folder of an earlier demo (it has demo.txt) is made again, an empty one is used;
    // anything else is kept.
    namespace fs = std::filesystem;
    std::error_code ec;
    const bool empty_folder = fs::is_directory(args->out, ec) && fs::is_empty(args->out, ec);
    if (fs::exists(args->out) && !empty_folder) {
      if (!fs::exists(fs::path(args->out) / "demo.txt")) {
        throw InputError(SourceLocation{"command line", 0, 0}, "--out",
                         fmt::format("'{}' exists and is not a demo folder; remove it or choose "
                                     "another folder",
                                     args->out));
      }
      fs::remove_all(args->out);
    }
    fs::create_directories(args->out);
    {
      std::ofstream marker(fs::path(args->out) / "demo.txt");
      marker << "made by clod demo; the next clod demo --out here replaces this folder\n";
    }
    std::fprintf(stderr,
                 "clod demo: the short study: a 100 x 30 mm bin of 30 g of the study's soil and a "
                 "24 mm straw tube, cut by a 100 mm disk (original and No. 1 at 1000x)\n");
    const double start = omp_get_wtime();
    const auto rows = study::run_demo_study(args->out, args->quiet);
    fmt::print("\n{:<14} {:>20} {:>20} {:>20}\n", "design", "soil peak |F| (N)",
               "soil mean |F| (N)", "straw bonds broken");
    for (const study::DemoRow& r : rows) {
      fmt::print("{:<14} {:>20.4g} {:>20.4g} {:>19.2f}%\n", r.design, r.soil_peak, r.soil_mean,
                 r.straw_broken);
    }
    fmt::print(
        "\n{:.0f} s; every case in {}/ (experiment.json, scenario.yaml, timeseries.csv, "
        "vtk/ with clod experiment ... --set cut_vtk_every=0.01)\n",
        omp_get_wtime() - start, args->out);
    ctx.exit_code = 0;
  });
}

}  // namespace clod::cli
