#pragma once
/// Lifting surfaces under the hull: the outboard's lower unit (gearcase and
/// skeg, turned by the helm) and the keel. Each is a vertical low-aspect-ratio
/// wing whose wetted span follows the water line; it makes the lateral grip
/// that keeps a planing boat from spinning, and stalls past its stall angle.
/// Pure: reads the model, the kinematics and the sea; no allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "boat/boat_config.h"
#include "sea/sea_patch.h"

namespace cox::physics {

/// One foil in the CoM-centred body frame, built once from a FoilConfig.
struct FoilModel {
  std::string name;
  Eigen::Vector3d top_m{0, 0, 0};   ///< quarter-chord point at the root, relative to the CoM
  double span_m{0.3};
  double chord_m{0.3};
  double stall_rad{0.38};
  bool steered{false};
  double drag_coeff{0.012};
};

/// Lift and drag coefficients of a foil at angle of attack alpha (rad, >= 0)
/// for an effective aspect ratio: Helmbold's low-aspect-ratio lift slope up to
/// the stall, then a blend over 6 degrees into flat-plate normal force
/// C_N = 1.2 sin(alpha). Drag: the zero-lift drag + induced C_L^2/(pi AR).
struct FoilCoefficients {
  double lift{0};
  double drag{0};
};
FoilCoefficients FoilCoeffs(double alpha_rad, double aspect_ratio, double stall_rad,
                            double zero_lift_drag = 0.012);

/// What one foil did in a step (body frame, about the CoM), for the State and tests.
struct FoilForce {
  Eigen::Vector3d force_n{0, 0, 0};
  Eigen::Vector3d torque_nm{0, 0, 0};
  double alpha_deg{0};   ///< angle of attack (signed: > 0 flow from port)
  double wet{0};         ///< wetted fraction of the span
  bool stalled{false};
};

/// Force of one foil. `rotation` body -> world, `com` world CoM, `v_com` and
/// `w` world velocity and angular velocity; `drive_dir_b` is the steered
/// chord direction (body x-y plane, unit) used when the foil is steered.
FoilForce ComputeFoilForce(const FoilModel& foil, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& com, const Eigen::Vector3d& v_com,
                           const Eigen::Vector3d& w, const Eigen::Vector3d& drive_dir_b,
                           const sea::SeaPatch& sea, double water_density);

/// Foils relative to the CoM from the hull-frame config.
std::vector<FoilModel> BuildFoils(const std::vector<boat::FoilConfig>& foils,
                                  const Eigen::Vector3d& com_hull_m);

}  // namespace cox::physics
