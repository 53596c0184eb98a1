// SeaPatch: bilinear accuracy at the chosen spacing, clamping, calm seas, no allocation.

#include "sea/sea_patch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

#include "sea/spectrum.h"

// Counting global allocator: lets a test assert the hot path allocates nothing.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace cox::sea {
namespace {

Sea WmoSea(int code, uint64_t seed, int components = 16) {
  SeaParams p;
  SeaStateDef d;
  d.wmo_code = code;
  d.seed = seed;
  d.components = components;
  p.sea_state = d;
  p.current_east_mps = 0.3;
  p.current_north_mps = 0.1;
  return Sea(p);
}

struct PatchErrors {
  double height_m{0}, velocity_mps{0};
};

// Max patch-vs-direct error at random points inside a patch around (cx, cy).
PatchErrors MeasurePatch(const Sea& sea, double t, double cx, double cy, double half,
                         SeaPatch* patch) {
  patch->Sample(sea, t, cx, cy, half);
  std::mt19937_64 rng(99);
  PatchErrors e;
  for (int i = 0; i < 20000; ++i) {
    const double x = cx + half * (2.0 * Uniform01(rng) - 1.0);
    const double y = cy + half * (2.0 * Uniform01(rng) - 1.0);
    double zp = 0, zs = 0;
    Eigen::Vector3d vp, vs;
    patch->Lookup(x, y, &zp, &vp);
    sea.SurfaceSample(x, y, t, &zs, &vs);
    e.height_m = std::max(e.height_m, std::abs(zp - sea.Height(x, y, t)));
    EXPECT_EQ(patch->Height(x, y), zp);
    e.velocity_mps = std::max(e.velocity_mps, (vp - vs).norm());
  }
  return e;
}

TEST(SeaPatch, BilinearLookupWithinOneCentimetreForWmo4) {
  // An 8 m boat: a patch of half-width 5 m around it, at the spacing the patch picks.
  const Sea sea = WmoSea(4, 3);
  SeaPatch patch;
  double worst = 0.0, worst_v = 0.0;
  for (double t : {0.0, 2.5, 100.0}) {
    const PatchErrors e = MeasurePatch(sea, t, 37.0, -12.0, 5.0, &patch);
    worst = std::max(worst, e.height_m);
    worst_v = std::max(worst_v, e.velocity_mps);
  }
  std::printf(
      "[ patch     ] WMO 4, 16 waves: spacing %.3f m, %d points, max height error %.3g m, "
      "max velocity error %.3g m/s\n",
      patch.spacing(), patch.points(), worst, worst_v);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(worst_v, 0.1);
}

TEST(SeaPatch, SpacingShrinksForShortWavesButStaysAboveFloor) {
  SeaPatch patch;
  double prev = 1e9;
  // Rougher seas have longer waves, calmer seas shorter ones: spacing follows.
  for (int code : {7, 4, 2, 1}) {
    const Sea sea = WmoSea(code, 5);
    const PatchErrors e = MeasurePatch(sea, 1.0, 0.0, 0.0, 4.0, &patch);
    std::printf("[ patch     ] WMO %d: spacing %.3f m, max height error %.3g m\n", code,
                patch.spacing(), e.height_m);
    EXPECT_LE(patch.spacing(), 0.5 + 1e-12);
    EXPECT_GE(patch.spacing(), 0.05 - 1e-12);
    EXPECT_LE(patch.spacing(), prev + 1e-12);
    EXPECT_LT(e.height_m, 0.01) << "wmo " << code;
    prev = patch.spacing();
  }
  // A tighter cap is honoured.
  patch.Sample(WmoSea(7, 5), 0.0, 0.0, 0.0, 4.0, 0.2);
  EXPECT_LE(patch.spacing(), 0.2 + 1e-12);
}

// WMO 5 plus two short steep swells scaled until the total steepness S hits `target`.
Sea SteepSea(double target) {
  SeaParams p;
  SeaStateDef d;
  d.wmo_code = 5;
  d.seed = 9;
  d.steepness = 1.0;
  p.sea_state = d;
  SwellComponent a, b;
  a.height_m = 2.0, a.period_s = 4.0, a.from_deg = 10.0, a.steepness = 1.0;
  b.height_m = 1.5, b.period_s = 3.0, b.from_deg = 60.0, b.steepness = 1.0;
  p.swell = {a, b};
  double lo = 0.0, hi = 3.0;
  for (int it = 0; it < 60; ++it) {
    const double m = 0.5 * (lo + hi);
    SeaParams q = p;
    for (SwellComponent& s : q.swell) s.height_m *= m;
    (Sea(q).TotalSteepness() < target ? lo : hi) = m;
  }
  for (SwellComponent& s : p.swell) s.height_m *= hi;
  return Sea(p);
}

TEST(SeaPatch, WithinOneCentimetreUpToTheSteepnessLimit) {
  for (double target : {0.75, 0.9, 1.0}) {
    const Sea sea = SteepSea(target);
    SeaPatch patch;
    double worst = 0.0;
    for (double t : {0.0, 1.7, 5.2, 9.9, 13.1}) {
      worst = std::max(worst, MeasurePatch(sea, t, 0.0, 0.0, 5.0, &patch).height_m);
    }
    std::printf(
        "[ patch     ] steep swell stack S = %.2f: spacing %.3f m, max height error %.3g m\n",
        sea.TotalSteepness(), patch.spacing(), worst);
    EXPECT_LT(worst, 0.01) << "S " << target;
  }
}

TEST(SeaPatch, LookupClampsOutsideThePatch) {
  const Sea sea = WmoSea(5, 8);
  SeaPatch patch;
  patch.Sample(sea, 3.0, 10.0, 20.0, 4.0);
  // Beyond the east edge: the value at the edge, same y.
  EXPECT_EQ(patch.Height(1000.0, 21.0), patch.Height(14.0, 21.0));
  EXPECT_EQ(patch.Height(-1000.0, -1000.0), patch.Height(6.0, 16.0));
  double z = 0;
  Eigen::Vector3d v;
  patch.Lookup(10.0, 1e6, &z, &v);
  EXPECT_TRUE(std::isfinite(z));
  EXPECT_EQ(z, patch.Height(10.0, 24.0));
}

TEST(SeaPatch, DegenerateExtentsGiveAFiniteTinyPatch) {
  const Sea sea = WmoSea(4, 3);
  SeaPatch patch;
  for (double half : {0.0, -3.0, std::nan("")}) {
    patch.Sample(sea, 1.0, 2.0, 3.0, half, std::nan(""));
    EXPECT_EQ(patch.points(), 4);
    EXPECT_NEAR(patch.Height(2.0, 3.0), sea.Height(2.0, 3.0, 1.0), 0.01);
  }
}

TEST(SeaPatch, CalmSeaIsFlatWithCurrent) {
  SeaParams p;
  p.current_east_mps = -0.4;
  const Sea sea(p);
  SeaPatch patch;
  patch.Sample(sea, 0.0, 5.0, 5.0, 3.0);
  double z = 1;
  Eigen::Vector3d v;
  patch.Lookup(5.0, 6.0, &z, &v);
  EXPECT_EQ(z, 0.0);
  EXPECT_EQ(patch.Height(-50.0, 9.0), 0.0);
  EXPECT_EQ(v, Eigen::Vector3d(-0.4, 0.0, 0.0));
  EXPECT_EQ(patch.DecayWavenumber(), 0.0);
}

TEST(SeaPatch, DecayWavenumberIsThePeakWavenumber) {
  const Sea sea = WmoSea(6, 2);
  SeaPatch patch;
  patch.Sample(sea, 0.0, 0.0, 0.0, 5.0);
  EXPECT_EQ(patch.DecayWavenumber(), sea.PeakWavenumber());
  // omega_p^2 / g with omega_p = 2 pi / Tp.
  const double wp = 2.0 * 3.141592653589793 / sea.SeaStateTp();
  EXPECT_NEAR(patch.DecayWavenumber(), wp * wp / 9.80665, 1e-12);
}

TEST(SeaPatch, ResamplingAllocatesNothingOnceWarmedUp) {
  const Sea sea = WmoSea(4, 3);
  SeaPatch patch;
  patch.Sample(sea, 0.0, 0.0, 0.0, 5.0);  // warm-up sizes the buffers
  const long before = g_allocations.load();
  double acc = 0.0;
  for (int step = 1; step <= 50; ++step) {
    patch.Sample(sea, step / 240.0, 0.1 * step, -0.05 * step, 5.0);
    double z = 0;
    Eigen::Vector3d v;
    patch.Lookup(0.1 * step, 0.0, &z, &v);
    acc += z + sea.Height(1.0, 2.0, 0.1) + sea.ParticleVelocity({1, 2, -1}, 0.2).x();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
}  // namespace cox::sea
