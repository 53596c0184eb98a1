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
  s.Update(0.1, {Boat(1, 5, 0)}, &news);
  s.Update(1.0, {Boat(1, 5, 20)}, &news);  // through g1: running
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

TEST(ExerciseSession, EachContactEpisodeIsOneNewsItemAndCountsInTheRunningDrill) {
  ExerciseSession s;
  s.Load(Dash(), OneBuoy());
  std::vector<ExerciseNews> news;
  s.Start("dash", {Boat(1, 1.0, 0)}, 0.0, &news);
  s.Update(0.1, {Boat(1, 1.0, 0)}, &news);
  s.Update(1.0, {Boat(1, 1.0, 20)}, &news);  // running
  news.clear();
  ContactInput c;
  c.boat = 1;
  c.boat_name = "red";
  c.kind = 0;
  c.other_name = "B1";
  c.relative_speed_mps = 2.0;
  c.impulse_ns = 350.0;
  c.t_s = 2.0;
  s.Contact(c, &news);
  ASSERT_EQ(news.size(), 1u);
  EXPECT_EQ(news[0].what, "buoy contact");
  EXPECT_EQ(news[0].other, "B1");
  EXPECT_DOUBLE_EQ(news[0].impulse_ns, 350.0);
  EXPECT_NE(news[0].text.find("red touched buoy B1 at 3.9 kn"), std::string::npos) << news[0].text;
  c.kind = 1;
  c.other_name = "blue";
  s.Contact(c, &news);
  c.boat = 2;  // a boat without a drill: news, nothing counted
  s.Contact(c, &news);
  EXPECT_EQ(news.size(), 3u);
  EXPECT_EQ(news[2].entry, -1);
  EXPECT_EQ(s.board()[0].run.score().buoy_contacts, 1);
  EXPECT_EQ(s.board()[0].run.score().boat_contacts, 1);
}

}  // namespace
}  // namespace cox::exercise
