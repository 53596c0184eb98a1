#pragma once
/// Broad phase of the contacts: which bodies are close enough to need the
/// narrow phase. Sweep and prune along world x over bounding spheres (the
/// order is kept between steps, so re-sorting a nearly sorted list is close
/// to linear), then a sphere-sphere test. Pure, allocation-free once warm.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace cox::physics {

struct BroadSphere {
  Eigen::Vector3d centre_m{0, 0, 0};
  double radius_m{0};   ///< grown by the contact skin and a step's travel by the caller
  uint8_t group{0};     ///< pairs within the same group are skipped when `self_pairs` is false for it
};

class BroadPhase {
 public:
  /// Groups whose members never collide with each other (buoys among buoys,
  /// vessels among vessels): bit g set = skip pairs within group g.
  explicit BroadPhase(uint32_t skip_within_groups = 0) : skip_(skip_within_groups) {}

  /// Fills `pairs` (i < j indices into `spheres`) whose spheres overlap.
  void Pairs(const std::vector<BroadSphere>& spheres, std::vector<std::pair<int, int>>* pairs);

 private:
  uint32_t skip_;
  std::vector<int> order_;
};

}  // namespace cox::physics
