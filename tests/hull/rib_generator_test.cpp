// The parametric RIB: a believable, symmetric hull whose mass, volume, bottom
// area and centre of mass barely change with the cube size.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "hull/voxel_hull.h"

namespace cox::hull {
namespace {

VoxelHull Rib(double cube_size_m) {
  RibDef def;
  def.cube_size_m = cube_size_m;
  return MakeRib(def);
}

/// Downward-facing exposed area: what the water pushes up on when planing.
double BottomArea(const VoxelHull& h) {
  int n = 0;
  for (const Cube& c : h.cubes) n += (c.exposed & kFaceNegZ) != 0;
  return n * h.cube_size_m * h.cube_size_m;
}

double Volume(const VoxelHull& h) { return double(h.cubes.size()) * h.CubeVolume(); }

double MaterialMass(const VoxelHull& h, Material m) {
  double kg = 0.0;
  for (const Cube& c : h.cubes) kg += c.material == m ? c.density_kgpm3 * h.CubeVolume() : 0.0;
  return kg;
}

TEST(RibGenerator, IsMirrorSymmetricAboutTheCentreline) {
  for (double s : {0.08, 0.1, 0.13, 0.2}) {
    const VoxelHull h = Rib(s);
    for (const Cube& c : h.cubes) {
      const Eigen::Vector3d mirror(c.center_m.x(), -c.center_m.y(), c.center_m.z());
      const int k = h.CubeAt(mirror);
      ASSERT_GE(k, 0) << "s=" << s << " no mirror for cube at " << c.center_m.transpose();
      const Cube& m = h.cubes[size_t(k)];
      EXPECT_EQ(m.material, c.material);
      EXPECT_EQ(m.density_kgpm3, c.density_kgpm3);
      EXPECT_EQ(m.center_m.y(), -c.center_m.y());
    }
    EXPECT_NEAR(h.CentreOfMass().y(), 0.0, 1e-9) << "s=" << s;
    const Eigen::Matrix3d inertia = h.InertiaAboutCom();
    EXPECT_NEAR(inertia(0, 1), 0.0, 1e-6 * inertia(0, 0));
    EXPECT_NEAR(inertia(1, 2), 0.0, 1e-6 * inertia(0, 0));
  }
}

TEST(RibGenerator, DefaultWeighsLikeARibHullWithTubes) {
  const VoxelHull h = Rib(0.1);
  EXPECT_GT(h.Mass(), 750.0);
  EXPECT_LT(h.Mass(), 950.0);
  // Tubes a third or more of the mass, rigid hull and console the rest.
  EXPECT_GT(MaterialMass(h, Material::kInflatable), 250.0);
  EXPECT_GT(MaterialMass(h, Material::kRigid), 400.0);
  // About 3,500 cubes at 0.1 m (seed 000 used 549; SPEC §1 prototype ~3,600).
  EXPECT_GT(h.cubes.size(), 2500u);
  EXPECT_LT(h.cubes.size(), 4500u);
}

TEST(RibGenerator, HasTheDefsOverallSize) {
  for (double s : {0.08, 0.1, 0.12}) {
    const VoxelHull h = Rib(s);
    const Eigen::Vector3d lo = h.MinCorner(), hi = h.MaxCorner();
    EXPECT_NEAR(hi.x() - lo.x(), 6.2, 1.5 * s) << "s=" << s;
    EXPECT_NEAR(hi.y() - lo.y(), 2.5, 2.5 * s) << "s=" << s;
    EXPECT_NEAR(lo.x(), -0.3, s) << "tubes run 0.3 m aft of the transom";
    EXPECT_NEAR(lo.z(), 0.0, s) << "keel at z = 0";
    EXPECT_LT(hi.z(), 1.3);
  }
}

TEST(RibGenerator, RigidBottomAndInflatableTubes) {
  const VoxelHull h = Rib(0.1);
  // Keel at the transom, and amidships, is rigid.
  for (double x : {0.05, 2.0}) {
    const int k = h.CubeAt(Eigen::Vector3d(x, 0.01, 0.15));
    ASSERT_GE(k, 0) << x;
    EXPECT_EQ(h.cubes[size_t(k)].material, Material::kRigid);
  }
  // The tube centres, over the chines, are inflatable; the cockpit is empty.
  for (double y : {-1.0, 1.0}) {
    const int k = h.CubeAt(Eigen::Vector3d(1.5, y, 0.45));
    ASSERT_GE(k, 0) << y;
    EXPECT_EQ(h.cubes[size_t(k)].material, Material::kInflatable);
  }
  EXPECT_EQ(h.CubeAt(Eigen::Vector3d(1.0, 0.4, 0.6)), -1) << "cockpit above the sole";
  // The console stands near mid-length.
  const Eigen::Vector3d console = RibConsoleAft(RibDef{});
  EXPECT_GE(h.CubeAt(console + Eigen::Vector3d(0.1, 0.0, 0.3)), 0);
  EXPECT_GT(console.x(), 2.0);
  EXPECT_LT(console.x(), 3.5);
}

TEST(RibGenerator, BottomIsClosedFromKeelToTubes) {
  // Every plan-view column from the centreline out through the tubes holds a
  // cube, over the aft two thirds: no slot lets the sea into the cockpit.
  for (double s : {0.08, 0.1, 0.12, 0.15, 0.2}) {
    const VoxelHull h = Rib(s);
    std::set<std::pair<int, int>> columns;
    for (const Cube& c : h.cubes) columns.insert({c.ix, c.iy});
    for (double x = 0.5 * s; x < 3.5; x += s) {
      for (double y = 0.5 * s - 1.1; y < 1.1; y += s) {
        const int ix = int(std::floor((x - h.grid_origin_m.x()) / s));
        const int iy = int(std::floor((y - h.grid_origin_m.y()) / s));
        EXPECT_TRUE(columns.count({ix, iy})) << "s=" << s << " hole at x=" << x << " y=" << y;
      }
    }
  }
}

TEST(RibGenerator, MassAndCentreOfMassBarelyDependOnCubeSize) {
  const VoxelHull ref = Rib(0.1);
  const Eigen::Vector3d ref_com = ref.CentreOfMass();
  for (double s : {0.08, 0.09, 0.11, 0.12, 0.15, 0.2}) {
    const VoxelHull h = Rib(s);
    EXPECT_NEAR(h.Mass(), ref.Mass(), 0.03 * ref.Mass()) << "s=" << s;
    const Eigen::Vector3d com = h.CentreOfMass();
    EXPECT_NEAR(com.x(), ref_com.x(), 0.1) << "s=" << s;
    EXPECT_NEAR(com.z(), ref_com.z(), 0.04) << "s=" << s;
  }
}

TEST(RibGenerator, TwentyPercentCubeChangeKeepsBottomVolumeAndComClose) {
  // SPEC §1: the boat must behave the same with the cube size changed +-20%.
  const VoxelHull ref = Rib(0.1);
  for (double s : {0.08, 0.12}) {
    const VoxelHull h = Rib(s);
    EXPECT_NEAR(BottomArea(h), BottomArea(ref), 0.05 * BottomArea(ref)) << "s=" << s;
    EXPECT_NEAR(Volume(h), Volume(ref), 0.06 * Volume(ref)) << "s=" << s;
    EXPECT_LT((h.CentreOfMass() - ref.CentreOfMass()).norm(), 0.05) << "s=" << s;
    const Eigen::Vector3d ri = ref.InertiaAboutCom().diagonal(), hi = h.InertiaAboutCom().diagonal();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(hi[a], ri[a], 0.06 * ri[a]) << "s=" << s << " axis " << a;
  }
}

TEST(RibGenerator, FloatsWithEngineAndCrew) {
  // 350 kg of engine and crew on top: the hull must displace that with well
  // under half of its cube volume.
  const VoxelHull h = Rib(0.1);
  const double displaced_m3 = (h.Mass() + 350.0) / 1025.0;
  EXPECT_LT(displaced_m3, 0.5 * Volume(h));
}

TEST(RibGenerator, LargerDefGivesLargerHeavierBoat) {
  RibDef big;
  big.length_m = 7.5;
  big.beam_m = 2.8;
  big.tube_diameter_m = 0.55;
  const VoxelHull h = MakeRib(big), ref = Rib(0.1);
  EXPECT_GT(h.Mass(), 1.2 * ref.Mass());
  EXPECT_NEAR(h.MaxCorner().x() - h.MinCorner().x(), 7.5, 0.15);
}

TEST(RibGenerator, BadDimensionsNameTheField) {
  const auto expect_field = [](RibDef def, const std::string& field) {
    try {
      MakeRib(def);
      ADD_FAILURE() << "no HullError for " << field;
    } catch (const HullError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field + ":", 0), 0u) << e.what();
    }
  };
  RibDef d;
  d.length_m = 0.0;
  expect_field(d, "rib.length_m");
  d = RibDef{};
  d.length_m = 1.0;  // too short for 0.5 m tubes
  expect_field(d, "rib.length_m");
  d = RibDef{};
  d.tube_diameter_m = 1.5;
  expect_field(d, "rib.tube_diameter_m");
  d = RibDef{};
  d.deadrise_deg = 70.0;
  expect_field(d, "rib.deadrise_deg");
  d = RibDef{};
  d.cube_size_m = 0.001;
  expect_field(d, "rib.cube_size_m");
  d = RibDef{};
  d.inflatable_density_kgpm3 = -150.0;
  expect_field(d, "rib.inflatable_density_kgpm3");
  d = RibDef{};
  d.beam_m = NAN;
  expect_field(d, "rib.beam_m");
}

}  // namespace
}  // namespace cox::hull
