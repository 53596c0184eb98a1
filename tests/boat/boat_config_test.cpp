// The default boat (seed 000 Table 2) and building its hull.

#include "boat/boat_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace cox::boat {
namespace {

TEST(DefaultBoat, KeepsTable2HullAndEqs11To14ButPhysicalEngineAndAirDrag) {
  const BoatConfig c = DefaultBoatConfig();
  EXPECT_EQ(c.hull.kind, HullKind::kRib);
  EXPECT_DOUBLE_EQ(c.hull.rib.rigid_density_kgpm3, 500.0);
  EXPECT_DOUBLE_EQ(c.hull.rib.inflatable_density_kgpm3, 150.0);
  EXPECT_TRUE(c.water_drag_coeff.isApprox(Eigen::Vector3d(0.5, 7, 1)));
  EXPECT_DOUBLE_EQ(c.engine.helix_efficiency(2000), 0.9);
  EXPECT_DOUBLE_EQ(c.engine.advance_ratio_coeff, 1.9);
  // Issue 10: bluff-body air drag, a 140 hp curve, an outboard's steering lock.
  for (int a = 0; a < 3; ++a) {
    EXPECT_GE(c.air_drag_coeff[a], 0.5);
    EXPECT_LE(c.air_drag_coeff[a], 1.2);
  }
  EXPECT_DOUBLE_EQ(c.engine.max_steering_deg, 35.0);
  EXPECT_EQ(c.engine.throttle_law, ThrottleLaw::kAir);
  EXPECT_NEAR(c.engine.steering_x(35) / -c.engine.steering_y(35), std::tan(35.0 * M_PI / 180.0), 1e-3);
  ASSERT_EQ(c.foils.size(), 1u);
  EXPECT_TRUE(c.foils[0].steered);
}

TEST(Table2Boat, IsSeed000AsPrinted) {
  const BoatConfig c = LoadBoatConfig(std::string(COXSWAIN_SOURCE_DIR) + "/deploy/boats/brio620_table2.json");
  EXPECT_TRUE(c.air_drag_coeff.isApprox(Eigen::Vector3d(8, 1, 6)));
  EXPECT_TRUE(c.water_drag_coeff.isApprox(Eigen::Vector3d(0.5, 7, 1)));
  EXPECT_DOUBLE_EQ(c.engine.torque_curve(5000), 500.0);
  EXPECT_DOUBLE_EQ(c.engine.k1_nm, 20.0);
  EXPECT_DOUBLE_EQ(c.engine.inertia, 18.5);
  EXPECT_DOUBLE_EQ(c.engine.steering_x(30), 0.5);
  EXPECT_DOUBLE_EQ(c.engine.steering_y(-60), -1.0);
  EXPECT_EQ(c.engine.throttle_law, ThrottleLaw::kTorque);
  EXPECT_EQ(c.propeller.mode, PropulsionMode::kLiteral);
  EXPECT_TRUE(c.foils.empty());
}

TEST(DefaultBoat, CarriesEngineAndTwoCrew) {
  const BoatConfig c = DefaultBoatConfig();
  ASSERT_EQ(c.point_masses.size(), 3u);
  double total = 0.0;
  for (const PointMass& p : c.point_masses) total += p.mass_kg;
  EXPECT_NEAR(total, 190.0 + 2 * 80.0, 1e-9);
  // The engine hangs off the transom; the crew stand near mid-length.
  EXPECT_EQ(c.point_masses[0].name, "engine");
  EXPECT_LT(c.point_masses[0].position_m.x(), 0.0);
  for (size_t i = 1; i < 3; ++i) {
    EXPECT_GT(c.point_masses[i].position_m.x(), 1.5);
    EXPECT_LT(c.point_masses[i].position_m.x(), 3.5);
  }
  // Crew side by side: no heel from them.
  EXPECT_NEAR(c.point_masses[1].position_m.y() + c.point_masses[2].position_m.y(), 0.0, 1e-12);
}

TEST(DefaultBoat, TotalMassIsThatOfALoadedSixMetreRib) {
  const BoatConfig c = DefaultBoatConfig();
  const hull::VoxelHull h = BuildHull(c);
  double total = h.Mass();
  for (const PointMass& p : c.point_masses) total += p.mass_kg;
  EXPECT_GT(total, 1050.0);
  EXPECT_LT(total, 1350.0);
}

TEST(DefaultBoat, HelmPointIsTheStandingDriversHead) {
  const BoatConfig c = DefaultBoatConfig();
  const hull::VoxelHull h = BuildHull(c);
  EXPECT_EQ(h.CubeAt(c.helm_point_m), -1) << "the head is in the air, not in a cube";
  EXPECT_GT(c.helm_point_m.z(), 1.4);
  EXPECT_LT(c.helm_point_m.z(), 2.1);
  EXPECT_LT(c.helm_point_m.x(), hull::RibConsoleAft(c.hull.rib).x()) << "behind the console";
}

TEST(DefaultBoat, IsAPlainBoatConfigPlusItsPointMasses) {
  // Code that starts from BoatConfig{} gets the same boat, minus engine and crew.
  BoatConfig plain;
  plain.point_masses = DefaultBoatConfig().point_masses;
  EXPECT_EQ(BoatConfigToJson(plain), BoatConfigToJson(DefaultBoatConfig()));
  const BoatConfig bare;
  EXPECT_GT(BuildHull(bare).cubes.size(), 1000u);
}

TEST(BuildHull, HelixPointIsInsideAHullCubeForEveryCubeSize) {
  BoatConfig c = DefaultBoatConfig();
  for (double s = 0.08; s <= 0.2001; s += 0.01) {
    c.hull.cube_size_m = s;
    const hull::VoxelHull h = BuildHull(c);
    const int k = h.CubeAt(c.helix_point_m);
    ASSERT_GE(k, 0) << "s=" << s;
    // At the transom, on the centreline, in the rigid hull.
    const hull::Cube& cube = h.cubes[size_t(k)];
    EXPECT_LT(cube.center_m.x(), s) << "s=" << s;
    EXPECT_EQ(cube.material, hull::Material::kRigid) << "s=" << s;
  }
}

TEST(BuildHull, AppliesTheUsersCubeSize) {
  BoatConfig c = DefaultBoatConfig();
  c.hull.cube_size_m = 0.15;
  c.hull.rib.cube_size_m = 0.1;  // ignored: hull.cube_size_m is the knob
  EXPECT_DOUBLE_EQ(BuildHull(c).cube_size_m, 0.15);
  c.hull.kind = HullKind::kBox;
  c.hull.cube_size_m = 0.25;
  c.helix_point_m = Eigen::Vector3d(0.1, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(BuildHull(c).cube_size_m, 0.25);
}

TEST(BuildHull, HelixPointOutsideTheHullIsAConfigError) {
  BoatConfig c = DefaultBoatConfig();
  c.source = "boats/odd.json";
  c.helix_point_m = Eigen::Vector3d(-1.0, 0.0, 0.2);
  try {
    BuildHull(c);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "boats/odd.json");
    EXPECT_EQ(e.field(), "helix_point_m");
    EXPECT_NE(std::string(e.what()).find("outside the hull"), std::string::npos) << e.what();
  }
}

TEST(BuildHull, HullErrorsBecomeConfigErrorsUnderHull) {
  BoatConfig c = DefaultBoatConfig();
  c.source = "b.json";
  c.hull.rib.tube_diameter_m = 2.0;
  try {
    BuildHull(c);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "b.json");
    EXPECT_EQ(e.field(), "hull.rib.tube_diameter_m");
  }
}

TEST(BuildHull, MeshPathIsRelativeToTheBoatFile) {
  namespace fs = std::filesystem;
  BoatConfig c = DefaultBoatConfig();
  c.hull.kind = HullKind::kMesh;
  c.hull.mesh.path = "../data/prism_v.stl";
  c.hull.cube_size_m = 0.05;
  c.source = std::string(COXSWAIN_SOURCE_DIR) + "/tests/boat/some_boat.json";
  c.helix_point_m = Eigen::Vector3d(0.05, 0.0, 0.4);
  const hull::VoxelHull h = BuildHull(c);
  EXPECT_NEAR(double(h.cubes.size()) * h.CubeVolume(), 0.5, 0.03);

  // Seen from elsewhere the same relative path does not exist.
  c.source = (fs::temp_directory_path() / "x" / "boat.json").string();
  try {
    BuildHull(c);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "hull.mesh.path");
    EXPECT_NE(std::string(e.what()).find("prism_v.stl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cox::boat
