#pragma once
/// The pose of a motion platform's upper frame relative to its neutral pose,
/// and the two attitude maps every motion module needs: attitude -> rotation
/// matrix and body angular velocity -> attitude rates (the "Euler-rate
/// transform" of the classical washout, Reid & Nahon 1985).
///
/// Frames (docs/conventions.md): the neutral frame is x forward, y to port,
/// z up, origin at the centre of the upper joint plane in its neutral pose.
/// Angles follow the project's attitude convention: roll > 0 starboard side
/// down, pitch > 0 bow up, yaw > 0 bow to starboard (clockwise seen from above,
/// like a nautical heading). Angular velocities are body-frame, right-handed
/// about x, y, z (so a bow-up pitch rate is a negative omega_y).

#include <Eigen/Core>
#include <array>

namespace cox::motion {

/// Platform pose relative to neutral. Plain value, all zero = neutral.
struct PlatformPose {
  double x_m{0.0};        ///< surge, forward
  double y_m{0.0};        ///< sway, to port
  double z_m{0.0};        ///< heave, up
  double roll_rad{0.0};   ///< > 0 starboard side down
  double pitch_rad{0.0};  ///< > 0 bow up
  double yaw_rad{0.0};    ///< > 0 bow to starboard
};

/// Degrees of freedom in the order of PlatformPose (and of every per-axis array).
enum Axis : int { kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4, kYaw = 5 };
inline constexpr int kNumAxes = 6;
/// Lower-case axis names in Axis order ("surge", ..., "yaw"), as used in configs and the CLI.
extern const std::array<const char*, kNumAxes> kAxisNames;

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The pose as (x, y, z, roll, pitch, yaw), and back.
Vector6d ToVector(const PlatformPose& p);
PlatformPose FromVector(const Vector6d& v);

/// True when all six numbers are finite.
bool IsFinite(const PlatformPose& p);

/// Rotation taking platform-frame vectors into the neutral frame. Internally a
/// right-handed z-y-x sequence Rz(-yaw) * Ry(-pitch) * Rx(roll): the signs turn
/// the project's bow-up / bow-to-starboard angles into right-handed rotations
/// about the port (y) and up (z) axes.
Eigen::Matrix3d AttitudeRotation(double roll_rad, double pitch_rad, double yaw_rad);
inline Eigen::Matrix3d AttitudeRotation(const PlatformPose& p) {
  return AttitudeRotation(p.roll_rad, p.pitch_rad, p.yaw_rad);
}

/// Partial derivatives of AttitudeRotation with respect to roll, pitch and yaw
/// (for the forward-kinematics Jacobian).
std::array<Eigen::Matrix3d, 3> AttitudeRotationDerivatives(double roll_rad, double pitch_rad,
                                                           double yaw_rad);

/// Euler-rate transform: body angular velocity [rad/s] -> (roll, pitch, yaw)
/// rates [rad/s] at the given attitude. |pitch| is clamped below 85 deg so the
/// 1/cos(pitch) term stays bounded (the platform never gets near that: 25 deg).
Eigen::Vector3d AttitudeRates(const Eigen::Vector3d& omega_body_radps, double roll_rad,
                              double pitch_rad);

}  // namespace cox::motion
