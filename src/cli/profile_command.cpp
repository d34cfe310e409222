// `clod profile list | show NAME | import FILE | extract IMAGE`: the tooth profiles of the bionic
// opener (docs/opener.md).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/profile_options.hpp"
#include "core/error.hpp"
#include "opener/picture.hpp"
#include "opener/profile.hpp"
#include "opener/profile_image.hpp"

namespace clod::cli {
namespace {

struct Outputs {
  std::string csv, svg, png;
  double magnification = 1000.0;
};

void add_outputs(CLI::App* cmd, Outputs& o) {
  cmd->add_option("--out,--csv", o.csv, "Write the profile as CSV (um, with a mark column)");
  cmd->add_option("--svg", o.svg, "Draw the profile as SVG");
  cmd->add_option("--png", o.png, "Draw the profile as PNG");
  cmd->add_option("--magnification", o.magnification,
                  "Magnification for the depth and length printed and drawn")
      ->capture_default_str();
}

/// Checks every output path before anything is written.
void check_outputs(const Outputs& o) {
  if (!o.svg.empty()) {
    opener::check_picture_path(o.svg, "--svg");
  }
  if (!o.png.empty()) {
    opener::check_picture_path(o.png, "--png");
  }
  for (const std::string* p : {&o.csv, &o.svg, &o.png}) {
    if (p->empty()) {
      continue;
    }
    const auto dir = std::filesystem::path(*p).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir)) {
      throw InputError(SourceLocation{}, *p == o.csv ? "--out" : (*p == o.svg ? "--svg" : "--png"),
                       fmt::format("folder '{}' does not exist", dir.string()));
    }
  }
  if (!(o.magnification > 0.0)) {
    throw InputError(SourceLocation{}, "--magnification", "must be > 0");
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
}

void write_outputs(const opener::Profile& p, const Outputs& o, std::vector<std::string>& written) {
  if (!o.csv.empty()) {
    write_text(o.csv, opener::profile_csv(p)), written.push_back(o.csv);
  }
  for (const std::string* pic : {&o.svg, &o.png}) {
    if (pic->empty()) {
      continue;
    }
    opener::write_picture(opener::profile_drawing(p, o.magnification), *pic);
    written.push_back(*pic);
  }
}

void print_profile(const opener::Profile& p, double magnification) {
  fmt::print("profile {}: {}\n", p.name, p.description);
  fmt::print("  {} points, length {:g} um, height {:g} um, {} segment(s)\n", p.points.size(),
             p.length(), p.height(), std::max<std::size_t>(1, p.segment_ranges().size()));
  for (const auto& [a, b] : p.segment_ranges()) {
    if (p.segment_ranges().size() > 1) {
      fmt::print("  segment x {:g} .. {:g} um\n", a, b);
    }
  }
  fmt::print("  at {:g}x: teeth {:.3f} mm deep, one copy {:.2f} mm long\n", magnification,
             p.height() * magnification * 1e-3, p.length() * magnification * 1e-3);
}

void print_written(const std::vector<std::string>& written) {
  if (!written.empty()) {
    fmt::print("wrote {}\n", fmt::join(written, ", "));
  }
}

std::vector<std::pair<double, double>> parse_ranges(const std::vector<std::string>& texts) {
  std::vector<std::pair<double, double>> out;
  for (const std::string& t : texts) {
    const auto colon = t.find(':');
    try {
      if (colon == std::string::npos) {
        throw std::invalid_argument("no colon");
      }
      std::size_t used_a = 0, used_b = 0;
      const std::string sa = t.substr(0, colon), sb = t.substr(colon + 1);
      const double a = std::stod(sa, &used_a), b = std::stod(sb, &used_b);
      if (used_a != sa.size() || used_b != sb.size()) {
        throw std::invalid_argument("trailing");
      }
      out.emplace_back(a, b);
    } catch (const std::exception&) {
      throw InputError(SourceLocation{}, "--segment",
                       fmt::format("'{}' is not a range FROM:TO in um (e.g. 0:250)", t));
    }
  }
  return out;
}

void add_list(CLI::App* profile, CommandContext& ctx) {
  CLI::App* cmd = profile->add_subcommand("list", "List the built-in tooth profiles");
  cmd->callback([&ctx] {
    fmt::print("{:<9} {:>5} {:>9} {:>8} {:>7} {:>7} {:>9}  {:<8}  {}\n", "name", "teeth",
               "height_um", "pitch_um", "land_um", "margin", "length_um", "flank",
               "depth at 500/1000/2000x (mm)");
    for (const std::string& n : opener::builtin_profile_names()) {
      const opener::ToothRowParams q = opener::builtin_params(n);
      const opener::Profile p = opener::builtin_profile(n);
      fmt::print("{:<9} {:>5} {:>9g} {:>8g} {:>7g} {:>7g} {:>9g}  {:<8}  {:g} / {:g} / {:g}   {}\n",
                 n, q.teeth, q.height, q.pitch, q.land, q.margin, p.length(),
                 opener::flank_name(q.flank), p.height() * 0.5, p.height(), p.height() * 2.0,
                 opener::builtin_description(n));
    }
    ctx.exit_code = 0;
  });
}

void add_show(CLI::App* profile, CommandContext& ctx) {
  struct S {
    std::string name;
    int segment = 0;
    ToothOptions teeth;
    Outputs out;
  };
  auto s = std::make_shared<S>();
  CLI::App* cmd = profile->add_subcommand("show", "Print and draw one profile (built-in or CSV)");
  cmd->add_option("name", s->name, "Built-in name (original, no1, no2, no3) or a profile CSV")
      ->required();
  cmd->add_option("--segment", s->segment, "Only segment K (1-based) of a profile with marks");
  add_tooth_options(cmd, s->teeth);
  add_outputs(cmd, s->out);
  cmd->callback([s, &ctx] {
    const opener::Profile p = load_profile(s->name, s->teeth, s->segment);
    check_outputs(s->out);
    print_profile(p, s->out.magnification);
    std::vector<std::string> written;
    write_outputs(p, s->out, written);
    print_written(written);
    ctx.exit_code = 0;
  });
}

void add_import(CLI::App* profile, CommandContext& ctx) {
  struct S {
    std::string file, name;
    Outputs out;
  };
  auto s = std::make_shared<S>();
  CLI::App* cmd = profile->add_subcommand(
      "import", "Read and check a profile CSV (x,y with units; optional mark column)");
  cmd->add_option("file", s->file, "Profile CSV")->required();
  cmd->add_option("--name", s->name, "Name of the profile (default: the file name)");
  add_outputs(cmd, s->out);
  cmd->callback([s, &ctx] {
    opener::Profile p = opener::read_profile_csv(s->file);
    if (!s->name.empty()) {
      p.name = s->name;
    }
    check_outputs(s->out);
    print_profile(p, s->out.magnification);
    fmt::print("  {}\n", opener::is_x_monotone(p)
                             ? "x never decreases: usable on a disk"
                             : "x goes back somewhere: fine as a drawing, not usable on a disk");
    std::vector<std::string> written;
    write_outputs(p, s->out, written);
    print_written(written);
    ctx.exit_code = 0;
  });
}

void add_extract(CLI::App* profile, CommandContext& ctx) {
  struct S {
    std::string image, edge = "top";
    double scale_bar_px = 0.0, scale_bar_um = 500.0;
    std::vector<std::string> segments;
    opener::ExtractOptions opt;
    Outputs out;
    CLI::Option* um_per_px = nullptr;
  };
  auto s = std::make_shared<S>();
  CLI::App* cmd = profile->add_subcommand(
      "extract", "Extract the tooth edge from a micrograph (Otsu threshold, largest outline)");
  cmd->add_option("image", s->image, "PNG, JPEG, TIFF or BMP micrograph")->required();
  s->um_per_px = cmd->add_option("--um-per-px", s->opt.um_per_pixel, "Jaw micrometres per pixel")
                     ->capture_default_str();
  cmd->add_option("--scale-bar-px", s->scale_bar_px,
                  "Length of the scale bar in pixels (sets --um-per-px with --scale-bar-um)")
      ->excludes(s->um_per_px);
  cmd->add_option("--scale-bar-um", s->scale_bar_um, "Length of the scale bar in um")
      ->capture_default_str();
  cmd->add_option("--threshold", s->opt.threshold, "Grey level 0..255 (default: Otsu)");
  cmd->add_flag("--invert", s->opt.invert, "The jaw is darker than the background");
  cmd->add_option("--edge", s->edge, "Edge carrying the teeth: top or bottom")
      ->check(CLI::IsMember({"top", "bottom"}))
      ->capture_default_str();
  cmd->add_option("--smooth", s->opt.smoothing, "Gaussian smoothing along x, px")
      ->capture_default_str();
  cmd->add_option("--spacing", s->opt.spacing, "Resampling step, px")->capture_default_str();
  cmd->add_option("--segment", s->segments,
                  "Cut a segment FROM:TO (um, repeatable); written as <out>_seg<k>.csv");
  add_outputs(cmd, s->out);
  cmd->callback([s, &ctx] {
    opener::ExtractOptions opt = s->opt;
    if (s->scale_bar_px != 0.0) {
      if (!(s->scale_bar_px > 0.0 && s->scale_bar_um > 0.0)) {
        throw InputError(SourceLocation{}, "--scale-bar-px", "scale bar lengths must be > 0");
      }
      opt.um_per_pixel = s->scale_bar_um / s->scale_bar_px;
    }
    opt.edge = s->edge == "bottom" ? opener::ImageEdge::bottom : opener::ImageEdge::top;
    opt.segments = parse_ranges(s->segments);
    check_outputs(s->out);
    const opener::Extraction ex = opener::extract_profile(s->image, opt);
    fmt::print("image {}: {} x {} px, grey level {}, outline area {:.0f} px^2, {} um/px\n",
               s->image, ex.image_width, ex.image_height, ex.threshold, ex.outline_area,
               opt.um_per_pixel);
    print_profile(ex.outline, s->out.magnification);
    std::vector<std::string> written;
    write_outputs(ex.outline, s->out, written);
    if (!s->out.csv.empty()) {
      const std::filesystem::path base(s->out.csv);
      for (std::size_t k = 0; k < ex.segments.size(); ++k) {
        const std::string f =
            (base.parent_path() / (base.stem().string() + "_seg" + std::to_string(k + 1) + ".csv"))
                .string();
        write_text(f, opener::profile_csv(ex.segments[k]));
        written.push_back(f);
      }
    }
    print_written(written);
    ctx.exit_code = 0;
  });
}

}  // namespace

void add_profile_command(CLI::App& app, CommandContext& ctx) {
  CLI::App* cmd = app.add_subcommand("profile",
                                     "Tooth profiles: list, show, import CSV, extract "
                                     "from a micrograph");
  cmd->require_subcommand(1);
  add_list(cmd, ctx);
  add_show(cmd, ctx);
  add_import(cmd, ctx);
  add_extract(cmd, ctx);
}

}  // namespace clod::cli
