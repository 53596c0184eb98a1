// Poses between recorded States: a recording holds 30 States per sim second
// (7.5 when the server ran at 8x, as here), the debrief video 30 frames, so
// most frames fall between States and must still move smoothly.
#include <gtest/gtest.h>

#include <cmath>

#include "debrief/exercise.h"
#include "debrief/timeline.h"
#include "exercise_recording.h"

namespace cox::testing {
namespace {

using debrief::Timeline;

TEST(DebriefTimeline, EveryVideoFrameOfAMovingBoatShowsANewPoseOnTheLineBetweenStates) {
  const auto ex = debrief::LoadExercise(ExerciseFile::Get().path());
  ASSERT_TRUE(ex.complete) << ex.problem;
  const auto* red = ex.FindBoat("red");
  ASSERT_TRUE(red);
  Timeline tl(ex);
  const double t0 = ExerciseFile::Get().times().end_s - 3.0;
  Eigen::Vector3d last = tl.BoatAt(red->id, t0)->position_m;
  for (int n = 1; n < 60; ++n) {
    const double t = t0 + n / 30.0;
    const auto b = tl.BoatAt(red->id, t);
    ASSERT_TRUE(b);
    // Planing: each frame a few decimetres on, never a repeated pose.
    const double step = (b->position_m - last).head<2>().norm();
    EXPECT_GT(step, 0.05) << "frame " << n;
    EXPECT_LT(step, 1.0) << "frame " << n;
    last = b->position_m;
    // Between the two States around t, on the straight line joining them.
    const size_t i = tl.IndexAt(t);
    const auto* a = ex.states[i].Find(red->id);
    const auto* c = ex.states[std::min(i + 1, ex.states.size() - 1)].Find(red->id);
    const double f = (t - ex.states[i].sim_time_s) /
                     std::max(1e-9, ex.states[std::min(i + 1, ex.states.size() - 1)].sim_time_s - ex.states[i].sim_time_s);
    const Eigen::Vector3d expect = a->position_m + (c->position_m - a->position_m) * std::clamp(f, 0.0, 1.0);
    EXPECT_LT((b->position_m - expect).norm(), 1e-9);
  }
}

TEST(DebriefTimeline, HeadingsTurnTheShortWayThroughNorth) {
  EXPECT_NEAR(debrief::LerpHeadingDeg(350, 10, 0.5), 0.0, 1e-9);
  EXPECT_NEAR(debrief::LerpHeadingDeg(350, 10, 0.25), 355.0, 1e-9);
  EXPECT_NEAR(debrief::LerpHeadingDeg(10, 350, 0.75), 355.0, 1e-9);
  EXPECT_NEAR(debrief::LerpHeadingDeg(90, 180, 0.5), 135.0, 1e-9);
  // Orientation: slerp keeps a unit quaternion half way through a turn.
  debrief::BoatSample a, b;
  a.orientation = channel::HullOrientation(350, 0, 0);
  b.orientation = channel::HullOrientation(10, 0, 0);
  a.heading_deg = 350;
  b.heading_deg = 10;
  const auto m = debrief::Lerp(a, b, 0.5);
  EXPECT_NEAR(m.orientation.norm(), 1.0, 1e-12);
  EXPECT_LT(m.orientation.angularDistance(channel::HullOrientation(0, 0, 0)), 1e-9);
}

TEST(DebriefTimeline, EventCaptionsSayWhatChangedAndWho) {
  const auto ex = debrief::LoadExercise(ExerciseFile::Get().path());
  std::vector<std::string> captions;
  for (const auto& e : ex.events) captions.push_back(e.caption);
  EXPECT_NE(std::find(captions.begin(), captions.end(), "wind 8 → 25 kn by ines"), captions.end())
      << ::testing::PrintToString(captions);
}

}  // namespace
}  // namespace cox::testing
