// The hull force laws against numbers computed here by hand (issue 18 item
// 8), on a 2 x 1 x 0.5 m box of 0.1 m cubes whose faces are plain (no
// facets to smooth): air drag 1/2 rho_air C A u^2 on the faces that meet the
// wind (seed 000 eq. 4, C from the boat's air_drag_coeff), buoyancy rho g V
// of the submerged volume (eq. 2). The box is held still; only the forces of
// one evaluation are looked at.
#include <gtest/gtest.h>

#include "boat/boat_config.h"
#include "physics/boat_model.h"
#include "physics/hull_forces.h"
#include "sea/gerstner.h"
#include "sea/sea_patch.h"

namespace cox::physics {
namespace {

constexpr double kG = 9.80665;

BoatModel Box() {
  boat::BoatConfig c = boat::DefaultBoatConfig();
  c.hull.kind = boat::HullKind::kBox;
  c.hull.box.length_m = 2.0;
  c.hull.box.beam_m = 1.0;
  c.hull.box.height_m = 0.5;
  c.hull.box.density_kgpm3 = 500.0;
  c.hull.cube_size_m = 0.1;
  c.point_masses.clear();
  c.foils.clear();
  c.air_drag_coeff = Eigen::Vector3d(0.9, 1.0, 1.0);
  return BuildBoatModel(c);
}

HullForces At(const BoatModel& m, double com_z, const Eigen::Vector3d& wind) {
  const sea::Sea calm{sea::SeaParams{}};
  sea::SeaPatch patch;
  patch.Sample(calm, 0.0, 0.0, 0.0, 5.0);
  HullKinematics k;
  k.com_m = Eigen::Vector3d(0.0, 0.0, com_z);
  HullForces f;
  ComputeHullForces(m, k, patch, wind, nullptr, &f);
  return f;
}

TEST(HullForceLaws, WindOnADryBoxIsHalfRhoCAU2OnTheFacesItMeets) {
  const BoatModel m = Box();
  ASSERT_EQ(m.cube_count, 20 * 10 * 5);
  // 10 m/s from the west (blowing to +x) on the 1 x 0.5 m end: 1/2 1.225 0.9 0.5 100.
  const HullForces fx = At(m, 20.0, Eigen::Vector3d(10.0, 0.0, 0.0));
  EXPECT_NEAR(fx.air_drag_n.x(), 27.5625, 1e-9);
  EXPECT_NEAR(fx.air_drag_n.y(), 0.0, 1e-12);
  EXPECT_NEAR(fx.air_drag_n.z(), 0.0, 1e-12);
  // 10 m/s from the south on the 2 x 0.5 m side (C_y 1.0): 61.25 N.
  const HullForces fy = At(m, 20.0, Eigen::Vector3d(0.0, 10.0, 0.0));
  EXPECT_NEAR(fy.air_drag_n.y(), 61.25, 1e-9);
  // Quadratic: twice the wind, four times the force.
  const HullForces f2 = At(m, 20.0, Eigen::Vector3d(0.0, 20.0, 0.0));
  EXPECT_NEAR(f2.air_drag_n.y(), 245.0, 1e-9);
  // Dry: no water force, no buoyancy.
  EXPECT_EQ(fx.buoyancy_n.norm(), 0.0);
  EXPECT_EQ(fx.water_drag_n.norm(), 0.0);
}

TEST(HullForceLaws, BuoyancyIsRhoGTimesTheSubmergedVolume) {
  const BoatModel m = Box();
  // Deep under: the whole 1 m^3.
  const HullForces deep = At(m, -5.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(deep.submerged_volume_m3, 1.0, 1e-9);
  EXPECT_NEAR(deep.buoyancy_n.z(), 1025.0 * kG * 1.0, 1e-6);
  EXPECT_NEAR(deep.air_drag_n.norm(), 0.0, 1e-12);
  // The water line through the middle layer of cubes: half the volume.
  const HullForces half = At(m, 0.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(half.submerged_volume_m3, 0.5, 1e-9);
  EXPECT_NEAR(half.buoyancy_n.z(), 1025.0 * kG * 0.5, 1e-6);
  // Weight is in the total: 500 kg/m^3 x 1 m^3 = 500 kg.
  EXPECT_NEAR(half.force_n.z(), 1025.0 * kG * 0.5 - 500.0 * kG, 1e-6);
}

}  // namespace
}  // namespace cox::physics
