// Attitude conventions (docs/conventions.md): roll > 0 starboard down,
// pitch > 0 bow up, yaw > 0 bow to starboard, in a frame x fwd, y port, z up.
#include "motion/platform_pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cox::motion {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(PlatformPose, PositivePitchRaisesTheBow) {
  const Eigen::Vector3d bow = AttitudeRotation(0, 10 * kDeg, 0) * Eigen::Vector3d::UnitX();
  EXPECT_GT(bow.z(), 0.17);
}

TEST(PlatformPose, PositiveRollLowersStarboard) {
  const Eigen::Vector3d starboard = AttitudeRotation(10 * kDeg, 0, 0) * -Eigen::Vector3d::UnitY();
  EXPECT_LT(starboard.z(), -0.17);
}

TEST(PlatformPose, PositiveYawTurnsTheBowToStarboard) {
  const Eigen::Vector3d bow = AttitudeRotation(0, 0, 10 * kDeg) * Eigen::Vector3d::UnitX();
  EXPECT_LT(bow.y(), -0.17);  // starboard is -y
}

TEST(PlatformPose, RotationDerivativesMatchFiniteDifferences) {
  const double r = 0.2, p = -0.3, y = 0.4, h = 1e-6;
  const auto d = AttitudeRotationDerivatives(r, p, y);
  EXPECT_LT(
      (d[0] - (AttitudeRotation(r + h, p, y) - AttitudeRotation(r - h, p, y)) / (2 * h)).norm(),
      1e-9);
  EXPECT_LT(
      (d[1] - (AttitudeRotation(r, p + h, y) - AttitudeRotation(r, p - h, y)) / (2 * h)).norm(),
      1e-9);
  EXPECT_LT(
      (d[2] - (AttitudeRotation(r, p, y + h) - AttitudeRotation(r, p, y - h)) / (2 * h)).norm(),
      1e-9);
}

TEST(PlatformPose, AttitudeRatesIntegrateTheBodyRates) {
  // Integrating the Euler-rate transform reproduces the rotation obtained by
  // composing small body rotations (R_dot = R [omega]x).
  const Eigen::Vector3d omega(0.3, -0.2, 0.5);
  double roll = 0.1, pitch = 0.2, yaw = -0.1;
  Eigen::Matrix3d r = AttitudeRotation(roll, pitch, yaw);
  const double dt = 1e-5;
  for (int k = 0; k < 100000; ++k) {
    const Eigen::Vector3d rates = AttitudeRates(omega, roll, pitch);
    roll += rates[0] * dt;
    pitch += rates[1] * dt;
    yaw += rates[2] * dt;
    Eigen::Matrix3d w;
    w << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
    r = r * (Eigen::Matrix3d::Identity() + w * dt + 0.5 * w * w * dt * dt);
  }
  EXPECT_LT((AttitudeRotation(roll, pitch, yaw) - r).norm(), 1e-4);
}

TEST(PlatformPose, VectorRoundTrip) {
  const PlatformPose p{1, 2, 3, 4, 5, 6};
  const PlatformPose q = FromVector(ToVector(p));
  EXPECT_EQ(ToVector(q), ToVector(p));
  EXPECT_STREQ(kAxisNames[kPitch], "pitch");
}

}  // namespace
}  // namespace cox::motion
