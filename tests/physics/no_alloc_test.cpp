// The hot path allocates nothing once warmed up (Drake's LimitMalloc habit).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "physics/boat_model.h"
#include "physics/engine.h"
#include "physics/hull_forces.h"
#include "physics/sea_sampler.h"
#include "physics/traffic.h"
#include "physics/wind_field.h"
#include "physics/wind_shadow.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
// A place to break in a debugger to see who allocates: `break NoteAllocation`.
[[gnu::noinline]] void NoteAllocation() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) NoteAllocation();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace cox::physics {
namespace {

// Simbody's SemiExplicitEulerIntegrator allocates temporaries inside every
// step (about 55 small vectors per boat; seen with `break NoteAllocation`), so
// the test covers everything of ours around it: the sea sampler, the cube
// forces, the engine, wind, shadow masks and traffic, as the World runs them.
TEST(NoAllocation, ForcePipelineAllocatesNothingOnceWarmedUp) {
  sea::SeaParams sp;
  sea::SeaStateDef ss;
  ss.wmo_code = 4;
  sp.sea_state = ss;
  const sea::Sea sea(sp);
  const BoatModel m = BuildBoatModel(boat::DefaultBoatConfig());
  const WindField wind({10.0, 0.0, 3.0, 8.0, 7});
  TrafficSet traffic;
  TrafficDef t;
  t.name = "a ferry with a long name that defeats the small-string buffer";
  t.waypoints = {{-100, 60, 0}, {100, 60, 0}};
  traffic.Add(t);
  SeaSampler sampler;
  EngineState engine = IdleEngine(m.config.engine);
  std::vector<Occluder> occ;
  std::vector<uint8_t> mask;
  HullKinematics k;
  k.velocity_mps = {8.0, 0.0, 0.0};
  HullForces f;
  auto step = [&](int i) {
    const double time = i / 240.0;
    k.com_m = Eigen::Vector3d(8.0 * time, 0.0, 0.3);
    const auto& patch = sampler.At(sea, 1, time, k.com_m.x(), k.com_m.y(), 8.0, 0.0, m.bounding_radius_m);
    ComputeHullForces(m, k, patch, wind.At(k.com_m, time), mask.empty() ? nullptr : mask.data(), &f);
    StepEngine(m.config.engine, m.config.propeller, {0.7, Gear::kForward, 10.0}, 8.0, true, 1025.0,
               1.0 / 240.0, &engine);
    occ.clear();
    occ.push_back(BoatOccluder(m, Eigen::Vector3d(0, 15, 0.3), Eigen::Matrix3d::Identity(), 1));
    traffic.AppendOccluders(&occ);
    ComputeShadowMask(m, k.com_m, k.rotation, 0, occ, wind.Direction(), 150.0, 0.0, &mask);
    traffic.Advance(1.0 / 240.0);
  };
  for (int i = 0; i < 240; ++i) step(i);  // warm up
  g_allocations = 0;
  g_counting = true;
  for (int i = 240; i < 1200; ++i) step(i);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "heap allocations in 960 steps";
}

}  // namespace
}  // namespace cox::physics
