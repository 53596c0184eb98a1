// The seed 000 §4.1 manoeuvres (float, accel, cruise, brake, turn) and what
// the manoeuvre families share; the handling and seakeeping families are in
// manoeuvre_handling.cpp and manoeuvre_seakeeping.cpp.

#include "physics/manoeuvre.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "math/units.h"
#include "physics/boat_model.h"
#include "physics/manoeuvre_runner.h"

namespace cox::physics {
namespace manoeuvres {

double Unwrap(double prev, double now) {
  double d = now - prev;
  while (d > 180.0) d -= 360.0;
  while (d <= -180.0) d += 360.0;
  return d;
}

double MeanOverLast(const std::vector<ManoeuvreSample>& s, double now, double seconds,
                    const std::function<double(const ManoeuvreSample&)>& get) {
  double sum = 0.0;
  int n = 0;
  for (auto it = s.rbegin(); it != s.rend() && it->t_s > now - seconds; ++it) {
    sum += get(*it);
    ++n;
  }
  return n ? sum / n : 0.0;
}

double FitCircleDiameter(const std::vector<ManoeuvreSample>& s, size_t from, size_t to,
                         Eigen::Vector2d* centre) {
  // Kasa: x^2 + y^2 + D x + E y + F = 0 in least squares, relative to the first
  // point so the normal equations stay well conditioned.
  to = std::min(to, s.size());
  if (to < from + 3) return 0.0;
  const double x0 = s[from].x_m, y0 = s[from].y_m;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (size_t i = from; i < to; ++i) {
    const double x = s[i].x_m - x0, y = s[i].y_m - y0;
    const Eigen::Vector3d row(x, y, 1.0);
    A += row * row.transpose();
    b -= row * (x * x + y * y);
  }
  const Eigen::Vector3d d = A.ldlt().solve(b);
  const double cx = -0.5 * d.x(), cy = -0.5 * d.y();
  const double r2 = cx * cx + cy * cy - d.z();
  if (centre) *centre = Eigen::Vector2d(cx + x0, cy + y0);
  return r2 > 0.0 ? 2.0 * std::sqrt(r2) : 0.0;
}

bool LogDecrement(const std::vector<double>& t, const std::vector<double>& x, double rest,
                  double floor, double* zeta, double* period_s) {
  // Extrema of x - rest: where the slope changes sign.
  std::vector<double> te, ae;
  for (size_t i = 1; i + 1 < x.size(); ++i) {
    const double a = x[i] - rest;
    const bool peak = (x[i] >= x[i - 1] && x[i] > x[i + 1]) || (x[i] <= x[i - 1] && x[i] < x[i + 1]);
    if (!peak) continue;
    if (std::fabs(a) < floor) break;
    // Alternating signs only: a ripple on one side is not a half cycle.
    if (!ae.empty() && (a > 0) == (ae.back() > 0)) {
      if (std::fabs(a) > std::fabs(ae.back())) {
        ae.back() = a;
        te.back() = t[i];
      }
      continue;
    }
    te.push_back(t[i]);
    ae.push_back(a);
  }
  if (ae.size() < 2) return false;
  // Half-cycle decrement delta/2 = ln(|a_i| / |a_i+1|), averaged over the half cycles.
  double sum = 0.0;
  for (size_t i = 0; i + 1 < ae.size(); ++i) sum += std::log(std::fabs(ae[i]) / std::fabs(ae[i + 1]));
  const double delta = 2.0 * sum / static_cast<double>(ae.size() - 1);
  *zeta = delta / std::sqrt(4.0 * M_PI * M_PI + delta * delta);
  *period_s = 2.0 * (te.back() - te.front()) / static_cast<double>(ae.size() - 1);
  return true;
}

double BoatLength_m(const ManoeuvreOptions& opt) {
  boat::BoatConfig c = opt.boat;
  if (opt.cube_size_m > 0.0) c.hull.cube_size_m = opt.cube_size_m;
  const BoatModel m = BuildBoatModel(c);
  return m.max_corner_m.x() - m.min_corner_m.x();
}

namespace {

// Steady speed the boat settles at under a fixed throttle, starting from
// `start_kn` reached at full throttle (planing boats have a hump: approach
// from above so the boat stays on the plane).
double SteadySpeed(const ManoeuvreOptions& opt, double throttle, double start_kn, double settle_s) {
  Runner r(opt);
  r.Run(3.0, kIdle);
  r.Run(60.0, kFull, [&](const BoatState& s) { return s.speed_kn >= start_kn; });
  r.Run(settle_s, Controls{throttle, Gear::kForward, 0.0});
  return MeanOverLast(r.samples(), r.time(), 3.0, [](const auto& m) { return m.speed_kn; });
}

}  // namespace

// 7 halvings of [0.05, 1] resolve 0.007 throttle (about 0.2 kn), inside the 0.5 kn band.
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
  const double throttle = std::isnan(opt.throttle) ? 1.0 : opt.throttle;
  Runner r(opt);
  r.Run(3.0, kIdle);
  const double t0 = r.time();
  r.Run(60.0, Controls{throttle, Gear::kForward, 0.0});
  ManoeuvreResult res;
  double t15 = -1, t25 = -1, top = 0, trim_top = 0, rpm_top = 0;
  for (const auto& m : r.samples()) {
    if (m.t_s < t0) continue;
    if (t15 < 0 && m.speed_kn >= 15.0) t15 = m.t_s - t0;
    if (t25 < 0 && m.speed_kn >= 25.0) t25 = m.t_s - t0;
    if (m.speed_kn > top) {
      top = m.speed_kn;
      trim_top = m.pitch_deg;
      rpm_top = m.rpm;
    }
  }
  res.focus_from_s = t0;
  res.figures["throttle"] = throttle;
  res.figures["time_to_plane_s"] = t15;
  res.figures["time_to_25kn_s"] = t25;
  res.figures["top_speed_kn"] = top;
  res.figures["trim_at_top_deg"] = trim_top;
  res.figures["rpm_at_top"] = rpm_top;
  // Engine response: how long the shaft takes to reach 90 % of its speed 3 s in.
  const double rpm3 = [&] {
    for (const auto& m : r.samples())
      if (m.t_s >= t0 + 3.0) return m.rpm;
    return 0.0;
  }();
  for (const auto& m : r.samples()) {
    if (m.t_s >= t0 && m.rpm >= 0.9 * rpm3) {
      res.figures["engine_spool_s"] = m.t_s - t0;
      break;
    }
  }
  if (t15 < 0) res.notes.push_back("did not plane (15 kn) in 60 s");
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

// Full helm at 15 kn: the turning circle. The true diameter is the circle
// fitted to the track once the turn is steady (from 90 to 450 degrees turned);
// the tactical diameter is the lateral offset at 180 degrees.
ManoeuvreResult Turn(const ManoeuvreOptions& opt) {
  const double helm = std::isnan(opt.helm_deg) ? opt.boat.engine.max_steering_deg : opt.helm_deg;
  const double throttle = std::isnan(opt.throttle) ? ThrottleFor(opt, 15.0) : opt.throttle;
  Runner r(opt);
  r.Run(3.0, kIdle);
  r.Run(60.0, kFull, [](const BoatState& s) { return s.speed_kn >= 16.0; });
  r.Run(20.0, Controls{throttle, Gear::kForward, 0.0});
  ManoeuvreResult res;
  res.figures["speed_at_entry_kn"] = r.Now().speed_kn;
  const double t0 = r.time();
  const BoatState start = r.Now();
  double prev = start.heading_deg, turned = 0.0, reach = 0.0, t360 = -1, tactical = 0.0;
  size_t i90 = 0, i450 = 0;
  r.Run(150.0, Controls{throttle, Gear::kForward, helm}, [&](const BoatState& s) {
    turned += Unwrap(prev, s.heading_deg);
    prev = s.heading_deg;
    const Eigen::Vector2d d(s.position_m.x() - start.position_m.x(), s.position_m.y() - start.position_m.y());
    reach = std::max(reach, d.norm());
    const double a = std::fabs(turned);
    if (!i90 && a >= 90.0) i90 = r.samples().size();
    if (a <= 180.0) {
      // Lateral offset from the entry line (entry heading 0 = north: x).
      const double h = DegToRad(start.heading_deg);
      tactical = std::max(tactical, std::fabs(d.x() * std::cos(h) - d.y() * std::sin(h)));
    }
    if (t360 < 0 && a >= 360.0) t360 = r.time() - t0;
    if (a >= 450.0) {
      i450 = r.samples().size();
      return true;
    }
    return false;
  });
  res.focus_from_s = t0 - 2.0;
  res.figures["throttle"] = throttle;
  res.figures["helm_deg"] = helm;
  res.figures["time_360_s"] = t360;
  res.figures["diameter_m"] = i450 ? FitCircleDiameter(r.samples(), i90, i450) : 0.0;
  res.figures["tactical_diameter_m"] = tactical;
  res.figures["max_distance_m"] = reach;
  res.figures["turned_deg"] = turned;
  res.figures["boat_length_m"] = BoatLength_m(opt);
  res.figures["boat_lengths"] = res.figures["diameter_m"] / res.figures["boat_length_m"];
  if (t360 < 0) res.notes.push_back("did not complete 360 degrees in 150 s");
  res.samples = std::move(r.samples());
  return res;
}

}  // namespace manoeuvres

std::vector<std::string> ManoeuvreNames() {
  return {"float", "accel", "cruise", "brake", "turn", "hard-turn", "throttle-sweep", "reverse",
          "swell", "roll-decay", "heave-decay", "drift"};
}

ManoeuvreResult RunManoeuvre(const std::string& name, const ManoeuvreOptions& opt) {
  using namespace manoeuvres;
  ManoeuvreResult res;
  if (name == "float") res = Float(opt);
  else if (name == "accel") res = Accel(opt);
  else if (name == "cruise") res = Cruise(opt);
  else if (name == "brake") res = Brake(opt);
  else if (name == "turn") res = Turn(opt);
  else if (name == "hard-turn") res = HardTurn(opt);
  else if (name == "throttle-sweep") res = ThrottleSweep(opt);
  else if (name == "reverse") res = Reverse(opt);
  else if (name == "swell") res = Swell(opt);
  else if (name == "roll-decay") res = RollDecay(opt);
  else if (name == "heave-decay") res = HeaveDecay(opt);
  else if (name == "drift") res = Drift(opt);
  else {
    std::string all;
    for (const auto& n : ManoeuvreNames()) all += (all.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown manoeuvre '" + name + "' (" + all + ")");
  }
  res.name = name;
  return res;
}

}  // namespace cox::physics
