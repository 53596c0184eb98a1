#include "motion/stewart.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cox::motion {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void Require(bool ok, const char* field, const char* reason) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": " + reason);
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

// Joint angles of the layout described in stewart.h.
void JointAngles(double a_b, double a_p, std::array<double, 6>& base, std::array<double, 6>& top) {
  for (int k = 0; k < 3; ++k) {
    base[2 * k] = 120.0 * k * kDeg + a_b;
    base[2 * k + 1] = (120.0 * k + 120.0) * kDeg - a_b;
    top[2 * k] = (120.0 * k + 60.0) * kDeg - a_p;
    top[2 * k + 1] = (120.0 * k + 60.0) * kDeg + a_p;
  }
}

// Platform origin in the base frame for a pose.
Eigen::Vector3d Origin(const PlatformPose& p, double h) { return {p.x_m, p.y_m, h + p.z_m}; }

}  // namespace

void ValidateStewartGeometry(const StewartGeometry& g) {
  Require(Positive(g.base_radius_m), "base_radius_m", "must be > 0");
  Require(Positive(g.platform_radius_m), "platform_radius_m", "must be > 0");
  // Below 60 deg the pairs do not overlap their neighbours; 0 is a 3-3 (singular) layout.
  Require(Positive(g.base_half_angle_rad) && g.base_half_angle_rad < 60.0 * kDeg,
          "base_half_angle_deg", "must be in (0, 60) deg");
  Require(Positive(g.platform_half_angle_rad) && g.platform_half_angle_rad < 60.0 * kDeg,
          "platform_half_angle_deg", "must be in (0, 60) deg");
  Require(Positive(g.neutral_height_m), "neutral_height_m", "must be > 0");
  Require(Positive(g.min_length_m), "min_length_m", "must be > 0");
  Require(std::isfinite(g.max_length_m) && g.max_length_m > g.min_length_m, "max_length_m",
          "must exceed min_length_m");
}

StewartPlatform::StewartPlatform(const StewartGeometry& g) : geom_(g) {
  ValidateStewartGeometry(g);
  std::array<double, 6> ab{}, ap{};
  JointAngles(g.base_half_angle_rad, g.platform_half_angle_rad, ab, ap);
  for (int i = 0; i < 6; ++i) {
    base_[i] = {g.base_radius_m * std::cos(ab[i]), g.base_radius_m * std::sin(ab[i]), 0.0};
    top_[i] = {g.platform_radius_m * std::cos(ap[i]), g.platform_radius_m * std::sin(ap[i]), 0.0};
  }
  neutral_length_m_ = InverseKinematics(PlatformPose{})[0];
  if (neutral_length_m_ < g.min_length_m || neutral_length_m_ > g.max_length_m) {
    throw std::invalid_argument("neutral_height_m: the neutral actuator length " +
                                std::to_string(neutral_length_m_) +
                                " m is outside [min_length_m, max_length_m]");
  }
}

ActuatorLengths StewartPlatform::InverseKinematics(const PlatformPose& pose) const {
  const Eigen::Matrix3d r = AttitudeRotation(pose);
  const Eigen::Vector3d o = Origin(pose, geom_.neutral_height_m);
  ActuatorLengths l{};
  for (int i = 0; i < 6; ++i) l[i] = (o + r * top_[i] - base_[i]).norm();
  return l;
}

bool StewartPlatform::Fits(const ActuatorLengths& l) const {
  for (double v : l) {
    // Written so NaN fails.
    if (!(v >= geom_.min_length_m && v <= geom_.max_length_m)) return false;
  }
  return true;
}

Eigen::Matrix<double, 6, 6> StewartPlatform::Jacobian(const PlatformPose& pose) const {
  const Eigen::Matrix3d r = AttitudeRotation(pose);
  const auto dr = AttitudeRotationDerivatives(pose.roll_rad, pose.pitch_rad, pose.yaw_rad);
  const Eigen::Vector3d o = Origin(pose, geom_.neutral_height_m);
  Eigen::Matrix<double, 6, 6> j;
  for (int i = 0; i < 6; ++i) {
    // d|v|/dq = (v/|v|) . dv/dq with v = o + R p - b.
    const Eigen::Vector3d v = o + r * top_[i] - base_[i];
    const Eigen::Vector3d n = v / v.norm();
    j.block<1, 3>(i, 0) = n.transpose();
    for (int a = 0; a < 3; ++a) j(i, 3 + a) = n.dot(dr[a] * top_[i]);
  }
  return j;
}

ForwardKinematicsResult StewartPlatform::ForwardKinematics(const ActuatorLengths& lengths,
                                                           const PlatformPose& guess,
                                                           int max_iterations, double tol_m) const {
  ForwardKinematicsResult res;
  Vector6d q = ToVector(guess);
  Eigen::Map<const Vector6d> target(lengths.data());
  auto residual = [&](const Vector6d& qq) {
    const ActuatorLengths l = InverseKinematics(FromVector(qq));
    return Vector6d(Eigen::Map<const Vector6d>(l.data()) - target);
  };
  Vector6d r = residual(q);
  double err = r.cwiseAbs().maxCoeff();
  for (int it = 0; it < max_iterations && err > tol_m; ++it) {
    res.iterations = it + 1;
    const Eigen::Matrix<double, 6, 6> j = Jacobian(FromVector(q));
    const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(j);
    const Vector6d step = lu.solve(-r);
    if (!step.allFinite()) break;  // singular pose
    // Damping: halve the step until the residual shrinks (at most 20 halvings,
    // i.e. a step of 1e-6 of Newton's; beyond that the point is a stall).
    double alpha = 1.0;
    bool improved = false;
    for (int h = 0; h < 20; ++h, alpha *= 0.5) {
      const Vector6d qn = q + alpha * step;
      const Vector6d rn = residual(qn);
      const double en = rn.cwiseAbs().maxCoeff();
      if (en < err) {
        q = qn;
        r = rn;
        err = en;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  res.pose = FromVector(q);
  res.residual_m = err;
  res.converged = err <= tol_m;
  return res;
}

}  // namespace cox::motion
