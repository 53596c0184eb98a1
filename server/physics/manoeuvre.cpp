#include "physics/manoeuvre.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>

#include "math/units.h"
#include "physics/world.h"

namespace cox::physics {
namespace {

constexpr double kSampleRate_hz = 60.0;  // what is kept of each run (the state rate)

// One boat in a calm world, stepped and sampled.
class Runner {
 public:
  explicit Runner(const ManoeuvreOptions& opt, sea::SeaParams sea = {}) {
    WorldParams wp;
    wp.rate_hz = opt.rate_hz;
    wp.sea = std::move(sea);
    world_ = std::make_unique<World>(wp);
    BoatDef def;
    def.name = "trainee";
    def.config = opt.boat;
    if (opt.cube_size_m > 0.0) def.config.hull.cube_size_m = opt.cube_size_m;
    def.spawn.heading_deg = 0.0;  // due north: the track runs up the y axis
    def.controls = {0.0, Gear::kNeutral, 0.0};
    id_ = world_->AddBoat(def);
    every_ = std::max(1, static_cast<int>(std::lround(opt.rate_hz / kSampleRate_hz)));
  }

  /// Steps for `seconds` (or until `stop` says so) with `controls` applied each step.
  void RunWith(double seconds, const std::function<Controls(const BoatState&)>& controls,
               const std::function<bool(const BoatState&)>& stop = nullptr) {
    const double end = world_->time_s() + seconds;
    while (world_->time_s() < end - 0.5 * world_->dt_s()) {
      const BoatState s = world_->Boat(id_);
      world_->SetControls(id_, controls(s));
      world_->Step();
      if (++count_ % every_ == 0) Record();
      if (stop && stop(world_->Boat(id_))) break;
    }
  }
  void Run(double seconds, Controls c, const std::function<bool(const BoatState&)>& stop = nullptr) {
    RunWith(seconds, [c](const BoatState&) { return c; }, stop);
  }

  BoatState Now() const { return world_->Boat(id_); }
  double time() const { return world_->time_s(); }
  std::vector<ManoeuvreSample>& samples() { return samples_; }
  int resets() const { return Now().resets; }

 private:
  void Record() {
    const BoatState s = world_->Boat(id_);
    ManoeuvreSample m;
    m.t_s = world_->time_s();
    m.x_m = s.position_m.x();
    m.y_m = s.position_m.y();
    m.z_m = s.position_m.z();
    m.speed_kn = s.speed_kn;
    m.heading_deg = s.heading_deg;
    m.roll_deg = s.roll_deg;
    m.pitch_deg = s.pitch_deg;
    m.rpm = s.engine_rpm;
    m.throttle = s.controls.throttle;
    m.helm_deg = s.controls.helm_deg;
    m.thrust_n = s.thrust_n;
    m.surface_z_m = world_->sea().Height(s.position_m.x(), s.position_m.y(), m.t_s);
    m.specific_force_helm_mps2 = s.specific_force_helm_mps2;
    m.angular_velocity_radps = s.angular_velocity_radps;
    samples_.push_back(m);
  }

  std::unique_ptr<World> world_;
  BoatId id_{kNoBoat};
  int every_{4};
  long count_{0};
  std::vector<ManoeuvreSample> samples_;
};

const Controls kIdle{0.0, Gear::kNeutral, 0.0};
const Controls kFull{1.0, Gear::kForward, 0.0};

double Unwrap(double prev, double now) {
  double d = now - prev;
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

// Steady speed the boat settles at under a fixed throttle, starting from
// `start_kn` reached at full throttle (planing boats have a hump: approach
// from above so the boat stays on the plane).
double SteadySpeed(const ManoeuvreOptions& opt, double throttle, double start_kn, double settle_s) {
  Runner r(opt);
  r.Run(3.0, kIdle);
  r.Run(60.0, kFull, [&](const BoatState& s) { return s.speed_kn >= start_kn; });
  r.Run(settle_s, Controls{throttle, Gear::kForward, 0.0});
  // Mean over the last 3 s.
  double sum = 0.0;
  int n = 0;
  for (auto it = r.samples().rbegin(); it != r.samples().rend() && it->t_s > r.time() - 3.0; ++it) {
    sum += it->speed_kn;
    ++n;
  }
  return n ? sum / n : 0.0;
}

// Throttle that holds `target_kn` in steady running: bisection on the steady
// speed, which rises monotonically with throttle on the plane. 7 halvings of
// [0.05, 1] resolve 0.007 throttle (about 0.2 kn), inside the 0.5 kn band.
double ThrottleFor(const ManoeuvreOptions& opt, double target_kn) {
  double lo = 0.05, hi = 1.0;
  for (int it = 0; it < 7; ++it) {
    const double mid = 0.5 * (lo + hi);
    (SteadySpeed(opt, mid, target_kn + 1.0, 25.0) < target_kn ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ManoeuvreResult Float(const ManoeuvreOptions& opt) {
  Runner r(opt);
  r.Run(30.0, kIdle);
  ManoeuvreResult res;
  const auto& s = r.samples();
  double max_roll = 0, max_pitch = 0, zmin = 1e9, zmax = -1e9;
  for (const auto& m : s) {
    if (m.t_s < 20.0) continue;
    max_roll = std::max(max_roll, std::fabs(m.roll_deg));
    max_pitch = std::max(max_pitch, std::fabs(m.pitch_deg));
    if (m.t_s >= 25.0) {
      zmin = std::min(zmin, m.z_m);
      zmax = std::max(zmax, m.z_m);
    }
  }
  const BoatState b = r.Now();
  res.figures["draft_m"] = b.draft_m;
  res.figures["roll_deg"] = max_roll;
  res.figures["pitch_deg"] = max_pitch;
  res.figures["heave_range_m"] = zmax - zmin;
  res.samples = std::move(r.samples());
  return res;
}

ManoeuvreResult Accel(const ManoeuvreOptions& opt) {
  Runner r(opt);
  r.Run(3.0, kIdle);
  const double t0 = r.time();
  r.Run(60.0, kFull);
  ManoeuvreResult res;
  double t25 = -1, top = 0, trim_top = 0;
  for (const auto& m : r.samples()) {
    if (m.t_s < t0) continue;
    if (t25 < 0 && m.speed_kn >= 25.0) t25 = m.t_s - t0;
    if (m.speed_kn > top) {
      top = m.speed_kn;
      trim_top = m.pitch_deg;
    }
  }
  res.figures["time_to_25kn_s"] = t25;
  res.figures["top_speed_kn"] = top;
  res.figures["trim_at_top_deg"] = trim_top;
  res.figures["rpm_at_top"] = r.samples().back().rpm;
  if (t25 < 0) res.notes.push_back("did not reach 25 kn in 60 s");
  res.samples = std::move(r.samples());
  return res;
}

// A fixed throttle holds 20 kn. Which one is found the way a driver finds
// it: a slow throttle governor (PI, gains a tenth of the boat's speed
// response) settles the boat at 20 kn; then its mean throttle is held fixed,
// and only the fixed-throttle minute is measured.
ManoeuvreResult Cruise(const ManoeuvreOptions& opt) {
  constexpr double kTarget_kn = 20.0, kKp = 0.04, kKi = 0.01;
  Runner r(opt);
  r.Run(3.0, kIdle);
  r.Run(60.0, kFull, [](const BoatState& s) { return s.speed_kn >= kTarget_kn; });
  double integral = 0.0, last_t = r.time(), sum_thr = 0.0;
  int n_thr = 0;
  const double base = 0.6;
  auto governor = [&](const BoatState& s) {
    const double now = r.time();
    const double err = kTarget_kn - s.speed_kn;
    integral = std::clamp(integral + err * (now - last_t), -40.0, 40.0);
    last_t = now;
    const double thr = std::clamp(base + kKp * err + kKi * integral, 0.0, 1.0);
    return Controls{thr, Gear::kForward, 0.0};
  };
  r.RunWith(40.0, governor);
  r.RunWith(10.0, [&](const BoatState& s) {
    const Controls c = governor(s);
    sum_thr += c.throttle;
    ++n_thr;
    return c;
  });
  const Controls fixed{sum_thr / n_thr, Gear::kForward, 0.0};
  r.Run(20.0, fixed);
  const double t0 = r.time();
  const double h0 = r.Now().heading_deg;
  r.Run(60.0, fixed);
  ManoeuvreResult res;
  double sum = 0, lo = 1e9, hi = -1e9, drift = 0;
  int n = 0;
  for (const auto& m : r.samples()) {
    if (m.t_s < t0) continue;
    sum += m.speed_kn;
    ++n;
    lo = std::min(lo, m.speed_kn);
    hi = std::max(hi, m.speed_kn);
    drift = std::max(drift, std::fabs(Unwrap(h0, m.heading_deg)));
  }
  res.focus_from_s = t0;
  res.figures["throttle"] = fixed.throttle;
  res.figures["mean_speed_kn"] = n ? sum / n : 0.0;
  res.figures["speed_spread_kn"] = hi - lo;
  res.figures["min_speed_kn"] = lo;
  res.figures["max_speed_kn"] = hi;
  res.figures["heading_drift_deg"] = drift;
  res.samples = std::move(r.samples());
  return res;
}

ManoeuvreResult Brake(const ManoeuvreOptions& opt) {
  Runner r(opt);
  r.Run(3.0, kIdle);
  r.Run(60.0, kFull, [](const BoatState& s) { return s.speed_kn >= 25.0; });
  ManoeuvreResult res;
  if (r.Now().speed_kn < 25.0) res.notes.push_back("did not reach 25 kn before the cut");
  // Throttle cut: throttle to zero and the clutch to neutral.
  const double t0 = r.time();
  res.focus_from_s = t0 - 2.0;
  double t3 = -1;
  r.Run(60.0, kIdle, [&](const BoatState& s) {
    if (s.speed_kn < 3.0 && t3 < 0) t3 = r.time() - t0;
    return t3 >= 0 && r.time() - t0 > t3 + 2.0;
  });
  res.figures["time_to_3kn_s"] = t3;
  res.figures["speed_at_cut_kn"] = 25.0;
  res.samples = std::move(r.samples());
  return res;
}

ManoeuvreResult Turn(const ManoeuvreOptions& opt) {
  const double throttle = ThrottleFor(opt, 15.0);
  Runner r(opt);
  r.Run(3.0, kIdle);
  r.Run(60.0, kFull, [](const BoatState& s) { return s.speed_kn >= 16.0; });
  r.Run(20.0, Controls{throttle, Gear::kForward, 0.0});
  ManoeuvreResult res;
  res.figures["speed_at_entry_kn"] = r.Now().speed_kn;
  // Full starboard rudder until the heading has turned through 360 degrees.
  const double t0 = r.time();
  const BoatState start = r.Now();
  double prev = start.heading_deg, turned = 0.0, diameter = 0.0, t360 = -1;
  r.Run(120.0, Controls{throttle, Gear::kForward, kMaxHelmDeg}, [&](const BoatState& s) {
    turned += Unwrap(prev, s.heading_deg);
    prev = s.heading_deg;
    const double d = std::hypot(s.position_m.x() - start.position_m.x(),
                                s.position_m.y() - start.position_m.y());
    diameter = std::max(diameter, d);
    if (std::fabs(turned) >= 360.0) {
      t360 = r.time() - t0;
      return true;
    }
    return false;
  });
  res.focus_from_s = t0 - 2.0;
  res.figures["throttle"] = throttle;
  res.figures["time_360_s"] = t360;
  res.figures["diameter_m"] = diameter;
  res.figures["turned_deg"] = turned;
  if (t360 < 0) res.notes.push_back("did not complete 360 degrees in 120 s");
  res.samples = std::move(r.samples());
  return res;
}

ManoeuvreResult Swell(const ManoeuvreOptions& opt) {
  sea::SeaParams sp;
  sea::SwellComponent c;
  c.height_m = opt.swell_height_m;
  c.period_s = opt.swell_period_s;
  c.from_deg = 0.0;
  c.steepness = 0.5;
  sp.swell.push_back(c);
  Runner r(opt, sp);
  r.Run(30.0 + 3.0 * opt.swell_period_s, kIdle);
  // Amplitude ratio over the last three periods: boat heave vs the surface under it.
  double bz0 = 1e9, bz1 = -1e9, sz0 = 1e9, sz1 = -1e9;
  for (const auto& m : r.samples()) {
    if (m.t_s < 30.0) continue;
    bz0 = std::min(bz0, m.z_m);
    bz1 = std::max(bz1, m.z_m);
    sz0 = std::min(sz0, m.surface_z_m);
    sz1 = std::max(sz1, m.surface_z_m);
  }
  ManoeuvreResult res;
  res.figures["heave_amplitude_ratio"] = (sz1 > sz0) ? (bz1 - bz0) / (sz1 - sz0) : 0.0;
  res.figures["heave_amplitude_m"] = 0.5 * (bz1 - bz0);
  res.figures["wave_amplitude_m"] = 0.5 * (sz1 - sz0);
  res.samples = std::move(r.samples());
  return res;
}

}  // namespace

std::vector<std::string> ManoeuvreNames() {
  return {"float", "accel", "cruise", "brake", "turn", "swell"};
}

ManoeuvreResult RunManoeuvre(const std::string& name, const ManoeuvreOptions& opt) {
  ManoeuvreResult res;
  if (name == "float") res = Float(opt);
  else if (name == "accel") res = Accel(opt);
  else if (name == "cruise") res = Cruise(opt);
  else if (name == "brake") res = Brake(opt);
  else if (name == "turn") res = Turn(opt);
  else if (name == "swell") res = Swell(opt);
  else throw std::invalid_argument("unknown manoeuvre '" + name + "' (float, accel, cruise, brake, turn, swell)");
  res.name = name;
  return res;
}

}  // namespace cox::physics
