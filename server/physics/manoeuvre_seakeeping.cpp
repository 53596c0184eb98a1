// Seakeeping manoeuvres: heave in a long swell, roll and heave decay after a
// release, and the drift of a boat lying in neutral in waves and wind
// (issue 10's table; docs/physics.md "Damping", "Drift").

#include <algorithm>
#include <cmath>

#include "math/units.h"
#include "physics/manoeuvre_runner.h"

namespace cox::physics::manoeuvres {
namespace {

sea::SeaParams SwellSea(const ManoeuvreOptions& opt) {
  sea::SeaParams sp;
  if (opt.swell_height_m > 0.0) {
    sea::SwellComponent c;
    c.height_m = opt.swell_height_m;
    c.period_s = opt.swell_period_s;
    c.from_deg = opt.swell_from_deg;
    c.steepness = 0.5;
    sp.swell.push_back(c);
  }
  if (opt.wmo_code >= 0) {
    sea::SeaStateDef ss;
    ss.wmo_code = opt.wmo_code;
    ss.from_deg = opt.swell_from_deg;
    sp.sea_state = ss;
  }
  return sp;
}

}  // namespace

ManoeuvreResult Swell(const ManoeuvreOptions& opt) {
  Runner r(opt, SwellSea(opt));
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
  res.focus_from_s = 30.0;
  res.figures["swell_height_m"] = opt.swell_height_m;
  res.figures["swell_period_s"] = opt.swell_period_s;
  res.figures["heave_amplitude_ratio"] = (sz1 > sz0) ? (bz1 - bz0) / (sz1 - sz0) : 0.0;
  res.figures["heave_amplitude_m"] = 0.5 * (bz1 - bz0);
  res.figures["wave_amplitude_m"] = 0.5 * (sz1 - sz0);
  res.samples = std::move(r.samples());
  return res;
}

// Released from 10 degrees of heel at rest in calm water: the roll's damping
// ratio from the logarithmic decrement, its period, and when it stays inside 0.5 degree.
ManoeuvreResult RollDecay(const ManoeuvreOptions& opt) {
  constexpr double kHeel_deg = 10.0, kSettled_deg = 0.5;
  Runner r(opt);
  r.Run(20.0, kIdle);
  const double rest = MeanOverLast(r.samples(), r.time(), 2.0, [](const auto& m) { return m.roll_deg; });
  r.world().PerturbBoat(r.id(), 0.0, kHeel_deg, 0.0);
  const double t0 = r.time();
  const size_t i0 = r.samples().size();
  r.Run(30.0, kIdle);
  std::vector<double> t, x;
  double settle = 0.0;
  for (size_t i = i0; i < r.samples().size(); ++i) {
    const auto& m = r.samples()[i];
    t.push_back(m.t_s - t0);
    x.push_back(m.roll_deg);
    if (std::fabs(m.roll_deg - rest) > kSettled_deg) settle = m.t_s - t0;
  }
  ManoeuvreResult res;
  double zeta = 0, period = 0;
  if (!LogDecrement(t, x, rest, 0.1, &zeta, &period)) {
    res.notes.push_back("fewer than two roll extrema above 0.1 degree: overdamped or stuck");
  }
  res.focus_from_s = t0;
  res.figures["initial_heel_deg"] = kHeel_deg;
  res.figures["damping_ratio"] = zeta;
  res.figures["period_s"] = period;
  res.figures["settle_s"] = settle;
  res.samples = std::move(r.samples());
  return res;
}

// Dropped from 0.2 m above its floating height at rest: damping ratio and period
// of the heave, and when it stays within +-5 mm of where it comes to rest.
ManoeuvreResult HeaveDecay(const ManoeuvreOptions& opt) {
  constexpr double kDrop_m = 0.2, kSettled_m = 0.005;
  Runner r(opt);
  r.Run(20.0, kIdle);
  r.world().PerturbBoat(r.id(), kDrop_m, 0.0, 0.0);
  const double t0 = r.time();
  const size_t i0 = r.samples().size();
  r.Run(40.0, kIdle);
  const double rest = MeanOverLast(r.samples(), r.time(), 5.0, [](const auto& m) { return m.z_m; });
  std::vector<double> t, x;
  double settle = 0.0, late = 0.0;
  for (size_t i = i0; i < r.samples().size(); ++i) {
    const auto& m = r.samples()[i];
    t.push_back(m.t_s - t0);
    x.push_back(m.z_m);
    if (std::fabs(m.z_m - rest) > kSettled_m) settle = m.t_s - t0;
    if (m.t_s - t0 >= 10.0) late = std::max(late, std::fabs(m.z_m - rest));
  }
  ManoeuvreResult res;
  double zeta = 0, period = 0;
  if (!LogDecrement(t, x, rest, 0.002, &zeta, &period)) {
    res.notes.push_back("fewer than two heave extrema above 2 mm: overdamped");
    zeta = 1.0;
  }
  res.focus_from_s = t0;
  res.figures["drop_m"] = kDrop_m;
  res.figures["damping_ratio"] = zeta;
  res.figures["period_s"] = period;
  res.figures["settle_s"] = settle;
  res.figures["heave_after_10s_m"] = late;
  res.samples = std::move(r.samples());
  return res;
}

// Lying in neutral: where the boat drifts over two minutes once the start-up
// has passed. Directions are where it goes TO (nautical); the components
// along the waves' and the wind's travel are > 0 downwave / downwind.
ManoeuvreResult Drift(const ManoeuvreOptions& opt) {
  WindParams w;
  w.speed_mps = opt.wind_mps;
  w.from_deg = opt.wind_from_deg;
  Runner r(opt, SwellSea(opt), w);
  r.Run(60.0, kIdle);
  // Positions averaged over 12 s at each end (whole periods of a 6 s swell,
  // many of a sea state), so the orbital excursion does not count as drift.
  constexpr double kWindow_s = 12.0;
  auto mean_pos = [&] {
    Eigen::Vector2d sum(0, 0);
    int n = 0;
    for (auto it = r.samples().rbegin(); it != r.samples().rend() && it->t_s > r.time() - kWindow_s; ++it) {
      sum += Eigen::Vector2d(it->x_m, it->y_m);
      ++n;
    }
    return Eigen::Vector2d(sum / std::max(n, 1));
  };
  r.Run(kWindow_s, kIdle);
  const Eigen::Vector2d a = mean_pos();
  const double ta = r.time();
  r.Run(120.0, kIdle);
  const Eigen::Vector2d b = mean_pos();
  const double dt = r.time() - ta;
  const Eigen::Vector2d v = (b - a) / dt;
  // Travel directions (unit, world x east / y north) of the waves and the wind.
  auto toward = [](double from_deg) {
    const double to = DegToRad(from_deg + 180.0);
    return Eigen::Vector2d(std::sin(to), std::cos(to));
  };
  ManoeuvreResult res;
  res.focus_from_s = ta;
  res.figures["drift_mps"] = v.norm();
  res.figures["drift_dir_deg"] = std::fmod(RadToDeg(std::atan2(v.x(), v.y())) + 360.0, 360.0);
  const bool waves = opt.swell_height_m > 0.0 || opt.wmo_code >= 0;
  if (waves) res.figures["downwave_mps"] = v.dot(toward(opt.swell_from_deg));
  if (opt.wind_mps > 0.0) res.figures["downwind_mps"] = v.dot(toward(opt.wind_from_deg));
  res.figures["swell_height_m"] = opt.swell_height_m;
  res.figures["swell_period_s"] = opt.swell_period_s;
  res.figures["wind_mps"] = opt.wind_mps;
  res.samples = std::move(r.samples());
  return res;
}

}  // namespace cox::physics::manoeuvres
