#pragma once
/// Which States a channel of an in-step group renders (--frame-grid HZ).
/// Every channel of a boat's 270° view renders only States whose tick is a
/// multiple of the grid, so the screens can show the same sim time. A
/// channel that cannot keep up with its grid (a loaded machine) takes
/// whichever grid tick comes after it is free — a different one on each
/// channel, and the screens never agree. So when it keeps missing grid
/// ticks its period doubles (1, 2, 4, 8 or 16 grid steps): multiples of a
/// power of two nest, so channels of similar speed take the same ticks and
/// a slower one a subset of a faster one's (the page shows the common ones).
/// After a long run without a miss it tries the shorter period again.
/// Pure: fed the ticks it rendered, no clocks.

#include <cstdint>

namespace cox::channel {

class FrameGrid {
 public:
  static constexpr uint64_t kMaxMultiple = 16;
  /// Frames without a miss before a shorter period is tried again.
  static constexpr int kCalmFrames = 150;

  /// `base_ticks`: the grid in States (state rate / HZ, at least 1).
  explicit FrameGrid(uint64_t base_ticks);

  /// True if the State of `tick` is on the current grid.
  bool Takes(uint64_t tick) const { return tick % period_ticks() == 0; }
  /// The State of `tick` was rendered: a gap of more than one period since
  /// the last one is a miss.
  void Rendered(uint64_t tick);

  uint64_t period_ticks() const { return base_ * multiple_; }
  uint64_t multiple() const { return multiple_; }

 private:
  uint64_t base_;
  uint64_t multiple_{1};
  uint64_t last_{0};
  bool have_last_{false};
  double misses_{0.0};  ///< smoothed fraction of frames after a miss
  int calm_{0};         ///< frames since the last miss
};

}  // namespace cox::channel
