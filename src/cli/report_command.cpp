// `clod report DIR [--out FILE] [--field FIELD_DIR ...]`: the HTML report of a sweep folder
// (docs/report.md). The work is in study/report.*.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "study/report/report.hpp"

namespace clod::cli {

void add_report_command(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string dir;
    std::string out;
    std::vector<std::string> fields;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Self-contained HTML report (inline SVG figures) of a sweep folder");
  cmd->add_option("dir", a->dir, "Sweep folder (with summary.json)")->required()->type_name("DIR");
  cmd->add_option("--out", a->out, "HTML file to write (default: DIR/report.html)")
      ->type_name("FILE");
  // One folder per --field, so that `--field F DIR` leaves DIR to the positional argument.
  cmd->add_option("--field", a->fields, "A results folder of clod field to add (repeatable)")
      ->type_name("FIELD_DIR")
      ->allow_extra_args(false);
  cmd->add_flag("--quiet", a->quiet, "Print nothing on success");
  cmd->callback([a, &ctx] {
    study::ReportOptions o;
    o.dir = a->dir;
    o.out = a->out;
    o.field_dirs.assign(a->fields.begin(), a->fields.end());
    const study::ReportOutcome r = study::write_report(o);
    if (!a->quiet) {
      fmt::print("clod report: wrote {} (charts: {} bar, {} time; {} summary rows{})\n",
                 r.out.string(), r.bar_charts, r.line_charts, r.rows,
                 r.complete ? "" : "; the sweep is incomplete");
    }
    ctx.exit_code = 0;
  });
}

}  // namespace clod::cli
