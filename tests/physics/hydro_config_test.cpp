// The water laws' options from a boat file (docs/boat-config.md "hydro") and
// the hull's water drag against seed 000's law worked by hand.
//
// Seed 000 eq. 5-6 (the literal mode, hydro.literal_drag): each exposed face
// of a wet cube drags F = -1/2 rho C_wd A v|v|, v the cube's velocity through
// still water, A the face's wetted area: the face area s^2 times the cube's
// submerged fraction (eq. 2's water line through the cube), C_wd the Table 2
// coefficient of the face's axis (x 0.5, y 7, z 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "boat/boat_config.h"
#include "physics/boat_model.h"
#include "physics/hull_forces.h"
#include "physics/world.h"
#include "sea/gerstner.h"
#include "sea/sea_patch.h"

namespace cox::physics {
namespace {

constexpr double kRho = 1025.0;

// A 2 x 1 x 0.5 m box of 0.1 m cubes, 500 kg/m^3, no foils, from a boat
// file's text (so the hydro options go the way a user's file takes).
BoatModel BoxFrom(const std::string& hydro_json) {
  boat::BoatConfig c = boat::ParseBoatConfigText(
      R"({"hull": {"kind": "box", "cube_size_m": 0.1,
                   "box": {"length_m": 2, "beam_m": 1, "height_m": 0.5, "density_kgpm3": 500}},
          "point_masses": [], "foils": [], "helix_point_m": [0.1, 0, 0.25],
          "helm_point_m": [1, 0, 0.5], "hydro": )" +
          hydro_json + "}",
      "box.json");
  return BuildBoatModel(c);
}

HullForces At(const BoatModel& m, double com_z, const Eigen::Vector3d& v) {
  const sea::Sea calm{sea::SeaParams{}};
  sea::SeaPatch patch;
  patch.Sample(calm, 0.0, 0.0, 0.0, 5.0);
  HullKinematics k;
  k.com_m = Eigen::Vector3d(0.0, 0.0, com_z);
  k.velocity_mps = v;
  HullForces f;
  ComputeHullForces(m, k, patch, Eigen::Vector3d::Zero(), nullptr, &f);
  return f;
}

// By hand: the box is 20 x 10 x 5 cubes in five layers of 20 x 10. In every
// layer 2 x 10 cubes show an x face (C 0.5) and 2 x 20 a y face (C 7): sum
// C over faces 10 + 280 = 290; the bottom and top layers add 200 z faces
// (C 1) each: 490. Whole box: 490 + 3 x 290 + 490 = 1850. With the water line
// at the CoM (the middle layer's centre) the two lower layers are under
// (fraction 1), the middle layer half (0.5), the two upper ones dry:
// 490 + 290 + 0.5 x 290 = 925, half of 1850.
TEST(HullWaterDrag, LiteralLawOnABoxIsHalfRhoSumCAV2ByHand) {
  const BoatModel m = BoxFrom(R"({"literal_drag": true})");
  ASSERT_EQ(m.cube_count, 1000);
  const double q = 0.5 * kRho * 0.1 * 0.1;  // 1/2 rho s^2 = 5.125 N per (m/s)^2
  // Fully under (CoM 5 m down), 2 m/s ahead: 5.125 x 1850 x 4 = 37 925 N astern.
  const HullForces deep = At(m, -5.0, Eigen::Vector3d(2.0, 0.0, 0.0));
  EXPECT_NEAR(deep.water_drag_n.x(), -q * 1850.0 * 4.0, 1e-6);
  EXPECT_NEAR(deep.water_drag_n.x(), -37925.0, 1e-6);
  EXPECT_NEAR(deep.water_drag_n.y(), 0.0, 1e-9);
  EXPECT_NEAR(deep.water_drag_n.z(), 0.0, 1e-9);
  // Floating half in, 2 m/s ahead: 5.125 x 925 x 4 = 18 962.5 N.
  const HullForces half = At(m, 0.0, Eigen::Vector3d(2.0, 0.0, 0.0));
  EXPECT_NEAR(half.water_drag_n.x(), -18962.5, 1e-6);
  // Along the velocity whatever its direction (eq. 6 is isotropic in v):
  // 1.5 m/s at 3-4-5 across the box, |v| v = 1.5 (0.9, 1.2) -> x 1.35, y 1.8.
  const HullForces skew = At(m, 0.0, Eigen::Vector3d(0.9, 1.2, 0.0));
  EXPECT_NEAR(skew.water_drag_n.x(), -q * 925.0 * 1.5 * 0.9, 1e-6);
  EXPECT_NEAR(skew.water_drag_n.y(), -q * 925.0 * 1.5 * 1.2, 1e-6);
  // Quadratic: half the speed, a quarter of the force.
  const HullForces slow = At(m, 0.0, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_NEAR(slow.water_drag_n.x(), -18962.5 / 4.0, 1e-6);
}

TEST(HydroConfig, SkinFrictionFromTheFileAddsTheIttcDragOnTheWettedSides) {
  // Ahead at 4 m/s, fully under: with skin friction the wetted sides, top and
  // bottom (2 (2 x 0.5) + 2 (2 x 1) = 6 m^2) drag 1/2 rho C_f S u^2 more, C_f
  // = 0.075 / (log10 Re - 2)^2 + 0.0004, Re = 4 x 2 / 1.19e-6 (15 C sea water):
  // 178 N on a flat plate of 6 m^2. The box's edge cubes carry smoothed
  // normals that lean into the flow (their facets see part of it as
  // pressure, not shear), so the extra lies below the plate's figure and
  // above three quarters of it (83 % measured).
  const BoatModel with = BoxFrom(R"({"pressure_recovery": 0, "run_up": false})");
  const BoatModel without = BoxFrom(R"({"skin_friction": false, "pressure_recovery": 0, "run_up": false})");
  EXPECT_TRUE(with.hydro.skin_friction);
  EXPECT_FALSE(without.hydro.skin_friction);
  const Eigen::Vector3d v(4.0, 0.0, 0.0);
  const double extra = At(without, -5.0, v).water_drag_n.x() - At(with, -5.0, v).water_drag_n.x();
  const double re = 4.0 * 2.0 / 1.19e-6;
  const double cf = 0.075 / std::pow(std::log10(re) - 2.0, 2) + 0.0004;
  const double plate = 0.5 * kRho * cf * 6.0 * 16.0;
  EXPECT_LT(extra, plate);
  EXPECT_GT(extra, 0.75 * plate);
}

TEST(HydroConfig, ALiteralDragBoatFileIsMeasurablySlowerThanTheDefault) {
  // The default RIB and the same file with "hydro": {"literal_drag": true},
  // side by side at full throttle for 15 s: seed 000's law as printed drags
  // the bottom along the velocity and cannot plane.
  World w;
  BoatDef d;
  d.controls = {1.0, Gear::kForward, 0.0};
  d.spawn = {0, 0, 0};
  const BoatId normal = w.AddBoat(d);
  d.config = boat::ParseBoatConfigText(R"({"hydro": {"literal_drag": true}})", "literal.json");
  d.spawn = {200, 0, 0};
  const BoatId literal = w.AddBoat(d);
  w.StepFor(15.0);
  const double v_normal = w.Boat(normal).speed_kn, v_literal = w.Boat(literal).speed_kn;
  EXPECT_GT(v_normal, 25.0);
  EXPECT_LT(v_literal, 0.7 * v_normal);
  std::printf("full throttle 15 s: default %.2f kn, literal drag %.2f kn\n", v_normal, v_literal);
}

}  // namespace
}  // namespace cox::physics
