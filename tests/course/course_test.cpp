// The course: parsing a scenario's buoys and the seed 000 corridor.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "course/course.h"

namespace cox::course {
namespace {

using nlohmann::json;

TEST(Course, Seed000CorridorIsTwoLinesOfTwentyBuoysTwentyMetresApart) {
  const std::vector<Buoy> b = CorridorBuoys({});
  ASSERT_EQ(b.size(), 40u);
  // Heading 0 (north): port line to the west, 30 m between buoys.
  EXPECT_EQ(b[0].side, BuoySide::kPort);
  EXPECT_EQ(b[0].name, "P1");
  EXPECT_NEAR(b[0].x_m, -10.0, 1e-9);
  EXPECT_NEAR(b[0].y_m, 40.0, 1e-9);
  EXPECT_NEAR(b[19].y_m, 40.0 + 19 * 30.0, 1e-9);
  EXPECT_EQ(b[20].side, BuoySide::kStarboard);
  EXPECT_EQ(b[20].name, "S1");
  EXPECT_NEAR(b[20].x_m - b[0].x_m, 20.0, 1e-9);
}

TEST(Course, CorridorHeadingEastPutsPortToTheNorth) {
  CorridorDef d;
  d.x_m = 0;
  d.y_m = 0;
  d.heading_deg = 90;
  d.buoys_per_line = 2;
  const std::vector<Buoy> b = CorridorBuoys(d);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_NEAR(b[0].y_m, 10.0, 1e-9);   // port to the north when heading east
  EXPECT_NEAR(b[2].y_m, -10.0, 1e-9);
  EXPECT_NEAR(b[1].x_m, 30.0, 1e-9);
}

TEST(Course, ParsesBuoysAndACorridor) {
  const json j = json::parse(R"({"name": "gate", "buoys": [
      {"name": "start", "x_m": 5, "y_m": -3, "side": "mark"},
      {"x_m": 1, "y_m": 2, "side": "starboard"}],
    "corridor": {"x_m": 0, "y_m": 100, "buoys_per_line": 3}})");
  const Course c = ParseCourse(j, "s.json", "course");
  EXPECT_EQ(c.name, "gate");
  ASSERT_EQ(c.buoys.size(), 2u + 6u);
  EXPECT_EQ(c.buoys[0].name, "start");
  EXPECT_EQ(c.buoys[0].side, BuoySide::kMark);
  EXPECT_EQ(c.buoys[1].side, BuoySide::kStarboard);
  EXPECT_NEAR(c.buoys[2].y_m, 100.0, 1e-9);
}

TEST(Course, BadInputNamesFileFieldAndReason) {
  auto why = [](const char* text) {
    try {
      ParseCourse(json::parse(text), "s.json", "course");
    } catch (const CourseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(why(R"({"bouys": []})"), "s.json: course.bouys: unknown field");
  EXPECT_EQ(why(R"({"buoys": [{"x_m": 1}]})"), "s.json: course.buoys[0]: needs x_m and y_m");
  EXPECT_EQ(why(R"({"buoys": [{"x_m": 1, "y_m": 2, "side": "left"}]})"),
            "s.json: course.buoys[0].side: must be \"port\", \"starboard\" or \"mark\"");
  EXPECT_NE(why(R"({"corridor": {"buoys_per_line": 5000}})").find("course.corridor.buoys_per_line"),
            std::string::npos);
  EXPECT_NE(why(R"({"corridor": {"buoys_per_line": 1000}, "buoys": [{"x_m": 0, "y_m": 0}]})")
                .find("at most 2000 buoys"),
            std::string::npos);
}

}  // namespace
}  // namespace cox::course
