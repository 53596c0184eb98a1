// End-to-end motion cueing: whatever comes in, the platform is never
// commanded outside seed 000 Table 1 or its stroke, and never jumps.
#include "motion/motion_cueing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include "math/units.h"

namespace cox::motion {
namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = M_PI / 180.0;

// Checks every command of a run against the limits and the previous two.
class LimitChecker {
 public:
  LimitChecker(const MotionCueing& mc, double dt) : mc_(mc), dt_(dt) {}

  void Check(const PlatformCommand& c) {
    const PlatformLimits& l = mc_.limits();
    const Vector6d p = ToVector(c.pose);
    ASSERT_TRUE(p.allFinite());
    for (int i = 0; i < 6; ++i) {
      ASSERT_LE(std::abs(p[i]), l.excursion[i] * (1 + 1e-12)) << kAxisNames[i] << " step " << n_;
    }
    ASSERT_TRUE(mc_.platform().Fits(c.lengths_m)) << "stroke, step " << n_;
    for (double len : c.lengths_m) ASSERT_TRUE(std::isfinite(len));
    // Velocity and acceleration from the commanded poses (first/second
    // differences); a fresh state stands still in neutral before step 0.
    {
      for (int i = 0; i < 6; ++i) {
        const double v = (p[i] - p1_[i]) / dt_;
        ASSERT_LE(std::abs(v), AxisVelocityLimit(l, i) * (1 + 1e-9) + 1e-12)
            << kAxisNames[i] << " velocity, step " << n_ << " flags " << FlagNames(c.flags);
        const double a = (v - v1_[i]) / dt_;
        ASSERT_LE(std::abs(a), AxisAccelerationLimit(l, i) * (1 + 1e-6) + 1e-9)
            << kAxisNames[i] << " acceleration, step " << n_ << " flags " << FlagNames(c.flags);
        max_accel_[i] = std::max(max_accel_[i], std::abs(a));
        v1_[i] = v;
      }
    }
    ASSERT_FALSE(c.flags & kFlagStrokeStep) << "the stroke backstop fired, step " << n_;
    p1_ = p;
    flags_ |= c.flags;
    ++n_;
  }
  uint32_t flags() const { return flags_; }
  const Vector6d& max_accel() const { return max_accel_; }

 private:
  const MotionCueing& mc_;
  double dt_;
  int n_{0};
  Vector6d p1_{Vector6d::Zero()}, v1_{Vector6d::Zero()}, max_accel_{Vector6d::Zero()};
  uint32_t flags_{0};
};

MotionCueing DefaultCueing() {
  return MotionCueing(WashoutParams{}, StewartGeometry{}, PlatformLimits{});
}

TEST(MotionCueing, SurgeStepThroughTheLimitsKeepsTheReferenceShape) {
  MotionCueing mc = DefaultCueing();
  MotionCueingState s;
  WashoutInput in;
  in.specific_force_mps2 = {2.0, 0, kG};
  LimitChecker check(mc, 0.01);
  PlatformCommand c;
  double peak = 0;
  for (int k = 0; k < 1000; ++k) {
    c = mc.Step(in, 0.01, s);
    check.Check(c);
    peak = std::max(peak, c.pose.x_m);
  }
  EXPECT_NEAR(peak, 0.062, 0.062 * 0.05);
  EXPECT_NEAR(c.pose.pitch_rad, std::asin(2.0 / kG), 1e-6);
  EXPECT_NEAR(c.felt_specific_force_mps2.x(), 2.0, 0.1);
  EXPECT_EQ(check.flags() & (kFlagExcursion | kFlagWorkspace | kFlagVelocity), 0u)
      << FlagNames(check.flags());
}

TEST(MotionCueing, HostileInputsNeverLeaveTheLimitsNorJump) {
  MotionCueing mc = DefaultCueing();
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::mt19937 rng(1234);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  for (double rate : {60.0, 240.0, 1000.0}) {
    const double dt = 1.0 / rate;
    MotionCueingState s;
    LimitChecker check(mc, dt);
    Eigen::Vector3d walk_f(0, 0, kG), walk_w(0, 0, 0);
    const int n = static_cast<int>(30.0 * rate);
    for (int k = 0; k < n; ++k) {
      // A random walk of force and rate, with spikes, NaN and inf thrown in.
      for (int i = 0; i < 3; ++i) {
        walk_f[i] += 20.0 * std::sqrt(dt) * noise(rng);
        walk_w[i] += 3.0 * std::sqrt(dt) * noise(rng);
      }
      WashoutInput in{walk_f, walk_w};
      switch (pick(rng)) {
        case 0:
          in.specific_force_mps2 = {50 * kG, -50 * kG, 50 * kG};
          break;  // collision
        case 1:
          in.specific_force_mps2.x() = nan;
          break;
        case 2:
          in.angular_velocity_radps.z() = inf;
          break;
        case 3:
          in.angular_velocity_radps = {40.0, -40.0, 40.0};
          break;  // absurd rates
        default:
          break;
      }
      const PlatformCommand c = mc.Step(in, dt, s);
      check.Check(c);
      if (::testing::Test::HasFatalFailure()) return;
    }
    std::printf(
        "[%4.0f Hz] flags seen: %s; max |accel| surge..yaw: %.2f %.2f %.2f m/s^2, "
        "%.0f %.0f %.0f deg/s^2\n",
        rate, FlagNames(check.flags()).c_str(), check.max_accel()[0], check.max_accel()[1],
        check.max_accel()[2], check.max_accel()[3] / kDeg, check.max_accel()[4] / kDeg,
        check.max_accel()[5] / kDeg);
    EXPECT_TRUE(check.flags() & kFlagInputInvalid);
    EXPECT_TRUE(check.flags() & kFlagInputClipped);
  }
}

TEST(MotionCueing, SingleFiftyGSpikeDoesNotJumpThePlatform) {
  MotionCueing mc = DefaultCueing();
  MotionCueingState s;
  LimitChecker check(mc, 1.0 / 240);
  WashoutInput calm;
  for (int k = 0; k < 240; ++k) check.Check(mc.Step(calm, 1.0 / 240, s));
  WashoutInput spike;
  spike.specific_force_mps2 = {-50 * kG, 20 * kG, 50 * kG};
  spike.angular_velocity_radps = {10, 10, 10};
  const PlatformCommand c = mc.Step(spike, 1.0 / 240, s);
  check.Check(c);
  // One step after a collision the platform has barely moved.
  EXPECT_LE(std::abs(c.pose.x_m), 0.5 * kG * std::pow(1.0 / 240, 2) * 1.01);  // a_max dt^2
  for (int k = 0; k < 2400; ++k) check.Check(mc.Step(calm, 1.0 / 240, s));
  EXPECT_LT(s.limiter.pose.cwiseAbs().maxCoeff(), 1e-3) << "back to neutral";
}

TEST(MotionCueing, PoseBeyondTheStrokeIsScaledTowardNeutralAndFlagged) {
  // A short-stroke platform: the Table 1 box no longer fits.
  StewartGeometry g;
  g.min_length_m = 0.85;
  g.max_length_m = 0.97;
  MotionCueing mc(WashoutParams{}, g, PlatformLimits{});
  Vector6d big;
  big << 0.08, 0.0, 0.0, 20 * kDeg, 20 * kDeg, 0.0;
  Vector6d fitted;
  const double s = FitToStroke(mc.platform(), big, fitted);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  EXPECT_TRUE(mc.platform().Fits(FromVector(fitted)));
  EXPECT_FALSE(mc.platform().Fits(FromVector(big * std::min(1.0, s + 1e-6))));
  // Through the whole chain, a strong sustained surge and sway tilt gets flagged.
  MotionCueingState st;
  WashoutInput in;
  in.specific_force_mps2 = {4.0, 4.0, kG};
  LimitChecker check(mc, 0.01);
  for (int k = 0; k < 1500; ++k) check.Check(mc.Step(in, 0.01, st));
  EXPECT_TRUE(check.flags() & kFlagWorkspace) << FlagNames(check.flags());
}

TEST(MotionCueing, ExcursionBoxHoldsUnderSustainedExtremeInput) {
  WashoutParams w;
  w.tilt.limit_rad = 40 * kDeg;  // a tilt the box must cut at 25 deg
  MotionCueing mc(w, StewartGeometry{}, PlatformLimits{});
  MotionCueingState s;
  WashoutInput in;
  in.specific_force_mps2 = {0.0, 0.0, kG};
  in.angular_velocity_radps = {1.5, 0, 0};  // 86 deg/s of roll for 5 s
  LimitChecker check(mc, 0.005);
  for (int k = 0; k < 1000; ++k) check.Check(mc.Step(in, 0.005, s));
  EXPECT_TRUE(check.flags() & (kFlagExcursion | kFlagWorkspace)) << FlagNames(check.flags());
}

TEST(MotionCueing, BrakingSpeedStopsExactlyWithinTheDistance) {
  // Stopping from BrakingSpeed(d) in steps of a*dt covers at most d.
  for (double d : {0.0, 1e-6, 3e-4, 0.01, 0.085, 1.3}) {
    const double a = 4.9, dt = 1.0 / 240;
    double v = BrakingSpeed(d, a, dt), x = 0;
    while (v > 0) {
      x += v * dt;
      v -= a * dt;
    }
    EXPECT_LE(x, d * (1 + 1e-12) + 1e-15) << d;
    EXPECT_GE(x, d * 0.999 - 1e-12) << "uses the distance it has, " << d;
  }
}

TEST(MotionCueing, BoatResetGlidesBackToNeutralWithoutAJump) {
  MotionCueing mc = DefaultCueing();
  MotionCueingState s;
  LimitChecker check(mc, 0.01);
  WashoutInput in;
  in.specific_force_mps2 = {3.0, -2.0, kG};
  in.angular_velocity_radps = {0.4, 0.3, -0.5};
  for (int k = 0; k < 150; ++k) check.Check(mc.Step(in, 0.01, s));
  ASSERT_GT(s.limiter.pose.cwiseAbs().maxCoeff(), 0.05);
  mc.ResetWashout(s);  // the boat respawns at rest
  for (int k = 0; k < 1000; ++k) check.Check(mc.Step(WashoutInput{}, 0.01, s));
  EXPECT_LT(s.limiter.pose.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(MotionCueing, SameInputGivesBitIdenticalCommands) {
  // Recordings are replayed for the debrief: the platform must replay too.
  auto run = [] {
    MotionCueing mc = DefaultCueing();
    MotionCueingState s;
    std::mt19937 rng(77);
    std::normal_distribution<double> n(0.0, 2.0);
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the command bytes
    for (int k = 0; k < 3000; ++k) {
      WashoutInput in{{n(rng), n(rng), kG + n(rng)}, {0.2 * n(rng), 0.2 * n(rng), 0.2 * n(rng)}};
      const PlatformCommand c = mc.Step(in, 1.0 / 240, s);
      const Vector6d p = ToVector(c.pose);
      const unsigned char* b = reinterpret_cast<const unsigned char*>(p.data());
      for (size_t i = 0; i < sizeof(double) * 6; ++i) h = (h ^ b[i]) * 1099511628211ull;
      b = reinterpret_cast<const unsigned char*>(c.lengths_m.data());
      for (size_t i = 0; i < sizeof(double) * 6; ++i) h = (h ^ b[i]) * 1099511628211ull;
      h = (h ^ c.flags) * 1099511628211ull;
    }
    return h;
  };
  EXPECT_EQ(run(), run());
}

// Against the hand-computed 0.9116 m (stewart_test.cpp derives it), not
// against neutral_length_m(), which is the same IK call.
TEST(MotionCueing, NeutralCommandHasNeutralLengths) {
  const MotionCueing mc = DefaultCueing();
  const PlatformCommand c = mc.Neutral();
  const double hand = std::sqrt(0.75 * 0.75 + 0.8 * 0.8 + 0.55 * 0.55 -
                                2.0 * 0.8 * 0.55 * std::cos(40.0 * cox::kPi / 180.0));
  for (double l : c.lengths_m) EXPECT_NEAR(l, hand, 1e-9);
}

}  // namespace
}  // namespace cox::motion
