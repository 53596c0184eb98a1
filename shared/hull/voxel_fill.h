#pragma once
/// Internal to the hull module: turns an inside/outside classifier into cubes
/// on a regular grid. Used by the box and RIB generators.

#include <functional>
#include <string>

#include "hull/voxel_hull.h"

namespace cox::hull {

/// Most cubes any generator or the voxeliser will produce (memory and the
/// physics step cost grow with it; 2 M cubes is ~20 s of CPU per sim second).
inline constexpr long kMaxCubes = 2'000'000;

/// A regular grid: cell (i, j, k) spans origin + [i, i+1] * size on each axis.
struct GridSpec {
  Eigen::Vector3d origin_m{0, 0, 0};
  int nx{0}, ny{0}, nz{0};
  double cube_size_m{0.1};
};

/// What lies at a hull-frame point: kNone, or a material.
enum class Sample : uint8_t { kNone = 0, kRigid = 1, kInflatable = 2 };
using Classifier = std::function<Sample(const Eigen::Vector3d& p_m)>;

struct FillDensities {
  double rigid_kgpm3{500.0};
  double inflatable_kgpm3{150.0};
};

/// Samples every cell of `grid` at `sub`^3 points (sub odd, so there is no tie)
/// and keeps the cells more than half inside, plus the fullest cell of any z
/// column that holds half a cube in all but keeps no cell (closes thin skins);
/// the material is the majority one. With `conserve_mass`, each material's
/// cube density is scaled by (its sampled shape volume / its cube volume) so
/// the mass does not depend on the cube size (the cubes' volume still does). Sampling several points per cell makes the hull's volume and centre of
/// mass change smoothly with the cube size instead of jumping by whole rows.
/// Exposed faces are computed. Throws HullError (prefixed with `what`) if the
/// grid or the result exceeds kMaxCubes.
VoxelHull FillGrid(const GridSpec& grid, int sub, const Classifier& classify,
                   const FillDensities& densities, const std::string& what,
                   bool conserve_mass = false);

/// Sub-samples per axis for a grid of `cells` cells: 3 while the grid is small,
/// 1 (cell centres) for very fine grids, where centres are already accurate
/// and 27 samples per cell would take seconds.
int SubsamplesFor(long cells);

/// Throws HullError("FIELD: must be a finite number > 0 (got V)") unless v > 0.
void RequirePositive(double v, const std::string& field);

/// Throws HullError for a cube size outside [0.02, 1] m (the range boat files allow).
void RequireCubeSize(double cube_size_m, const std::string& field);

/// "%g"-style formatting for messages (std::to_string prints 6 decimals).
std::string Num(double v);

}  // namespace cox::hull
