/// Classifier -> cubes on a regular grid (shared by the parametric generators).

#include "hull/voxel_fill.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace cox::hull {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void RequirePositive(double v, const std::string& field) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw HullError(field + ": must be a finite number > 0 (got " + Num(v) + ")");
  }
}

void RequireCubeSize(double cube_size_m, const std::string& field) {
  // Below 2 cm a boat needs tens of millions of cubes; above 1 m it is a few blocks.
  if (!(std::isfinite(cube_size_m) && cube_size_m >= 0.02 && cube_size_m <= 1.0)) {
    throw HullError(field + ": must be between 0.02 and 1 m (got " + Num(cube_size_m) + ")");
  }
}

int SubsamplesFor(long cells) {
  // 400 k cells x 27 samples ~ 10 M classifier calls, about 0.3 s: the most we
  // want to spend when a boat is spawned.
  constexpr long kSupersampleLimit = 400'000;
  return cells <= kSupersampleLimit ? 3 : 1;
}

VoxelHull FillGrid(const GridSpec& grid, int sub, const Classifier& classify,
                   const FillDensities& densities, const std::string& what) {
  const long cells = static_cast<long>(grid.nx) * grid.ny * grid.nz;
  if (grid.nx <= 0 || grid.ny <= 0 || grid.nz <= 0) {
    throw HullError(what + ": nothing to voxelise (empty grid)");
  }
  if (cells > 8 * kMaxCubes) {
    throw HullError(what + ": cube_size_m " + Num(grid.cube_size_m) +
                    " gives a grid of " + std::to_string(cells) +
                    " cells, too many (use larger cubes)");
  }
  if (sub < 1 || sub % 2 == 0) sub = 1;

  VoxelHull hull;
  hull.cube_size_m = grid.cube_size_m;
  hull.grid_origin_m = grid.origin_m;
  const double s = grid.cube_size_m;
  const int total = sub * sub * sub;
  // y is measured from the grid's middle so that the cells of a grid centred
  // on y = 0 mirror exactly, bit for bit (origin + f * s would round unevenly).
  const double mid_y = grid.origin_m.y() + 0.5 * grid.ny * s;
  const auto at = [&](double fx, double fy, double fz) {
    return Eigen::Vector3d(grid.origin_m.x() + fx * s, mid_y + (fy - 0.5 * grid.ny) * s,
                           grid.origin_m.z() + fz * s);
  };
  for (int k = 0; k < grid.nz; ++k) {
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        // Count the samples of each material; offsets are symmetric about the
        // cell centre so a mirror-symmetric shape gives a mirror-symmetric hull.
        int rigid = 0, inflatable = 0;
        for (int c = 0; c < sub; ++c) {
          for (int b = 0; b < sub; ++b) {
            for (int a = 0; a < sub; ++a) {
              const Sample sm = classify(at(i + (a + 0.5) / sub, j + (b + 0.5) / sub,
                                            k + (c + 0.5) / sub));
              rigid += sm == Sample::kRigid;
              inflatable += sm == Sample::kInflatable;
            }
          }
        }
        if (2 * (rigid + inflatable) <= total) continue;

        Cube cube;
        cube.ix = i;
        cube.iy = j;
        cube.iz = k;
        cube.center_m = at(i + 0.5, j + 0.5, k + 0.5);
        cube.material = rigid >= inflatable ? Material::kRigid : Material::kInflatable;
        cube.density_kgpm3 = cube.material == Material::kRigid ? densities.rigid_kgpm3
                                                                : densities.inflatable_kgpm3;
        hull.cubes.push_back(cube);
      }
    }
  }
  if (static_cast<long>(hull.cubes.size()) > kMaxCubes) {
    throw HullError(what + ": " + std::to_string(hull.cubes.size()) + " cubes at cube_size_m " +
                    Num(s) + ", more than " + std::to_string(kMaxCubes) +
                    " (use larger cubes)");
  }
  if (hull.cubes.empty()) {
    throw HullError(what + ": no cube is more than half inside at cube_size_m " +
                    Num(s) + " (cubes larger than the shape?)");
  }
  ComputeExposedFaces(hull);
  return hull;
}

}  // namespace cox::hull
