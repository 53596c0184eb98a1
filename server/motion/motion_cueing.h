#pragma once
/// One platform's motion cueing, end to end (SPEC §1 "Motion cueing"):
///
///   head specific force, angular velocity
///     -> Washout (washout.h)                        pose the cue asks for
///     -> ClampToExcursion (seed 000 Table 1 box)     flag kFlagExcursion
///     -> FitToStroke (scale toward neutral)          flag kFlagWorkspace
///     -> LimitStep (velocity, 0.5 g, 500 deg/s^2)    flags kFlagVelocity, kFlagAcceleration
///     -> Stewart inverse kinematics                  six actuator lengths
///
/// Whatever the input (NaN, inf, a 50 g collision spike), the command stays
/// inside the excursion box and the stroke and moves continuously with
/// bounded acceleration. The output struct is what joins the server's state
/// stream and the UDP datagram (motion_udp/).

#include <Eigen/Core>
#include <cstdint>

#include "motion/platform_limits.h"
#include "motion/platform_pose.h"
#include "motion/saturation.h"
#include "motion/stewart.h"
#include "motion/washout.h"

namespace cox::motion {

/// One step's command to a platform. Plain value.
struct PlatformCommand {
  PlatformPose pose{};          ///< commanded pose relative to neutral
  ActuatorLengths lengths_m{};  ///< joint-to-joint lengths, legs 1..6 (stewart.h layout)
  uint32_t flags{0};            ///< SaturationFlag bits
  /// Specific force the driver feels on the platform [m/s^2], platform frame
  /// (x fwd, y port, z up; (0, 0, g) at rest), from the commanded motion.
  Eigen::Vector3d felt_specific_force_mps2{0.0, 0.0, 9.80665};
  PlatformPose washout_pose{};  ///< what the washout asked for, before the limits
  double stroke_fraction{1.0};  ///< FitToStroke's s (1 = not scaled)
};

/// Every mutable number of one platform's cueing. Zero = at rest in neutral.
struct MotionCueingState {
  WashoutState washout{};
  LimiterState limiter{};
  uint64_t steps{0};
};

class MotionCueing {
 public:
  /// Throws std::invalid_argument("FIELD: REASON") for invalid parameters.
  MotionCueing(const WashoutParams& washout, const StewartGeometry& geometry,
               const PlatformLimits& limits);

  /// One step of length dt_s (> 0, otherwise std::invalid_argument). No allocation.
  PlatformCommand Step(const WashoutInput& in, double dt_s, MotionCueingState& state);

  /// Forgets the washout's filters (a boat reset or respawn) but keeps the
  /// commanded pose and velocity, so the platform glides back to neutral
  /// under the limits instead of jumping there (as `state = {}` would).
  void ResetWashout(MotionCueingState& state) const;

  /// The command of the neutral pose (what a fresh state stands for).
  PlatformCommand Neutral() const;

  const Washout& washout() const { return washout_; }
  const StewartPlatform& platform() const { return platform_; }
  const PlatformLimits& limits() const { return limits_; }

 private:
  Washout washout_;
  StewartPlatform platform_;
  PlatformLimits limits_;
};

}  // namespace cox::motion
