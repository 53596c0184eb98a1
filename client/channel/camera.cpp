#include "channel/camera.h"

#include <cmath>
#include <stdexcept>
#include "math/units.h"

namespace cox::channel {
namespace {

constexpr double kDegToRad = cox::kPi / 180.0;

// Right-handed camera axes from a forward direction and a rough up.
CameraPose LookAlong(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward,
                     const Eigen::Vector3d& up_hint) {
  CameraPose p;
  p.eye_m = eye;
  p.forward = forward.normalized();
  p.right = p.forward.cross(up_hint).normalized();
  p.up = p.right.cross(p.forward);
  return p;
}

}  // namespace

CameraMode ParseCameraMode(const std::string& name) {
  if (name == "helm") return CameraMode::kHelm;
  if (name == "chase") return CameraMode::kChase;
  if (name == "top") return CameraMode::kTop;
  throw std::invalid_argument("camera: '" + name + "' is not one of helm, chase, top");
}

const char* CameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::kHelm:
      return "helm";
    case CameraMode::kChase:
      return "chase";
    case CameraMode::kTop:
      return "top";
  }
  return "?";
}

CameraDef DefaultScreenChannel(int index, uint32_t boat_id) {
  CameraDef d;
  d.boat_id = boat_id;
  d.yaw_offset_deg = 90.0 * (index - 1);
  return d;
}

double FovVDeg(const CameraDef& def) {
  if (def.fov_v_deg > 0.0) return def.fov_v_deg;
  // Square pixels: tan(v/2) = tan(h/2) * H / W.
  const double t = std::tan(0.5 * def.fov_h_deg * kDegToRad) * def.height_px / def.width_px;
  return 2.0 * std::atan(t) / kDegToRad;
}

CameraPose PlaceCamera(const CameraDef& def, const Scene& scene) {
  const BoatPose* boat = scene.FindBoat(def.boat_id);
  const BoatPose fallback = LevelBoat(0, 0.0, 0.0, 0.0, 0.0);
  const BoatPose& b = boat ? *boat : fallback;
  const Eigen::Matrix3d r = b.orientation.toRotationMatrix();
  // Yaw offset > 0 turns the view to starboard: a negative rotation about hull z.
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(-def.yaw_offset_deg * kDegToRad, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  switch (def.mode) {
    case CameraMode::kHelm: {
      // Rides with the boat: roll and pitch move the horizon (the motion
      // platform moves the trainee with it).
      const Eigen::Vector3d eye =
          boat ? Eigen::Vector3d(b.position_m + r * def.helm_point_m) : Eigen::Vector3d(0, 0, 1.75);
      return LookAlong(eye, r * yaw * Eigen::Vector3d::UnitX(), r * Eigen::Vector3d::UnitZ());
    }
    case CameraMode::kChase: {
      // Follows the heading only, so the horizon stays level.
      Eigen::Vector3d fwd = r * yaw * Eigen::Vector3d::UnitX();
      fwd.z() = 0.0;
      if (fwd.norm() < 1e-6) fwd = Eigen::Vector3d::UnitY();
      fwd.normalize();
      const Eigen::Vector3d follow = b.position_m + r * Eigen::Vector3d(2.5, 0, 1.0);
      const Eigen::Vector3d eye =
          follow - fwd * def.chase_distance_m + Eigen::Vector3d(0, 0, def.chase_height_m);
      // Look 10 m past the boat: the boat sits low in the frame and the
      // horizon (what a driver steers by) stays in view.
      return LookAlong(eye, follow + 10.0 * fwd - eye, Eigen::Vector3d::UnitZ());
    }
    case CameraMode::kTop: {
      const Eigen::Vector3d eye = b.position_m + Eigen::Vector3d(0, 0, def.top_height_m);
      // Straight down with north at the top of the image.
      return LookAlong(eye, -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
    }
  }
  return {};
}

std::optional<Eigen::Vector2d> Project(const CameraDef& def, const CameraPose& pose,
                                       const Eigen::Vector3d& world_m) {
  const Eigen::Vector3d d = world_m - pose.eye_m;
  const double zf = d.dot(pose.forward);
  if (zf <= 0.0) return std::nullopt;
  const double th = std::tan(0.5 * def.fov_h_deg * kDegToRad);
  const double tv = std::tan(0.5 * FovVDeg(def) * kDegToRad);
  const double nx = d.dot(pose.right) / (zf * th);
  const double ny = d.dot(pose.up) / (zf * tv);
  return Eigen::Vector2d(0.5 * (nx + 1.0) * def.width_px, 0.5 * (1.0 - ny) * def.height_px);
}

}  // namespace cox::channel
