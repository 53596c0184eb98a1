#include "motion/platform_limits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "motion/saturation.h"

namespace cox::motion {

namespace {

const char* const kExcursionKeys[kNumAxes] = {"surge_m",  "sway_m",    "heave_m",
                                              "roll_deg", "pitch_deg", "yaw_deg"};

void Require(bool ok, const std::string& field, const char* reason) {
  if (!ok) throw std::invalid_argument(field + ": " + reason);
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

void ValidatePlatformLimits(const PlatformLimits& l) {
  for (int i = 0; i < kNumAxes; ++i) {
    Require(Positive(l.excursion[i]), std::string("excursion.") + kExcursionKeys[i], "must be > 0");
  }
  // Why 80 deg: the Euler-rate transform and the tilt are only meaningful well below 90.
  for (int i = 3; i < kNumAxes; ++i) {
    Require(l.excursion[i] < 1.4, std::string("excursion.") + kExcursionKeys[i],
            "must be below 80 deg");
  }
  Require(Positive(l.linear_velocity_mps), "velocity.linear_mps", "must be > 0");
  Require(Positive(l.angular_velocity_radps), "velocity.angular_degps", "must be > 0");
  Require(Positive(l.linear_acceleration_mps2), "acceleration.linear_mps2", "must be > 0");
  Require(Positive(l.angular_acceleration_radps2), "acceleration.angular_degps2", "must be > 0");
}

double AxisVelocityLimit(const PlatformLimits& l, int axis) {
  return axis < 3 ? l.linear_velocity_mps : l.angular_velocity_radps;
}

double AxisAccelerationLimit(const PlatformLimits& l, int axis) {
  return axis < 3 ? l.linear_acceleration_mps2 : l.angular_acceleration_radps2;
}

bool ClampToExcursion(const PlatformLimits& l, Vector6d& pose) {
  bool changed = false;
  for (int i = 0; i < kNumAxes; ++i) {
    const double c = std::clamp(pose[i], -l.excursion[i], l.excursion[i]);
    if (c != pose[i]) changed = true;
    pose[i] = c;
  }
  return changed;
}

double FitToStroke(const StewartPlatform& platform, const Vector6d& pose, Vector6d& fitted) {
  if (platform.Fits(FromVector(pose))) {
    fitted = pose;
    return 1.0;
  }
  // Invariant: lo fits, hi does not.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 24; ++i) {  // see the header for the count
    const double mid = 0.5 * (lo + hi);
    if (platform.Fits(FromVector(mid * pose))) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  fitted = lo * pose;
  return lo;
}

double BrakingSpeed(double distance, double accel, double dt_s) {
  if (!(distance > 0.0)) return 0.0;
  // Stopping distance from v = (m + f) a dt is a dt^2 (m + 1)(m/2 + f):
  // find the whole steps m first, then the fraction f.
  const double unit = accel * dt_s * dt_s;
  const double d = distance / unit;
  const double m = std::floor((-1.0 + std::sqrt(1.0 + 8.0 * d)) / 2.0);
  const double f = std::clamp((d - 0.5 * m * (m + 1.0)) / (m + 1.0), 0.0, 1.0);
  return (m + f) * accel * dt_s;
}

bool StopsInsideStroke(const StewartPlatform& platform, const PlatformLimits& l,
                       const Vector6d& pose, const Vector6d& velocity, double dt_s) {
  const StewartGeometry& g = platform.geometry();
  const ActuatorLengths len = platform.InverseKinematics(FromVector(pose));
  if (!platform.Fits(len)) return false;
  double margin = 1e300;
  for (double v : len) margin = std::min({margin, v - g.min_length_m, g.max_length_m - v});

  // Stopping distance per axis is at most v^2 / (2 a) (+ v dt for the step in
  // progress); a joint at radius r moves at most |translation| + r * |rotation|.
  Eigen::Vector3d trans;
  double rot = 0.0;
  int steps = 0;
  for (int i = 0; i < kNumAxes; ++i) {
    const double a = AxisAccelerationLimit(l, i), v = std::abs(velocity[i]);
    const double d = v * v / (2.0 * a) + v * dt_s;
    if (i < 3) {
      trans[i] = d;
    } else {
      rot += d;
    }
    steps = std::max(steps, static_cast<int>(std::ceil(v / (a * dt_s))));
  }
  if (trans.norm() + g.platform_radius_m * rot < margin) return true;

  // Near an end: simulate the stop step by step.
  Vector6d p = pose, v = velocity;
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < kNumAxes; ++i) {
      const double dv = std::min(std::abs(v[i]), AxisAccelerationLimit(l, i) * dt_s);
      v[i] -= std::copysign(dv, v[i]);
    }
    p += v * dt_s;
    if (!platform.Fits(FromVector(p))) return false;
  }
  return true;
}

uint32_t LimitStep(const PlatformLimits& l, const Vector6d& target, double dt_s, LimiterState& s) {
  uint32_t flags = 0;
  for (int i = 0; i < kNumAxes; ++i) {
    const double vmax = AxisVelocityLimit(l, i);
    const double amax = AxisAccelerationLimit(l, i);
    const double lim = l.excursion[i];
    const double p = s.pose[i], v = s.velocity[i];

    // Follow the target's own motion, and close the remaining gap as fast as
    // braking allows; when already on target this is exactly (target - p) / dt.
    const double v_target = std::clamp((target[i] - s.previous_target[i]) / dt_s, -vmax, vmax);
    const double gap = s.previous_target[i] - p;
    const double close = std::min(std::abs(gap) / dt_s, BrakingSpeed(std::abs(gap), amax, dt_s));
    double v_des = v_target + std::copysign(close, gap);

    // Never further toward an excursion edge than braking can stop before it.
    v_des = std::min(v_des, BrakingSpeed(lim - p, amax, dt_s));
    v_des = std::max(v_des, -BrakingSpeed(p + lim, amax, dt_s));
    double v_new = std::clamp(v_des, -vmax, vmax);
    if (v_new != v_des) flags |= kFlagVelocity;
    v_new = std::clamp(v_new, v - amax * dt_s, v + amax * dt_s);

    const double exact = (target[i] - p) / dt_s;
    if (std::abs(v_new - exact) > 1e-9 * (1.0 + std::abs(exact))) flags |= kFlagAcceleration;
    // The clamp is a backstop for rounding only: BrakingSpeed keeps p inside.
    s.pose[i] = std::clamp(p + v_new * dt_s, -lim, lim);
    s.velocity[i] = v_new;
  }
  s.previous_target = target;
  return flags;
}

}  // namespace cox::motion
