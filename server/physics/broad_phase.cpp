#include "physics/broad_phase.h"

#include <algorithm>

namespace cox::physics {

void BroadPhase::Pairs(const std::vector<BroadSphere>& s, std::vector<std::pair<int, int>>* pairs) {
  pairs->clear();
  const int n = static_cast<int>(s.size());
  if (static_cast<int>(order_.size()) != n) {
    order_.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) order_[static_cast<size_t>(i)] = i;
  }
  auto lo = [&](int i) { return s[static_cast<size_t>(i)].centre_m.x() - s[static_cast<size_t>(i)].radius_m; };
  // Insertion sort: the order barely changes between steps.
  for (int a = 1; a < n; ++a) {
    const int v = order_[static_cast<size_t>(a)];
    const double key = lo(v);
    int b = a - 1;
    while (b >= 0 && lo(order_[static_cast<size_t>(b)]) > key) {
      order_[static_cast<size_t>(b + 1)] = order_[static_cast<size_t>(b)];
      --b;
    }
    order_[static_cast<size_t>(b + 1)] = v;
  }
  for (int a = 0; a < n; ++a) {
    const int i = order_[static_cast<size_t>(a)];
    const BroadSphere& si = s[static_cast<size_t>(i)];
    const double hi = si.centre_m.x() + si.radius_m;
    for (int b = a + 1; b < n; ++b) {
      const int j = order_[static_cast<size_t>(b)];
      if (lo(j) > hi) break;
      const BroadSphere& sj = s[static_cast<size_t>(j)];
      if (si.group == sj.group && (skip_ >> si.group & 1u)) continue;
      const double r = si.radius_m + sj.radius_m;
      if ((si.centre_m - sj.centre_m).squaredNorm() > r * r) continue;
      pairs->emplace_back(std::min(i, j), std::max(i, j));
    }
  }
}

}  // namespace cox::physics
