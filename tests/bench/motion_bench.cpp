// Motion cueing cost per step (target: washout + IK < 2 us). Numbers and the
// CPU they came from: docs/motion.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "motion/motion_cueing.h"
#include "motion/stewart.h"
#include "motion/washout.h"

namespace {

using namespace cox::motion;

constexpr double kG = 9.80665;

// A boat-like input: slow surge, roll and yaw sinusoids plus heave at wave frequency.
WashoutInput Input(int k, double dt) {
  const double t = k * dt;
  WashoutInput in;
  in.specific_force_mps2 = {1.5 * std::sin(0.3 * t), 0.8 * std::sin(0.7 * t),
                            kG + 2.0 * std::sin(5.0 * t)};
  in.angular_velocity_radps = {0.3 * std::sin(2.0 * t), 0.2 * std::sin(3.0 * t),
                               0.1 * std::sin(0.5 * t)};
  return in;
}

// Precomputed inputs so the benchmark measures the cueing, not std::sin.
struct Inputs {
  static constexpr int kN = 4096;
  WashoutInput v[kN];
  explicit Inputs(double dt) {
    for (int k = 0; k < kN; ++k) v[k] = Input(k, dt);
  }
};

void BM_Washout(benchmark::State& st) {
  const double dt = 1.0 / 240;
  static const Inputs in(dt);
  Washout w(WashoutParams{});
  WashoutState s;
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(w.Step(in.v[k++ & (Inputs::kN - 1)], dt, s));
  }
}
BENCHMARK(BM_Washout);

void BM_InverseKinematics(benchmark::State& st) {
  const StewartPlatform p{StewartGeometry{}};
  PlatformPose pose{0.02, -0.01, 0.03, 0.1, -0.05, 0.2};
  for (auto _ : st) {
    pose.roll_rad += 1e-9;
    benchmark::DoNotOptimize(p.InverseKinematics(pose));
  }
}
BENCHMARK(BM_InverseKinematics);

// The brief's figure: washout followed by inverse kinematics.
void BM_WashoutPlusIK(benchmark::State& st) {
  const double dt = 1.0 / 240;
  static const Inputs in(dt);
  Washout w(WashoutParams{});
  WashoutState s;
  const StewartPlatform p{StewartGeometry{}};
  int k = 0;
  for (auto _ : st) {
    const WashoutOutput o = w.Step(in.v[k++ & (Inputs::kN - 1)], dt, s);
    benchmark::DoNotOptimize(p.InverseKinematics(o.pose));
  }
}
BENCHMARK(BM_WashoutPlusIK);

// The whole MotionCueing step: washout, excursion, stroke fit, limiter, stroke braking, IK.
void BM_MotionCueingStep(benchmark::State& st) {
  const double dt = 1.0 / 240;
  static const Inputs in(dt);
  MotionCueing mc(WashoutParams{}, StewartGeometry{}, PlatformLimits{});
  MotionCueingState s;
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(mc.Step(in.v[k++ & (Inputs::kN - 1)], dt, s));
  }
}
BENCHMARK(BM_MotionCueingStep);

// Worst case: a sustained strong input that keeps the platform at its stroke
// ends, so the stroke fit bisects and the braking check simulates every step.
void BM_MotionCueingStepSaturated(benchmark::State& st) {
  const double dt = 1.0 / 240;
  MotionCueing mc(WashoutParams{}, StewartGeometry{}, PlatformLimits{});
  MotionCueingState s;
  int k = 0;
  for (auto _ : st) {
    WashoutInput w;
    const double t = (k++ % 2400) * dt;
    w.specific_force_mps2 = {4.5 * std::copysign(1.0, std::sin(t)), 4.5,
                             kG + 4.0 * std::sin(6 * t)};
    w.angular_velocity_radps = {1.2 * std::sin(3 * t), 1.2 * std::cos(3 * t), 1.0};
    benchmark::DoNotOptimize(mc.Step(w, dt, s));
  }
}
BENCHMARK(BM_MotionCueingStepSaturated);

void BM_ForwardKinematics(benchmark::State& st) {
  const StewartPlatform p{StewartGeometry{}};
  const ActuatorLengths l = p.InverseKinematics({0.02, -0.01, 0.03, 0.1, -0.05, 0.2});
  for (auto _ : st) benchmark::DoNotOptimize(p.ForwardKinematics(l));
}
BENCHMARK(BM_ForwardKinematics);

}  // namespace

BENCHMARK_MAIN();
