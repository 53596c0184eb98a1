// A collision reaches the motion platform as a bump: the contact force is in
// the boat's acceleration, so in the specific force at the helm the washout
// takes in (server/app/motion_output.cpp feeds it after every step); the
// washout scales and clamps it and the platform stays inside its limits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/units.h"
#include "motion/motion_config.h"
#include "motion/motion_cueing.h"
#include "physics/world.h"
#include "launch.h"

namespace cox::physics {
namespace {

BoatId Launch(World& w, const std::string& name, double y, double heading_deg, double kn) {
  return test_support::Launch(w, name, 0.0, y, heading_deg, kn);
}

struct Cue {
  double peak_sf_x_mps2{0};   // the boat: largest |specific force| along the hull at the helm
  double surge_before_m{0};   // the platform: largest |surge| before the touch
  double surge_after_m{0};    // ... within 0.5 s after it
  double felt_before_mps2{0}; // largest |felt| along x before the touch
  double felt_after_mps2{0};  // ... within 0.5 s after it
  bool inside_limits{true};
};

Cue Crash(bool contacts) {
  WorldParams p;
  p.rate_hz = 240.0;
  p.contacts.enabled = contacts;
  World w(p);
  const BoatId a = Launch(w, "alpha", -6.0, 0.0, 15.0);
  Launch(w, "bravo", 6.0, 180.0, 15.0);
  const motion::MotionConfig mc;
  motion::MotionCueing cueing(mc.washout, mc.geometry, mc.limits);
  motion::MotionCueingState state;
  Cue c;
  double touched = -1.0;
  // Where the hulls would meet without contacts too (bows ~5 m apart at 15.4 m/s).
  const double meet_s = 5.0 / (2.0 * KnotsToMps(15.0));
  while (w.time_s() < 1.5) {
    w.Step();
    const BoatState b = w.Boat(a);
    motion::WashoutInput in;
    in.specific_force_mps2 = b.specific_force_helm_mps2;
    in.angular_velocity_radps = b.angular_velocity_radps;
    const motion::PlatformCommand cmd = cueing.Step(in, w.dt_s(), state);
    if (touched < 0.0 && (w.touching_pairs() > 0 || (!contacts && w.time_s() >= meet_s))) touched = w.time_s();
    const double surge = std::fabs(cmd.pose.x_m);
    if (touched < 0.0) {
      c.surge_before_m = std::max(c.surge_before_m, surge);
      if (w.time_s() > 0.1) c.felt_before_mps2 = std::max(c.felt_before_mps2, std::fabs(cmd.felt_specific_force_mps2.x()));
    } else if (w.time_s() < touched + 0.5) {
      c.surge_after_m = std::max(c.surge_after_m, surge);
      c.felt_after_mps2 = std::max(c.felt_after_mps2, std::fabs(cmd.felt_specific_force_mps2.x()));
      c.peak_sf_x_mps2 = std::max(c.peak_sf_x_mps2, std::fabs(b.specific_force_helm_mps2.x()));
    }
    for (int i = 0; i < 6; ++i) {
      const double v[6] = {cmd.pose.x_m, cmd.pose.y_m, cmd.pose.z_m, cmd.pose.roll_rad, cmd.pose.pitch_rad,
                           cmd.pose.yaw_rad};
      if (std::fabs(v[i]) > mc.limits.excursion[static_cast<size_t>(i)] + 1e-9) c.inside_limits = false;
    }
  }
  return c;
}

TEST(ContactCue, AHeadOnHitIsABumpOnThePlatformWithinItsLimits) {
  const Cue c = Crash(true);
  std::printf("boat peak |f_x| %.0f m/s^2; platform surge %.4f m before, %.4f m after; felt %.2f -> %.2f m/s^2\n",
              c.peak_sf_x_mps2, c.surge_before_m, c.surge_after_m, c.felt_before_mps2, c.felt_after_mps2);
  EXPECT_GT(c.peak_sf_x_mps2, 5.0 * kGravity_mps2) << "the crash is in the helm's specific force";
  EXPECT_GT(c.surge_after_m, 0.01) << "the platform surges";
  EXPECT_GT(c.surge_after_m, c.surge_before_m + 0.02) << "a bump, beyond the coasting";
  EXPECT_GT(c.felt_after_mps2, 2.0 * c.felt_before_mps2) << "felt by the driver";
  EXPECT_TRUE(c.inside_limits);
}

TEST(ContactCue, WithoutContactsThereIsNoBump) {
  const Cue c = Crash(false);
  std::printf("boat peak |f_x| %.0f m/s^2; platform surge %.4f m before, %.4f m after; felt %.2f -> %.2f m/s^2\n",
              c.peak_sf_x_mps2, c.surge_before_m, c.surge_after_m, c.felt_before_mps2, c.felt_after_mps2);
  EXPECT_LT(c.peak_sf_x_mps2, 1.0 * kGravity_mps2);
  EXPECT_LT(c.surge_after_m, c.surge_before_m + 0.01);
  EXPECT_LT(c.felt_after_mps2, 1.5 * c.felt_before_mps2);
}

}  // namespace
}  // namespace cox::physics
