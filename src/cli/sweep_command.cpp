// `clod sweep STUDY.yaml [--out DIR] [--jobs N] [--threads T] [--shard K/N] [--dry-run]
//  [--aggregate]` and `clod sweep --status DIR` (docs/sweep.md).
#include <fmt/format.h>

#include <memory>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "study/sweep/sweep.hpp"

namespace clod::cli {

namespace {

/// "K/N" -> (K, N); throws InputError.
void parse_shard(const std::string& text, int& k, int& n) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) {
      throw std::invalid_argument(text);
    }
    std::size_t used = 0;
    k = std::stoi(text.substr(0, slash), &used);
    const std::string rest = text.substr(slash + 1);
    std::size_t used_n = 0;
    n = std::stoi(rest, &used_n);
    if (used != slash || used_n != rest.size()) {
      throw std::invalid_argument(text);
    }
  } catch (const std::exception&) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--shard",
                     fmt::format("expected K/N (e.g. 0/4), got '{}'", text));
  }
}

}  // namespace

void add_sweep_command(CLI::App& app, CommandContext& ctx) {
  struct Args {
    study::SweepOptions o;
    std::string shard, status;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Runs a study's matrix of experiments (resumable, shardable) and aggregates it");
  cmd->add_option("study", a->o.study, "The study file (examples/study/quick.yaml)");
  cmd->add_option("--out", a->o.out, "Sweep folder (default: results/sweep-<name>)");
  cmd->add_option("--cache", a->o.cache,
                  "Prepared beds and tubes, shared between sweeps (default: DIR/cache)");
  cmd->add_option("--jobs,-j", a->o.jobs, "Cases at once (default: 1, on every core)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--threads", a->o.threads, "OpenMP threads per case (default: cores / jobs)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", a->shard, "K/N: run every N-th case from the K-th (0-based)");
  cmd->add_flag("--dry-run", a->o.dry_run, "List the cases and an estimated cost, run nothing");
  cmd->add_flag("--aggregate", a->o.aggregate_only, "Run nothing; aggregate what has finished");
  cmd->add_option("--status", a->status, "Report on the sweep folder DIR and exit");
  cmd->add_flag("--quiet", a->o.quiet, "No progress output");
  cmd->callback([a, &ctx] {
    if (!a->status.empty()) {
      ctx.exit_code = study::sweep_status(a->status);
      return;
    }
    if (a->o.study.empty()) {
      throw InputError(SourceLocation{"command line", 0, 0}, "study",
                       "give a study file (or --status DIR)");
    }
    if (!a->shard.empty()) {
      parse_shard(a->shard, a->o.shard_k, a->o.shard_n);
    }
    a->o.command_line = "clod sweep " + a->o.study;
    ctx.exit_code = study::run_sweep(a->o);
  });
}

}  // namespace clod::cli
