// The washout against SPEC §1's reference figures and the behaviour a
// driver on the platform would notice.
#include "motion/washout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "motion/saturation.h"

namespace cox::motion {
namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = M_PI / 180.0;

struct StepFigures {
  double peak_mm{-1e9}, peak_t{0}, dip_mm{1e9}, dip_t{0};
  double x_end_mm{0}, pitch_end_deg{0}, felt_x_end{0};
  double max_pitch_rate_degps{0};
  double ramp_end_t{0};  // first time pitch is within 0.01 deg of its final value
};

// SPEC §1: 2 m/s^2 surge step for 10 s with the reference parameters.
StepFigures RunSurgeStep(double rate_hz) {
  Washout w(WashoutParams{});  // defaults are the SPEC reference set
  WashoutState s;
  WashoutInput in;
  in.specific_force_mps2 = {2.0, 0.0, kG};
  const double dt = 1.0 / rate_hz;
  const int n = static_cast<int>(std::lround(10.0 * rate_hz));
  StepFigures f;
  double prev_pitch = 0;
  const double final_pitch = std::asin(2.0 / kG) / kDeg;
  for (int k = 1; k <= n; ++k) {
    const WashoutOutput o = w.Step(in, dt, s);
    const double t = k * dt, x_mm = o.pose.x_m * 1e3, pitch = o.pose.pitch_rad / kDeg;
    if (x_mm > f.peak_mm) {
      f.peak_mm = x_mm;
      f.peak_t = t;
    }
    if (x_mm < f.dip_mm) {
      f.dip_mm = x_mm;
      f.dip_t = t;
    }
    f.max_pitch_rate_degps = std::max(f.max_pitch_rate_degps, (pitch - prev_pitch) / dt);
    if (f.ramp_end_t == 0 && std::abs(pitch - final_pitch) < 0.01) f.ramp_end_t = t;
    prev_pitch = pitch;
    f.x_end_mm = x_mm;
    f.pitch_end_deg = pitch;
    f.felt_x_end = o.felt_specific_force_mps2.x();
  }
  return f;
}

void ExpectWithin5Percent(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 0.05 * std::abs(want)) << what;
}

class SurgeStepReference : public ::testing::TestWithParam<double> {};

TEST_P(SurgeStepReference, MatchesSpecFiguresWithin5Percent) {
  const StepFigures f = RunSurgeStep(GetParam());
  std::printf(
      "[%5.0f Hz] peak %+.2f mm at %.3f s, dip %+.2f mm at %.2f s, x(10 s) %+.3f mm, "
      "pitch %.3f deg (ramp %.3f deg/s, done %.2f s), felt fx %.3f m/s^2\n",
      GetParam(), f.peak_mm, f.peak_t, f.dip_mm, f.dip_t, f.x_end_mm, f.pitch_end_deg,
      f.max_pitch_rate_degps, f.ramp_end_t, f.felt_x_end);
  ExpectWithin5Percent(f.peak_mm, 62.0, "surge peak [mm]");
  ExpectWithin5Percent(f.peak_t, 0.7, "surge peak time [s]");
  ExpectWithin5Percent(f.dip_mm, -28.0, "surge dip [mm]");
  ExpectWithin5Percent(f.dip_t, 4.0, "surge dip time [s] ('near 4 s')");
  EXPECT_LT(std::abs(f.x_end_mm), 0.05 * 62.0) << "back to ~0 by 10 s";
  ExpectWithin5Percent(f.pitch_end_deg, std::asin(2.0 / kG) / kDeg, "final pitch (nose up)");
  EXPECT_NEAR(f.max_pitch_rate_degps, 3.0, 1e-6) << "ramps at exactly the 3 deg/s tilt-rate limit";
  ExpectWithin5Percent(f.ramp_end_t, 11.77 / 3.0, "ramp duration asin(2/g) / 3 deg/s");
  ExpectWithin5Percent(f.felt_x_end, 2.0, "felt specific force at 10 s");
}

// The discretisation is exact ZOH, so the figures hold from 60 Hz to 1 kHz.
INSTANTIATE_TEST_SUITE_P(Rates, SurgeStepReference, ::testing::Values(60.0, 100.0, 240.0, 1000.0));

TEST(Washout, AtRestStaysExactlyInNeutral) {
  Washout w(WashoutParams{});
  WashoutState s;
  for (int k = 0; k < 1000; ++k) {
    const WashoutOutput o = w.Step(WashoutInput{}, 1.0 / 240, s);
    ASSERT_EQ(ToVector(o.pose).cwiseAbs().maxCoeff(), 0.0);
    ASSERT_EQ(o.flags, 0u);
  }
}

TEST(Washout, ForwardAccelerationPitchesNoseUpAndBrakingNoseDown) {
  Washout w(WashoutParams{});
  WashoutState up, down;
  WashoutInput accel, brake;
  accel.specific_force_mps2 = {1.5, 0, kG};
  brake.specific_force_mps2 = {-1.5, 0, kG};
  WashoutOutput a, b;
  for (int k = 0; k < 600; ++k) {
    a = w.Step(accel, 0.01, up);
    b = w.Step(brake, 0.01, down);
  }
  EXPECT_GT(a.pose.pitch_rad, 0.1);
  EXPECT_LT(b.pose.pitch_rad, -0.1);
  EXPECT_NEAR(a.pose.pitch_rad, -b.pose.pitch_rad, 1e-9);
  EXPECT_NEAR(a.felt_specific_force_mps2.x(), 1.5, 0.05) << "gravity supplies the sustained push";
}

TEST(Washout, SustainedPortForceRollsStarboardDown) {
  Washout w(WashoutParams{});
  WashoutState s;
  WashoutInput in;
  in.specific_force_mps2 = {0, 1.0, kG};  // boat turning to port: felt toward port in f
  WashoutOutput o;
  for (int k = 0; k < 1000; ++k) o = w.Step(in, 0.01, s);
  EXPECT_NEAR(o.pose.roll_rad, std::asin(1.0 / kG), 1e-3);
  EXPECT_NEAR(o.felt_specific_force_mps2.y(), 1.0, 0.05);
  EXPECT_NEAR(o.pose.y_m, 0.0, 1e-3) << "sway washes back to neutral";
}

TEST(Washout, SustainedHeaveReturnsToNeutralWithoutTilt) {
  Washout w(WashoutParams{});
  WashoutState s;
  WashoutInput in;
  in.specific_force_mps2 = {0, 0, kG + 2.0};
  double peak = 0;
  WashoutOutput o;
  for (int k = 0; k < 1500; ++k) {
    o = w.Step(in, 0.01, s);
    peak = std::max(peak, o.pose.z_m);
  }
  EXPECT_GT(peak, 0.05);
  EXPECT_LT(std::abs(o.pose.z_m), 1e-4);
  EXPECT_EQ(o.pose.roll_rad, 0.0);
  EXPECT_EQ(o.pose.pitch_rad, 0.0);
}

TEST(Washout, RotationOnsetFollowsTheRateThenWashesOut) {
  Washout w(WashoutParams{});
  WashoutState s;
  WashoutInput in;
  in.angular_velocity_radps = {0.2, 0, 0};  // roll rate, starboard going down
  WashoutOutput o;
  for (int k = 0; k < 10; ++k) o = w.Step(in, 0.01, s);
  EXPECT_NEAR(o.pose.roll_rad, 0.2 * 0.1, 0.2 * 0.1 * 0.15) << "onset ~ rate * t";
  in.angular_velocity_radps.setZero();
  for (int k = 0; k < 2000; ++k) o = w.Step(in, 0.01, s);
  EXPECT_LT(std::abs(o.pose.roll_rad), 1e-4);
}

TEST(Washout, BowUpPitchRateGivesPositivePitch) {
  Washout w(WashoutParams{});
  WashoutState s;
  WashoutInput in;
  in.angular_velocity_radps = {0, -0.1, 0};  // right-handed about port axis: bow up
  WashoutOutput o;
  for (int k = 0; k < 20; ++k) o = w.Step(in, 0.01, s);
  EXPECT_GT(o.pose.pitch_rad, 0.0);
  in.angular_velocity_radps = {0, 0, -0.1};  // about up axis, negative: bow to starboard
  WashoutState s2;
  for (int k = 0; k < 20; ++k) o = w.Step(in, 0.01, s2);
  EXPECT_GT(o.pose.yaw_rad, 0.0);
}

TEST(Washout, NonFiniteInputIsReplacedByRestAndFlagged) {
  Washout w(WashoutParams{});
  WashoutState s;
  WashoutInput in;
  in.specific_force_mps2 = {NAN, 0, kG};
  const WashoutOutput o = w.Step(in, 0.01, s);
  EXPECT_TRUE(o.flags & kFlagInputInvalid);
  EXPECT_TRUE(IsFinite(o.pose));
  EXPECT_EQ(ToVector(o.pose).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Washout, FiftyGSpikeIsClippedToTheForceLimit) {
  Washout w(WashoutParams{});
  WashoutState clipped, half_g;
  WashoutInput spike, limit;
  spike.specific_force_mps2 = {50 * kG, -50 * kG, 50 * kG};
  limit.specific_force_mps2 = {0.5 * kG, -0.5 * kG, 1.5 * kG};
  const WashoutOutput a = w.Step(spike, 0.01, clipped);
  const WashoutOutput b = w.Step(limit, 0.01, half_g);
  EXPECT_TRUE(a.flags & kFlagInputClipped);
  EXPECT_NEAR((ToVector(a.pose) - ToVector(b.pose)).norm(), 0.0, 1e-15);
}

TEST(Washout, TiltIsRateAndAngleLimited) {
  WashoutParams p;
  p.tilt.limit_rad = 10 * kDeg;
  Washout w(p);
  WashoutState s;
  WashoutInput in;
  in.specific_force_mps2 = {4.0, 0, kG};  // asin(4/g) = 24 deg > 10 deg limit
  WashoutOutput o;
  bool saw_rate = false;
  for (int k = 0; k < 1000; ++k) {
    o = w.Step(in, 0.01, s);
    saw_rate |= (o.flags & kFlagTiltRate) != 0;
  }
  EXPECT_TRUE(saw_rate);
  EXPECT_TRUE(o.flags & kFlagTiltLimit);
  EXPECT_NEAR(o.tilt_pitch_rad, 10 * kDeg, 1e-12);
}

TEST(Washout, InvalidParametersNameTheField) {
  WashoutParams p;
  p.translational_hp[2].wb_radps = 0.0;
  try {
    Washout w(p);
    FAIL() << "accepted wb = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("translational_hp.heave.wb_radps"), std::string::npos)
        << e.what();
  }
  p = WashoutParams{};
  p.tilt.rate_limit_radps = -1;
  EXPECT_THROW(Washout{p}, std::invalid_argument);
}

TEST(Washout, ChangingDtMidRunStaysContinuous) {
  Washout w(WashoutParams{});
  WashoutState s;
  WashoutInput in;
  in.specific_force_mps2 = {2.0, 0, kG};
  WashoutOutput o;
  for (int k = 0; k < 50; ++k) o = w.Step(in, 0.01, s);
  const double x = o.pose.x_m;
  o = w.Step(in, 0.001, s);
  EXPECT_NEAR(o.pose.x_m, x, 1e-3);
}

}  // namespace
}  // namespace cox::motion
