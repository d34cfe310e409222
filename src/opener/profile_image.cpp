#include "opener/profile_image.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace clod::opener {
namespace {

[[noreturn]] void image_error(const std::string& path, const std::string& message) {
  throw InputError(SourceLocation{path, 0, 0}, "", message);
}

[[noreturn]] void option_error(const std::string& key, const std::string& message) {
  throw InputError(SourceLocation{}, key, message);
}

void check_options(const ExtractOptions& o) {
  if (!(std::isfinite(o.um_per_pixel) && o.um_per_pixel > 0.0)) {
    option_error("--um-per-px", "must be > 0");
  }
  if (o.threshold < -1 || o.threshold > 255) {
    option_error("--threshold", "must be 0 to 255");
  }
  if (!(std::isfinite(o.smoothing) && o.smoothing >= 0.0 && o.smoothing <= 1000.0)) {
    option_error("--smooth", "must be 0 to 1000 px");
  }
  if (!(std::isfinite(o.spacing) && o.spacing > 0.0 && o.spacing <= 1000.0)) {
    option_error("--spacing", "must be > 0 and at most 1000 px");
  }
}

/// Gaussian smoothing of samples h[i] at unit spacing. Past the ends the samples are continued by
/// point reflection through the end value (h[-k] = 2 h[0] - h[k]), which keeps a straight sloped
/// edge straight up to its ends; a truncated kernel would bend it by about sigma times the slope.
std::vector<double> smooth(const std::vector<double>& h, double sigma) {
  if (sigma <= 0.0 || h.size() < 2) {
    return h;
  }
  const int n = static_cast<int>(h.size());
  const int radius = std::min(static_cast<int>(std::ceil(3.0 * sigma)), n - 1);
  std::vector<double> w(static_cast<std::size_t>(radius) + 1);
  double norm = 0.0;
  for (int k = 0; k <= radius; ++k) {
    w[static_cast<std::size_t>(k)] = std::exp(-0.5 * k * k / (sigma * sigma));
    norm += (k == 0 ? 1.0 : 2.0) * w[static_cast<std::size_t>(k)];
  }
  auto at = [&](int j) {
    if (j < 0) {
      return 2.0 * h.front() - h[static_cast<std::size_t>(-j)];
    }
    if (j >= n) {
      return 2.0 * h.back() - h[static_cast<std::size_t>(2 * (n - 1) - j)];
    }
    return h[static_cast<std::size_t>(j)];
  };
  std::vector<double> out(h.size());
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k) {
      sum += w[static_cast<std::size_t>(std::abs(k))] * at(i + k);
    }
    out[static_cast<std::size_t>(i)] = sum / norm;
  }
  return out;
}

}  // namespace

Extraction extract_profile(const std::string& path, const ExtractOptions& opt) {
  check_options(opt);
  if (!std::filesystem::is_regular_file(path)) {
    image_error(path, "no such image file");
  }
  const cv::Mat grey = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (grey.empty()) {
    image_error(path, "OpenCV cannot read this file as an image (PNG, JPEG, TIFF, BMP, ...)");
  }
  Extraction ex;
  ex.image_width = grey.cols;
  ex.image_height = grey.rows;
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(grey, &lo, &hi);
  if (hi - lo < 1.0) {
    image_error(path, "the image has a single grey level: nothing to outline");
  }

  cv::Mat binary;
  const int type = (opt.invert ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY) |
                   (opt.threshold < 0 ? cv::THRESH_OTSU : 0);
  ex.threshold = static_cast<int>(
      cv::threshold(grey, binary, opt.threshold < 0 ? 0 : opt.threshold, 255, type));

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::size_t best = contours.size();
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const double a = cv::contourArea(contours[i]);
    if (best == contours.size() || a > ex.outline_area) {
      best = i, ex.outline_area = a;
    }
  }
  if (best == contours.size() || ex.outline_area < 4.0) {
    image_error(path, fmt::format("no outline found at grey level {} (try --invert or "
                                  "--threshold)",
                                  ex.threshold));
  }
  // The filled outline as a mask; its edge in each column is the first (top) or last (bottom)
  // pixel set.
  cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8U);
  cv::drawContours(mask, contours, static_cast<int>(best), cv::Scalar(255), cv::FILLED);
  const cv::Rect box = cv::boundingRect(contours[best]);
  std::vector<double> height;
  for (int c = box.x; c < box.x + box.width; ++c) {
    int row = -1;
    for (int k = 0; k < box.height; ++k) {
      const int r = opt.edge == ImageEdge::top ? box.y + k : box.y + box.height - 1 - k;
      if (mask.at<unsigned char>(r, c)) {
        row = r;
        break;
      }
    }
    // A column inside the bounding box always meets the outline (it is connected) except in
    // pathological masks; reuse the neighbour's height there.
    const double h = row < 0 ? (height.empty() ? 0.0 : height.back())
                             : (opt.edge == ImageEdge::top ? grey.rows - 1 - row : row);
    height.push_back(h);
  }
  if (height.size() < 2) {
    image_error(path, "the outline is a single column wide");
  }
  const std::vector<double> hs = smooth(height, opt.smoothing);

  // Resample at even spacing (linear interpolation), always keeping both ends and the segment
  // boundaries.
  std::vector<double> xs;
  const double first = box.x, last = box.x + box.width - 1;
  for (double c = first; c < last - 1e-9; c += opt.spacing) {
    xs.push_back(c);
  }
  xs.push_back(last);
  for (const auto& [a, b] : opt.segments) {
    for (double v : {a, b}) {
      const double c = v / opt.um_per_pixel;
      if (c > first && c < last) {
        xs.push_back(c);
      }
      ex.outline.marks.push_back(v);
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  for (double c : xs) {
    const double t = c - first;
    const auto i = std::min(static_cast<std::size_t>(t), hs.size() - 2);
    const double f = t - static_cast<double>(i);
    const double y = hs[i] + f * (hs[i + 1] - hs[i]);
    ex.outline.points.push_back({c * opt.um_per_pixel, y * opt.um_per_pixel});
  }
  std::sort(ex.outline.marks.begin(), ex.outline.marks.end());
  ex.outline.marks.erase(std::unique(ex.outline.marks.begin(), ex.outline.marks.end()),
                         ex.outline.marks.end());
  ex.outline.source_lines.assign(ex.outline.points.size(), 0);
  ex.outline.name = std::filesystem::path(path).stem().string();
  ex.outline.description = fmt::format("extracted from {} (grey level {}, {} um/px)", path,
                                       ex.threshold, opt.um_per_pixel);
  validate_profile(ex.outline, path);
  ex.segments = cut_profile(ex.outline, opt.segments);
  return ex;
}

}  // namespace clod::opener
