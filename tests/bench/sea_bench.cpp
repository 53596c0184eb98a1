// Sea query costs: inverted height, surface sample, velocity, and the per-boat patch.
// Figures and machine: docs/sea.md.

#include <benchmark/benchmark.h>

#include <cstdint>

#include "sea/gerstner.h"
#include "sea/sea_patch.h"

namespace cox::sea {
namespace {

// A WMO 4 sea (Hs 1.875 m, Tp 6.8 s) with n components and a current.
Sea MakeSea(int n) {
  SeaParams p;
  SeaStateDef d;
  d.wmo_code = 4;
  d.components = n;
  d.seed = 7;
  p.sea_state = d;
  p.current_east_mps = 0.3;
  return Sea(p);
}

// Query points wander over a 200 m square so no two calls hit the same spot.
struct Walker {
  uint64_t i{0};
  void Next(double* x, double* y, double* t) {
    ++i;
    *x = static_cast<double>((i * 7919) % 2000) * 0.1 - 100.0;
    *y = static_cast<double>((i * 104729) % 1999) * 0.1 - 100.0;
    *t = static_cast<double>(i % 10000) * (1.0 / 240.0);
  }
};

void BM_Height(benchmark::State& state) {
  const Sea sea = MakeSea(static_cast<int>(state.range(0)));
  Walker w;
  for (auto _ : state) {
    double x, y, t;
    w.Next(&x, &y, &t);
    benchmark::DoNotOptimize(sea.Height(x, y, t));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Height)->Arg(16)->Arg(64);

void BM_HeightReference(benchmark::State& state) {
  const Sea sea = MakeSea(16);
  Walker w;
  for (auto _ : state) {
    double x, y, t;
    w.Next(&x, &y, &t);
    benchmark::DoNotOptimize(sea.HeightReference(x, y, t));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HeightReference);

void BM_SurfaceSample(benchmark::State& state) {
  const Sea sea = MakeSea(16);
  Walker w;
  for (auto _ : state) {
    double x, y, t, z;
    Eigen::Vector3d v;
    w.Next(&x, &y, &t);
    sea.SurfaceSample(x, y, t, &z, &v);
    benchmark::DoNotOptimize(z);
    benchmark::DoNotOptimize(v);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SurfaceSample);

void BM_ParticleVelocityBelowSurface(benchmark::State& state) {
  const Sea sea = MakeSea(16);
  Walker w;
  for (auto _ : state) {
    double x, y, t;
    w.Next(&x, &y, &t);
    benchmark::DoNotOptimize(sea.ParticleVelocity({x, y, -0.4}, t));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParticleVelocityBelowSurface);

// One physics step's patch for an 8 m boat: half-width 5 m (hull plus a margin
// for roll and yaw), spacing as the patch chooses. Items = grid nodes.
void BM_PatchSample8mBoat(benchmark::State& state) {
  const Sea sea = MakeSea(16);
  SeaPatch patch;
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0 / 240.0;
    patch.Sample(sea, t, 12.0 * t, 3.0, 5.0);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * patch.points());
  state.counters["points"] = patch.points();
  state.counters["spacing_m"] = patch.spacing();
}
BENCHMARK(BM_PatchSample8mBoat)->Unit(benchmark::kMicrosecond);

void BM_PatchLookup(benchmark::State& state) {
  const Sea sea = MakeSea(16);
  SeaPatch patch;
  patch.Sample(sea, 1.0, 0.0, 0.0, 5.0);
  uint64_t i = 0;
  for (auto _ : state) {
    ++i;
    const double x = static_cast<double>((i * 7919) % 1000) * 0.01 - 5.0;
    const double y = static_cast<double>((i * 104729) % 997) * 0.01 - 5.0;
    double z;
    Eigen::Vector3d v;
    patch.Lookup(x, y, &z, &v);
    benchmark::DoNotOptimize(z);
    benchmark::DoNotOptimize(v);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PatchLookup);

}  // namespace
}  // namespace cox::sea

BENCHMARK_MAIN();
