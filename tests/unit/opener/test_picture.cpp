#include "opener/picture.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"

namespace clod::opener {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Picture, SvgOfAProfileAndAnOpener) {
  Profile no1 = builtin_profile("no1");
  no1.marks = {20.0};
  const std::string svg = to_svg(profile_drawing(no1, 1000.0));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_GE(count(svg, "<path"), 4u);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 1u);  // the one segment mark
  EXPECT_NE(svg.find("8.00 mm deep"), std::string::npos);

  DiskParams p;
  const DiskOpener d = build_disk_opener(builtin_profile("no3"), p);
  const std::string disk = to_svg(opener_drawing(d, p));
  EXPECT_NE(disk.find("profile no3 at 1000x, 19 copies"), std::string::npos);
  EXPECT_NE(disk.find("4.00 mm deep"), std::string::npos);
}

TEST(Picture, PngIsWrittenWithOpenCvAndPathsAreChecked) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "clod_picture_test";
  fs::create_directories(dir);
  DiskParams p;
  const DiskOpener d = build_disk_opener(builtin_profile("no1"), p);
  const std::string png = (dir / "disk.png").string();
  write_picture(opener_drawing(d, p), png);
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1280);
  EXPECT_EQ(img.rows, 640);
  // The disk's steel grey fills the centre of the left panel, between hub and rim.
  const cv::Vec3b px = img.at<cv::Vec3b>(300 + 70 - 150, 300);
  EXPECT_EQ(px, cv::Vec3b(204, 196, 190));
  EXPECT_NO_THROW(check_picture_path("a.SVG", "--picture"));
  EXPECT_THROW(check_picture_path("a.jpg", "--picture"), InputError);
  EXPECT_THROW(check_picture_path("noext", "--picture"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod::opener
