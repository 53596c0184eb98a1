#pragma once
/// A boat's hull as a signed distance field on its own voxel grid, for the
/// contact narrow phase: distance [m] from a body-frame point to the surface
/// of the voxel set (< 0 inside a cube of the hull, > 0 outside), with its
/// gradient (the outward normal). Built once per boat from the real cubes
/// (BoatModel::px/py/pz), padded outside the hull by `pad_m` so spheres and
/// points approaching the hull read a distance before they touch. Beyond the
/// padding the distance is only a lower bound (the box's own distance).
///
/// Distances come from a two-pass 3-D chamfer transform with the 26-neighbour
/// weights (1, sqrt 2, sqrt 3) x cell: within 8 % of Euclidean, exact along
/// the axes and diagonals. Pure and immutable after construction.

#include <Eigen/Core>
#include <vector>

#include "physics/boat_model.h"

namespace cox::physics {

class HullSdf {
 public:
  /// Grid of the boat's cubes (cell = cube size) grown by pad_m each side.
  explicit HullSdf(const BoatModel& model, double pad_m = 1.2);

  /// Signed distance at body-frame point p (CoM-centred, body axes), trilinear.
  double Distance(const Eigen::Vector3d& p) const;
  /// Distance and outward unit normal (the normalised gradient; +x if flat).
  double Distance(const Eigen::Vector3d& p, Eigen::Vector3d* normal) const;
  /// Is p inside the box the field covers (grown hull bounds)?
  bool Covers(const Eigen::Vector3d& p) const;
  /// Is p inside an occupied cube (the real voxel set, not the interpolation)?
  bool InsideCube(const Eigen::Vector3d& p) const;

  /// Exposed cubes' centres (body frame): the points tested against others.
  const std::vector<Eigen::Vector3d>& surface_points() const { return surface_; }
  double cell_m() const { return cell_; }
  double pad_m() const { return pad_; }

 private:
  double At(int i, int j, int k) const { return d_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i]; }

  double cell_{0.1};
  double pad_{1.2};
  Eigen::Vector3d origin_{0, 0, 0};  ///< body-frame centre of cell (0,0,0)
  int nx_{0}, ny_{0}, nz_{0};
  std::vector<float> d_;             ///< signed distance at cell centres
  std::vector<uint8_t> occupied_;
  std::vector<Eigen::Vector3d> surface_;
};

}  // namespace cox::physics
