// A squall line arriving (issue 13): the front sweeps over the area at its
// own speed; a point ahead of it has the old wind exactly until the ramp
// reaches it, then the squall's, and a boat riding in the world feels it:
// the wind's drag on it turns from the old wind's way to the squall's as the
// line passes the boat, not before.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "physics/squall_front.h"
#include "physics/wind_field.h"
#include "physics/world.h"

namespace cox::physics {
namespace {

/// 4 m/s from the east, ahead; 16 m/s from the west behind a front that
/// comes from the west (moving east) at 10 m/s and crosses x = 0 at t = 10 s.
SquallFront WestFront() {
  SquallFront f;
  f.from_deg = 270.0;
  f.speed_mps = 10.0;
  f.x_m = 0.0;
  f.y_m = 0.0;
  f.pass_s = 10.0;
  f.ramp_m = 100.0;
  f.behind.speed_mps = 16.0;
  f.behind.from_deg = 270.0;
  f.behind.gust_mps = 4.0;
  f.behind.gust_period_s = 6.0;
  return f;
}

WindParams EastWind() {
  WindParams w;
  w.speed_mps = 4.0;
  w.from_deg = 90.0;
  w.gust_mps = 0.0;
  return w;
}

TEST(SquallFront, APointAheadHasTheOldWindExactlyUntilTheRampReachesIt) {
  const WindField old_only(EastWind());
  const WindField with(EastWind(), WestFront());
  const WindField squall_only(WestFront().behind);
  const Eigen::Vector3d p(500.0, 30.0, 2.0);
  // The ramp's leading edge (50 m ahead of the line) reaches x = 500 at t = 10 + 450 / 10 = 55 s;
  // its trailing edge passes it at t = 65 s.
  for (double t = 0.0; t < 55.0; t += 0.5) {
    ASSERT_EQ(with.At(p, t), old_only.At(p, t)) << "t " << t;
  }
  for (double t = 65.0; t < 120.0; t += 0.5) {
    ASSERT_EQ(with.At(p, t), squall_only.At(p, t)) << "t " << t;
  }
  // Across the ramp the east wind gives way to the west wind, monotonically in its mean.
  const Eigen::Vector3d mid = with.At(p, 60.0);
  EXPECT_GT(mid.x(), old_only.At(p, 60.0).x());
  EXPECT_LT(mid.x(), squall_only.At(p, 60.0).x());
  // The same moment, a point 300 m further east still has the old wind; one 300 m west the squall.
  EXPECT_EQ(with.At(p + Eigen::Vector3d(300, 0, 0), 60.0), old_only.At(p + Eigen::Vector3d(300, 0, 0), 60.0));
  EXPECT_EQ(with.At(p - Eigen::Vector3d(300, 0, 0), 60.0), squall_only.At(p - Eigen::Vector3d(300, 0, 0), 60.0));
  // Along the line (north-south) nothing changes: the front is straight.
  // (to rounding: the winds' unit vectors carry a 1e-16 north component)
  EXPECT_LT((with.At(Eigen::Vector3d(500, -2000, 2), 60.0) - with.At(Eigen::Vector3d(500, 2000, 2), 60.0)).norm(), 1e-9);
  EXPECT_NEAR(AheadOfFront(WestFront(), 500, -2000, 60.0), AheadOfFront(WestFront(), 500, 2000, 60.0), 1e-9);
}

TEST(SquallFront, TheShareIsSmoothAndBoundedAcrossTheRamp) {
  const SquallFront f = WestFront();
  EXPECT_EQ(SquallShare(f, 51.0), 0.0);
  EXPECT_EQ(SquallShare(f, -51.0), 1.0);
  EXPECT_DOUBLE_EQ(SquallShare(f, 0.0), 0.5);
  double last = 0.0;
  for (double d = 50.0; d >= -50.0; d -= 1.0) {
    const double s = SquallShare(f, d);
    EXPECT_GE(s, last);
    last = s;
  }
}

TEST(SquallFront, BadFrontsAreRefusedByField) {
  SquallFront f = WestFront();
  f.speed_mps = 0.0;
  try {
    WindField w(EastWind(), f);
    FAIL() << "a front that does not move was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("squall.speed_mps"), std::string::npos) << e.what();
  }
  f = WestFront();
  f.behind.speed_mps = 99.0;
  try {
    WindField w(EastWind(), f);
    FAIL() << "a 99 m/s squall was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("squall.wind.speed_mps"), std::string::npos) << e.what();
  }
  World w;
  f.behind.speed_mps = 99.0;
  EXPECT_THROW(w.SetSquall(f), std::invalid_argument);
  EXPECT_FALSE(w.params().squall.has_value()) << "a refused squall changed the world";
}

TEST(SquallFront, ABoatAheadOfTheFrontFeelsTheOldWindUntilTheFrontPassesIt) {
  WorldParams p;
  p.rate_hz = 120.0;
  p.wind = EastWind();
  p.shadow.enabled = false;
  World w(p);
  BoatDef d;
  d.name = "red";
  d.spawn = {300.0, 0.0, 0.0};  // heading north: the winds are on its beam
  d.controls = {0.0, Gear::kNeutral, 0.0};
  const BoatId id = w.AddBoat(d);
  w.StepFor(2.0);
  // The line is 600 m west of the boat now and crosses it 60 s from now.
  SquallFront f = WestFront();
  f.pass_s = w.time_s() + 30.0;
  f.x_m = 0.0;
  f.speed_mps = 10.0;
  w.SetSquall(f);
  const double passes = f.pass_s + 300.0 / f.speed_mps;  // the line at the boat
  int ahead_samples = 0, behind_samples = 0;
  while (w.time_s() < passes + 20.0) {
    w.StepFor(0.5);
    const BoatState b = w.Boat(id);
    const double t = w.time_s();
    const double ahead = AheadOfFront(f, b.com_m.x(), b.com_m.y(), t);
    if (ahead > 0.5 * f.ramp_m + 5.0) {
      // Ahead: the east wind pushes it west, and the world's wind there is the old wind.
      ASSERT_LT(b.air_force_n.x(), 0.0) << "t " << t << ": ahead of the front the wind is from the east";
      ASSERT_EQ(w.WindAt(b.com_m), WindField(EastWind()).At(b.com_m, t));
      ++ahead_samples;
    } else if (ahead < -0.5 * f.ramp_m - 5.0) {
      ASSERT_GT(b.air_force_n.x(), 0.0) << "t " << t << ": behind the front the squall blows from the west";
      ++behind_samples;
    }
  }
  EXPECT_GT(ahead_samples, 40);
  EXPECT_GT(behind_samples, 10);
  // Cleared: the old wind everywhere again.
  w.SetSquall(std::nullopt);
  EXPECT_EQ(w.WindAt(w.Boat(id).com_m), WindField(EastWind()).At(w.Boat(id).com_m, w.time_s()));
}

}  // namespace
}  // namespace cox::physics
