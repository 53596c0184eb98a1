#pragma once
/// Kinematics of a 6-6 Stewart platform (Stewart 1965; seed 000 §3): six
/// actuators between six base joints and six platform joints, each set on a
/// circle in three pairs.
///
/// Layout (angles from +x forward toward +y port, seen from above):
///   leg 2k   : base at 120k deg + a_b,        platform at 120k + 60 deg - a_p
///   leg 2k+1 : base at 120k deg + 120 - a_b,  platform at 120k + 60 deg + a_p
/// for k = 0, 1, 2, where a_b, a_p are the half-angles of the joint pairs. The
/// layout is mirror-symmetric about the x-z plane: leg i mirrors leg 5 - i.
/// The base joints lie in the plane z = 0 of the base frame; the platform
/// joints in the plane z = 0 of the platform frame, whose origin sits
/// neutral_height_m above the base centre in the neutral pose. A PlatformPose
/// moves the platform frame relative to that neutral pose (platform_pose.h).

#include <Eigen/Core>
#include <array>

#include "motion/platform_pose.h"

namespace cox::motion {

/// Geometry of one platform. Defaults fit seed 000 Table 1's excursions (each
/// axis alone at its limit, and all six at half their limit together) inside
/// the stroke; tests/motion/stewart_test.cpp checks that.
struct StewartGeometry {
  double base_radius_m{0.80};                       ///< radius of the base joint circle, > 0
  double platform_radius_m{0.55};                   ///< radius of the platform joint circle, > 0
  double base_half_angle_rad{0.20943951023931953};  ///< 12 deg, half the angle within a base pair
  double platform_half_angle_rad{0.13962634015954636};  ///< 8 deg, same for a platform pair
  double neutral_height_m{0.75};  ///< platform joint plane above base joint plane, > 0
  double min_length_m{0.62};      ///< shortest actuator (joint to joint) [m]
  double max_length_m{1.22};      ///< longest actuator [m]; neutral is 0.912 m, mid-stroke
};

/// Throws std::invalid_argument("FIELD: REASON") with the config key of the
/// first bad field, e.g. "max_length_m: must exceed min_length_m"; also when
/// the neutral pose itself does not fit the stroke.
void ValidateStewartGeometry(const StewartGeometry& g);

using ActuatorLengths = std::array<double, 6>;

/// What forward kinematics found.
struct ForwardKinematicsResult {
  PlatformPose pose{};
  bool converged{false};
  int iterations{0};
  double residual_m{0.0};  ///< max |IK(pose) - lengths| at the end
};

/// A platform with its joint positions precomputed. Immutable after construction.
class StewartPlatform {
 public:
  /// Throws std::invalid_argument for an invalid geometry (ValidateStewartGeometry).
  explicit StewartPlatform(const StewartGeometry& g);

  /// Six actuator lengths [m] for a pose. No allocation.
  ActuatorLengths InverseKinematics(const PlatformPose& pose) const;
  /// True when every length is finite and within [min_length_m, max_length_m].
  bool Fits(const ActuatorLengths& l) const;
  bool Fits(const PlatformPose& pose) const { return Fits(InverseKinematics(pose)); }

  /// Pose whose lengths are `lengths`, by damped Newton iteration from `guess`
  /// (the neutral pose by default). Converged when the largest length
  /// residual is below tol_m. Why Newton: the Jacobian is analytic, the
  /// problem is smooth near the working range and converges quadratically in
  /// 3-6 steps from neutral; the step halving keeps it from jumping to one of
  /// the other assembly modes.
  ForwardKinematicsResult ForwardKinematics(const ActuatorLengths& lengths,
                                            const PlatformPose& guess = {}, int max_iterations = 50,
                                            double tol_m = 1e-12) const;

  /// d(lengths)/d(x, y, z, roll, pitch, yaw) at a pose.
  Eigen::Matrix<double, 6, 6> Jacobian(const PlatformPose& pose) const;

  const StewartGeometry& geometry() const { return geom_; }
  const std::array<Eigen::Vector3d, 6>& base_joints() const { return base_; }
  const std::array<Eigen::Vector3d, 6>& platform_joints() const { return top_; }
  /// Actuator length in the neutral pose (all six equal).
  double neutral_length_m() const { return neutral_length_m_; }

 private:
  StewartGeometry geom_;
  std::array<Eigen::Vector3d, 6> base_{};  ///< base frame
  std::array<Eigen::Vector3d, 6> top_{};   ///< platform frame
  double neutral_length_m_{0.0};
};

}  // namespace cox::motion
