// Channels of one boat's 270° view keep in step on a loaded machine: a
// channel that keeps missing grid ticks takes every 2nd, 4th... one, and
// channels at similar speed end on the same ticks (the screens agree).
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "channel/frame_grid.h"

namespace cox::channel {
namespace {

/// A channel that needs `busy` ticks to draw a frame, starting at `phase`:
/// the ticks it renders in `n` ticks of stream.
std::vector<uint64_t> Stream(FrameGrid* g, uint64_t busy, uint64_t phase, uint64_t n) {
  std::vector<uint64_t> out;
  uint64_t free_at = phase;
  for (uint64_t t = 1; t <= n; ++t) {
    if (t < free_at || !g->Takes(t)) continue;
    g->Rendered(t);
    out.push_back(t);
    free_at = t + busy;
  }
  return out;
}

TEST(FrameGrid, AChannelThatKeepsUpStaysOnItsGrid) {
  FrameGrid g(2);  // 30 Hz of a 60 Hz stream
  const auto ticks = Stream(&g, 1, 0, 600);
  EXPECT_EQ(g.multiple(), 1u);
  EXPECT_EQ(ticks.size(), 300u);
}

TEST(FrameGrid, SlowChannelsOfDifferentPhaseEndOnTheSameTicks) {
  // Three channels, each drawing in 3 ticks (20 fps) against a 2-tick grid,
  // free at different moments: without the doubling they take different ticks.
  FrameGrid a(2), b(2), c(2);
  const auto ta = Stream(&a, 3, 0, 1200), tb = Stream(&b, 3, 1, 1200), tc = Stream(&c, 4, 3, 1200);
  EXPECT_EQ(a.multiple(), 2u);
  EXPECT_EQ(b.multiple(), 2u);
  EXPECT_GE(c.multiple(), 2u);
  // The last second of stream: every tick c drew, a and b drew too.
  const std::set<uint64_t> sa(ta.begin(), ta.end()), sb(tb.begin(), tb.end());
  int common = 0;
  for (uint64_t t : tc) {
    if (t < 1140) continue;
    EXPECT_TRUE(sa.count(t) && sb.count(t)) << "tick " << t;
    ++common;
  }
  EXPECT_GT(common, 5);
}

TEST(FrameGrid, WhenTheLoadGoesTheShortPeriodComesBack) {
  FrameGrid g(2);
  Stream(&g, 5, 0, 300);
  EXPECT_GE(g.multiple(), 4u);
  // Fast again: it tries half the period after a calm spell, and keeps it.
  Stream(&g, 1, 0, 20000);
  EXPECT_EQ(g.multiple(), 1u);
}

}  // namespace
}  // namespace cox::channel
