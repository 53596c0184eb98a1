/// Classifier -> cubes on a regular grid (shared by the parametric generators).

#include "hull/voxel_fill.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace cox::hull {
namespace {

/// Samples of each material in one cell.
struct CellFill {
  int rigid{0}, inflatable{0};
};

/// Scales each material's cube density by (shape volume / cube volume) of
/// that material, so the hull weighs what the sampled shape weighs.
void ConserveMass(VoxelHull& hull, const CellFill& shape_samples, int samples_per_cell) {
  int rigid_cubes = 0, inflatable_cubes = 0;
  for (const Cube& c : hull.cubes) {
    (c.material == Material::kRigid ? rigid_cubes : inflatable_cubes) += 1;
  }
  const auto factor = [&](int samples, int cubes) {
    return cubes > 0 ? static_cast<double>(samples) / (double(cubes) * samples_per_cell) : 1.0;
  };
  const double rigid = factor(shape_samples.rigid, rigid_cubes);
  const double inflatable = factor(shape_samples.inflatable, inflatable_cubes);
  for (Cube& c : hull.cubes) c.density_kgpm3 *= c.material == Material::kRigid ? rigid : inflatable;
}

// Radius of the ball over which the shape's occupancy gradient gives a cube's
// surface normal: 0.12 m, in metres so the normal is the same at every cube
// size; small against the hull's curvature (tube radius 0.25 m), large against
// the sampling step (R/4) so the estimate is smooth.
constexpr double kNormalBall_m = 0.12;
constexpr int kNormalSteps = 4;  // samples per radius

/// Outward normal of the classified shape near p: minus the gradient of the
/// inside indicator averaged over a ball (zero where the ball is all inside
/// or all outside).
Eigen::Vector3d ShapeNormal(const Classifier& classify, const Eigen::Vector3d& p) {
  Eigen::Vector3d g(0, 0, 0);
  const double h = kNormalBall_m / kNormalSteps;
  for (int a = -kNormalSteps; a <= kNormalSteps; ++a)
    for (int b = -kNormalSteps; b <= kNormalSteps; ++b)
      for (int c = -kNormalSteps; c <= kNormalSteps; ++c) {
        const int r2 = a * a + b * b + c * c;
        if (r2 == 0 || r2 > kNormalSteps * kNormalSteps) continue;
        const Eigen::Vector3d d(a * h, b * h, c * h);
        if (classify(p + d) != Sample::kNone) g -= d / d.norm();
      }
  const double n = g.norm();
  return n > 1e-9 ? Eigen::Vector3d(g / n) : Eigen::Vector3d::Zero();
}

/// Where the shape's surface crosses the line p + t n, |t| <= reach: the
/// inside-to-outside crossing nearest p (bisection to a millimetre). Returns
/// false if the line does not cross it.
bool SurfaceAlong(const Classifier& classify, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                  double reach, double* t_out) {
  const auto inside = [&](double t) { return classify(p + t * n) != Sample::kNone; };
  // Step outwards from the deepest inside point found on the line.
  constexpr int kSteps = 24;
  for (int k = 0; k < kSteps; ++k) {
    const double t0 = -reach + 2.0 * reach * k / kSteps, t1 = -reach + 2.0 * reach * (k + 1) / kSteps;
    if (inside(t0) && !inside(t1)) {
      double lo = t0, hi = t1;
      for (int it = 0; it < 12 && hi - lo > 1e-3; ++it) {
        const double mid = 0.5 * (lo + hi);
        (inside(mid) ? lo : hi) = mid;
      }
      const double t = 0.5 * (lo + hi);
      if (std::fabs(t) < std::fabs(*t_out) || *t_out == 0.0) *t_out = t;
    }
  }
  return *t_out != 0.0;
}

/// Fills the exposed cubes' surface normal and offset from the shape.
void ComputeSurfaceNormals(VoxelHull& hull, const Classifier& classify) {
  const double s = hull.cube_size_m;
  for (Cube& c : hull.cubes) {
    if (!c.exposed) continue;
    // The normal where the surface passes the cube: take the ball round the
    // centre first, then again round the surface point it leads to.
    Eigen::Vector3d n = ShapeNormal(classify, c.center_m);
    if (n.isZero()) continue;
    double t = 0.0;
    if (!SurfaceAlong(classify, c.center_m, n, 1.5 * s, &t)) continue;
    const Eigen::Vector3d n2 = ShapeNormal(classify, c.center_m + t * n);
    if (!n2.isZero()) {
      n = n2;
      double t2 = 0.0;
      if (SurfaceAlong(classify, c.center_m, n, 1.5 * s, &t2)) t = t2;
    }
    c.surface_normal = n;
    c.surface_offset_m = t;
  }
}

}  // namespace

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

namespace {

/// Grid coordinates -> hull frame. y is measured from the grid's middle so
/// that the cells of a grid centred on y = 0 mirror exactly, bit for bit
/// (origin + f * s would round differently on the two sides).
struct GridPoints {
  const GridSpec& g;
  double mid_y;
  explicit GridPoints(const GridSpec& grid)
      : g(grid), mid_y(grid.origin_m.y() + 0.5 * grid.ny * grid.cube_size_m) {}
  Eigen::Vector3d At(double fx, double fy, double fz) const {
    const double s = g.cube_size_m;
    return {g.origin_m.x() + fx * s, mid_y + (fy - 0.5 * g.ny) * s, g.origin_m.z() + fz * s};
  }
};

/// Counts the samples of each material in every cell of z column (i, j).
/// Offsets are symmetric about the cell centre, so a mirror-symmetric shape
/// gives a mirror-symmetric hull.
void SampleColumn(const GridPoints& pts, int sub, const Classifier& classify, int i, int j,
                  std::vector<CellFill>& column) {
  for (size_t k = 0; k < column.size(); ++k) {
    CellFill& f = column[k];
    f = {};
    for (int c = 0; c < sub; ++c) {
      for (int b = 0; b < sub; ++b) {
        for (int a = 0; a < sub; ++a) {
          const Sample sm = classify(
              pts.At(i + (a + 0.5) / sub, j + (b + 0.5) / sub, double(k) + (c + 0.5) / sub));
          f.rigid += sm == Sample::kRigid;
          f.inflatable += sm == Sample::kInflatable;
        }
      }
    }
  }
}

/// The cells of one sampled column that become cubes.
void KeepColumn(const std::vector<CellFill>& column, int total, std::vector<int>& keep) {
  keep.clear();
  int fullest = 0, column_samples = 0;
  const auto n = [&](int k) { return column[size_t(k)].rigid + column[size_t(k)].inflatable; };
  for (int k = 0; k < int(column.size()); ++k) {
    column_samples += n(k);
    if (n(k) > n(fullest)) fullest = k;
    if (2 * n(k) > total) keep.push_back(k);  // more than half full
  }
  // A thin sloping skin can leave every cell of a column under half full and
  // open a slot through the bottom. If the column holds at least half a cube
  // of material, keep its fullest cell (this adds volume; ConserveMass keeps
  // the mass right).
  if (keep.empty() && 2 * column_samples >= total) keep.push_back(fullest);
}

}  // namespace

VoxelHull FillGrid(const GridSpec& grid, int sub, const Classifier& classify,
                   const FillDensities& densities, const std::string& what, bool conserve_mass) {
  const long cells = static_cast<long>(grid.nx) * grid.ny * grid.nz;
  if (grid.nx <= 0 || grid.ny <= 0 || grid.nz <= 0) {
    throw HullError(what + ": nothing to voxelise (empty grid)");
  }
  if (cells > 8 * kMaxCubes) {
    throw HullError(what + ": cube_size_m " + Num(grid.cube_size_m) + " gives a grid of " +
                    std::to_string(cells) + " cells, too many (use larger cubes)");
  }
  if (sub < 1 || sub % 2 == 0) sub = 1;
  const int total = sub * sub * sub;
  const GridPoints pts(grid);

  VoxelHull hull;
  hull.cube_size_m = grid.cube_size_m;
  hull.grid_origin_m = grid.origin_m;
  std::vector<CellFill> column(size_t(grid.nz));
  std::vector<int> keep;
  CellFill shape_samples;  // all samples inside the shape, kept or not
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      SampleColumn(pts, sub, classify, i, j, column);
      for (const CellFill& f : column) {
        shape_samples.rigid += f.rigid;
        shape_samples.inflatable += f.inflatable;
      }
      KeepColumn(column, total, keep);
      for (int k : keep) {
        const CellFill& f = column[size_t(k)];
        Cube cube;
        cube.ix = i;
        cube.iy = j;
        cube.iz = k;
        cube.center_m = pts.At(i + 0.5, j + 0.5, k + 0.5);
        cube.material = f.rigid >= f.inflatable ? Material::kRigid : Material::kInflatable;
        cube.density_kgpm3 = cube.material == Material::kRigid ? densities.rigid_kgpm3
                                                                : densities.inflatable_kgpm3;
        hull.cubes.push_back(cube);
      }
    }
    // Stop early rather than fill memory with a hull that will be refused.
    if (static_cast<long>(hull.cubes.size()) > kMaxCubes) {
      throw HullError(what + ": more than " + std::to_string(kMaxCubes) + " cubes at cube_size_m " +
                      Num(grid.cube_size_m) + " (use larger cubes)");
    }
  }
  if (hull.cubes.empty()) {
    throw HullError(what + ": no cube is more than half inside at cube_size_m " +
                    Num(grid.cube_size_m) + " (cubes larger than the shape?)");
  }
  if (conserve_mass) ConserveMass(hull, shape_samples, total);
  ComputeExposedFaces(hull);
  ComputeSurfaceNormals(hull, classify);
  return hull;
}

}  // namespace cox::hull
