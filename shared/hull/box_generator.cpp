/// A solid rectangular block of cubes: the simplest hull, for tests and barges.

#include <cmath>

#include "hull/voxel_fill.h"

namespace cox::hull {
namespace {

/// Whole cubes along one side of `length_m`; the side is rounded to a multiple
/// of the cube size, so it must hold at least half a cube.
int CellsAlong(double length_m, double cube_size_m, const std::string& field) {
  const double n = std::round(length_m / cube_size_m);
  if (n < 1.0) {
    throw HullError(field + ": " + Num(length_m) + " m is less than half a cube (cube_size_m " +
                    Num(cube_size_m) + ")");
  }
  if (n > 1e6) throw HullError(field + ": " + Num(length_m) + " m is too many cubes long");
  return static_cast<int>(n);
}

}  // namespace

VoxelHull MakeBox(const BoxDef& def) {
  // Validate every dimension first, naming the field.
  RequirePositive(def.length_m, "box.length_m");
  RequirePositive(def.beam_m, "box.beam_m");
  RequirePositive(def.height_m, "box.height_m");
  RequirePositive(def.density_kgpm3, "box.density_kgpm3");
  RequireCubeSize(def.cube_size_m, "box.cube_size_m");

  // Grid: x from the transom, y centred on the centreline, z from the keel.
  const double s = def.cube_size_m;
  GridSpec grid;
  grid.cube_size_m = s;
  grid.nx = CellsAlong(def.length_m, s, "box.length_m");
  grid.ny = CellsAlong(def.beam_m, s, "box.beam_m");
  grid.nz = CellsAlong(def.height_m, s, "box.height_m");
  grid.origin_m = Eigen::Vector3d(0.0, -0.5 * grid.ny * s, 0.0);

  // Every cell is inside: one sample per cell is exact.
  const auto solid = [](const Eigen::Vector3d&) { return Sample::kRigid; };
  FillDensities densities;
  densities.rigid_kgpm3 = def.density_kgpm3;
  return FillGrid(grid, 1, solid, densities, "box");
}

}  // namespace cox::hull
