#pragma once
/// Mean wind plus deterministic gusts. The gust is a sum of three sinusoids
/// with periods around gust_period_s and seeded phases, travelling downwind at
/// the mean speed, so boats downwind feel a gust a little later. With a
/// squall front (squall_front.h) the squall's own wind and gusts take over
/// behind the moving line.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "physics/squall_front.h"
#include "physics/world_types.h"

namespace cox::physics {

class WindField {
 public:
  /// Throws std::invalid_argument naming the field for out-of-range values.
  explicit WindField(const WindParams& p = {}, const std::optional<SquallFront>& front = std::nullopt);
  const WindParams& params() const { return base_.p; }
  const std::optional<SquallFront>& front() const { return front_; }
  /// Wind velocity (world, m/s, where the air moves TO) at point p, time t.
  Eigen::Vector3d At(const Eigen::Vector3d& p, double t) const;
  /// Unit vector the (old) mean wind blows toward (zero for no wind).
  Eigen::Vector3d Direction() const { return base_.dir; }
  /// Unit vector the mean wind blows toward at p, t: the squall's behind its
  /// front, blended across the ramp (zero for no wind).
  Eigen::Vector3d DirectionAt(const Eigen::Vector3d& p, double t) const;

 private:
  /// One steady wind with its gusts.
  struct Gusty {
    explicit Gusty(const WindParams& p);
    Eigen::Vector3d At(const Eigen::Vector3d& p, double t) const;
    WindParams p;
    Eigen::Vector3d dir{0, 0, 0};
    std::array<double, 3> omega{}, phase{}, weight{};
  };
  double Share(const Eigen::Vector3d& p, double t) const;

  Gusty base_;
  std::optional<SquallFront> front_;
  std::optional<Gusty> behind_;
};

}  // namespace cox::physics
