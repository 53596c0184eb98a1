#include "physics/engine.h"

#include <algorithm>
#include <cmath>

namespace cox::physics {
namespace {

// Idle governor: the throttle the engine's idle control adds when the speed
// drops below idle. Full authority 150 rpm under idle; a proportional band
// that wide holds idle within a few rpm without hunting at 240 Hz.
double GovernorThrottle(const boat::EngineConfig& e, double rpm) {
  return std::clamp((e.idle_rpm - rpm) / 150.0, 0.0, 1.0);
}

}  // namespace

EngineState IdleEngine(const boat::EngineConfig& e) {
  EngineState s;
  s.omega_revps = e.idle_rpm / 60.0;
  return s;
}

void DriveDirection(const boat::EngineConfig& e, const boat::PropellerConfig& p, double helm_deg,
                    double* dx, double* dy) {
  // Eq. 11 gives d; eq. 14's minus sign turns it into the thrust direction.
  // Table 2 has d = (0, -1) straight ahead, so forward = -d_y and the lateral
  // component d_x > 0 (positive helm) pushes the stern to port: turn to starboard.
  double fx = -e.steering_y(helm_deg);
  double fy = e.steering_x(helm_deg);
  if (p.mode == boat::PropulsionMode::kOpenWater) {
    const double n = std::hypot(fx, fy);
    if (n > 1e-9) {
      fx /= n;
      fy /= n;
    }
  }
  *dx = fx;
  *dy = fy;
}

void StepEngine(const boat::EngineConfig& e, const boat::PropellerConfig& p, const Controls& c,
                double advance_speed_mps, bool submerged, double water_density, double dt,
                EngineState* s) {
  const double rpm = s->rpm();
  // Eq. 7: torque curve times throttle, with the idle governor and a rev limiter.
  const double throttle = std::max(std::clamp(c.throttle, 0.0, 1.0), GovernorThrottle(e, rpm));
  // Part-throttle pumping loss: torque falls with speed at a fixed opening.
  double tau_e = throttle * e.torque_curve(rpm) - (1.0 - throttle) * e.pumping_loss * s->omega_revps;
  if (rpm > e.max_rpm) tau_e = 0.0;

  // Propeller load and thrust, through the clutch.
  double thrust = 0.0, load = 0.0;
  const bool engaged = c.gear != Gear::kNeutral && submerged;
  if (engaged && p.mode == boat::PropulsionMode::kOpenWater) {
    const double dir = c.gear == Gear::kForward ? 1.0 : -1.0;
    const double n = s->omega_revps / p.gear_ratio;  // propeller rev/s
    if (n > 1e-6) {
      // Seed 004: J = V_a / (n D); astern the inflow is the speed astern.
      const double va = std::max(0.0, dir * advance_speed_mps) * (1.0 - p.wake_fraction);
      const double j = va / (n * p.diameter_m);
      const double n2 = n * n;
      const double d4 = std::pow(p.diameter_m, 4);
      const double kt = std::max(0.0, p.kt(j));
      const double kq = std::max(0.0, p.kq(j));
      thrust = dir * kt * water_density * n2 * d4 * p.thrust_scale *
               (dir < 0 ? p.reverse_efficiency : 1.0);
      load = kq * water_density * n2 * d4 * p.diameter_m / p.gear_ratio;
    }
  } else if (engaged) {
    // Literal eq. 12-14: F = eta(|omega_h|) |omega_h| C_a, omega_h in rpm.
    const double rpm_h = rpm * e.differential_ratio;
    const double dir = c.gear == Gear::kForward ? 1.0 : -1.0;
    thrust = dir * e.helix_efficiency(rpm_h) * rpm_h * e.advance_ratio_coeff;
  }

  // Eq. 8-10 with k3 folded into the inertia: (I + k3) alpha = tau_e - k1 - k2 omega - Q.
  const double friction = (s->omega_revps > 0.0 ? e.k1_nm : 0.0) + e.k2 * s->omega_revps;
  const double alpha = (tau_e - friction - load) / (e.inertia + e.k3);
  s->omega_revps = std::max(0.0, s->omega_revps + alpha * dt);
  s->thrust_n = thrust;
  s->load_torque_nm = load;
  s->engine_torque_nm = tau_e;
}

}  // namespace cox::physics
