#include "motion/motion_cueing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cox::motion {

std::string FlagNames(uint32_t flags) {
  static const char* const kNames[] = {
      "input_invalid", "input_clipped", "tilt_rate",     "tilt_limit",   "excursion",  "workspace",
      "velocity",      "acceleration",  "washout_reset", "stroke_brake", "stroke_step"};
  std::string out;
  for (int i = 0; i < 11; ++i) {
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

void MotionCueing::ResetWashout(MotionCueingState& state) const { state.washout = WashoutState{}; }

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

  // Stroke: keep a way to stop inside it. If braking every axis at its limit
  // from the new pose and velocity would leave the stroke, blend the velocity
  // toward full braking (which the previous step guaranteed to stop inside)
  // until it does. Both ends respect the acceleration limits, so the blend does.
  if (!StopsInsideStroke(platform_, limits_, lim.pose, lim.velocity, dt_s)) {
    const Vector6d v_lim = lim.velocity;
    Vector6d v_brake;
    for (int i = 0; i < kNumAxes; ++i) {
      const double dv = std::min(std::abs(prev_vel[i]), AxisAccelerationLimit(limits_, i) * dt_s);
      v_brake[i] = prev_vel[i] - std::copysign(dv, prev_vel[i]);
    }
    // Why 12 halvings: the blend is then within 1/4096 of the step's velocity
    // change of the fastest safe one; each halving costs one stopping check.
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 12; ++i) {
      const double mid = 0.5 * (lo + hi);
      const Vector6d v = v_brake + mid * (v_lim - v_brake);
      if (StopsInsideStroke(platform_, limits_, prev_pose + v * dt_s, v, dt_s)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    lim.velocity = v_brake + lo * (v_lim - v_brake);
    lim.pose = prev_pose + lim.velocity * dt_s;
    ClampToExcursion(limits_, lim.pose);  // rounding only: both velocities brake for the box
    cmd.flags |= kFlagStrokeBrake;
  }

  // Backstop for the invariant above (never expected): shorten the step to the part that fits.
  ActuatorLengths lengths = platform_.InverseKinematics(FromVector(lim.pose));
  if (!platform_.Fits(lengths)) {
    const Vector6d step = lim.pose - prev_pose;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 24; ++i) {  // same resolution as FitToStroke
      const double mid = 0.5 * (lo + hi);
      if (platform_.Fits(FromVector(prev_pose + mid * step))) {
        lo = mid;
      } else {
        hi = mid;
      }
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
