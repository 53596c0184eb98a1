#include "physics/sea_sampler.h"

#include <algorithm>
#include <cmath>

namespace cox::physics {

const sea::SeaPatch& SeaSampler::At(const sea::Sea& sea, uint64_t sea_version, double t, double x,
                                    double y, double vx, double vy, double radius_m) {
  const bool in_time = valid_ && t >= ta_ && t <= ta_ + kInterval_s;
  if (!in_time || version_ != sea_version || !a_.Covers(x, y, radius_m)) {
    // Centre the pair where the boat will be halfway through the interval and
    // widen it by the distance it covers, plus half a metre of margin.
    const double speed = std::hypot(vx, vy);
    const double cx = x + 0.5 * vx * kInterval_s, cy = y + 0.5 * vy * kInterval_s;
    const double half = radius_m + 0.5 + speed * kInterval_s;
    a_.Sample(sea, t, cx, cy, half);
    b_.Sample(sea, t + kInterval_s, cx, cy, half);
    ta_ = t;
    version_ = sea_version;
    valid_ = true;
    ++resamples_;
  }
  now_.Blend(a_, b_, std::clamp((t - ta_) / kInterval_s, 0.0, 1.0));
  return now_;
}

}  // namespace cox::physics
