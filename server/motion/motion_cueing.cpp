#include "motion/motion_cueing.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cox::motion {

std::string FlagNames(uint32_t flags) {
  static const char* const kNames[] = {"input_invalid", "input_clipped", "tilt_rate",
                                       "tilt_limit",    "excursion",     "workspace",
                                       "velocity",      "acceleration",  "washout_reset",
                                       "stroke_step"};
  std::string out;
  for (int i = 0; i < 10; ++i) {
    if (flags & (1u << i)) {
      if (!out.empty()) out += '|';
      out += kNames[i];
    }
  }
  return out.empty() ? "none" : out;
}

MotionCueing::MotionCueing(const WashoutParams& washout, const StewartGeometry& geometry,
                           const PlatformLimits& limits)
    : washout_(washout), platform_(geometry), limits_(limits) {
  ValidatePlatformLimits(limits_);
}

PlatformCommand MotionCueing::Neutral() const {
  PlatformCommand c;
  c.lengths_m = platform_.InverseKinematics(PlatformPose{});
  c.felt_specific_force_mps2 = {0.0, 0.0, washout_.params().gravity_mps2};
  return c;
}

PlatformCommand MotionCueing::Step(const WashoutInput& in, double dt_s, MotionCueingState& state) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("motion dt must be > 0");
  PlatformCommand cmd;
  const WashoutOutput wo = washout_.Step(in, dt_s, state.washout);
  cmd.flags = wo.flags;
  cmd.washout_pose = wo.pose;

  // Target: inside the Table 1 box, then scaled toward neutral until the stroke fits.
  Vector6d target = ToVector(wo.pose);
  if (ClampToExcursion(limits_, target)) cmd.flags |= kFlagExcursion;
  Vector6d fitted;
  cmd.stroke_fraction = FitToStroke(platform_, target, fitted);
  if (cmd.stroke_fraction < 1.0) cmd.flags |= kFlagWorkspace;

  // Velocity and acceleration limits: continuous, bounded motion toward the target.
  LimiterState& lim = state.limiter;
  const Vector6d prev_pose = lim.pose, prev_vel = lim.velocity;
  cmd.flags |= LimitStep(limits_, fitted, dt_s, lim);

  // The stroke region is not convex in rotation, so a step between two poses
  // that fit can (rarely) leave it: shorten that step to the part that fits.
  ActuatorLengths lengths = platform_.InverseKinematics(FromVector(lim.pose));
  if (!platform_.Fits(lengths)) {
    const Vector6d step = lim.pose - prev_pose;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 40; ++i) {  // same resolution as FitToStroke
      const double mid = 0.5 * (lo + hi);
      (platform_.Fits(FromVector(prev_pose + mid * step)) ? lo : hi) = mid;
    }
    lim.pose = prev_pose + lo * step;
    lim.velocity = (lim.pose - prev_pose) / dt_s;
    lengths = platform_.InverseKinematics(FromVector(lim.pose));
    cmd.flags |= kFlagStrokeStep;
  }

  cmd.pose = FromVector(lim.pose);
  cmd.lengths_m = lengths;
  // Felt specific force: commanded acceleration minus gravity, in the platform frame.
  const Eigen::Vector3d accel = (lim.velocity.head<3>() - prev_vel.head<3>()) / dt_s;
  const Eigen::Vector3d g_up(0.0, 0.0, washout_.params().gravity_mps2);
  cmd.felt_specific_force_mps2 = AttitudeRotation(cmd.pose).transpose() * (accel + g_up);
  ++state.steps;
  return cmd;
}

}  // namespace cox::motion
