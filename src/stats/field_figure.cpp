#include "stats/field_figure.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "clod/version.hpp"
#include "stats/field_report.hpp"

extern char** environ;  // NOLINT(readability-redundant-declaration): unistd.h declares it only with
                        // _GNU_SOURCE

namespace clod::stats {

namespace {

// A gnuplot double-quoted string: backslash and quote escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out + "\"";
}

// A gnuplot single-quoted string (no escapes inside; a quote is doubled).
std::string single_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c == '\'' ? std::string("''") : std::string(1, c);
  }
  return out + "'";
}

// The plotting commands for one terminal; the data blocks are defined once, before.
std::string panels(const FieldAnalysis& a, std::size_t rows, std::size_t cols, double xmin,
                   double xmax, double ymax) {
  std::string g = fmt::format(
      "set multiplot layout {},{} title \"Sowing depth: histogram and fitted Gaussian\"\n", rows,
      cols);
  g += fmt::format("set xrange [{}:{}]\nset yrange [0:{}]\n", xmin, xmax, ymax);
  for (std::size_t s = 0; s < a.structures.size(); ++s) {
    const auto& r = a.structures[s];
    const auto& d = r.summary;
    // Two-line title: the name (quoted as given) and the summary; "\n" is gnuplot's line break.
    std::string title_escaped = quoted(fmt::format("{} (n = {})", r.name, d.n));
    title_escaped.pop_back();
    title_escaped += fmt::format("\\nmean {:.2f} mm, sd {:.2f} mm", d.mean, d.sd);
    title_escaped += r.fit.converged ? fmt::format(", fit R² {:.3f}", r.fit.r_squared)
                                     : std::string(", no Gaussian peak to fit");
    title_escaped += '"';
    g += "set title " + title_escaped + "\n";
    g += fmt::format("plot $s{} using 1:2:3 with boxes lc rgb \"#4c72b0\" title \"counts\"", s);
    if (r.fit.converged) {
      g += fmt::format(
          ", A{0}*exp(-(x-c{0})**2/(2*w{0}**2)) with lines lw 2 lc rgb \"#c44e52\" title "
          "\"Gaussian fit\"",
          s);
    }
    g += "\n";
  }
  return g + "unset multiplot\n";
}

}  // namespace

std::optional<std::filesystem::path> find_program_on_path(const std::string& program,
                                                          const std::string& path_list) {
  std::size_t start = 0;
  while (start <= path_list.size()) {
    const auto end = std::min(path_list.find(':', start), path_list.size());
    // An empty entry means the current directory (POSIX); skip it: only explicit directories.
    if (end > start) {
      const std::filesystem::path candidate =
          std::filesystem::path(path_list.substr(start, end - start)) / program;
      std::error_code ec;
      if (std::filesystem::is_regular_file(candidate, ec) &&
          ::access(candidate.c_str(), X_OK) == 0) {
        return candidate;
      }
    }
    start = end + 1;
  }
  return std::nullopt;
}

std::string field_gnuplot_script(const FieldAnalysis& a, const std::string& png_name,
                                 const std::string& svg_name) {
  std::string g = fmt::format(
      "# Sowing-depth histograms with fitted Gaussians, written by clod field (clod {} {}).\n"
      "# Redraw in this folder with: gnuplot histograms.gp\n",
      kVersion, kGitRevision);
  g += "set encoding utf8\n";
  double xmin = a.structures.front().histogram.edges.front();
  double xmax = a.structures.front().histogram.edges.back();
  double ymax = 1.0;
  for (std::size_t s = 0; s < a.structures.size(); ++s) {
    const auto& r = a.structures[s];
    const auto& h = r.histogram;
    xmin = std::min(xmin, h.edges.front());
    xmax = std::max(xmax, h.edges.back());
    g += fmt::format("$s{} << EOD\n# centre_mm count width_mm ({})\n", s, r.name);
    for (std::size_t i = 0; i < h.bins(); ++i) {
      g += fmt::format("{} {} {}\n", h.centres[i], h.counts[i], h.width);
      ymax = std::max(ymax, h.counts[i]);
    }
    g += "EOD\n";
    if (r.fit.converged) {
      g += fmt::format("A{0} = {1}\nc{0} = {2}\nw{0} = {3}\n", s, r.fit.curve.amplitude,
                       r.fit.curve.centre, r.fit.curve.width);
      // The curve's height where it is drawn: its peak lies inside the data (fit_gaussian).
      ymax = std::max(ymax, evaluate(r.fit.curve, r.fit.curve.centre));
    }
  }
  const double pad = 0.05 * (xmax - xmin);
  const std::size_t k = a.structures.size();
  const std::size_t cols = std::min<std::size_t>(k, 3);
  const std::size_t rows = (k + cols - 1) / cols;
  const std::size_t width = 440 * cols, height = 360 * rows + 40;
  g += "set style fill solid 0.5 border -1\nset key top right\nset samples 400\n"
       "set xlabel \"sowing depth (mm)\"\nset ylabel \"count\"\nset grid ytics\n";
  const std::string body = panels(a, rows, cols, xmin - pad, xmax + pad, std::ceil(ymax * 1.2));
  g += fmt::format("set terminal pngcairo noenhanced size {},{} font \"sans,10\"\n", width, height);
  g += "set output " + quoted(png_name) + "\n" + body;
  g += fmt::format("set terminal svg noenhanced size {},{} dynamic font \"sans,10\"\n", width,
                   height);
  g += "set output " + quoted(svg_name) + "\n" + body + "set output\n";
  return g;
}

FigureResult write_field_figure(const FieldAnalysis& a, const std::filesystem::path& dir,
                                const std::string& path_list) {
  FigureResult result;
  const auto script = dir / "histograms.gp";
  write_text_file(script, field_gnuplot_script(a, "histograms.png", "histograms.svg"));
  const auto gnuplot = find_program_on_path("gnuplot", path_list);
  if (!gnuplot) {
    result.note = "gnuplot is not on PATH: figure skipped (the script is " + script.string() + ")";
    return result;
  }
  std::error_code ec;
  const auto abs_dir = std::filesystem::absolute(dir, ec);
  const std::string cd = "cd " + single_quoted(ec ? dir.string() : abs_dir.string());
  const std::string script_name = "histograms.gp";
  std::vector<std::string> args = {gnuplot->string(), "-e", cd, script_name};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (auto& s : args) {
    argv.push_back(s.data());
  }
  argv.push_back(nullptr);
  // posix_spawn rather than system(): no shell, so no quoting of user-chosen paths.
  pid_t pid = 0;
  if (posix_spawn(&pid, gnuplot->c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    result.note = "gnuplot could not be started: figure skipped";
    return result;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    result.note = "gnuplot failed (see its messages above): figure incomplete";
    return result;
  }
  result.written = std::filesystem::exists(dir / "histograms.png", ec) &&
                   std::filesystem::exists(dir / "histograms.svg", ec);
  result.note = result.written ? "histograms.png and histograms.svg written by " + gnuplot->string()
                               : "gnuplot ran but did not write the images";
  return result;
}

}  // namespace clod::stats
