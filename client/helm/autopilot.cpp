#include "helm/autopilot.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cox::helm {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<Waypoint> ParseWaypoints(const std::string& text) {
  std::vector<Waypoint> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ':')) {
    const auto comma = part.find(',');
    if (comma == std::string::npos) {
      throw std::invalid_argument("waypoint '" + part + "' is not x,y (metres)");
    }
    try {
      size_t used = 0;
      Waypoint w;
      w.x_m = std::stod(part.substr(0, comma), &used);
      w.y_m = std::stod(part.substr(comma + 1), &used);
      if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m)) throw std::invalid_argument("nan");
      out.push_back(w);
    } catch (const std::exception&) {
      throw std::invalid_argument("waypoint '" + part + "' is not x,y (metres)");
    }
  }
  if (out.empty()) throw std::invalid_argument("no waypoints: give x1,y1:x2,y2:...");
  return out;
}

double HeadingError(double from_deg, double to_deg) {
  double e = std::fmod(to_deg - from_deg, 360.0);
  if (e <= -180.0) e += 360.0;
  if (e > 180.0) e -= 360.0;
  return e;
}

double Bearing(double x0, double y0, double x1, double y1) {
  // Nautical: clockwise from north, so atan2(east, north).
  double b = std::atan2(x1 - x0, y1 - y0) * 180.0 / kPi;
  return b < 0 ? b + 360.0 : b;
}

Autopilot::Autopilot(std::vector<Waypoint> waypoints, double speed_kn, AutopilotGains gains)
    : wps_(std::move(waypoints)), speed_kn_(speed_kn), g_(gains) {
  if (wps_.empty()) throw std::invalid_argument("autopilot: no waypoints");
  if (!(speed_kn >= 0 && speed_kn <= 60)) {
    throw std::invalid_argument("autopilot: speed out of range, allowed 0..60 kn");
  }
}

AutopilotOutput Autopilot::Update(const BoatView& b, double t_s) {
  AutopilotOutput out;
  const double dt = last_t_ < 0 ? 0.0 : std::clamp(t_s - last_t_, 0.0, 1.0);
  last_t_ = t_s;
  // Advance past reached waypoints.
  while (!done_ && std::hypot(wps_[target_].x_m - b.x_m, wps_[target_].y_m - b.y_m) <
                       g_.arrive_radius_m) {
    if (target_ + 1 < wps_.size()) {
      ++target_;
    } else if (g_.loop) {
      target_ = 0;
    } else {
      done_ = true;
    }
  }
  out.target = target_;
  if (done_) {
    out.done = true;
    return out;
  }
  // Speed: PI on throttle, with the integral clamped so it cannot wind up
  // while the boat accelerates from rest (why: full throttle for ~10 s would
  // otherwise overshoot the target by several knots).
  const double e_kn = speed_kn_ - b.speed_kn;
  integral_ = std::clamp(integral_ + e_kn * dt, -10.0 / std::max(g_.speed_ki, 1e-9),
                         10.0 / std::max(g_.speed_ki, 1e-9));
  const double ff = speed_kn_ / 40.0;  // feed-forward: ~full throttle near top speed
  out.throttle = std::clamp(ff + g_.speed_kp * e_kn + g_.speed_ki * integral_, 0.0, 1.0);
  if (out.throttle >= 1.0 || out.throttle <= 0.0) integral_ -= e_kn * dt;  // anti-windup
  // Heading: proportional helm toward the bearing of the target.
  const double bearing = Bearing(b.x_m, b.y_m, wps_[target_].x_m, wps_[target_].y_m);
  out.helm_deg = std::clamp(g_.heading_kp * HeadingError(b.heading_deg, bearing), -60.0, 60.0);
  return out;
}

}  // namespace cox::helm
