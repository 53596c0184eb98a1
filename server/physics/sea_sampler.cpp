#include "physics/sea_sampler.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "math/contract.h"

namespace cox::physics {
namespace {

// The patch's own curvature bound keeps its bilinear error <= 1 cm at any
// spacing it picks; the 1 m cap only binds for long, smooth seas, where a
// finer grid would buy nothing but inversions.
constexpr double kMaxSpacing_m = 1.0;

}  // namespace

void SeaSampler::Restore(const SeaGrid& g) {
  valid_ = g.valid;
  ta_ = g.t0_s;
  cx_ = g.cx_m;
  cy_ = g.cy_m;
  half_ = g.half_m;
  rebuild_ = g.valid;
}

const sea::SeaPatch& SeaSampler::At(const sea::Sea& sea, uint64_t sea_version, double t, double x,
                                    double y, double vx, double vy, double radius_m) {
  if (rebuild_) {
    // A restored grid: the same two samples the original took there, for the sea now.
    a_.Sample(sea, ta_, cx_, cy_, half_, kMaxSpacing_m);
    b_.Sample(sea, ta_ + kInterval_s, cx_, cy_, half_, kMaxSpacing_m);
    version_ = sea_version;
    rebuild_ = false;
    samples_ += 2;
  }
  const bool same_sea = valid_ && version_ == sea_version;
  if (same_sea && t > ta_ + kInterval_s && t <= ta_ + 2.0 * kInterval_s && b_.Covers(x, y, radius_m)) {
    // The next interval on the same grid: yesterday's later sample is today's
    // earlier one, so only one new sample is taken.
    std::swap(a_, b_);
    ta_ += kInterval_s;
    b_.Sample(sea, ta_ + kInterval_s, cx_, cy_, half_, kMaxSpacing_m);
    ++samples_;
  } else if (!same_sea || t < ta_ || t > ta_ + kInterval_s || !a_.Covers(x, y, radius_m)) {
    // Centre a fresh pair where the boat will be halfway through the interval
    // and widen it by the distance it covers, plus half a metre of margin.
    const double speed = std::hypot(vx, vy);
    cx_ = x + 0.5 * vx * kInterval_s;
    cy_ = y + 0.5 * vy * kInterval_s;
    half_ = radius_m + 0.5 + speed * kInterval_s;
    a_.Sample(sea, t, cx_, cy_, half_, kMaxSpacing_m);
    b_.Sample(sea, t + kInterval_s, cx_, cy_, half_, kMaxSpacing_m);
    ta_ = t;
    version_ = sea_version;
    valid_ = true;
    samples_ += 2;
  }
  now_.Blend(a_, b_, std::clamp((t - ta_) / kInterval_s, 0.0, 1.0));
  // Contract: every cube reads the sea inside the patch (a lookup outside it
  // clamps to the edge: a flat sea where there are waves).
  COX_DEMAND(now_.Covers(x, y, radius_m), "the sea sample patch covers the boat");
  return now_;
}

}  // namespace cox::physics
