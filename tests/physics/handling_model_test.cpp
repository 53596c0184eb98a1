// The parts of the handling model checked against physics rather than our own
// numbers: the propeller against the actuator-disc limit, the engine's
// response and idle, the lifting surfaces against wing theory, the depth
// decay, and a current that carries a boat at its own speed.

#include <gtest/gtest.h>

#include <cmath>

#include "physics/engine.h"
#include "physics/exp_neg.h"
#include "physics/foil.h"
#include "physics/world.h"

namespace cox::physics {
namespace {

TEST(Propeller, OpenWaterEfficiencyStaysBelowTheActuatorDiscLimitAndPeaksNear07) {
  const boat::PropellerConfig p;
  double best = 0.0;
  for (double j = 0.05; j < 1.7; j += 0.01) {
    const double kt = p.kt(j), kq = p.kq(j);
    if (kt <= 0.0) break;
    const double eta = j * kt / (2.0 * M_PI * kq);  // seed 004: eta0 = J K_T / (2 pi K_Q)
    // Momentum theory: eta_ideal = 2 / (1 + sqrt(1 + C_T)), C_T = 8 K_T / (pi J^2).
    const double ct = 8.0 * kt / (M_PI * j * j);
    const double ideal = 2.0 / (1.0 + std::sqrt(1.0 + ct));
    EXPECT_LT(eta, ideal) << "at J = " << j;
    best = std::max(best, eta);
  }
  EXPECT_GT(best, 0.6);
  EXPECT_LT(best, 0.75);
}

// Engine and propeller alone at a fixed boat speed; returns rpm after `seconds`.
double RunEngine(double throttle, double speed_mps, double seconds, EngineState* s) {
  const boat::BoatConfig b = boat::DefaultBoatConfig();
  const double dt = 1.0 / 240.0;
  for (double t = 0.0; t < seconds; t += dt) {
    StepEngine(b.engine, b.propeller, {throttle, Gear::kForward, 0.0}, speed_mps, true, 1025.0, dt, s);
  }
  return s->rpm();
}

TEST(Engine, ShaftFollowsAThrottleStepWithinASecond) {
  const boat::BoatConfig b = boat::DefaultBoatConfig();
  EngineState s = IdleEngine(b.engine);
  RunEngine(0.3, 10.0, 5.0, &s);  // settled at part throttle, 10 m/s
  const double from = s.rpm();
  EngineState probe = s;
  const double to = RunEngine(1.0, 10.0, 5.0, &probe);
  ASSERT_GT(to, from + 1000.0);
  // Time to 90 % of the change.
  const double dt = 1.0 / 240.0;
  double t = 0.0;
  while (s.rpm() < from + 0.9 * (to - from) && t < 5.0) {
    StepEngine(b.engine, b.propeller, {1.0, Gear::kForward, 0.0}, 10.0, true, 1025.0, dt, &s);
    t += dt;
  }
  EXPECT_LE(t, 1.0) << from << " -> " << to << " rpm";
}

TEST(Engine, IdlesAtItsIdleSpeedInNeutralAndInGear) {
  const boat::BoatConfig b = boat::DefaultBoatConfig();
  const double dt = 1.0 / 240.0;
  for (Gear g : {Gear::kNeutral, Gear::kForward}) {
    EngineState s = IdleEngine(b.engine);
    for (double t = 0.0; t < 10.0; t += dt) StepEngine(b.engine, b.propeller, {0.0, g, 0.0}, 1.0, true, 1025.0, dt, &s);
    EXPECT_NEAR(s.rpm(), b.engine.idle_rpm, 30.0) << "gear " << int(g);
  }
}

TEST(Engine, TorqueRisesWithThrottleAtEverySpeedAndIsTheCurveWideOpen) {
  const boat::EngineConfig e = boat::DefaultBoatConfig().engine;
  for (double rpm = 1000.0; rpm <= 6000.0; rpm += 500.0) {
    double prev = -1.0;
    for (double t = 0.0; t <= 1.0001; t += 0.1) {
      const double tau = EngineTorque_nm(e, t, rpm);
      EXPECT_GE(tau, prev) << "throttle " << t << " at " << rpm << " rpm";
      prev = tau;
    }
    EXPECT_NEAR(EngineTorque_nm(e, 1.0, rpm), e.torque_curve(rpm), 1e-9);
  }
  // Rated power of the default: 103 kW (140 hp) at the crank, net of friction, +-5 %.
  const double omega = 6000.0 * 2.0 * M_PI / 60.0;
  const double brake = EngineTorque_nm(e, 1.0, 6000.0) - e.k1_nm - e.k2 * 100.0;
  EXPECT_NEAR(brake * omega / 1000.0, 103.0, 5.0);
}

TEST(Foil, LiftSlopeIsHelmboldsAndStallsIntoAFlatPlate) {
  const double ar = 3.6, stall = 20.0 * M_PI / 180.0;
  const double slope = 2.0 * M_PI * ar / (2.0 + std::sqrt(ar * ar + 4.0));
  const FoilCoefficients small = FoilCoeffs(0.02, ar, stall);
  EXPECT_NEAR(small.lift / 0.02, slope, 0.01 * slope);
  // Induced drag C_L^2 / (pi A) on top of the zero-lift drag.
  EXPECT_NEAR(small.drag, 0.012 + small.lift * small.lift / (M_PI * ar), 1e-9);
  const double at_stall = FoilCoeffs(stall, ar, stall).lift;
  const double past = FoilCoeffs(stall + 10.0 * M_PI / 180.0, ar, stall).lift;
  EXPECT_LT(past, 0.7 * at_stall) << "lift must fall past the stall";
  // Broadside: a flat plate, C_N = 1.2, all of it drag.
  const FoilCoefficients side = FoilCoeffs(0.5 * M_PI, ar, stall);
  EXPECT_NEAR(side.lift, 0.0, 1e-9);
  EXPECT_NEAR(side.drag, 1.2 + 0.012, 1e-9);
}

TEST(ExpNeg, MatchesExpToFourPartsInTenThousand) {
  for (double x = 0.0; x <= 8.0; x += 0.01) {
    EXPECT_NEAR(ExpNeg(x) / std::exp(-x), 1.0, 4e-4) << "x = " << x;
  }
  EXPECT_NEAR(ExpNeg(3.0) / std::exp(-3.0), 1.0, 1e-6);
  EXPECT_EQ(ExpNeg(-1.0), 1.0);
}

TEST(Current, CarriesABoatInNeutralAtTheCurrentsSpeedUnderARipple) {
  WorldParams wp;
  wp.sea.current_east_mps = 1.0;
  sea::SwellComponent ripple;
  ripple.height_m = 0.02;
  ripple.period_s = 2.0;
  wp.sea.swell.push_back(ripple);
  World w(wp);
  BoatDef def;
  def.controls = {0.0, Gear::kNeutral, 0.0};
  const BoatId id = w.AddBoat(def);
  w.StepFor(40.0);
  const double x0 = w.Boat(id).position_m.x(), t0 = w.time_s();
  w.StepFor(40.0);
  const double v = (w.Boat(id).position_m.x() - x0) / (w.time_s() - t0);
  EXPECT_NEAR(v, 1.0, 0.02) << "the current is uniform with depth";
}

TEST(Steering, TheOutboardStopsAtItsLockAndFollowsTheHelmAtItsRate) {
  World w;
  BoatDef def;
  const BoatId id = w.AddBoat(def);
  w.SetControls(id, {0.0, Gear::kForward, 60.0});
  EXPECT_DOUBLE_EQ(w.Boat(id).controls.helm_deg, 35.0) << "steering lock";
  w.StepFor(0.5);
  EXPECT_NEAR(w.Boat(id).drive_deg, 0.5 * def.config.engine.steering_rate_degps, 0.5);
  w.StepFor(1.0);
  EXPECT_DOUBLE_EQ(w.Boat(id).drive_deg, 35.0);
}

}  // namespace
}  // namespace cox::physics
