// Scoring of one drill run on synthetic tracks: gates in order, missed,
// wrong way, the time limit, speed windows, reversals and the total.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exercise/scoring.h"

namespace cox::exercise {
namespace {

/// Two gates across x = 0..20 at y = 10 and y = 50, passed northbound.
Drill TwoGates() {
  Drill d;
  d.name = "two";
  d.gates.push_back({"first", {0, 10}, {20, 10}, 0.0, 0.0, 0.0});
  d.gates.push_back({"second", {0, 50}, {20, 50}, 0.0, 0.0, 0.0});
  return d;
}

/// Drives the run along a straight line from (x0, y0) to (x1, y1) at speed_kn, sampled at 10 Hz.
double Drive(DrillRun* run, double t0, double x0, double y0, double x1, double y1, double speed_kn,
             std::vector<DrillNews>* news, double throttle = 0.5) {
  const double dist = std::hypot(x1 - x0, y1 - y0);
  const double v = speed_kn * 1852.0 / 3600.0;
  const int n = std::max(1, static_cast<int>(dist / v * 10));
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    run->Sample({t0 + f * dist / v, x0 + f * (x1 - x0), y0 + f * (y1 - y0), speed_kn, throttle, 0.0}, news);
  }
  return t0 + dist / v;
}

int Count(const std::vector<DrillNews>& news, DrillNews::Kind k) {
  int n = 0;
  for (const auto& x : news) n += x.kind == k ? 1 : 0;
  return n;
}

TEST(DrillRun, PassingEveryGateInOrderFinishesWithFullMarks) {
  DrillRun run(TwoGates(), Weights{}, 0.0);
  std::vector<DrillNews> news;
  Drive(&run, 0, 10, 0, 10, 60, 10, &news);
  EXPECT_EQ(run.status(), RunStatus::kFinished);
  const Score s = run.score();
  EXPECT_EQ(s.gates_passed, 2);
  EXPECT_EQ(s.gates_missed, 0);
  EXPECT_DOUBLE_EQ(s.total_pct, 100.0);
  // The clock runs from the first gate to the last: 40 m at 10 kn.
  EXPECT_NEAR(s.elapsed_s, 40.0 / (10 * 1852.0 / 3600.0), 1e-6);
  EXPECT_EQ(Count(news, DrillNews::Kind::kStarted), 1);
  EXPECT_EQ(Count(news, DrillNews::Kind::kGatePassed), 2);
}

TEST(DrillRun, GoingRoundAGateMissesItAndCostsItsWeight) {
  DrillRun run(TwoGates(), Weights{}, 0.0);
  std::vector<DrillNews> news;
  // Outside the first gate (x = 30), then in through the second.
  double t = Drive(&run, 0, 30, 0, 30, 40, 10, &news);
  t = Drive(&run, t, 30, 40, 10, 45, 10, &news);
  Drive(&run, t, 10, 45, 10, 60, 10, &news);
  EXPECT_EQ(run.status(), RunStatus::kFinished);
  const Score s = run.score();
  EXPECT_EQ(s.gates_passed, 1);
  EXPECT_EQ(s.gates_missed, 1);
  EXPECT_DOUBLE_EQ(s.total_pct, 100.0 - Weights{}.gate_missed);
  EXPECT_EQ(run.gates()[0].status, GateStatus::kMissed);
}

TEST(DrillRun, CrossingTheNextGateTheWrongWayIsCounted) {
  DrillRun run(TwoGates(), Weights{}, 0.0);
  std::vector<DrillNews> news;
  double t = Drive(&run, 0, 10, 0, 10, 20, 10, &news);   // first gate
  t = Drive(&run, t, 10, 20, 10, 60, 10, &news);          // second: finished
  EXPECT_EQ(run.score().wrong_way, 0);
  DrillRun back(TwoGates(), Weights{}, 0.0);
  news.clear();
  t = Drive(&back, 0, 10, 0, 10, 20, 10, &news);
  t = Drive(&back, t, 10, 20, 10, 5, 10, &news);          // back south over the first: already passed, ignored
  t = Drive(&back, t, 10, 5, 10, 60, 10, &news);          // over the first again (already passed) and the second
  EXPECT_EQ(back.score().wrong_way, 0);
  DrillRun wrong(TwoGates(), Weights{}, 0.0);
  news.clear();
  t = Drive(&wrong, 0, 10, 0, 10, 20, 10, &news);
  t = Drive(&wrong, t, 10, 20, 30, 60, 10, &news);        // round the second gate's end
  t = Drive(&wrong, t, 30, 60, 10, 60, 10, &news);
  t = Drive(&wrong, t, 10, 60, 10, 40, 10, &news);        // south over the second: wrong way
  EXPECT_EQ(wrong.score().wrong_way, 1);
  EXPECT_EQ(wrong.status(), RunStatus::kRunning);
  Drive(&wrong, t, 10, 40, 10, 60, 10, &news);
  EXPECT_EQ(wrong.status(), RunStatus::kFinished);
  EXPECT_DOUBLE_EQ(wrong.score().total_pct, 100.0 - Weights{}.wrong_way);
}

TEST(DrillRun, TheTimeLimitEndsTheRunAndMissesTheGatesLeft) {
  Drill d = TwoGates();
  d.time_limit_s = 5.0;
  DrillRun run(d, Weights{}, 0.0);
  std::vector<DrillNews> news;
  Drive(&run, 0, 10, 8, 10, 40, 3, &news);  // 30 m after the first gate at 3 kn: > 5 s
  EXPECT_EQ(run.status(), RunStatus::kTimedOut);
  EXPECT_EQ(run.score().gates_missed, 1);
  EXPECT_NEAR(run.score().elapsed_s, 5.0, 1e-9);
  // Never started within the limit: timed out from being made ready, every gate missed.
  DrillRun late(d, Weights{}, 0.0);
  news.clear();
  Drive(&late, 0, 30, 0, 30, 40, 3, &news);
  EXPECT_EQ(late.status(), RunStatus::kTimedOut);
  EXPECT_EQ(late.score().gates_missed, 2);
}

TEST(DrillRun, SpeedWindowsScoreTheRmsErrorBeyondTheTolerance) {
  Drill d = TwoGates();
  d.windows.push_back({0, 1, 20.0, 2.0});
  {
    DrillRun run(d, Weights{}, 0.0);
    std::vector<DrillNews> news;
    Drive(&run, 0, 10, 0, 10, 60, 21.5, &news);  // inside the tolerance
    EXPECT_DOUBLE_EQ(run.score().speed_rms_kn, 0.0);
    EXPECT_DOUBLE_EQ(run.score().total_pct, 100.0);
  }
  DrillRun run(d, Weights{}, 0.0);
  std::vector<DrillNews> news;
  Drive(&run, 0, 10, 0, 10, 60, 25.0, &news);  // 5 kn fast: 3 kn beyond the tolerance
  EXPECT_NEAR(run.score().speed_rms_kn, 3.0, 1e-9);
  EXPECT_NEAR(run.score().total_pct, 100.0 - 3.0 * Weights{}.speed_rms_kn, 1e-9);
}

TEST(DrillRun, GateSpeedLimitsMakeSpeedFaults) {
  Drill d = TwoGates();
  d.gates[1].max_speed_kn = 5.0;
  DrillRun run(d, Weights{}, 0.0);
  std::vector<DrillNews> news;
  Drive(&run, 0, 10, 0, 10, 60, 10, &news);
  EXPECT_EQ(run.score().speed_faults, 1);
  EXPECT_TRUE(run.gates()[1].speed_fault);
  EXPECT_FALSE(run.gates()[0].speed_fault);
}

TEST(DrillRun, LeavingTheInsidePolygonIsACorridorExit) {
  Drill d = TwoGates();
  d.inside = {{0, 0}, {0, 60}, {20, 60}, {20, 0}};
  DrillRun run(d, Weights{}, 0.0);
  std::vector<DrillNews> news;
  double t = Drive(&run, 0, 10, 0, 10, 20, 10, &news);
  t = Drive(&run, t, 10, 20, 25, 30, 10, &news);  // out
  t = Drive(&run, t, 25, 30, 10, 40, 10, &news);  // back in
  Drive(&run, t, 10, 40, 10, 55, 10, &news);
  EXPECT_EQ(run.score().corridor_exits, 1);
}

TEST(DrillRun, ContactsCountOnlyWhileRunningAndStopMissesTheRest) {
  DrillRun run(TwoGates(), Weights{}, 0.0);
  std::vector<DrillNews> news;
  run.Contact(false);  // ready: the clock has not started
  Drive(&run, 0, 10, 0, 10, 20, 10, &news);
  run.Contact(false);
  run.Contact(true);
  run.Stop(100.0, &news);
  const Score s = run.score();
  EXPECT_EQ(run.status(), RunStatus::kStopped);
  EXPECT_EQ(s.buoy_contacts, 1);
  EXPECT_EQ(s.boat_contacts, 1);
  EXPECT_EQ(s.gates_missed, 1);
  const Weights w;
  EXPECT_NEAR(s.total_pct, 100.0 - w.buoy_contact - w.boat_contact - w.gate_missed, 1e-9);
  double sum = 0;
  for (const auto& l : s.breakdown) sum += l.points;
  EXPECT_NEAR(100.0 - sum, s.total_pct, 1e-9);
}

TEST(DrillRun, TheTotalNeverGoesBelowZero) {
  Weights w;
  w.gate_missed = 80;
  DrillRun run(TwoGates(), w, 0.0);
  std::vector<DrillNews> news;
  run.Stop(1.0, &news);
  EXPECT_DOUBLE_EQ(run.score().total_pct, 0.0);
}

TEST(ReversalCounter, CountsChangesOfDirectionBeyondTheBandOnly) {
  ReversalCounter c(10.0);
  for (double v : {0.0, 3.0, -2.0, 4.0, 1.0}) c.Add(v);  // noise inside the band
  EXPECT_EQ(c.count(), 0);
  for (double v : {20.0, 30.0, 15.0, 5.0, 25.0, 40.0, 35.0}) c.Add(v);  // up, down (1), up (2), small dip
  EXPECT_EQ(c.count(), 2);
}

TEST(Geometry, SegmentsCrossAndPolygonsContain) {
  double u = 0;
  EXPECT_TRUE(SegmentsCross({0, -1}, {0, 1}, {-1, 0}, {1, 0}, &u));
  EXPECT_NEAR(u, 0.5, 1e-12);
  EXPECT_FALSE(SegmentsCross({2, -1}, {2, 1}, {-1, 0}, {1, 0}, &u));
  EXPECT_TRUE(InsidePolygon({{0, 0}, {0, 10}, {10, 10}, {10, 0}}, {5, 5}));
  EXPECT_FALSE(InsidePolygon({{0, 0}, {0, 10}, {10, 10}, {10, 0}}, {15, 5}));
}

}  // namespace
}  // namespace cox::exercise
