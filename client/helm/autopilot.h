#pragma once
/// Waypoint autopilot for coxswain-helm (demos and tests): a PI controller on
/// speed drives the throttle, a proportional controller on the heading error
/// drives the helm. Pure: no clock, no I/O; the caller passes sim time.

#include <string>
#include <vector>

namespace cox::helm {

struct Waypoint {
  double x_m{0}, y_m{0};  ///< world east / north
};

/// Parses "x1,y1:x2,y2:..." (metres). Throws std::invalid_argument naming the bad part.
std::vector<Waypoint> ParseWaypoints(const std::string& text);

struct AutopilotGains {
  double speed_kp{0.08};        ///< throttle per knot of speed error
  double speed_ki{0.02};        ///< throttle per knot-second
  double heading_kp{1.5};       ///< helm degrees per degree of heading error
  double arrive_radius_m{12.0}; ///< a waypoint counts as reached inside this
  bool loop{false};             ///< back to the first waypoint after the last
};

/// What the autopilot reads of its boat.
struct BoatView {
  double x_m{0}, y_m{0};
  double heading_deg{0};   ///< nautical
  double speed_kn{0};
};

struct AutopilotOutput {
  double throttle{0};      ///< 0..1
  double helm_deg{0};      ///< -60..60, > 0 to starboard
  bool done{false};        ///< last waypoint reached (not looping): throttle 0
  size_t target{0};        ///< index of the waypoint being steered to
};

class Autopilot {
 public:
  /// Throws std::invalid_argument for no waypoints or a speed outside 0..60 kn.
  Autopilot(std::vector<Waypoint> waypoints, double speed_kn, AutopilotGains gains = {});
  /// One control update at sim time t_s.
  AutopilotOutput Update(const BoatView& boat, double t_s);

 private:
  std::vector<Waypoint> wps_;
  double speed_kn_;
  AutopilotGains g_;
  size_t target_{0};
  double integral_{0};
  double last_t_{-1};
  bool done_{false};
};

/// Heading error in degrees, wrapped to (-180, 180]: > 0 means turn to starboard.
double HeadingError(double from_deg, double to_deg);
/// Nautical bearing (deg, 0 = north, 90 = east) from (x0,y0) to (x1,y1).
double Bearing(double x0, double y0, double x1, double y1);

}  // namespace cox::helm
