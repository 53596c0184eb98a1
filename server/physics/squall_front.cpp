#include "physics/squall_front.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "math/units.h"

namespace cox::physics {

Eigen::Vector2d FrontMotion(const SquallFront& f) {
  const double a = DegToRad(f.from_deg);
  return {-std::sin(a), -std::cos(a)};  // from the north (0) it moves south
}

double AheadOfFront(const SquallFront& f, double x_m, double y_m, double t_s) {
  const Eigen::Vector2d n = FrontMotion(f);
  return (x_m - f.x_m) * n.x() + (y_m - f.y_m) * n.y() - f.speed_mps * (t_s - f.pass_s);
}

double SquallShare(const SquallFront& f, double ahead_m) {
  const double u = std::clamp(0.5 - ahead_m / f.ramp_m, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);  // smoothstep
}

void CheckSquallFront(const SquallFront& f) {
  auto check = [](bool ok, const char* field, const char* range) {
    if (!ok) throw std::invalid_argument(std::string("squall.") + field + ": out of range, allowed " + range);
  };
  check(std::isfinite(f.from_deg) && f.from_deg >= 0 && f.from_deg <= 360, "from_deg", "0..360");
  check(std::isfinite(f.speed_mps) && f.speed_mps >= 0.5 && f.speed_mps <= 40, "speed_mps", "0.5..40");
  check(std::isfinite(f.x_m) && std::fabs(f.x_m) <= 1e5, "x_m", "-100000..100000");
  check(std::isfinite(f.y_m) && std::fabs(f.y_m) <= 1e5, "y_m", "-100000..100000");
  check(std::isfinite(f.pass_s) && std::fabs(f.pass_s) <= 1e7, "pass_s", "a sim time within 10^7 s");
  check(std::isfinite(f.ramp_m) && f.ramp_m >= 1 && f.ramp_m <= 5000, "ramp_m", "1..5000");
}

}  // namespace cox::physics
