#pragma once
/// The seed 000 §4.1 manoeuvres and what a coxswain checks first (SPEC §1,
/// issue 10's handling table): each runs a World headless with one boat and
/// measures the figures the envelopes are written in. docs/physics.md.

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "physics/world_types.h"

namespace cox::physics {

struct ManoeuvreOptions {
  boat::BoatConfig boat{boat::DefaultBoatConfig()};
  double rate_hz{240.0};
  double cube_size_m{0.0};      ///< > 0 overrides the boat's cube size
  /// Swell of the swell and drift manoeuvres (height crest to trough, period,
  /// where it comes from); height 0 = none.
  double swell_height_m{1.0};
  double swell_period_s{8.0};   ///< swell: lambda = 100 m >> boat
  double swell_from_deg{0.0};
  int wmo_code{-1};             ///< drift: a spectral sea of this WMO code as well (-1 = none)
  double wind_mps{0.0};         ///< drift: mean wind
  double wind_from_deg{90.0};
  /// Held controls where a manoeuvre holds them (NaN = the manoeuvre's own:
  /// full throttle / full helm).
  double throttle{std::numeric_limits<double>::quiet_NaN()};
  double helm_deg{std::numeric_limits<double>::quiet_NaN()};
};

/// One sample of the run (every physics step is not kept: every 1/60 s).
struct ManoeuvreSample {
  double t_s{0};
  double x_m{0}, y_m{0}, z_m{0};
  double speed_kn{0};
  double surge_kn{0};           ///< horizontal speed along the heading (< 0 astern)
  double heading_deg{0}, roll_deg{0}, pitch_deg{0};
  double rpm{0}, throttle{0}, helm_deg{0}, thrust_n{0};
  double surface_z_m{0};        ///< sea height at the boat's CoM
  Eigen::Vector3d specific_force_helm_mps2{0, 0, 0};  ///< body frame
  Eigen::Vector3d angular_velocity_radps{0, 0, 0};    ///< body frame
};

struct ManoeuvreResult {
  std::string name;
  /// Named figures, e.g. "time_to_25kn_s"; the JSON output prints these.
  std::map<std::string, double> figures;
  /// Named arrays, e.g. the throttle sweep's "speed_from_rest_kn".
  std::map<std::string, std::vector<double>> series;
  std::vector<ManoeuvreSample> samples;
  std::vector<std::string> notes;  ///< e.g. "did not reach 25 kn"
  double focus_from_s{0.0};        ///< where the manoeuvre proper starts (the track plot shows from here)
};

/// Names: ManoeuvreNames(). Throws std::invalid_argument for an unknown name.
ManoeuvreResult RunManoeuvre(const std::string& name, const ManoeuvreOptions& opt);
std::vector<std::string> ManoeuvreNames();

}  // namespace cox::physics
