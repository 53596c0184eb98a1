// Mass properties, lookup and exposed faces of voxel hulls, checked against
// the analytic values of a solid box.

#include "hull/voxel_hull.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cox::hull {
namespace {

VoxelHull Box(double l, double b, double h, double s, double rho = 500.0) {
  BoxDef def;
  def.length_m = l;
  def.beam_m = b;
  def.height_m = h;
  def.cube_size_m = s;
  def.density_kgpm3 = rho;
  return MakeBox(def);
}

TEST(VoxelHull, BoxMassAndCentreOfMassAreAnalytic) {
  const VoxelHull hull = Box(2.0, 1.0, 0.5, 0.1, 500.0);
  EXPECT_EQ(hull.cubes.size(), 20u * 10u * 5u);
  EXPECT_NEAR(hull.Mass(), 500.0 * 2.0 * 1.0 * 0.5, 1e-9);
  const Eigen::Vector3d com = hull.CentreOfMass();
  EXPECT_NEAR(com.x(), 1.0, 1e-12);
  EXPECT_NEAR(com.y(), 0.0, 1e-12);
  EXPECT_NEAR(com.z(), 0.25, 1e-12);
}

TEST(VoxelHull, BoxInertiaIncludesEachCubesOwnInertia) {
  // A block of cubes has exactly the inertia of the solid block, but only if
  // each cube's own s^2 m / 6 is added to the parallel-axis terms.
  const double l = 2.0, b = 1.0, h = 0.6;
  const VoxelHull hull = Box(l, b, h, 0.2, 300.0);
  const double m = 300.0 * l * b * h;
  const Eigen::Matrix3d inertia = hull.InertiaAboutCom();
  EXPECT_NEAR(inertia(0, 0), m * (b * b + h * h) / 12.0, 1e-9);
  EXPECT_NEAR(inertia(1, 1), m * (l * l + h * h) / 12.0, 1e-9);
  EXPECT_NEAR(inertia(2, 2), m * (l * l + b * b) / 12.0, 1e-9);
  EXPECT_NEAR(inertia(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(inertia(0, 2), 0.0, 1e-9);
  EXPECT_NEAR(inertia(1, 2), 0.0, 1e-9);
}

TEST(VoxelHull, SingleCubeInertiaIsSSquaredMOverSix) {
  VoxelHull hull;
  hull.cube_size_m = 0.5;
  hull.cubes.push_back(Cube{});
  hull.cubes[0].density_kgpm3 = 1000.0;
  const double m = 1000.0 * 0.125;
  EXPECT_NEAR(hull.Mass(), m, 1e-12);
  const Eigen::Matrix3d inertia = hull.InertiaAboutCom();
  EXPECT_NEAR(inertia(0, 0), 0.25 * m / 6.0, 1e-12);
  EXPECT_NEAR(inertia(1, 1), 0.25 * m / 6.0, 1e-12);
  EXPECT_NEAR(inertia(2, 2), 0.25 * m / 6.0, 1e-12);
}

TEST(VoxelHull, MixedDensitiesShiftTheCentreOfMass) {
  VoxelHull hull = Box(0.2, 0.1, 0.1, 0.1, 100.0);  // two cubes along x
  ASSERT_EQ(hull.cubes.size(), 2u);
  hull.cubes[1].density_kgpm3 = 300.0;             // the forward one
  EXPECT_NEAR(hull.CentreOfMass().x(), (0.05 * 100 + 0.15 * 300) / 400.0, 1e-12);
}

TEST(VoxelHull, BoxBoundsMatchTheDef) {
  const VoxelHull hull = Box(2.0, 1.0, 0.5, 0.1);
  EXPECT_TRUE(hull.MinCorner().isApprox(Eigen::Vector3d(0, -0.5, 0), 1e-12));
  EXPECT_TRUE(hull.MaxCorner().isApprox(Eigen::Vector3d(2, 0.5, 0.5), 1e-12));
}

TEST(VoxelHull, CubeAtFindsTheCubeHoldingAPoint) {
  const VoxelHull hull = Box(2.0, 1.0, 0.5, 0.1);
  const int i = hull.CubeAt(Eigen::Vector3d(0.43, -0.21, 0.36));
  ASSERT_GE(i, 0);
  const Cube& c = hull.cubes[size_t(i)];
  EXPECT_NEAR(c.center_m.x(), 0.45, 1e-12);
  EXPECT_NEAR(c.center_m.y(), -0.25, 1e-12);
  EXPECT_NEAR(c.center_m.z(), 0.35, 1e-12);
  // Every cube centre maps back to its own cube.
  for (size_t k = 0; k < hull.cubes.size(); k += 37) {
    EXPECT_EQ(hull.CubeAt(hull.cubes[k].center_m), int(k));
  }
}

TEST(VoxelHull, CubeAtIsMinusOneOutsideOrForNonsense) {
  const VoxelHull hull = Box(2.0, 1.0, 0.5, 0.1);
  EXPECT_EQ(hull.CubeAt(Eigen::Vector3d(-0.01, 0, 0.2)), -1);
  EXPECT_EQ(hull.CubeAt(Eigen::Vector3d(1.0, 0.51, 0.2)), -1);
  EXPECT_EQ(hull.CubeAt(Eigen::Vector3d(1.0, 0.0, 0.51)), -1);
  EXPECT_EQ(hull.CubeAt(Eigen::Vector3d(NAN, 0.0, 0.2)), -1);
  EXPECT_EQ(hull.CubeAt(Eigen::Vector3d(1e300, 0.0, 0.2)), -1);
}

TEST(VoxelHull, OnlyTheBoxSurfaceFacesAreExposed) {
  // a x b x c cubes expose 2(ab + bc + ca) faces.
  const VoxelHull hull = Box(0.7, 0.5, 0.3, 0.1);
  const int a = 7, b = 5, c = 3;
  EXPECT_EQ(hull.ExposedFaceCount(), 2 * (a * b + b * c + c * a));
  for (const Cube& cube : hull.cubes) {
    // A face is exposed exactly when the cube is on that side of the box.
    EXPECT_EQ(bool(cube.exposed & kFacePosX), cube.ix == a - 1);
    EXPECT_EQ(bool(cube.exposed & kFaceNegX), cube.ix == 0);
    EXPECT_EQ(bool(cube.exposed & kFacePosY), cube.iy == b - 1);
    EXPECT_EQ(bool(cube.exposed & kFaceNegY), cube.iy == 0);
    EXPECT_EQ(bool(cube.exposed & kFacePosZ), cube.iz == c - 1);
    EXPECT_EQ(bool(cube.exposed & kFaceNegZ), cube.iz == 0);
  }
}

TEST(VoxelHull, ExposedFacesFollowEditsToTheCubeList) {
  VoxelHull hull = Box(0.3, 0.3, 0.3, 0.1);  // 3x3x3
  // Remove the centre cube: the six cubes round it gain one face each.
  for (size_t k = 0; k < hull.cubes.size(); ++k) {
    const Cube& c = hull.cubes[k];
    if (c.ix == 1 && c.iy == 1 && c.iz == 1) {
      hull.cubes.erase(hull.cubes.begin() + long(k));
      break;
    }
  }
  ComputeExposedFaces(hull);
  EXPECT_EQ(hull.ExposedFaceCount(), 54 + 6);
}

TEST(VoxelHull, ExposedFacesWorkForAnyGridIndices) {
  // Cubes far apart in index space (a hand-built hull) never alias each other.
  VoxelHull hull;
  for (int ix : {-3'000'000, -2'999'999, 0, 1 << 21, 5'000'000}) {
    Cube c;
    c.ix = ix;
    c.iy = -ix / 3;
    c.iz = 7;
    hull.cubes.push_back(c);
  }
  hull.cubes[1].iy = hull.cubes[0].iy;  // touches cube 0 along x
  ComputeExposedFaces(hull);
  EXPECT_EQ(hull.ExposedFaceCount(), 5 * 6 - 2);
  EXPECT_EQ(hull.cubes[0].exposed, kAllFaces & ~kFacePosX);
}

TEST(VoxelHull, BoxSidesRoundToWholeCubes) {
  const VoxelHull hull = Box(1.04, 0.96, 0.5, 0.1);
  EXPECT_EQ(hull.cubes.size(), 10u * 10u * 5u);
}

TEST(VoxelHull, BadBoxDimensionsNameTheField) {
  BoxDef def;
  def.beam_m = -1.0;
  try {
    MakeBox(def);
    FAIL() << "no HullError";
  } catch (const HullError& e) {
    EXPECT_NE(std::string(e.what()).find("box.beam_m"), std::string::npos) << e.what();
  }
  def = BoxDef{};
  def.cube_size_m = 0.0;
  EXPECT_THROW(MakeBox(def), HullError);
  def = BoxDef{};
  def.height_m = 0.04;  // less than half a cube
  EXPECT_THROW(MakeBox(def), HullError);
  def = BoxDef{};
  def.density_kgpm3 = NAN;
  EXPECT_THROW(MakeBox(def), HullError);
}

}  // namespace
}  // namespace cox::hull
