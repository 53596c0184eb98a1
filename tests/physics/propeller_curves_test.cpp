// The default propeller at its documented points (issue 18 item 8;
// docs/physics.md "Engine and propeller"), against numbers computed here by
// hand from seed 004's laws, T = K_T rho n^2 D^4 and Q = K_Q rho n^2 D^5,
// with the B-series table of deploy/boats/brio620.json written out (K_T(0) =
// 0.616, K_Q(0) = 0.126; D = 0.36 m, gear 2.59, wake 0.05; astern K_T x 0.36,
// K_Q x 0.8): bollard thrust and load ahead and astern, a mid-table point,
// and the open-water efficiency's documented peak of 0.70 near J = 1.35.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/engine.h"
#include "math/units.h"

namespace cox::physics {
namespace {

constexpr double kRho = 1025.0;
constexpr double kD = 0.36;
constexpr double kGear = 2.59;
constexpr double kWake = 0.05;

struct Point {
  double thrust_n, load_nm;
};

// One step from an engine at `omega` rev/s with the boat at `speed` along the drive.
Point At(double omega_revps, double speed_mps, Gear gear) {
  const boat::BoatConfig b = boat::DefaultBoatConfig();
  EngineState s = IdleEngine(b.engine);
  s.omega_revps = omega_revps;
  StepEngine(b.engine, b.propeller, {1.0, gear, 0.0}, speed_mps, true, kRho, 1.0 / 240.0, &s);
  return {s.thrust_n, s.load_torque_nm};
}

TEST(Propeller, BollardThrustAndLoadAheadAreKtAndKqOfJZero) {
  const double n = 30.0;  // propeller rev/s
  const Point p = At(n * kGear, 0.0, Gear::kForward);
  const double thrust = 0.616 * kRho * n * n * std::pow(kD, 4);       // 9,544.6 N
  const double load = 0.126 * kRho * n * n * std::pow(kD, 5) / kGear;  // 271.5 N m at the engine
  EXPECT_NEAR(thrust, 9544.6, 0.1);
  EXPECT_NEAR(p.thrust_n, thrust, 1e-6 * thrust);
  EXPECT_NEAR(p.load_nm, load, 1e-6 * load);
}

TEST(Propeller, AsternTheBladesGive36PercentOfTheThrustFor80PercentOfTheTorque) {
  const double n = 30.0;
  const Point p = At(n * kGear, 0.0, Gear::kReverse);
  EXPECT_NEAR(p.thrust_n, -0.36 * 0.616 * kRho * n * n * std::pow(kD, 4), 1e-3);
  EXPECT_NEAR(p.load_nm, 0.8 * 0.126 * kRho * n * n * std::pow(kD, 5) / kGear, 1e-3);
}

TEST(Propeller, AtJ0904TheTableValuesHoldWithTheWakeFraction) {
  const double n = 40.0;
  // V_a = J n D, V = V_a / (1 - w): J = 0.904 exactly, a knot of the table.
  const double speed = 0.904 * n * kD / (1.0 - kWake);
  const Point p = At(n * kGear, speed, Gear::kForward);
  EXPECT_NEAR(p.thrust_n, 0.363 * kRho * n * n * std::pow(kD, 4), 1e-3);
  EXPECT_NEAR(p.load_nm, 0.0888 * kRho * n * n * std::pow(kD, 5) / kGear, 1e-3);
}

TEST(Propeller, OpenWaterEfficiencyPeaksAt070NearJ135) {
  const double n = 40.0;
  double best = 0.0, best_j = 0.0;
  for (double j = 0.05; j < 1.7; j += 0.01) {
    const double va = j * n * kD;
    const Point p = At(n * kGear, va / (1.0 - kWake), Gear::kForward);
    // eta_0 = T V_a / (2 pi n Q), Q the propeller's torque (load x gear).
    const double eta = p.thrust_n * va / (2.0 * cox::kPi * n * p.load_nm * kGear);
    if (eta > best) {
      best = eta;
      best_j = j;
    }
  }
  std::printf("  eta_0 peak %.3f at J = %.2f\n", best, best_j);
  EXPECT_NEAR(best, 0.70, 0.02);
  EXPECT_NEAR(best_j, 1.35, 0.06);
}

}  // namespace
}  // namespace cox::physics
