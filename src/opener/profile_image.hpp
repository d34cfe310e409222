#pragma once
// Tooth profiles from a micrograph (PNG, JPEG or any format OpenCV reads): threshold (Otsu's
// method unless a level is given), take the largest outline, follow its upper (or lower) edge
// column by column, smooth it with a Gaussian along x, resample it evenly and cut it into
// segments at given x ranges. The edge is the outline's envelope, so the result is a function of
// x (overhangs are shadowed), which is what the disk needs.
#include <string>
#include <utility>
#include <vector>

#include "opener/profile.hpp"

namespace clod::opener {

enum class ImageEdge { top, bottom };

struct ExtractOptions {
  double um_per_pixel = 1.0;        ///< um at jaw scale per image pixel (from the scale bar)
  int threshold = -1;               ///< grey level 0..255 splitting jaw from background; -1: Otsu
  bool invert = false;              ///< the jaw is darker than the background
  ImageEdge edge = ImageEdge::top;  ///< which edge of the outline carries the teeth
  double smoothing = 1.0;           ///< px, standard deviation of the Gaussian along x (0: none)
  double spacing = 1.0;             ///< px between resampled points
  std::vector<std::pair<double, double>> segments;  ///< um, x ranges to cut out
};

struct Extraction {
  Profile outline;                        ///< the whole edge, marks at the segment boundaries
  std::vector<Profile> segments;          ///< one per range in ExtractOptions::segments
  int threshold = 0;                      ///< grey level used
  double outline_area = 0.0;              ///< px^2, area of the largest outline
  int image_width = 0, image_height = 0;  ///< px
};

/// Profile coordinates: x = column * um_per_pixel and y = (height - 1 - row) * um_per_pixel for
/// the top edge, where row is the first jaw pixel of the column (y up from the bottom row), or
/// y = row * um_per_pixel for the bottom edge (teeth pointing down become +y). Pixel coordinates
/// are those OpenCV draws with: a pixel is jaw when more than half of it is covered, so an edge
/// is found within half a pixel plus what the smoothing takes off sharp crests. Throws InputError
/// naming the image for a file OpenCV cannot read, an image without two grey levels or without an
/// outline, and naming the option for bad options.
Extraction extract_profile(const std::string& image_path, const ExtractOptions& options);

}  // namespace clod::opener
