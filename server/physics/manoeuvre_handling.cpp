// Handling manoeuvres a coxswain checks first: the throttle sweep (steady
// speed against throttle, from rest and from top speed), full helm at top
// speed, and going astern (issue 10's table; docs/physics.md).

#include <algorithm>
#include <cmath>

#include "math/units.h"
#include "physics/boat_model.h"
#include "physics/engine.h"
#include "physics/manoeuvre_runner.h"

namespace cox::physics::manoeuvres {
namespace {

// A speed is steady when its mean over the last 2 s differs from the mean
// 4 s earlier by less than 0.04 kn (a residual slope of 0.01 kn/s, which the
// approach to top speed keeps longest); at least 12 s and at most 60 s at
// each throttle.
double HoldUntilSteady(Runner& r, const Controls& c) {
  const double t0 = r.time();
  std::vector<double> means;
  for (;;) {
    r.Run(2.0, c);
    means.push_back(MeanOverLast(r.samples(), r.time(), 2.0, [](const auto& m) { return m.speed_kn; }));
    const size_t n = means.size();
    const bool settled = n >= 3 && std::fabs(means[n - 1] - means[n - 3]) < 0.04;
    if ((r.time() - t0 >= 12.0 && settled) || r.time() - t0 >= 60.0) return means.back();
  }
}

// Planing hump in the displacement Froude number Fn = V / sqrt(g vol^(1/3)):
// from 1 (the bow wave's length is the boat's) to 3.5, where a planing hull's
// trim has fallen back and it runs fully on its bottom (Savitsky's planing
// regime starts at 3; the trim settles by 3.5). In between, a planing hull may
// have two steady speeds at one throttle and its speed climbs steeply.
void HumpRange_kn(const ManoeuvreOptions& opt, double* lo, double* hi) {
  boat::BoatConfig c = opt.boat;
  if (opt.cube_size_m > 0.0) c.hull.cube_size_m = opt.cube_size_m;
  const BoatModel m = BuildBoatModel(c);
  const double vol = m.mass_kg / m.hydro.water_density_kgpm3;
  const double v1 = std::sqrt(kGravity_mps2 * std::cbrt(vol));
  *lo = MpsToKnots(1.0 * v1);
  *hi = MpsToKnots(3.5 * v1);
}

}  // namespace

ManoeuvreResult ThrottleSweep(const ManoeuvreOptions& opt) {
  // Throttle 0 (idle in gear) to 1 in steps of 0.05, as a sea trial runs it:
  // up from rest, each speed settled before the next step, then down from top speed.
  std::vector<double> throttle;
  for (int i = 0; i <= 20; ++i) throttle.push_back(0.05 * i);
  Runner r(opt);
  r.Run(2.0, kIdle);
  std::vector<double> up, down(throttle.size(), 0.0);
  for (double t : throttle) up.push_back(HoldUntilSteady(r, Controls{t, Gear::kForward, 0.0}));
  // From top speed: a second boat accelerates from rest at full throttle (as
  // the accel manoeuvre does) and is then throttled back step by step.
  Runner d(opt);
  d.Run(2.0, kIdle);
  d.Run(40.0, kFull);
  const double top = HoldUntilSteady(d, kFull);
  for (size_t k = throttle.size(); k-- > 0;) {
    down[k] = k + 1 == throttle.size() ? top : HoldUntilSteady(d, Controls{throttle[k], Gear::kForward, 0.0});
  }
  double hump_lo = 0, hump_hi = 0;
  HumpRange_kn(opt, &hump_lo, &hump_hi);
  auto in_hump = [&](double a, double b) {
    // A step is in the hump unless both ends lie on one side of it.
    return !((a < hump_lo && b < hump_lo) || (a > hump_hi && b > hump_hi));
  };
  double max_step = 0, max_step_hump = 0, max_hyst = 0, hyst_outside = 0, max_drop = 0;
  for (size_t k = 0; k < throttle.size(); ++k) {
    const double h = std::fabs(up[k] - down[k]);
    max_hyst = std::max(max_hyst, h);
    if (!in_hump(up[k], down[k])) hyst_outside = std::max(hyst_outside, h);
    if (k == 0) continue;
    for (const auto* v : {&up, &down}) {
      const double a = (*v)[k - 1], b = (*v)[k];
      const double step = std::fabs(b - a);
      max_drop = std::max(max_drop, a - b);  // speed falling as the throttle rises
      (in_hump(a, b) ? max_step_hump : max_step) = std::max(in_hump(a, b) ? max_step_hump : max_step, step);
    }
  }
  ManoeuvreResult res;
  res.series["throttle"] = throttle;
  res.series["speed_from_rest_kn"] = up;
  res.series["speed_from_top_kn"] = down;
  res.figures["idle_speed_kn"] = up.front();
  res.figures["top_speed_kn"] = top;
  res.figures["max_step_kn"] = max_step;
  res.figures["max_step_in_hump_kn"] = max_step_hump;
  res.figures["max_hysteresis_kn"] = max_hyst;
  res.figures["hysteresis_outside_hump_kn"] = hyst_outside;
  res.figures["max_speed_drop_kn"] = max_drop;
  res.figures["hump_from_kn"] = hump_lo;
  res.figures["hump_to_kn"] = hump_hi;
  res.samples = std::move(r.samples());
  return res;
}

// Full helm at top speed: what a trainee does wrong first. Measured over 25 s
// of the turn (or 720 degrees): the peak yaw rate and drift angle, the heel
// and speed once steady, the circle fitted to the steady part.
ManoeuvreResult HardTurn(const ManoeuvreOptions& opt) {
  const double helm = std::isnan(opt.helm_deg) ? opt.boat.engine.max_steering_deg : opt.helm_deg;
  const double throttle = std::isnan(opt.throttle) ? 1.0 : opt.throttle;
  Runner r(opt);
  r.Run(2.0, kIdle);
  const Controls ahead{throttle, Gear::kForward, 0.0};
  r.Run(50.0, ahead);
  const double entry_kn = r.Now().speed_kn;
  const double t0 = r.time();
  const size_t i0 = r.samples().size();
  double prev = r.Now().heading_deg, turned = 0.0;
  double max_yaw = 0, max_drift = 0;
  size_t i180 = 0, iend = 0;
  r.Run(30.0, Controls{throttle, Gear::kForward, helm}, [&](const BoatState& s) {
    turned += Unwrap(prev, s.heading_deg);
    prev = s.heading_deg;
    max_yaw = std::max(max_yaw, RadToDeg(std::fabs(s.angular_velocity_radps.z())));
    if (s.speed_kn > 3.0) {
      // Drift angle: between where the bow points and where the boat goes.
      const double course = RadToDeg(std::atan2(s.velocity_mps.x(), s.velocity_mps.y()));
      max_drift = std::max(max_drift, std::fabs(Unwrap(s.heading_deg, course)));
    }
    if (!i180 && std::fabs(turned) >= 180.0) i180 = r.samples().size();
    if (std::fabs(turned) >= 720.0) {
      iend = r.samples().size();
      return true;
    }
    return false;
  });
  if (!iend) iend = r.samples().size();
  const auto& s = r.samples();
  // Steady part: from 180 degrees on (or the last 10 s).
  const size_t from = i180 ? i180 : (s.size() > 600 ? s.size() - 600 : i0);
  double heel = 0, speed = 0;
  for (size_t i = from; i < iend; ++i) {
    heel += s[i].roll_deg;
    speed += s[i].speed_kn;
  }
  const double n = std::max<double>(1.0, static_cast<double>(iend - from));
  const double sign = helm >= 0 ? 1.0 : -1.0;  // + roll is starboard down: into a starboard turn
  ManoeuvreResult res;
  res.focus_from_s = t0 - 2.0;
  res.figures["helm_deg"] = helm;
  res.figures["entry_speed_kn"] = entry_kn;
  res.figures["max_yaw_rate_degps"] = max_yaw;
  res.figures["max_drift_angle_deg"] = max_drift;
  res.figures["heel_deg"] = sign * heel / n;
  res.figures["steady_speed_kn"] = speed / n;
  res.figures["speed_loss_pct"] = entry_kn > 0 ? 100.0 * (1.0 - (speed / n) / entry_kn) : 0.0;
  res.figures["diameter_m"] = FitCircleDiameter(s, from, iend);
  res.figures["turned_deg"] = turned;
  res.figures["time_180_s"] = i180 ? s[i180 - 1].t_s - t0 : -1.0;
  if (!i180) res.notes.push_back("did not turn 180 degrees in 30 s");
  res.samples = std::move(r.samples());
  return res;
}

// Astern: full throttle in reverse from rest; and the bollard pull ahead and
// astern (engine and propeller alone at zero speed, settled), whose ratio is
// what a real outboard's reverse gives.
ManoeuvreResult Reverse(const ManoeuvreOptions& opt) {
  const double throttle = std::isnan(opt.throttle) ? 1.0 : opt.throttle;
  Runner r(opt);
  r.Run(2.0, kIdle);
  const double t0 = r.time();
  r.Run(40.0, Controls{throttle, Gear::kReverse, 0.0});
  // Speed astern: the velocity component against the heading, last 5 s.
  const double surge =
      MeanOverLast(r.samples(), r.time(), 5.0, [](const ManoeuvreSample& m) { return m.surge_kn; });
  // Bollard pull: 3 s of engine and propeller at zero advance speed.
  auto bollard = [&](Gear g) {
    const BoatModel m = BuildBoatModel(opt.boat);
    EngineState e = IdleEngine(m.config.engine);
    const double dt = 1.0 / opt.rate_hz;
    for (double t = 0; t < 3.0; t += dt) {
      StepEngine(m.config.engine, m.config.propeller, Controls{throttle, g, 0.0}, 0.0, true,
                 m.hydro.water_density_kgpm3, dt, &e);
    }
    return std::fabs(e.thrust_n);
  };
  const double ahead = bollard(Gear::kForward), back = bollard(Gear::kReverse);
  ManoeuvreResult res;
  res.focus_from_s = t0;
  res.figures["astern_speed_kn"] = -surge;
  res.figures["bollard_ahead_n"] = ahead;
  res.figures["bollard_astern_n"] = back;
  res.figures["bollard_ratio"] = ahead > 0 ? back / ahead : 0.0;
  res.figures["rpm_astern"] = r.samples().back().rpm;
  res.samples = std::move(r.samples());
  return res;
}

}  // namespace cox::physics::manoeuvres
