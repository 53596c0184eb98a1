// The scoreboard and touches: a restarted drill is the next attempt and the
// old one's end keeps its own score; a hull rubbing along a buoy is one
// contact; two hulls overlapping touch each other.
#include <gtest/gtest.h>

#include <algorithm>

#include "exercise/exercise_session.h"

namespace cox::exercise {
namespace {

course::Course OneBuoy() {
  course::Course c;
  c.buoys.push_back({"B", 0.0, 50.0, course::BuoySide::kMark});
  return c;
}

Exercise Dash() {
  Exercise e;
  Drill d;
  d.name = "dash";
  d.gates.push_back({"g1", {-10, 10}, {10, 10}, 0.0, 0.0, 0.0});
  d.gates.push_back({"g2", {-10, 100}, {10, 100}, 0.0, 0.0, 0.0});
  e.drills.push_back(d);
  return e;
}

BoatInput Boat(uint32_t id, double x, double y) {
  BoatInput b;
  b.id = id;
  b.name = id == 1 ? "red" : "blue";
  b.outline.cx_m = x;
  b.outline.cy_m = y;
  b.vy_mps = 5;
  b.speed_kn = 10;
  return b;
}

TEST(ExerciseSession, ARestartedDrillIsTheNextAttemptAndTheOldEndKeepsItsScore) {
  ExerciseSession s;
  s.Load(Dash(), OneBuoy());
  std::vector<ExerciseNews> news;
  ASSERT_EQ(s.Start("dash", {Boat(1, 5, 0)}, 0.0, &news), "");
  s.Update(0.1, {Boat(1, 5, 0)}, {}, &news);
  s.Update(1.0, {Boat(1, 5, 20)}, {}, &news);  // through g1: running
  news.clear();
  ASSERT_EQ(s.Start("dash", {Boat(1, 5, 20)}, 2.0, &news), "");
  ASSERT_EQ(s.board().size(), 1u);
  EXPECT_EQ(s.board()[0].attempt, 2u);
  EXPECT_EQ(s.board()[0].run.status(), RunStatus::kReady);
  const ExerciseNews* ended = nullptr;
  for (const auto& n : news) {
    if (n.what == "drill stopped") ended = &n;
  }
  ASSERT_TRUE(ended && ended->ended);
  EXPECT_EQ(ended->ended->attempt, 1u);
  EXPECT_EQ(ended->ended->run.score().gates_passed, 1);
  EXPECT_EQ(s.Start("loop", {Boat(1, 0, 0)}, 3.0, &news), "no drill named 'loop' (the scenario has: dash)");
}

TEST(ExerciseSession, RubbingAlongABuoyIsOneContactAndOverlappingHullsTouch) {
  ExerciseSession s;
  s.Load(Dash(), OneBuoy());
  std::vector<ExerciseNews> news;
  s.Start("dash", {Boat(1, 1.0, 0)}, 0.0, &news);
  s.Update(0.1, {Boat(1, 1.0, 0)}, {}, &news);
  s.Update(1.0, {Boat(1, 1.0, 20)}, {}, &news);  // running
  news.clear();
  // The hull (6.2 x 2.5 m) slides past the buoy 1 m off its centreline: inside the outline.
  for (int i = 0; i <= 40; ++i) s.Update(2.0 + 0.1 * i, {Boat(1, 1.0, 40.0 + 0.5 * i)}, {}, &news);
  int buoy = 0;
  for (const auto& n : news) buoy += n.what == "buoy contact" ? 1 : 0;
  EXPECT_EQ(buoy, 1);
  EXPECT_EQ(s.board()[0].run.score().buoy_contacts, 1);
  // Two hulls side by side 2 m apart (beams 2.5 m) touch; 3 m apart they do not.
  news.clear();
  s.Update(7.0, {Boat(1, 0, 200), Boat(2, 2.0, 200)}, {}, &news);
  EXPECT_EQ(std::count_if(news.begin(), news.end(), [](const ExerciseNews& n) { return n.what == "boat contact"; }), 2);
  news.clear();
  s.Update(7.1, {Boat(1, 0, 300), Boat(2, 3.0, 300)}, {}, &news);
  EXPECT_TRUE(news.empty());
}

TEST(Outline, DistanceAndOverlap) {
  Outline o;  // 6.2 x 2.5 m at the origin, heading north
  EXPECT_DOUBLE_EQ(DistanceToOutline(o, 0, 0), 0.0);
  EXPECT_NEAR(DistanceToOutline(o, 2.25, 0), 1.0, 1e-12);
  Outline east = o;
  east.heading_deg = 90;  // now 6.2 m along x
  EXPECT_NEAR(DistanceToOutline(east, 4.1, 0), 1.0, 1e-12);
  Outline other = o;
  other.cx_m = 2.4;
  EXPECT_TRUE(OutlinesOverlap(o, other, 0.0));
  other.cx_m = 2.6;
  EXPECT_FALSE(OutlinesOverlap(o, other, 0.0));
  EXPECT_TRUE(OutlinesOverlap(o, other, 0.1));
}

}  // namespace
}  // namespace cox::exercise
