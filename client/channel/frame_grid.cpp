#include "channel/frame_grid.h"

#include <algorithm>

namespace cox::channel {

FrameGrid::FrameGrid(uint64_t base_ticks) : base_(std::max<uint64_t>(1, base_ticks)) {}

void FrameGrid::Rendered(uint64_t tick) {
  const bool missed = have_last_ && tick > last_ + period_ticks();
  const bool restart = have_last_ && tick <= last_;  // a new stream (reconnect, restart)
  last_ = tick;
  have_last_ = true;
  if (restart) return;
  misses_ = 0.8 * misses_ + 0.2 * (missed ? 1.0 : 0.0);
  calm_ = missed ? 0 : calm_ + 1;
  // One miss in three frames: this channel cannot keep the period.
  if (misses_ > 0.3 && multiple_ < kMaxMultiple) {
    multiple_ *= 2;
    misses_ = 0.0;
    calm_ = 0;
  } else if (calm_ >= kCalmFrames && multiple_ > 1) {
    multiple_ /= 2;
    calm_ = 0;
  }
}

}  // namespace cox::channel
