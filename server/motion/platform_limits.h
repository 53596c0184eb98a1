#pragma once
/// What the platform may be commanded to do (seed 000 Table 1, plus velocity
/// limits from the actuators) and the pieces that enforce it:
///  - ClampToExcursion: the pose box (roll/pitch 25 deg, yaw 30 deg, surge/sway/heave 0.085 m);
///  - FitToStroke: the largest fraction of a pose, scaled toward neutral, whose
///    six lengths fit the actuator stroke (bisection);
///  - LimitStep: a per-axis velocity and acceleration limiter that follows the
///    target exactly when it can, brakes so it never leaves the excursion box,
///    and so never jumps, whatever the target does;
///  - StopsInsideStroke: the check MotionCueing uses to brake before the stroke ends.

#include <array>
#include <cstdint>

#include "motion/platform_pose.h"
#include "motion/stewart.h"

namespace cox::motion {

struct PlatformLimits {
  /// Largest |offset| from neutral per axis (surge, sway, heave [m]; roll, pitch, yaw [rad]).
  std::array<double, kNumAxes> excursion{
      0.085, 0.085, 0.085, 0.4363323129985824, 0.4363323129985824, 0.5235987755982988};
  /// Largest |velocity| of surge, sway, heave [m/s] (not in Table 1: a typical
  /// electric actuator's 0.5 m/s).
  double linear_velocity_mps{0.5};
  /// Largest |rate| of roll, pitch, yaw [rad/s] (not in Table 1: 60 deg/s).
  double angular_velocity_radps{1.0471975511965976};
  /// Largest |acceleration| of surge, sway, heave [m/s^2]: 0.5 g (Table 1).
  double linear_acceleration_mps2{0.5 * 9.80665};
  /// Largest |acceleration| of roll, pitch, yaw [rad/s^2]: 500 deg/s^2 (Table 1).
  double angular_acceleration_radps2{8.726646259971648};
};

/// Throws std::invalid_argument("FIELD: REASON") with the config key of the first bad field.
void ValidatePlatformLimits(const PlatformLimits& l);

/// Velocity limit of an axis (linear for 0..2, angular for 3..5).
double AxisVelocityLimit(const PlatformLimits& l, int axis);
/// Acceleration limit of an axis.
double AxisAccelerationLimit(const PlatformLimits& l, int axis);

/// Clamps every axis into its excursion; returns true if anything changed.
bool ClampToExcursion(const PlatformLimits& l, Vector6d& pose);

/// Largest s in [0, 1] such that s * pose fits the stroke (pose itself if it
/// fits: s = 1). Bisection, 24 halvings: s to 6e-8, i.e. nanometres and
/// micro-degrees, far below any actuator's resolution, at 24 inverse
/// kinematics (~2 us); the neutral pose always fits (checked when the
/// geometry is built). Returns s and writes the fitted pose.
double FitToStroke(const StewartPlatform& platform, const Vector6d& pose, Vector6d& fitted);

/// Largest speed from which an axis can stop within `distance` (>= 0) with
/// deceleration `accel` applied in whole steps of dt: the exact inverse of
/// the discrete stopping distance dt * sum_k max(v - k a dt, 0). Using the
/// discrete (not the continuous sqrt(2 a d)) curve is what makes the
/// excursion box hold exactly.
double BrakingSpeed(double distance, double accel, double dt_s);

/// True when braking every axis at its acceleration limit from (pose,
/// velocity), in steps of dt, keeps every pose on the way inside the stroke
/// (the pose itself included). Cheap when far from the stroke ends: a bound
/// on how far the legs can still move (translation distance plus platform
/// radius times rotation) settles it without simulating the stop.
bool StopsInsideStroke(const StewartPlatform& platform, const PlatformLimits& l,
                       const Vector6d& pose, const Vector6d& velocity, double dt_s);

/// Commanded pose and velocity carried from step to step.
struct LimiterState {
  Vector6d pose{Vector6d::Zero()};
  Vector6d velocity{Vector6d::Zero()};
  Vector6d previous_target{Vector6d::Zero()};
};

/// One step toward `target` (already inside the excursion box) under the
/// velocity and acceleration limits. Returns the kFlagVelocity /
/// kFlagAcceleration bits that shaped it. |new velocity| <= limit,
/// |velocity change| <= accel * dt, and the pose stays in the box.
uint32_t LimitStep(const PlatformLimits& l, const Vector6d& target, double dt_s, LimiterState& s);

}  // namespace cox::motion
