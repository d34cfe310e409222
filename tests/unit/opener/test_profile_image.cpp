#include "opener/profile_image.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace clod::opener {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 640, kH = 320;

/// The known curve, in image rows (y down): two teeth on a gentle wave.
double curve_row(double c) {
  return 200.0 - 60.0 * std::exp(-std::pow((c - 170.0) / 28.0, 2)) -
         45.0 * std::exp(-std::pow((c - 400.0) / 22.0, 2)) +
         8.0 * std::sin(2.0 * std::numbers::pi * c / 150.0);
}

/// Draws the region below the curve (the jaw) into an image with OpenCV, sub-pixel vertices.
cv::Mat jaw_image(bool dark_jaw, int line_type) {
  cv::Mat img(kH, kW, CV_8U, cv::Scalar(dark_jaw ? 230 : 25));
  constexpr int shift = 8;
  std::vector<cv::Point> poly;
  for (int i = 0; i <= 4 * (kW - 1); ++i) {
    const double c = 0.25 * i;
    poly.emplace_back(static_cast<int>(std::lround(c * 256)),
                      static_cast<int>(std::lround(curve_row(c) * 256)));
  }
  poly.emplace_back((kW - 1) * 256, (kH - 1) * 256);
  poly.emplace_back(0, (kH - 1) * 256);
  const std::vector<std::vector<cv::Point>> polys{poly};
  cv::fillPoly(img, polys, cv::Scalar(dark_jaw ? 40 : 220), line_type, shift);
  return img;
}

class ImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("clod_profile_image_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(ImageTest, RecoversADrawnCurveWithinOnePixel) {
  for (const int line_type : {cv::LINE_8, cv::LINE_AA}) {
    const std::string file = path("jaw.png");
    ASSERT_TRUE(cv::imwrite(file, jaw_image(false, line_type)));
    ExtractOptions opt;
    opt.um_per_pixel = 2.0;
    const Extraction ex = extract_profile(file, opt);
    EXPECT_EQ(ex.image_width, kW);
    ASSERT_GT(ex.outline.points.size(), 600u);
    EXPECT_GE(ex.threshold, 25);
    EXPECT_LT(ex.threshold, 220);
    // Distance from each extracted point to the true curve, in pixels (on a steep flank the
    // vertical difference overstates it by sqrt(1 + slope^2)).
    double worst = 0.0;
    for (const ProfilePoint& p : ex.outline.points) {
      const double c = p.x / opt.um_per_pixel, y = p.y / opt.um_per_pixel;
      double d = 1e9;
      for (double s = std::max(0.0, c - 4.0); s <= std::min(kW - 1.0, c + 4.0); s += 0.01) {
        d = std::min(d, std::hypot(s - c, (kH - 1) - curve_row(s) - y));
      }
      worst = std::max(worst, d);
    }
    EXPECT_LE(worst, 1.0) << "line type " << line_type;
    std::printf("extraction, line type %d: worst error %.3f px over %zu points\n", line_type, worst,
                ex.outline.points.size());
  }
}

TEST_F(ImageTest, DarkJawSegmentsAndSpacing) {
  const std::string file = path("dark.png");
  ASSERT_TRUE(cv::imwrite(file, jaw_image(true, cv::LINE_8)));
  ExtractOptions opt;
  opt.invert = true;
  opt.spacing = 4.0;
  opt.segments = {{100.0, 250.0}, {250.0, 520.0}};
  const Extraction ex = extract_profile(file, opt);
  EXPECT_NEAR(ex.outline.points.size(), kW / 4.0 + 4, 6);
  ASSERT_EQ(ex.segments.size(), 2u);
  EXPECT_DOUBLE_EQ(ex.segments[0].points.front().x, 100.0);
  EXPECT_DOUBLE_EQ(ex.segments[0].points.back().x, 250.0);
  EXPECT_DOUBLE_EQ(ex.segments[1].points.back().x, 520.0);
  EXPECT_EQ(ex.outline.marks, (std::vector<double>{100.0, 250.0, 520.0}));
  // The tooth at column 170 is the highest point of the first segment.
  const auto top = std::max_element(ex.segments[0].points.begin(), ex.segments[0].points.end(),
                                    [](auto& a, auto& b) { return a.y < b.y; });
  EXPECT_NEAR(top->x, 170.0, 4.0);
  // Without --invert the bright background would be the "jaw": its outline is the whole frame
  // minus the jaw, and its top edge is flat (the image border), far from the curve.
  opt.invert = false;
  opt.segments.clear();
  const Extraction wrong = extract_profile(file, opt);
  EXPECT_GT(wrong.outline.points.front().y, 300.0);
}

TEST_F(ImageTest, BadImagesGiveClearErrors) {
  auto message = [](const std::string& f, const ExtractOptions& o) {
    try {
      extract_profile(f, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(path("missing.png"), {}).find("no such image"), std::string::npos);
  const std::string text = path("text.png");
  std::ofstream(text) << "this is not a picture\n";
  EXPECT_NE(message(text, {}).find("cannot read"), std::string::npos);
  const std::string blank = path("blank.png");
  ASSERT_TRUE(cv::imwrite(blank, cv::Mat(50, 50, CV_8U, cv::Scalar(128))));
  EXPECT_NE(message(blank, {}).find("single grey level"), std::string::npos);
  const std::string ok = path("ok.png");
  ASSERT_TRUE(cv::imwrite(ok, jaw_image(false, cv::LINE_8)));
  ExtractOptions bad;
  bad.um_per_pixel = 0.0;
  EXPECT_NE(message(ok, bad).find("--um-per-px"), std::string::npos);
  bad = {};
  bad.segments = {{500.0, 100.0}};
  EXPECT_NE(message(ok, bad).find("--segment"), std::string::npos);
}

}  // namespace
}  // namespace clod::opener
