#pragma once
/// Channel cameras: the helm eye point of a boat (with a yaw offset, so three
/// 90 deg channels make the 270 deg screen), a chase camera and a top-down
/// view; and the pinhole projection the renderer and the tests share.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "channel/scene.h"

namespace cox::channel {

enum class CameraMode { kHelm, kChase, kTop };

/// "helm", "chase", "top" -> mode. Throws std::invalid_argument otherwise.
CameraMode ParseCameraMode(const std::string& name);
const char* CameraModeName(CameraMode mode);

struct CameraDef {
  CameraMode mode{CameraMode::kHelm};
  uint32_t boat_id{1};         ///< boat the camera rides on / follows
  double yaw_offset_deg{0.0};  ///< > 0 looks to starboard (clockwise seen from above)
  double fov_h_deg{90.0};      ///< horizontal field of view
  double fov_v_deg{0.0};       ///< vertical field of view; 0 = square pixels
  int width_px{1280};
  int height_px{1024};
  /// Eye in the hull frame for the helm camera (BoatConfig::helm_point_m).
  Eigen::Vector3d helm_point_m{2.175, -0.3, 1.75};
  double chase_distance_m{14.0};  ///< behind the boat, horizontally
  double chase_height_m{4.5};     ///< above the boat's origin
  double top_height_m{90.0};      ///< above the boat, looking straight down, north up
  double near_m{0.05};            ///< near clip plane (the far plane is at infinity)
};

/// Three channels for the 270 deg screen: yaw -90, 0, +90, 90 deg each, 1280x1024.
CameraDef DefaultScreenChannel(int index, uint32_t boat_id);

/// Where a camera is: eye (world) and its axes (world unit vectors).
struct CameraPose {
  Eigen::Vector3d eye_m{0, 0, 0};
  Eigen::Vector3d forward{0, 1, 0};
  Eigen::Vector3d right{1, 0, 0};
  Eigen::Vector3d up{0, 0, 1};
};

/// The camera's pose in a scene; a missing boat gives a camera at the world
/// origin, eye 1.75 m above the sea, looking north.
CameraPose PlaceCamera(const CameraDef& def, const Scene& scene);

/// Vertical field of view the def resolves to (degrees).
double FovVDeg(const CameraDef& def);

/// Projects a world point to pixel coordinates (x right, y down; pixel i
/// spans [i, i+1)). nullopt if the point is behind the camera.
std::optional<Eigen::Vector2d> Project(const CameraDef& def, const CameraPose& pose,
                                       const Eigen::Vector3d& world_m);

}  // namespace cox::channel
