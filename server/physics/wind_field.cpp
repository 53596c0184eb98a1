#include "physics/wind_field.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "math/units.h"

namespace cox::physics {

WindField::Gusty::Gusty(const WindParams& w) : p(w) {
  auto check = [](bool ok, const char* field, const char* range) {
    if (!ok) throw std::invalid_argument(std::string("wind.") + field + ": out of range, allowed " + range);
  };
  check(std::isfinite(w.speed_mps) && w.speed_mps >= 0 && w.speed_mps <= 60, "speed_mps", "0..60");
  check(std::isfinite(w.from_deg) && w.from_deg >= -360 && w.from_deg <= 720, "from_deg", "0..360");
  check(std::isfinite(w.gust_mps) && w.gust_mps >= 0 && w.gust_mps <= 30, "gust_mps", "0..30");
  check(std::isfinite(w.gust_period_s) && w.gust_period_s > 0.5 && w.gust_period_s <= 600,
        "gust_period_s", "0.5..600");
  // Blowing FROM from_deg means moving toward from_deg + 180 (x east, y north).
  const double a = DegToRad(w.from_deg);
  dir = Eigen::Vector3d(-std::sin(a), -std::cos(a), 0.0);
  // Three incommensurate gust periods around the typical one; mt19937_64's raw
  // output is portable, unlike the std distributions.
  std::mt19937_64 rng(w.seed);
  const double scales[3] = {1.0, 0.61, 1.73};
  double wsum = 0.0;
  for (int i = 0; i < 3; ++i) {
    omega[i] = 2.0 * kPi / (w.gust_period_s * scales[i]);
    phase[i] = 2.0 * kPi * static_cast<double>(rng() >> 11) / 9007199254740992.0;
    weight[i] = 1.0 / (1.0 + i);
    wsum += weight[i];
  }
  for (auto& x : weight) x /= wsum;
}

Eigen::Vector3d WindField::Gusty::At(const Eigen::Vector3d& q, double t) const {
  if (p.speed_mps <= 0.0 && p.gust_mps <= 0.0) return Eigen::Vector3d::Zero();
  double speed = p.speed_mps;
  if (p.gust_mps > 0.0) {
    // Gusts travel with the mean wind: phase uses the along-wind coordinate.
    const double along = q.dot(dir);
    const double tau = t - along / std::max(p.speed_mps, 1.0);
    double g = 0.0;
    for (int i = 0; i < 3; ++i) g += weight[i] * std::sin(omega[i] * tau + phase[i]);
    speed = std::max(0.0, speed + p.gust_mps * g);
  }
  return speed * dir;
}

WindField::WindField(const WindParams& p, const std::optional<SquallFront>& front) : base_(p), front_(front) {
  if (front_) {
    CheckSquallFront(*front_);
    try {
      behind_.emplace(front_->behind);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("squall.") + e.what());
    }
  }
}

double WindField::Share(const Eigen::Vector3d& p, double t) const {
  if (!front_) return 0.0;
  return SquallShare(*front_, AheadOfFront(*front_, p.x(), p.y(), t));
}

Eigen::Vector3d WindField::At(const Eigen::Vector3d& p, double t) const {
  const double s = Share(p, t);
  if (s <= 0.0) return base_.At(p, t);
  if (s >= 1.0) return behind_->At(p, t);
  return (1.0 - s) * base_.At(p, t) + s * behind_->At(p, t);
}

Eigen::Vector3d WindField::DirectionAt(const Eigen::Vector3d& p, double t) const {
  const double s = Share(p, t);
  if (s <= 0.0) return base_.dir;
  const Eigen::Vector3d a = base_.dir * base_.p.speed_mps, b = behind_->dir * behind_->p.speed_mps;
  const Eigen::Vector3d v = (1.0 - s) * a + s * b;
  const double n = v.norm();
  return n > 1e-9 ? Eigen::Vector3d(v / n) : (s >= 1.0 ? behind_->dir : base_.dir);
}

}  // namespace cox::physics
