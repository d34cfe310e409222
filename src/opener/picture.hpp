#pragma once
// Pictures of profiles and openers. A picture is first a list of shapes in pixel coordinates
// (y down); the same list is written as SVG text or drawn with OpenCV into a PNG, so the two
// formats always show the same thing.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "opener/disk_opener.hpp"
#include "opener/polygon2d.hpp"
#include "opener/profile.hpp"

namespace clod::opener {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct Stroke {
  Rgb color;
  double width = 1.0;  ///< px
  bool dashed = false;
};

struct PathShape {
  std::vector<Point2> points;  ///< px, (u right, v down)
  bool closed = false;
  std::optional<Rgb> fill;
  std::optional<Stroke> stroke;
};

struct TextShape {
  Point2 at;  ///< px, the baseline's left end (or centre when `centered`)
  std::string text;
  double size = 14.0;  ///< px, font height
  Rgb color;
  bool centered = false;
};

struct Drawing {
  int width = 800, height = 600;                           ///< px
  std::vector<std::variant<PathShape, TextShape>> shapes;  ///< painted in order
};

std::string to_svg(const Drawing& drawing);

/// Throws InputError (key `key`) unless `path` ends in .svg or .png.
void check_picture_path(const std::string& path, const std::string& key);

/// Writes SVG or PNG by the extension; throws std::runtime_error if the file cannot be written.
void write_picture(const Drawing& drawing, const std::string& path);

/// The profile at jaw scale with its segment marks; with a magnification, the depth and length
/// it gives on the disk.
Drawing profile_drawing(const Profile& profile, std::optional<double> magnification = {});

/// The opener: the whole disk face on the left, the rim unrolled over one copy (and a little of
/// its neighbours) on the right with the nominal circle and the bevel crease.
Drawing opener_drawing(const DiskOpener& opener, const DiskParams& params);

}  // namespace clod::opener
