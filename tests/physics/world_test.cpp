// World behaviour a user would notice: Archimedes, wind shadowing, the
// bad-boat reset, engine idling/throttle/clutch, determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "math/units.h"
#include "physics/world.h"

namespace cox::physics {
namespace {

boat::BoatConfig BoxBoat(double density, double cube = 0.05) {
  boat::BoatConfig c = boat::DefaultBoatConfig();
  c.hull.kind = boat::HullKind::kBox;
  c.hull.box.length_m = 2.0;
  c.hull.box.beam_m = 1.0;
  c.hull.box.height_m = 0.5;
  c.hull.box.density_kgpm3 = density;
  c.hull.cube_size_m = cube;
  c.point_masses.clear();
  c.helix_point_m = Eigen::Vector3d(0.1, 0.0, 0.25);
  c.helm_point_m = Eigen::Vector3d(1.0, 0.0, 0.5);
  return c;
}

BoatId AddAt(World& w, const boat::BoatConfig& c, double x, double y, double heading = 0.0) {
  BoatDef d;
  d.config = c;
  d.spawn = {x, y, heading};
  d.controls = {0.0, Gear::kNeutral, 0.0};
  return w.AddBoat(d);
}

class Archimedes : public ::testing::TestWithParam<double> {};

TEST_P(Archimedes, BoxFloatsAtTheDraftItsDensityGivesWithin2Percent) {
  const double rho = GetParam();
  World w;
  const BoatId id = AddAt(w, BoxBoat(rho), 0, 0);
  w.StepFor(20.0);
  const double expected = 0.5 * rho / 1025.0;
  const BoatState s = w.Boat(id);
  EXPECT_NEAR(s.draft_m, expected, 0.02 * expected) << "density " << rho;
  EXPECT_LT(std::fabs(s.roll_deg), 0.5);
  EXPECT_LT(std::fabs(s.pitch_deg), 0.5);
}

INSTANTIATE_TEST_SUITE_P(Densities, Archimedes, ::testing::Values(250.0, 500.0, 750.0));

// Two boats side by side across a north wind: B sits 12 m south, downwind of A.
struct ShadowScene {
  explicit ShadowScene(bool shadow_on, bool with_a = true) {
    WorldParams p;
    p.wind.speed_mps = 15.0;
    p.wind.from_deg = 0.0;
    p.shadow.enabled = shadow_on;
    world = std::make_unique<World>(p);
    const auto def = boat::DefaultBoatConfig();
    if (with_a) a = AddAt(*world, def, 0.0, 0.0, 90.0);
    b = AddAt(*world, def, 0.0, -12.0, 90.0);
    world->StepFor(1.0);
  }
  std::unique_ptr<World> world;
  BoatId a{kNoBoat}, b{kNoBoat};
};

TEST(WindShadow, DownwindBoatFeelsLessWindWhenShadowingIsOn) {
  ShadowScene on(true), off(false);
  const BoatState b_on = on.world->Boat(on.b), b_off = off.world->Boat(off.b);
  EXPECT_GT(b_on.shadowed_faces, 0);
  EXPECT_EQ(b_off.shadowed_faces, 0);
  // The wind pushes south (-y); shadowed, the downwind boat is pushed less.
  EXPECT_LT(std::fabs(b_on.air_force_n.y()), 0.7 * std::fabs(b_off.air_force_n.y()));
}

TEST(WindShadow, OffMeansEachBoatFeelsWhatItWouldAlone) {
  ShadowScene off(false), alone(false, false);
  const BoatState b_off = off.world->Boat(off.b), b_alone = alone.world->Boat(alone.b);
  EXPECT_NEAR(b_off.air_force_n.y(), b_alone.air_force_n.y(), 1e-9);
}

TEST(WindShadow, UpwindBoatIsNotShadowed) {
  ShadowScene on(true);
  EXPECT_EQ(on.world->Boat(on.a).shadowed_faces, 0);
}

TEST(WindShadow, TrafficVesselShadowsABoatInItsLee) {
  WorldParams p;
  p.wind.speed_mps = 15.0;
  p.wind.from_deg = 0.0;
  World w(p);
  const BoatId b = AddAt(w, boat::DefaultBoatConfig(), 0.0, -30.0, 90.0);
  TrafficDef t;
  t.waypoints = {{-5.0, 0.0, 0.0}, {5.0, 0.0, 0.0}};
  t.speed_mps = 0.0;
  w.AddTraffic(t);
  w.StepFor(0.5);
  EXPECT_GT(w.Boat(b).shadowed_faces, 0);
  w.SetShadow({false, 150.0});
  w.StepFor(0.5);
  EXPECT_EQ(w.Boat(b).shadowed_faces, 0);
}

TEST(BadBoat, RunawayBoatIsResetAndReportedWhileTheOtherIsUntouched) {
  boat::BoatConfig rocket = boat::DefaultBoatConfig();
  rocket.propeller.thrust_scale = 1e5;  // a launch to orbit
  World w, reference;
  const BoatId good = AddAt(w, boat::DefaultBoatConfig(), 0.0, 0.0);
  const BoatId bad = AddAt(w, rocket, 50.0, 0.0);
  const BoatId ref = AddAt(reference, boat::DefaultBoatConfig(), 0.0, 0.0);
  w.SetControls(bad, {1.0, Gear::kForward, 0.0});
  w.TakeEvents();
  w.StepFor(3.0);
  reference.StepFor(3.0);
  const auto events = w.TakeEvents();
  int resets = 0;
  for (const auto& e : events) {
    resets += (e.kind == WorldEvent::Kind::kBoatReset || e.kind == WorldEvent::Kind::kBoatFault) &&
              e.boat == bad;
  }
  EXPECT_GT(resets, 0);
  EXPECT_GT(w.Boat(bad).resets, 0);
  EXPECT_TRUE(w.Boat(bad).position_m.allFinite());
  const BoatState g = w.Boat(good), r = reference.Boat(ref);
  EXPECT_EQ(g.position_m, r.position_m);
  EXPECT_EQ(g.velocity_mps, r.velocity_mps);
  EXPECT_EQ(g.resets, 0);
}

// The per-boat barrier (issue 18 item 9): a boat whose state is NaN breaks
// the step's entry contract; it alone is reset to its spawn with a fault event
// naming the contract, and the other boat steps on bit for bit as in a world
// without the broken one. Catches: the barrier removed (the throw escapes
// Step), the contract check removed (NaN spreads into the sea patch and the
// boat stays NaN), the reset done to every boat.
TEST(BadBoat, ABoatWithANonFiniteStateIsResetWithAFaultWhileTheOtherIsUntouched) {
  World w, reference;
  const BoatId good = AddAt(w, boat::DefaultBoatConfig(), 0.0, 0.0);
  const BoatId bad = AddAt(w, boat::DefaultBoatConfig(), 50.0, 0.0);
  const BoatId ref = AddAt(reference, boat::DefaultBoatConfig(), 0.0, 0.0);
  w.SetControls(good, {0.8, Gear::kForward, 10.0});
  reference.SetControls(ref, {0.8, Gear::kForward, 10.0});
  w.SetControls(bad, {1.0, Gear::kForward, 0.0});
  w.StepFor(2.0);
  reference.StepFor(2.0);
  w.TakeEvents();
  // A restore with a NaN angular velocity (as a corrupt recording would give).
  const BoatState b = w.Boat(bad);
  BoatRestart r;
  r.position_m = b.position_m;
  r.orientation = b.orientation;
  r.velocity_mps = b.velocity_mps;
  r.angular_velocity_radps = Eigen::Vector3d(0.0, std::nan(""), 0.0);
  r.engine_omega_revps = b.engine_omega_revps;
  r.controls = b.controls;
  ASSERT_TRUE(w.RestoreBoat(bad, r));
  ASSERT_NO_THROW(w.StepFor(1.0));
  reference.StepFor(1.0);
  const auto events = w.TakeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, WorldEvent::Kind::kBoatFault);
  EXPECT_EQ(events[0].boat, bad);
  EXPECT_NE(events[0].message.find("reset to its spawn: contract violated: boat state finite at the "
                                   "start of a step"),
            std::string::npos)
      << events[0].message;
  const BoatState after = w.Boat(bad);
  EXPECT_EQ(after.resets, 1);
  EXPECT_TRUE(after.position_m.allFinite() && after.velocity_mps.allFinite() &&
              after.angular_velocity_radps.allFinite());
  EXPECT_LT(std::hypot(after.position_m.x() - 50.0, after.position_m.y()), 20.0)
      << "back at its spawn and driving on from there";
  const BoatState g = w.Boat(good), rf = reference.Boat(ref);
  EXPECT_EQ(g.position_m, rf.position_m);
  EXPECT_EQ(g.velocity_mps, rf.velocity_mps);
  EXPECT_EQ(g.resets, 0);
}

TEST(Engine, IdlesWithTheThrottleClosedAndRevsUpWhenOpened) {
  World w;
  const BoatId id = AddAt(w, boat::DefaultBoatConfig(), 0, 0);
  w.StepFor(5.0);
  const double idle = w.Boat(id).engine_rpm;
  EXPECT_GT(idle, 500.0);
  EXPECT_LT(idle, 1000.0);
  w.SetControls(id, {1.0, Gear::kForward, 0.0});
  w.StepFor(8.0);
  EXPECT_GT(w.Boat(id).engine_rpm, 3000.0);
}

// At the bollard a part-open throttle already lets the engine make its full
// torque from 0.7 up (the air cap is above the curve there), so the sweep stops at 0.6.
TEST(Engine, ThrustRisesWithThrottle) {
  double last = -1.0;
  for (double thr : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}) {
    World w;
    const BoatId id = AddAt(w, boat::DefaultBoatConfig(), 0, 0);
    w.SetControls(id, {thr, Gear::kForward, 0.0});
    w.StepFor(2.0);
    const double t = w.Boat(id).thrust_n;
    EXPECT_GT(t, last) << "throttle " << thr;
    last = t;
  }
}

TEST(Engine, ThrottleCutToNeutralHalvesTheRevsIn6sAndTheThrustIsZero) {
  World w;
  const BoatId id = AddAt(w, boat::DefaultBoatConfig(), 0, 0);
  w.SetControls(id, {1.0, Gear::kForward, 0.0});
  w.StepFor(10.0);
  w.SetControls(id, {0.0, Gear::kNeutral, 0.0});
  const double before = w.Boat(id).engine_rpm;
  w.StepFor(6.0);
  EXPECT_LT(w.Boat(id).engine_rpm, 0.5 * before);
  EXPECT_EQ(w.Boat(id).thrust_n, 0.0);
}

TEST(Engine, ReverseGearPullsTheBoatAstern) {
  World w;
  const BoatId id = AddAt(w, boat::DefaultBoatConfig(), 0, 0);  // bow north
  w.SetControls(id, {0.5, Gear::kReverse, 0.0});
  w.StepFor(8.0);
  EXPECT_LT(w.Boat(id).velocity_mps.y(), -0.3);
}

TEST(Engine, LiteralModeGivesTheSeedThrustAtFullThrottle) {
  // Seed 000 Table 2 and eq. 7-14 as printed.
  const boat::BoatConfig c =
      boat::LoadBoatConfig(std::string(COXSWAIN_SOURCE_DIR) + "/deploy/boats/brio620_table2.json");
  World w;
  const BoatId id = AddAt(w, c, 0, 0);
  w.SetControls(id, {1.0, Gear::kForward, 0.0});
  w.StepFor(20.0);
  // SPEC §1: rev/s engine state, rpm in eq. 14 -> ~6,700 rpm, ~3.1 kN.
  EXPECT_NEAR(w.Boat(id).engine_rpm, 6700.0, 400.0);
  EXPECT_NEAR(w.Boat(id).thrust_n, 3100.0, 500.0);
}

TEST(Helm, PositiveHelmTurnsToStarboard) {
  World w;
  const BoatId id = AddAt(w, boat::DefaultBoatConfig(), 0, 0, 0.0);
  w.SetControls(id, {0.6, Gear::kForward, 30.0});
  w.StepFor(6.0);
  const double h = w.Boat(id).heading_deg;
  EXPECT_GT(h, 10.0);
  EXPECT_LT(h, 180.0);
}

TEST(Determinism, SameInputsGiveBitIdenticalStates) {
  auto run = [] {
    WorldParams p;
    sea::SeaStateDef ss;
    ss.wmo_code = 3;
    p.sea.sea_state = ss;
    p.wind.speed_mps = 8.0;
    p.wind.gust_mps = 3.0;
    World w(p);
    const BoatId a = AddAt(w, boat::DefaultBoatConfig(), 0, 0);
    const BoatId b = AddAt(w, boat::DefaultBoatConfig(), 10, -10);
    w.SetControls(a, {0.8, Gear::kForward, 10.0});
    w.SetControls(b, {0.5, Gear::kForward, -20.0});
    w.StepFor(5.0);
    return w.Boats();
  };
  const auto x = run(), y = run();
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].position_m, y[i].position_m);
    EXPECT_EQ(x[i].orientation.coeffs(), y[i].orientation.coeffs());
    EXPECT_EQ(x[i].engine_rpm, y[i].engine_rpm);
  }
}

TEST(WorldInput, OutOfRangeEnvironmentIsRefusedAndNothingChanges) {
  World w;
  WindParams bad;
  bad.speed_mps = 500.0;
  EXPECT_THROW(w.SetWind(bad), std::invalid_argument);
  EXPECT_EQ(w.params().wind.speed_mps, 0.0);
  EXPECT_THROW(w.SetShadow({true, -1.0}), std::invalid_argument);
  EXPECT_THROW(World(WorldParams{5.0}), std::invalid_argument);
  const BoatId id = AddAt(w, boat::DefaultBoatConfig(), 0, 0);
  w.SetControls(id, {7.0, Gear::kForward, 400.0});
  EXPECT_EQ(w.Boat(id).controls.throttle, 1.0);
  EXPECT_EQ(w.Boat(id).controls.helm_deg, boat::DefaultBoatConfig().engine.max_steering_deg)
      << "clamped to the outboard's steering lock";
}

}  // namespace
}  // namespace cox::physics
