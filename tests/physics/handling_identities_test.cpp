// Physical identities of the default boat (issue 18 item 1), checked from
// what the World reports against what it must equal by Newton and Archimedes,
// not against tuned figures: they fail when a force is applied but not
// reported (or the other way round), when the weight and the model's mass
// disagree, or when a steady turn's track and yaw rate disagree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "boat/boat_config.h"
#include "math/units.h"
#include "physics/boat_model.h"
#include "physics/world.h"

namespace cox::physics {
namespace {

constexpr double kG = 9.80665;
constexpr double kRho = 1025.0;

BoatId Add(World& w, const boat::BoatConfig& c) {
  BoatDef d;
  d.config = c;
  d.spawn = {0.0, 0.0, 0.0};
  d.controls = {0.0, Gear::kNeutral, 0.0};  // not idling in gear: at rest
  return w.AddBoat(d);
}

// Archimedes at rest: the volume below the calm surface, counted cube by cube
// from the pose the World reports (the cube law of seed 000 eq. 3: a cube's
// submerged fraction is its depth over its edge, clamped), times rho g, is
// the weight of the hull's cubes and the config's point masses summed here,
// not the model's mass. Catches: a mass added in the model but not in the
// config (+300 kg), a buoyancy law off by a factor, a pose reported wrong.
TEST(Identities, AtRestTheDisplacedVolumeTimesRhoGIsTheWeightOfHullAndPointMasses) {
  const boat::BoatConfig c = boat::DefaultBoatConfig();
  World w;
  const BoatId id = Add(w, c);
  w.StepFor(20.0);  // settled (heave settles in < 4 s)
  const BoatState b = w.Boat(id);
  ASSERT_LT(b.velocity_mps.norm(), 1e-3);

  double mass = boat::BuildHull(c).Mass();
  for (const auto& pm : c.point_masses) mass += pm.mass_kg;
  const BoatModel m = BuildBoatModel(c);
  const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
  const double s = m.cube_size_m;
  double volume = 0.0;
  for (int i = 0; i < m.cube_count; ++i) {
    const Eigen::Vector3d hull_p = m.com_hull_m + Eigen::Vector3d(m.px[i], m.py[i], m.pz[i]);
    const double z = (b.position_m + R * hull_p).z();
    volume += std::clamp(0.5 - z / s, 0.0, 1.0) * s * s * s;
  }
  std::printf("  mass %.1f kg, displaced %.4f m3 -> %.1f kg\n", mass, volume, volume * kRho);
  EXPECT_NEAR(volume * kRho * kG / (mass * kG), 1.0, 0.02);
}

// At top speed nothing accelerates: the propeller's thrust along the track
// equals the water and air drag the World reports (the foils removed, whose
// force the State does not carry). Catches a force applied twice or not
// reported, a thrust reported but scaled where it is applied.
TEST(Identities, AtTopSpeedThrustEqualsTheTotalDrag) {
  boat::BoatConfig c = boat::DefaultBoatConfig();
  c.foils.clear();
  World w;
  const BoatId id = Add(w, c);
  w.SetControls(id, {1.0, Gear::kForward, 0.0});
  w.StepFor(40.0);
  double thrust = 0.0, drag = 0.0, speed0 = w.Boat(id).speed_kn;
  const int n = 240;
  for (int k = 0; k < n; ++k) {
    w.Step();
    const BoatState b = w.Boat(id);
    const Eigen::Vector3d along = Eigen::Vector3d(b.velocity_mps.x(), b.velocity_mps.y(), 0.0).normalized();
    const Eigen::Vector3d drive = b.orientation * Eigen::Vector3d::UnitX();
    thrust += b.thrust_n * drive.dot(along);
    drag += -(b.water_force_n + b.air_force_n).dot(along);
  }
  const double speed1 = w.Boat(id).speed_kn;
  std::printf("  top %.2f kn: thrust %.0f N, drag %.0f N\n", speed1, thrust / n, drag / n);
  ASSERT_LT(std::fabs(speed1 - speed0), 0.05) << "not at a steady top speed";
  ASSERT_GT(thrust / n, 1000.0);
  EXPECT_NEAR(drag / thrust, 1.0, 0.03);
}

// A steady turn: the circle the track draws has the diameter 2 V / omega of
// the speed and yaw rate the State reports. Catches a yaw rate reported in
// the wrong frame or units, a speed that is not the speed over ground.
TEST(Identities, ASteadyTurnsDiameterIsTwiceTheSpeedOverTheYawRate) {
  World w;
  const BoatId id = Add(w, boat::DefaultBoatConfig());
  const Eigen::Vector3d com_hull = BuildBoatModel(boat::DefaultBoatConfig()).com_hull_m;
  w.SetControls(id, {0.28, Gear::kForward, 35.0});
  w.StepFor(40.0);  // well into the steady circle
  double v = 0.0, r = 0.0;
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  int n = 0;
  const double period_guess = 25.0;  // longer than one circle (about 17 s)
  const double end = w.time_s() + period_guess;
  while (w.time_s() < end) {
    w.Step();
    const BoatState b = w.Boat(id);
    v += std::hypot(b.velocity_mps.x(), b.velocity_mps.y());
    // Yaw rate about the world vertical from the body rates.
    r += std::fabs((b.orientation * b.angular_velocity_radps).z());
    // The centre of mass's circle (its velocity is the one reported).
    const Eigen::Vector3d com = b.position_m + b.orientation * com_hull;
    xmin = std::min(xmin, com.x());
    xmax = std::max(xmax, com.x());
    ymin = std::min(ymin, com.y());
    ymax = std::max(ymax, com.y());
    ++n;
  }
  v /= n;
  r /= n;
  const double diameter = 0.5 * ((xmax - xmin) + (ymax - ymin));
  std::printf("  V %.2f m/s, omega %.3f rad/s, 2V/omega %.2f m, track %.2f m\n", v, r, 2 * v / r,
              diameter);
  ASSERT_GT(r, 0.1) << "not turning";
  EXPECT_NEAR(diameter / (2.0 * v / r), 1.0, 0.05);
}

}  // namespace
}  // namespace cox::physics
