/// Mass properties, lookup and face occlusion of a voxel hull (seed 000 §2).

#include "hull/voxel_hull.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace cox::hull {
namespace {

/// Maps grid cells (and their neighbours, one cell beyond the hull's index
/// range) to distinct 64-bit keys: a linear index into the padded range.
struct CellKeys {
  int64_t min_x{0}, min_y{0}, min_z{0}, nx{1}, ny{1};
  explicit CellKeys(const std::vector<Cube>& cubes) {
    if (cubes.empty()) return;
    int64_t max_x = cubes[0].ix, max_y = cubes[0].iy;
    min_x = max_x;
    min_y = max_y;
    min_z = cubes[0].iz;
    for (const Cube& c : cubes) {
      min_x = std::min<int64_t>(min_x, c.ix);
      max_x = std::max<int64_t>(max_x, c.ix);
      min_y = std::min<int64_t>(min_y, c.iy);
      max_y = std::max<int64_t>(max_y, c.iy);
      min_z = std::min<int64_t>(min_z, c.iz);
    }
    nx = max_x - min_x + 3;
    ny = max_y - min_y + 3;
  }
  uint64_t operator()(int64_t ix, int64_t iy, int64_t iz) const {
    return static_cast<uint64_t>(((iz - min_z + 1) * ny + (iy - min_y + 1)) * nx + (ix - min_x + 1));
  }
};

/// Face bit, its neighbour's grid offset, in Face order.
struct FaceNeighbour {
  uint8_t bit;
  int dx, dy, dz;
};
constexpr std::array<FaceNeighbour, 6> kNeighbours{{
    {kFacePosX, 1, 0, 0}, {kFaceNegX, -1, 0, 0},
    {kFacePosY, 0, 1, 0}, {kFaceNegY, 0, -1, 0},
    {kFacePosZ, 0, 0, 1}, {kFaceNegZ, 0, 0, -1},
}};

}  // namespace

double VoxelHull::Mass() const {
  const double v = CubeVolume();
  double m = 0.0;
  for (const Cube& c : cubes) m += c.density_kgpm3 * v;
  return m;
}

Eigen::Vector3d VoxelHull::CentreOfMass() const {
  const double v = CubeVolume();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (const Cube& c : cubes) {
    const double mc = c.density_kgpm3 * v;
    moment += mc * c.center_m;
    m += mc;
  }
  if (m <= 0.0) return Eigen::Vector3d::Zero();
  return moment / m;
}

Eigen::Matrix3d VoxelHull::InertiaAboutCom() const {
  const double v = CubeVolume();
  const Eigen::Vector3d com = CentreOfMass();
  // A solid cube of side s about its own centre: s^2 m / 6 on every axis.
  const double own = cube_size_m * cube_size_m / 6.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const Cube& c : cubes) {
    const double mc = c.density_kgpm3 * v;
    const Eigen::Vector3d r = c.center_m - com;
    // Parallel-axis term m (|r|^2 I - r r^T) plus the cube's own inertia.
    inertia += mc * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    inertia.diagonal().array() += mc * own;
  }
  return inertia;
}

Eigen::Vector3d VoxelHull::MinCorner() const {
  if (cubes.empty()) return grid_origin_m;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (const Cube& c : cubes) lo = lo.cwiseMin(c.center_m);
  return lo - Eigen::Vector3d::Constant(0.5 * cube_size_m);
}

Eigen::Vector3d VoxelHull::MaxCorner() const {
  if (cubes.empty()) return grid_origin_m;
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  for (const Cube& c : cubes) hi = hi.cwiseMax(c.center_m);
  return hi + Eigen::Vector3d::Constant(0.5 * cube_size_m);
}

int VoxelHull::CubeAt(const Eigen::Vector3d& p) const {
  if (!(cube_size_m > 0.0) || !p.allFinite()) return -1;
  // The grid cell holding p; a point on a cell boundary belongs to the cell above it.
  const Eigen::Vector3d g = (p - grid_origin_m) / cube_size_m;
  constexpr double kLimit = 1e9;  // keeps the int conversion defined
  if ((g.array().abs() > kLimit).any()) return -1;
  const int ix = static_cast<int>(std::floor(g.x()));
  const int iy = static_cast<int>(std::floor(g.y()));
  const int iz = static_cast<int>(std::floor(g.z()));
  // Linear scan: called at load time (helix cube, tests), never per step.
  for (size_t i = 0; i < cubes.size(); ++i) {
    const Cube& c = cubes[i];
    if (c.ix == ix && c.iy == iy && c.iz == iz) return static_cast<int>(i);
  }
  return -1;
}

int VoxelHull::ExposedFaceCount() const {
  int n = 0;
  for (const Cube& c : cubes) n += __builtin_popcount(static_cast<unsigned>(c.exposed & kAllFaces));
  return n;
}

void ComputeExposedFaces(VoxelHull& hull) {
  // Occupied cells, then one lookup per face.
  const CellKeys key(hull.cubes);
  std::unordered_set<uint64_t> occupied;
  occupied.reserve(hull.cubes.size() * 2);
  for (const Cube& c : hull.cubes) occupied.insert(key(c.ix, c.iy, c.iz));
  for (Cube& c : hull.cubes) {
    uint8_t mask = 0;
    for (const FaceNeighbour& f : kNeighbours) {
      if (occupied.count(key(int64_t{c.ix} + f.dx, int64_t{c.iy} + f.dy, int64_t{c.iz} + f.dz)) == 0) {
        mask |= f.bit;
      }
    }
    c.exposed = mask;
  }
}

}  // namespace cox::hull
