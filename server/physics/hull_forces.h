#pragma once
/// Per-cube forces of seed 000 §2 (eq. 1-6, 15) summed into one spatial force
/// about the boat's centre of mass. Pure: reads the model, the pose, the sea
/// patch and the wind; writes the result; no allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "physics/boat_model.h"
#include "sea/sea_patch.h"

namespace cox::physics {

/// The rigid-body state the forces depend on (world frame unless noted).
struct HullKinematics {
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< body -> world
  Eigen::Vector3d com_m{0, 0, 0};
  Eigen::Vector3d velocity_mps{0, 0, 0};        ///< of the CoM
  Eigen::Vector3d angular_velocity_radps{0, 0, 0};
};

struct HullForces {
  Eigen::Vector3d force_n{0, 0, 0};       ///< world, total (incl. weight)
  Eigen::Vector3d torque_nm{0, 0, 0};     ///< world, about the CoM
  Eigen::Vector3d buoyancy_n{0, 0, 0};    ///< world
  Eigen::Vector3d water_drag_n{0, 0, 0};  ///< world
  Eigen::Vector3d air_drag_n{0, 0, 0};    ///< world
  double submerged_volume_m3{0};
  double draft_m{0};              ///< deepest cube bottom below the local surface (< 0: airborne)
  int wet_cubes{0};
  int shadowed_faces{0};
};

/// Sums weight, buoyancy, water drag and air drag over all cubes.
/// `wind_mps` is the (unshadowed) wind at the boat; `shadow` holds one
/// hull::Face mask per cube of faces whose wind is zeroed, or nullptr.
void ComputeHullForces(const BoatModel& model, const HullKinematics& kin,
                       const sea::SeaPatch& sea, const Eigen::Vector3d& wind_mps,
                       const uint8_t* shadow, HullForces* out);

/// The straightforward implementation the benchmark compares against: every
/// cube does its own inverted 16-wave sea query. Same laws, same result up to
/// the patch interpolation error.
void ComputeHullForcesDirect(const BoatModel& model, const HullKinematics& kin,
                             const sea::Sea& sea, double t, const Eigen::Vector3d& wind_mps,
                             const uint8_t* shadow, HullForces* out);

}  // namespace cox::physics
