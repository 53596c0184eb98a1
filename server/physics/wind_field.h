#pragma once
/// Mean wind plus deterministic gusts. The gust is a sum of three sinusoids
/// with periods around gust_period_s and seeded phases, travelling downwind at
/// the mean speed, so boats downwind feel a gust a little later.

#include <Eigen/Core>
#include <array>

#include "physics/world_types.h"

namespace cox::physics {

class WindField {
 public:
  /// Throws std::invalid_argument naming the field for out-of-range values.
  explicit WindField(const WindParams& p = {});
  const WindParams& params() const { return p_; }
  /// Wind velocity (world, m/s, where the air moves TO) at point p, time t.
  Eigen::Vector3d At(const Eigen::Vector3d& p, double t) const;
  /// Unit vector the wind blows toward (zero for no wind).
  Eigen::Vector3d Direction() const { return dir_; }

 private:
  WindParams p_;
  Eigen::Vector3d dir_{0, 0, 0};
  std::array<double, 3> omega_{}, phase_{}, weight_{};
};

}  // namespace cox::physics
