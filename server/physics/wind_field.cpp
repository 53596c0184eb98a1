#include "physics/wind_field.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "math/units.h"

namespace cox::physics {

WindField::WindField(const WindParams& p) : p_(p) {
  auto check = [](bool ok, const char* field, const char* range) {
    if (!ok) throw std::invalid_argument(std::string("wind.") + field + ": out of range, allowed " + range);
  };
  check(std::isfinite(p.speed_mps) && p.speed_mps >= 0 && p.speed_mps <= 60, "speed_mps", "0..60");
  check(std::isfinite(p.from_deg) && p.from_deg >= -360 && p.from_deg <= 720, "from_deg", "0..360");
  check(std::isfinite(p.gust_mps) && p.gust_mps >= 0 && p.gust_mps <= 30, "gust_mps", "0..30");
  check(std::isfinite(p.gust_period_s) && p.gust_period_s > 0.5 && p.gust_period_s <= 600,
        "gust_period_s", "0.5..600");
  // Blowing FROM from_deg means moving toward from_deg + 180 (x east, y north).
  const double a = DegToRad(p.from_deg);
  dir_ = Eigen::Vector3d(-std::sin(a), -std::cos(a), 0.0);
  // Three incommensurate gust periods around the typical one; mt19937_64's raw
  // output is portable, unlike the std distributions.
  std::mt19937_64 rng(p.seed);
  const double scales[3] = {1.0, 0.61, 1.73};
  double wsum = 0.0;
  for (int i = 0; i < 3; ++i) {
    omega_[i] = 2.0 * kPi / (p.gust_period_s * scales[i]);
    phase_[i] = 2.0 * kPi * static_cast<double>(rng() >> 11) / 9007199254740992.0;
    weight_[i] = 1.0 / (1.0 + i);
    wsum += weight_[i];
  }
  for (auto& w : weight_) w /= wsum;
}

Eigen::Vector3d WindField::At(const Eigen::Vector3d& p, double t) const {
  if (p_.speed_mps <= 0.0 && p_.gust_mps <= 0.0) return Eigen::Vector3d::Zero();
  double speed = p_.speed_mps;
  if (p_.gust_mps > 0.0) {
    // Gusts travel with the mean wind: phase uses the along-wind coordinate.
    const double along = p.dot(dir_);
    const double tau = t - along / std::max(p_.speed_mps, 1.0);
    double g = 0.0;
    for (int i = 0; i < 3; ++i) g += weight_[i] * std::sin(omega_[i] * tau + phase_[i]);
    speed = std::max(0.0, speed + p_.gust_mps * g);
  }
  return speed * dir_;
}

}  // namespace cox::physics
