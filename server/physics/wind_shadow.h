#pragma once
/// Wind shadowing from other ships (seed 000 §2.1): from each exposed,
/// windward, dry cube a ray is cast upwind; if it meets another ship within
/// the reach, that cube's windward faces get zero wind (their drag from the
/// cube's own motion stays). Other ships are approximated by their oriented
/// bounding boxes (boats: the voxel hull's box; traffic: its hull box).
/// Broad phase first: a ship is tested only if its bounding sphere touches
/// the capsule swept upwind from the boat's bounding sphere.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "physics/boat_model.h"

namespace cox::physics {

struct Occluder {
  Eigen::Vector3d center_m{0, 0, 0};                 ///< world, box centre
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< box axes -> world
  Eigen::Vector3d half_m{1, 1, 1};                   ///< half extents along its axes
  double radius_m{0};                                ///< bounding sphere about center_m
  int owner{-1};                                     ///< index of the boat it belongs to, -1 traffic
};

/// Box of a boat from its model and pose.
Occluder BoatOccluder(const BoatModel& m, const Eigen::Vector3d& com, const Eigen::Matrix3d& R,
                      int owner);

/// Slab test: does the ray origin + s dir, 0 <= s <= reach, meet the box?
bool RayHitsBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double reach,
                const Occluder& box);

/// Fills `mask` (one hull::Face mask per cube) for boat `self` with pose
/// (com, R), given every occluder in the world (its own is skipped by owner).
/// `wind_dir` is the unit vector the wind blows toward. Returns the number of
/// cubes shadowed. No allocation once `mask` has the cube count.
int ComputeShadowMask(const BoatModel& m, const Eigen::Vector3d& com, const Eigen::Matrix3d& R,
                      int self, const std::vector<Occluder>& occluders,
                      const Eigen::Vector3d& wind_dir, double reach_m, double sea_level_m,
                      std::vector<uint8_t>* mask);

}  // namespace cox::physics
