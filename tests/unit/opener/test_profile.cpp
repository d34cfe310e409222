#include "opener/profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace clod::opener {
namespace {

/// Points at the profile's maximum height (the crests, each sampled exactly).
int count_crests(const Profile& p) {
  const double top = std::max_element(p.points.begin(), p.points.end(), [](auto& a, auto& b) {
                       return a.y < b.y;
                     })->y;
  return static_cast<int>(std::count_if(p.points.begin(), p.points.end(),
                                        [&](const ProfilePoint& q) { return q.y == top; }));
}

std::string error_of(const std::string& csv) {
  try {
    parse_profile_csv(csv, "p.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Profile, BuiltInsHaveTheirTeeth) {
  EXPECT_EQ(builtin_profile_names(), (std::vector<std::string>{"original", "no1", "no2", "no3"}));
  const Profile orig = builtin_profile("original");
  EXPECT_EQ(orig.height(), 0.0);
  EXPECT_EQ(orig.length(), 56.0);
  const Profile no1 = builtin_profile("no1");
  EXPECT_EQ(count_crests(no1), 3);
  EXPECT_EQ(no1.height(), 8.0);
  EXPECT_DOUBLE_EQ(no1.length(), 2 * 6.0 + 3 * 16.0 - 4.0);
  const Profile no2 = builtin_profile("no2");
  EXPECT_EQ(count_crests(no2), 2);
  EXPECT_EQ(no2.height(), 12.0);
  const Profile no3 = builtin_profile("no3");
  EXPECT_EQ(count_crests(no3), 5);
  EXPECT_DOUBLE_EQ(no3.length(), 60.0);
  // Wavy: no flat stretch, a root only between waves (5 waves: 6 points at y = 0).
  EXPECT_EQ(std::count_if(no3.points.begin(), no3.points.end(), [](auto& q) { return q.y == 0.0; }),
            6);
  for (const std::string& n : builtin_profile_names()) {
    const Profile p = builtin_profile(n);
    EXPECT_NO_THROW(validate_profile(p, n));
    EXPECT_TRUE(is_x_monotone(p)) << n;
  }
  // Cosine flanks: halfway up the rising flank of the first no1 tooth the height is h/2.
  const auto mid = std::find_if(no1.points.begin(), no1.points.end(),
                                [](auto& q) { return std::fabs(q.x - (6.0 + 3.0)) < 1e-12; });
  ASSERT_NE(mid, no1.points.end());
  EXPECT_NEAR(mid->y, 4.0, 1e-12);
}

TEST(Profile, OverridesChangeTheRowAndAreChecked) {
  ToothRowOverrides o;
  o.teeth = 4;
  o.height = 10.0;
  o.flank = FlankShape::triangle;
  const Profile p = builtin_profile("no1", o);
  EXPECT_EQ(count_crests(p), 4);
  EXPECT_EQ(p.height(), 10.0);
  // Triangle flank: straight, so a quarter of the tooth width up the flank is half the height.
  const auto q = std::find_if(p.points.begin(), p.points.end(),
                              [](auto& v) { return std::fabs(v.x - 9.0) < 1e-12; });
  ASSERT_NE(q, p.points.end());
  EXPECT_NEAR(q->y, 5.0, 1e-12);
  ToothRowOverrides bad;
  bad.pitch = 3.0;  // below the land of 4 um
  try {
    builtin_profile("no1", bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--pitch");
  }
  ToothRowOverrides crest;
  crest.crest = 1.0;
  EXPECT_THROW(builtin_profile("no2", crest), InputError);
  EXPECT_THROW(builtin_profile("no4"), InputError);
  EXPECT_THROW(parse_flank("round"), InputError);
}

TEST(ProfileCsv, HeadersUnitsAndMarks) {
  const Profile a = parse_profile_csv("# jaw\nx_um,y_um\n0,0\n10,5\n20,0\n", "a.csv");
  ASSERT_EQ(a.points.size(), 3u);
  EXPECT_EQ(a.points[1].y, 5.0);
  EXPECT_EQ(a.source_lines[1], 4);
  const Profile b = parse_profile_csv("x [mm], y [mm]\n0, 0\n0.01, 0.005\n0.02, 0\n", "b.csv");
  EXPECT_DOUBLE_EQ(b.points[1].x, 10.0);
  EXPECT_DOUBLE_EQ(b.points[1].y, 5.0);
  const Profile c = parse_profile_csv("x,y,unit\n0,0,mm\n10,5,um\n20000,0,nm\n", "c.csv");
  EXPECT_DOUBLE_EQ(c.points[0].x, 0.0);
  EXPECT_DOUBLE_EQ(c.points[2].x, 20.0);
  const Profile d = parse_profile_csv("0 0\n10 5\n20 0\n", "d.csv");  // no header: um
  EXPECT_EQ(d.points.size(), 3u);
  const Profile e = parse_profile_csv("x,y,mark\n0,0,0\n10,5,1\n20,0,\n30,4,1\n40,0,0\n", "e.csv");
  EXPECT_EQ(e.marks, (std::vector<double>{10.0, 30.0}));
  const auto ranges = e.segment_ranges();
  ASSERT_EQ(ranges.size(), 3u);
  EXPECT_EQ(ranges[1], std::make_pair(10.0, 30.0));
  // The writer's output reads back to the same profile.
  const Profile no1 = builtin_profile("no1");
  const Profile back = parse_profile_csv(profile_csv(no1), "back.csv");
  ASSERT_EQ(back.points.size(), no1.points.size());
  for (std::size_t i = 0; i < back.points.size(); ++i) {
    EXPECT_NEAR(back.points[i].x, no1.points[i].x, 1e-8);
    EXPECT_NEAR(back.points[i].y, no1.points[i].y, 1e-8);
  }
}

TEST(ProfileCsv, BadFilesGiveClearErrors) {
  EXPECT_NE(error_of("").find("p.csv: the profile has no points"), std::string::npos);
  EXPECT_NE(error_of("# only a comment\nx,y\n").find("no points"), std::string::npos);
  EXPECT_NE(error_of("x,y\n1,2\n").find("single point"), std::string::npos);
  EXPECT_NE(error_of("x,y\n0,0\n1,abc\n").find("p.csv:3: y: 'abc' is not a number"),
            std::string::npos)
      << error_of("x,y\n0,0\n1,abc\n");
  EXPECT_NE(error_of("x_furlong,y\n0,0\n1,1\n").find("unknown unit"), std::string::npos);
  EXPECT_NE(error_of("x,y,z\n0,0,0\n").find("unknown column"), std::string::npos);
  EXPECT_NE(error_of("x,y\n0,0\n1\n").find("p.csv:3: expected 2 fields"), std::string::npos);
  EXPECT_NE(error_of("x,y\n0,0\n0,0\n1,1\n").find("repeats"), std::string::npos);
  // A bow tie: the segment starting on line 4 crosses the one starting on line 2.
  const std::string cross = error_of("x,y\n0,0\n10,10\n10,0\n0,10\n");
  EXPECT_NE(cross.find("crosses itself"), std::string::npos) << cross;
  EXPECT_NE(cross.find("p.csv:4:"), std::string::npos) << cross;
  EXPECT_NE(cross.find("line 2"), std::string::npos) << cross;
  // Folding straight back onto itself is a crossing too.
  EXPECT_NE(error_of("x,y\n0,0\n10,0\n5,0\n").find("crosses itself"), std::string::npos);
}

TEST(Profile, CrossingCutAndMirror) {
  std::vector<ProfilePoint> zig{{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}};
  EXPECT_FALSE(find_self_crossing(zig));
  zig.push_back({1, 0.5});  // back through the second tooth
  ASSERT_TRUE(find_self_crossing(zig));
  Profile p = builtin_profile("no3");
  const auto parts = cut_profile(p, {{0.0, 12.0}, {12.0, 30.0}});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].points.front().x, 0.0);
  EXPECT_EQ(parts[0].points.back().x, 12.0);
  EXPECT_NEAR(parts[1].length(), 18.0, 1e-12);
  EXPECT_NEAR(parts[1].points.back().y, 4.0, 1e-9);  // x = 30 um is the third crest
  EXPECT_THROW(cut_profile(p, {{10.0, 5.0}}), InputError);
  const Profile m = mirrored(builtin_profile("no1"));
  EXPECT_TRUE(is_x_monotone(m));
  EXPECT_EQ(m.points.front().x, 0.0);
  EXPECT_DOUBLE_EQ(m.length(), 56.0);
}

}  // namespace
}  // namespace clod::opener
