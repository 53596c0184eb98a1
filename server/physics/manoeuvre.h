#pragma once
/// The seed 000 §4.1 manoeuvres on calm water with the default boat: each runs
/// a World headless and measures what SPEC §1's envelope table asks for.

#include <map>
#include <string>
#include <vector>

#include "physics/world_types.h"

namespace cox::physics {

struct ManoeuvreOptions {
  boat::BoatConfig boat{boat::DefaultBoatConfig()};
  double rate_hz{240.0};
  double cube_size_m{0.0};      ///< > 0 overrides the boat's cube size
  double swell_height_m{1.0};   ///< swell manoeuvre only
  double swell_period_s{8.0};   ///< swell manoeuvre only (lambda = 100 m >> boat)
};

/// One sample of the run (every physics step is not kept: every 1/60 s).
struct ManoeuvreSample {
  double t_s{0};
  double x_m{0}, y_m{0}, z_m{0};
  double speed_kn{0};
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
  std::vector<ManoeuvreSample> samples;
  std::vector<std::string> notes;  ///< e.g. "did not reach 25 kn"
  double focus_from_s{0.0};        ///< where the manoeuvre proper starts (the track plot shows from here)
};

/// Names: float, accel, cruise, brake, turn, swell. Throws std::invalid_argument
/// for an unknown name.
ManoeuvreResult RunManoeuvre(const std::string& name, const ManoeuvreOptions& opt);
std::vector<std::string> ManoeuvreNames();

}  // namespace cox::physics
