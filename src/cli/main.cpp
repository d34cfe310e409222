// The `clod` executable: parses the command line (CLI11) and hands over to one subcommand.
#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "cli/openmp_wait.hpp"
#include "clod/version.hpp"
#include "core/error.hpp"

// NOLINTNEXTLINE(bugprone-exception-escape): every clod error is caught below
int main(int argc, char** argv) {
  clod::cli::bound_openmp_spin(argv);  // may start clod again, with GOMP_SPINCOUNT set
  CLI::App app{"clod: an open discrete element method engine for soil-tool interaction"};
  app.set_version_flag("--version",
                       std::string("clod ") + clod::kVersion + " (" + clod::kGitRevision + ")");
  app.require_subcommand(1);
  clod::cli::CommandContext ctx;
  // One line per command; keep the list in the order `clod --help` shows it.
  clod::cli::add_run_command(app, ctx);
  clod::cli::add_check_command(app, ctx);
  clod::cli::add_demo_command(app, ctx);
  clod::cli::add_field_command(app, ctx);
  clod::cli::add_profile_command(app, ctx);
  clod::cli::add_opener_command(app, ctx);
  clod::cli::add_experiment_command(app, ctx);
  clod::cli::add_sweep_command(app, ctx);
  clod::cli::add_calibrate_command(app, ctx);
  clod::cli::add_report_command(app, ctx);
  clod::cli::add_export_command(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const clod::InputError& e) {
    std::fprintf(stderr, "clod: error: %s\n", e.what());
    return 2;
  } catch (const clod::RunInterrupted& e) {
    std::fprintf(stderr, "clod: %s\n", e.what());
    return 128 + e.signal();
  } catch (const clod::RunAborted& e) {
    std::fprintf(stderr, "clod: error: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clod: error: %s\n", e.what());
    return 1;
  }
  return ctx.exit_code;
}
