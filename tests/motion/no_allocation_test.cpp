// The hot path allocates nothing once warmed up (STYLE.md; Drake's
// LimitMalloc habit): counts global operator new calls around the steps.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "motion/motion_cueing.h"

// Sanitizers bring their own allocator; the count is only taken without them.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define COX_COUNT_ALLOCATIONS 0
#else
#define COX_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

#if COX_COUNT_ALLOCATIONS
// GCC cannot see that this new and this delete pair up through malloc/free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace cox::motion {
namespace {

TEST(NoAllocation, MotionCueingStepsAllocateNothing) {
  if (!COX_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation count needs the default allocator";
  MotionCueing mc(WashoutParams{}, StewartGeometry{}, PlatformLimits{});
  MotionCueingState s;
  WashoutInput in;
  in.specific_force_mps2 = {3.0, 2.0, 12.0};
  in.angular_velocity_radps = {0.5, -0.4, 0.3};
  mc.Step(in, 1.0 / 240, s);  // warm-up: the first step discretises the filters
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 5000; ++k) {
    // Strong and hostile inputs too, so the stroke fit and braking paths run.
    in.specific_force_mps2.x() = (k % 500 < 250) ? 4.0 : -4.0;
    if (k % 97 == 0)
      in.angular_velocity_radps.y() = std::nan("");
    else
      in.angular_velocity_radps.y() = 1.2;
    mc.Step(in, 1.0 / 240, s);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

}  // namespace
}  // namespace cox::motion
