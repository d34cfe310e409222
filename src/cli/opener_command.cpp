// `clod opener --profile NAME --magnification M --out disk.stl`: the bionic disk furrow opener as
// a closed STL mesh in metres, with a picture of its rim (docs/opener.md).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/profile_options.hpp"
#include "core/error.hpp"
#include "geometry/stl.hpp"
#include "geometry/trimesh.hpp"
#include "opener/disk_opener.hpp"
#include "opener/picture.hpp"

namespace clod::cli {
namespace {

struct OpenerSettings {
  std::string profile;
  int segment = 0;
  ToothOptions teeth;
  // Command-line lengths are millimetres; DiskParams holds metres.
  double diameter = 355.6, thickness = 4.0, bevel_width = 10.0, edge_thickness = 0.5;
  double hub_diameter = 50.0, resolution = 1.0, face_size = 10.0, min_ligament = 2.0;
  double magnification = 1000.0;
  int repeats = 0;
  bool mirror = false, ascii = false, quiet = false;
  std::string out;
  std::vector<std::string> pictures;
};

void check_folder(const std::string& path, const std::string& key) {
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir)) {
    throw InputError(SourceLocation{}, key,
                     fmt::format("folder '{}' does not exist", dir.string()));
  }
}

void run_opener(const OpenerSettings& s, CommandContext& ctx) {
  // Everything is read, checked and built before the first file is written.
  const opener::Profile prof = load_profile(s.profile, s.teeth, s.segment);
  opener::DiskParams p;
  p.diameter = s.diameter * 1e-3;
  p.thickness = s.thickness * 1e-3;
  p.bevel_width = s.bevel_width * 1e-3;
  p.edge_thickness = s.edge_thickness * 1e-3;
  p.hub_diameter = s.hub_diameter * 1e-3;
  p.resolution = s.resolution * 1e-3;
  p.face_size = s.face_size * 1e-3;
  p.min_ligament = s.min_ligament * 1e-3;
  p.magnification = s.magnification;
  p.repeats = s.repeats;
  p.mirror = s.mirror;
  const std::string ext = std::filesystem::path(s.out).extension().string();
  if (ext != ".stl" && ext != ".STL") {
    throw InputError(SourceLocation{}, "--out", fmt::format("'{}' must end in .stl", s.out));
  }
  check_folder(s.out, "--out");
  for (const std::string& pic : s.pictures) {
    opener::check_picture_path(pic, "--picture");
    check_folder(pic, "--picture");
  }
  const opener::DiskOpener d = opener::build_disk_opener(prof, p);
  const MeshReport report = check_mesh(d.mesh);
  // The generator is built to give a closed, oriented, non-intersecting surface; a mesh that is
  // not would be a bug, and is refused rather than written.
  if (!report.closed_manifold() || report.signed_volume <= 0.0 ||
      !self_intersections(d.mesh, 1).empty()) {
    throw std::runtime_error("internal error: the generated opener mesh is not a valid solid (" +
                             describe(report) + ")");
  }

  write_stl(d.mesh, s.out, s.ascii ? StlFormat::ascii : StlFormat::binary, "opener " + prof.name);
  std::vector<std::string> written{s.out};
  for (const std::string& pic : s.pictures) {
    opener::write_picture(opener::opener_drawing(d, p), pic);
    written.push_back(pic);
  }
  if (!s.quiet) {
    fmt::print(
        "clod opener: profile {} at {:g}x, {} copies round the rim (stretch {:.4f}), teeth "
        "{:.3f} mm deep\n",
        prof.name, p.magnification, d.repeats, d.stretch, d.tooth_depth * 1e3);
    fmt::print(
        "  disk: diameter {:g} mm, thickness {:g} mm, bevel {:g} mm to a {:g} mm edge "
        "(crease at r = {:.3f} mm), hub hole {:g} mm\n",
        s.diameter, s.thickness, s.bevel_width, s.edge_thickness, d.crease_radius * 1e3,
        s.hub_diameter);
    fmt::print("  rim radius: max {:.6f} mm, min {:.6f} mm\n", d.max_rim_radius * 1e3,
               d.min_rim_radius * 1e3);
    fmt::print("  mesh: {}\n", describe(report));
    fmt::print("  wrote {} ({}, metres); use it as geometries: {{disk: {{mesh: {{file: {}}}}}}}\n",
               fmt::join(written, ", "), s.ascii ? "ASCII STL" : "binary STL", s.out);
  }
  ctx.exit_code = 0;
}

}  // namespace

void add_opener_command(CLI::App& app, CommandContext& ctx) {
  auto s = std::make_shared<OpenerSettings>();
  CLI::App* cmd = app.add_subcommand(
      "opener", "Bionic disk furrow opener: profile on the rim -> closed STL mesh (metres)");
  cmd->add_option("--profile", s->profile,
                  "Built-in profile (original, no1, no2, no3) or a profile CSV")
      ->required();
  cmd->add_option("--segment", s->segment, "Only segment K (1-based) of a profile with marks");
  cmd->add_option("--magnification,-m", s->magnification, "Profile magnification (jaw -> rim)")
      ->capture_default_str();
  cmd->add_option("--out,-o", s->out, "STL file to write")->required();
  cmd->add_option("--picture", s->pictures, "Picture of the rim, .svg or .png (repeatable)");
  cmd->add_flag("--ascii", s->ascii, "Write ASCII STL instead of binary");
  const std::string g = "Disk (millimetres)";
  cmd->add_option("--diameter", s->diameter, "Nominal outer diameter (tooth crests)")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--thickness", s->thickness, "Disk thickness")->capture_default_str()->group(g);
  cmd->add_option("--bevel-width", s->bevel_width, "Radial width of the chamfer on the +y face")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--edge-thickness", s->edge_thickness, "Thickness left at the rim")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--hub-diameter", s->hub_diameter, "Diameter of the hub hole")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--min-ligament", s->min_ligament,
                  "Least steel between the deepest tooth root and the hub hole")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--repeats", s->repeats,
                  "Copies of the profile round the rim (0: from the magnified length)")
      ->capture_default_str()
      ->group(g);
  cmd->add_flag("--mirror", s->mirror, "Run the profile the other way round the rim")->group(g);
  cmd->add_option("--resolution", s->resolution, "Longest rim edge along the circumference")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--face-size", s->face_size, "Element size of the faces away from the rim")
      ->capture_default_str()
      ->group(g);
  add_tooth_options(cmd, s->teeth);
  cmd->add_flag("--quiet", s->quiet, "Print nothing on success");
  cmd->callback([s, &ctx] { run_opener(*s, ctx); });
}

}  // namespace clod::cli
