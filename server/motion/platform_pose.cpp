#include "motion/platform_pose.h"

#include <algorithm>
#include <cmath>

namespace cox::motion {

const std::array<const char*, kNumAxes> kAxisNames = {"surge", "sway",  "heave",
                                                      "roll",  "pitch", "yaw"};

Vector6d ToVector(const PlatformPose& p) {
  Vector6d v;
  v << p.x_m, p.y_m, p.z_m, p.roll_rad, p.pitch_rad, p.yaw_rad;
  return v;
}

PlatformPose FromVector(const Vector6d& v) {
  return PlatformPose{v[0], v[1], v[2], v[3], v[4], v[5]};
}

bool IsFinite(const PlatformPose& p) { return ToVector(p).allFinite(); }

namespace {

// Elementary right-handed rotations and their derivatives d/dangle.
Eigen::Matrix3d Rx(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}
Eigen::Matrix3d Ry(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}
Eigen::Matrix3d Rz(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}
Eigen::Matrix3d dRx(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << 0, 0, 0, 0, -s, -c, 0, c, -s;
  return m;
}
Eigen::Matrix3d dRy(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << -s, 0, c, 0, 0, 0, -c, 0, -s;
  return m;
}
Eigen::Matrix3d dRz(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << -s, -c, 0, c, -s, 0, 0, 0, 0;
  return m;
}

// Why 85 deg: keeps tan/cos of the Euler-rate transform finite; the platform's
// own pitch limit (25 deg, seed 000 Table 1) is far below it.
constexpr double kMaxPitchForRates_rad = 85.0 * 3.14159265358979323846 / 180.0;

}  // namespace

Eigen::Matrix3d AttitudeRotation(double roll_rad, double pitch_rad, double yaw_rad) {
  return Rz(-yaw_rad) * Ry(-pitch_rad) * Rx(roll_rad);
}

std::array<Eigen::Matrix3d, 3> AttitudeRotationDerivatives(double roll_rad, double pitch_rad,
                                                           double yaw_rad) {
  const Eigen::Matrix3d rx = Rx(roll_rad), ry = Ry(-pitch_rad), rz = Rz(-yaw_rad);
  // Chain rule: pitch and yaw enter with a minus sign (see AttitudeRotation).
  return {rz * ry * dRx(roll_rad), -(rz * dRy(-pitch_rad) * rx), -(dRz(-yaw_rad) * ry * rx)};
}

Eigen::Vector3d AttitudeRates(const Eigen::Vector3d& omega_body_radps, double roll_rad,
                              double pitch_rad) {
  // Right-handed z-y-x Euler kinematics with theta = -pitch; then back to the
  // project's signs (pitch rate = -theta_dot, yaw rate = -psi_dot).
  const double theta = -std::clamp(pitch_rad, -kMaxPitchForRates_rad, kMaxPitchForRates_rad);
  const double p = omega_body_radps.x(), q = omega_body_radps.y(), r = omega_body_radps.z();
  const double sphi = std::sin(roll_rad), cphi = std::cos(roll_rad);
  const double qr = q * sphi + r * cphi;
  const double phi_dot = p + qr * std::tan(theta);
  const double theta_dot = q * cphi - r * sphi;
  const double psi_dot = qr / std::cos(theta);
  return {phi_dot, -theta_dot, -psi_dot};
}

}  // namespace cox::motion
