// `clod experiment NAME [--profile P --magnification M | --opener FILE.stl] [--speed KMH]
//  [--replicate K] [--out DIR] [--cache DIR] [--set KEY=VALUE ...] [--threads N] [--quiet]`
// (docs/experiments.md).
#include <fmt/format.h>
#include <omp.h>

#include <memory>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "study/experiment/experiment.hpp"

namespace clod::cli {

void add_experiment_command(CLI::App& app, CommandContext& ctx) {
  struct Args {
    study::ExperimentOptions o;
    int threads = 0;
    bool list_keys = false;
    std::string method;
  };
  auto a = std::make_shared<Args>();
  const auto names = study::experiment_names();
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      fmt::format("One virtual experiment of the study ({})", fmt::join(names, ", ")));
  cmd->add_option("name", a->o.name, "Experiment")->required();
  cmd->add_option("--profile", a->o.disk.profile,
                  "Opener profile: original, no1, no2, no3 or a CSV")
      ->capture_default_str();
  cmd->add_option("--magnification,-m", a->o.disk.magnification, "Profile magnification")
      ->capture_default_str();
  cmd->add_option("--opener", a->o.disk.stl, "A disk of your own (STL, metres, axle along +y)");
  cmd->add_option("--speed", a->o.speed_kmh, "Planter speed of the seeding experiments (km/h)");
  cmd->add_option("--replicate", a->o.replicate, "Replicate K: the seed of the random packing")
      ->capture_default_str();
  cmd->add_option("--out", a->o.out, "Results folder (default: results/<case>)");
  cmd->add_option("--cache", a->o.cache, "Prepared beds and tubes (default: results/cache)");
  cmd->add_option("--set", a->o.sets, "KEY=VALUE: an experiment key or a scenario key")->take_all();
  cmd->add_option("--threads", a->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--method", a->method, "repose: funnel (default) or cylinder (= --set method=1)")
      ->check(CLI::IsMember({"funnel", "cylinder"}));
  cmd->add_flag("--keys", a->list_keys, "List the experiment's keys and defaults, run nothing");
  cmd->add_flag("--quiet", a->o.quiet, "No progress output");
  cmd->callback([a, &ctx] {
    if (a->list_keys) {
      for (const study::ParamDef& d : study::experiment_keys(a->o.name)) {
        const std::string value = d.words.empty() ? fmt::format("{:g}", d.value)
                                                  : d.words.at(static_cast<std::size_t>(d.value));
        fmt::print("{:<22} {:>10} {:<8} {}{}\n", d.key, value, d.unit, d.help,
                   d.ours ? " (our reading)" : "");
      }
      return;
    }
    if (!a->method.empty()) {
      if (!study::experiment_traits(a->o.name).takes_method) {
        throw InputError(SourceLocation{"command line", 0, 0}, "--method",
                         "only the repose experiment has methods (funnel, cylinder)");
      }
      a->o.sets.insert(a->o.sets.begin(), a->method == "cylinder" ? "method=1" : "method=0");
    }
    if (a->threads > 0) {
      omp_set_num_threads(a->threads);
    }
    std::string line = "clod experiment " + a->o.name;
    for (const auto& s : a->o.sets) {
      line += " --set " + s;
    }
    a->o.command_line = line;
    const study::ExperimentOutcome r = study::run_experiment(a->o);
    fmt::print("{} ({:.1f} s): {}\n", a->o.name, r.wall_seconds, r.out);
    for (const study::Figure& f : r.headline) {
      fmt::print("  {:<26} {:>14.6g} {:<7} {}\n", f.key, f.value, f.unit, f.what);
    }
    ctx.exit_code = 0;
  });
}

}  // namespace clod::cli
