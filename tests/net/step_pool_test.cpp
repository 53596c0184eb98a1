// The parallel world step (server/app/step_pool.h, physics/step_executor.h):
// every job runs exactly once, and a world stepped on the pool is the same,
// bit for bit, as the serial world — with contacts, wind shadow, a sea and
// a boat fault in the run.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "app/step_pool.h"
#include "physics/world.h"

namespace cox::app {
namespace {

TEST(StepPool, RunsEveryJobExactlyOnceWhateverTheCountAndThreads) {
  for (int threads : {1, 2, 3, 8}) {
    StepPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (size_t n : {size_t{0}, size_t{1}, size_t{2}, size_t{7}, size_t{64}}) {
      std::vector<std::atomic<int>> runs(n);
      for (int rep = 0; rep < 200; ++rep) {
        pool.Run(n, [](void* ctx, size_t i) {
          (*static_cast<std::vector<std::atomic<int>>*>(ctx))[i].fetch_add(1);
        }, &runs);
      }
      for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(runs[i].load(), 200) << "job " << i << " of " << n << " on " << threads << " threads";
      }
    }
  }
}

TEST(StepPool, SpreadsTheJobsOverItsThreads) {
  StepPool pool(2);
  struct Ctx {
    std::atomic<int> in{0};
    std::atomic<int> most{0};
  } ctx;
  // Jobs that wait a little for company: with two threads, two run at once.
  for (int rep = 0; rep < 50 && ctx.most.load() < 2; ++rep) {
    pool.Run(8, [](void* p, size_t) {
      auto& c = *static_cast<Ctx*>(p);
      const int now = ++c.in;
      int m = c.most.load();
      while (now > m && !c.most.compare_exchange_weak(m, now)) {}
      for (volatile int k = 0; k < 200000; ++k) {}
      --c.in;
    }, &ctx);
  }
  EXPECT_EQ(ctx.most.load(), 2) << "two threads never ran jobs at the same time";
}

TEST(StepPool, RefusesAThreadCountOutOfRange) {
  EXPECT_THROW(StepPool(0), std::invalid_argument);
  EXPECT_THROW(StepPool(65), std::invalid_argument);
  EXPECT_GE(StepPool::Resolve(0), 1);
  EXPECT_LE(StepPool::Resolve(0), 8);
  EXPECT_EQ(StepPool::Resolve(3), 3);
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* what, size_t boat) {
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(SameBits(a[k], b[k])) << what << "[" << k << "] of boat " << boat;
}

std::vector<physics::BoatState> RunWorld(physics::StepExecutor* executor, std::vector<physics::WorldEvent>* events) {
  physics::WorldParams p;
  sea::SeaStateDef ss;
  ss.wmo_code = 4;
  p.sea.sea_state = ss;
  p.wind.speed_mps = 9.0;
  p.wind.gust_mps = 3.0;
  physics::World w(p);
  w.SetExecutor(executor);
  // Six boats: two close enough to collide, all in one another's wind shadow.
  const double xs[] = {0, 5.5, 30, 45, 60, 75};
  std::vector<physics::BoatId> ids;
  for (int i = 0; i < 6; ++i) {
    physics::BoatDef d;
    d.config = boat::DefaultBoatConfig();
    d.name = "b" + std::to_string(i);
    d.spawn = {xs[i], i < 2 ? 0.0 : -8.0 * i, i == 1 ? 180.0 : 90.0};
    d.controls = {0.3 + 0.1 * i, physics::Gear::kForward, -20.0 + 8.0 * i};
    ids.push_back(w.AddBoat(d));
  }
  w.StepFor(2.0);
  // A boat whose state breaks its contract mid-run: reset alone, reported.
  physics::BoatState s = w.Boat(ids[3]);
  physics::BoatRestart r;
  r.position_m = s.position_m;
  r.orientation = s.orientation;
  r.velocity_mps = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  r.angular_velocity_radps = s.angular_velocity_radps;
  r.engine_omega_revps = s.engine_omega_revps;
  r.controls = s.controls;
  r.engine_running = s.engine_running;
  w.RestoreBoat(ids[3], r);
  w.StepFor(2.0);
  *events = w.TakeEvents();
  return w.Boats();
}

TEST(StepPool, ParallelWorldIsBitIdenticalToTheSerialWorld) {
  std::vector<physics::WorldEvent> serial_events, parallel_events;
  const auto serial = RunWorld(nullptr, &serial_events);
  StepPool pool(3);
  const auto parallel = RunWorld(&pool, &parallel_events);
  ASSERT_EQ(serial.size(), parallel.size());
  for (size_t i = 0; i < serial.size(); ++i) {
    ExpectSameBits(serial[i].position_m, parallel[i].position_m, "position", i);
    ExpectSameBits(serial[i].velocity_mps, parallel[i].velocity_mps, "velocity", i);
    ExpectSameBits(serial[i].angular_velocity_radps, parallel[i].angular_velocity_radps, "angular velocity", i);
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(SameBits(serial[i].orientation.coeffs()[k], parallel[i].orientation.coeffs()[k])) << "boat " << i;
    }
    EXPECT_TRUE(SameBits(serial[i].engine_rpm, parallel[i].engine_rpm)) << "boat " << i;
  }
  ASSERT_EQ(serial_events.size(), parallel_events.size());
  bool fault = false;
  for (size_t i = 0; i < serial_events.size(); ++i) {
    EXPECT_EQ(serial_events[i].message, parallel_events[i].message);
    EXPECT_EQ(serial_events[i].boat, parallel_events[i].boat);
    fault = fault || serial_events[i].kind == physics::WorldEvent::Kind::kBoatFault;
  }
  EXPECT_TRUE(fault) << "the run was to include a boat fault";
  // The boats really moved apart from each other (the comparison is not of six idle hulls).
  EXPECT_GT((serial[0].position_m - serial[5].position_m).norm(), 20.0);
  EXPECT_GT(serial[5].speed_kn, 5.0);
}

}  // namespace
}  // namespace cox::app
