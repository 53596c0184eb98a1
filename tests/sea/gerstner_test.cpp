// The Gerstner sea: determinism, dispersion, directions, inversion accuracy, velocity.

#include "sea/gerstner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "math/units.h"
#include "math/bit_cast.h"

namespace cox::sea {
namespace {

SeaParams WmoSea(int code, uint64_t seed = 1, double steepness = 0.5, int components = 16) {
  SeaParams p;
  SeaStateDef d;
  d.wmo_code = code;
  d.seed = seed;
  d.steepness = steepness;
  d.components = components;
  p.sea_state = d;
  return p;
}

SwellComponent Swell(double h, double t, double from, double q, double phase = 0.0) {
  SwellComponent s;
  s.height_m = h;
  s.period_s = t;
  s.from_deg = from;
  s.steepness = q;
  s.phase_rad = phase;
  return s;
}

// FNV-1a over the bit patterns of doubles.
uint64_t HashHeights(const Sea& sea) {
  uint64_t h = 1469598103934665603ull;
  for (double t : {0.0, 7.5, 3600.25}) {
    for (int j = 0; j < 32; ++j) {
      for (int i = 0; i < 32; ++i) {
        // Binary-exact coordinates: an FMA-contracted test build must ask the same points.
        const uint64_t b =
            cox::BitCast<uint64_t>(sea.Height(-80.0 + 5.125 * i, -60.0 + 4.75 * j, t));
        for (int k = 0; k < 8; ++k) {
          h ^= (b >> (8 * k)) & 0xff;
          h *= 1099511628211ull;
        }
      }
    }
  }
  return h;
}

TEST(Gerstner, SameParamsSeedAndTimeGiveBitIdenticalHeights) {
  SeaParams p = WmoSea(5, 42);
  p.swell.push_back(Swell(1.2, 9.0, 250.0, 0.8, 0.3));
  const Sea a(p), b(p);
  for (int i = 0; i < 2000; ++i) {
    const double x = -300.0 + 0.37 * i, y = 150.0 - 0.21 * i, t = 0.011 * i;
    ASSERT_EQ(cox::BitCast<uint64_t>(a.Height(x, y, t)),
              cox::BitCast<uint64_t>(b.Height(x, y, t)));
  }
  EXPECT_EQ(HashHeights(a), HashHeights(b));
}

TEST(Gerstner, DifferentSeedsGiveDifferentSeas) {
  EXPECT_NE(HashHeights(Sea(WmoSea(4, 1))), HashHeights(Sea(WmoSea(4, 2))));
}

// Golden hash of a height grid. The sea must be the same on every machine
// (server and clients regenerate it), and the hot path uses only IEEE
// arithmetic (sea/sincos.h) with FMA contraction disabled in the sea sources,
// so this holds for any -march (checked with -march=native on an AVX-512/FMA
// machine). If the model changes on purpose, update the value printed by the failure.
TEST(Gerstner, GoldenHashOfHeightGrid) {
  SeaParams p = WmoSea(4, 20260101);
  p.swell.push_back(Swell(0.8, 10.0, 300.0, 1.0, 1.0));
  p.current_east_mps = 0.4;
  const uint64_t h = HashHeights(Sea(p));
  constexpr uint64_t kGolden = 0x685d2aa0fc21092aull;
  EXPECT_EQ(h, kGolden) << "golden hash changed: 0x" << std::hex << h;
}

TEST(Gerstner, DeepWaterDispersionForEveryComponent) {
  for (int code = 1; code <= 9; ++code) {
    for (Spectrum s : {Spectrum::kPiersonMoskowitz, Spectrum::kJonswap}) {
      SeaParams p = WmoSea(code, 7);
      p.sea_state->spectrum = s;
      const Sea sea(p);
      ASSERT_EQ(sea.components().size(), 16u) << "wmo " << code;
      for (const WaveComponent& c : sea.components()) {
        EXPECT_NEAR(c.omega * c.omega, kGravity_mps2 * c.wavenumber,
                    1e-12 * kGravity_mps2 * c.wavenumber)
            << "wmo " << code;
      }
    }
  }
}

TEST(Gerstner, ExplicitSwellPeriodSetsWavenumber) {
  // T = 8 s: omega = 2 pi/8, k = omega^2/g, lambda = g T^2 / (2 pi) = 99.9 m.
  SeaParams p;
  p.swell.push_back(Swell(1.0, 8.0, 0.0, 0.5));
  const Sea sea(p);
  ASSERT_EQ(sea.components().size(), 1u);
  const WaveComponent& c = sea.components()[0];
  EXPECT_NEAR(c.omega, 2.0 * kPi / 8.0, 1e-15);
  EXPECT_NEAR(c.wavenumber, std::pow(2.0 * kPi / 8.0, 2) / kGravity_mps2, 1e-15);
  EXPECT_NEAR(2.0 * kPi / c.wavenumber, kGravity_mps2 * 64.0 / (2.0 * kPi), 1e-9);
  EXPECT_NEAR(sea.MinWavelength(), 2.0 * kPi / c.wavenumber, 1e-9);
  EXPECT_NEAR(sea.PeakWavenumber(), c.wavenumber, 1e-15);
  EXPECT_DOUBLE_EQ(c.amplitude_m, 0.5);
}

TEST(Gerstner, SwellFromNorthRunsSouth) {
  // Pure sinusoid (Q = 0) from 0 deg: crest at the origin at t = 0 travels toward -y.
  SeaParams p;
  p.swell.push_back(Swell(2.0, 8.0, 0.0, 0.0));
  const Sea sea(p);
  const WaveComponent& c = sea.components()[0];
  EXPECT_NEAR(c.dir_x, 0.0, 1e-15);
  EXPECT_NEAR(c.dir_y, -1.0, 1e-15);
  const double speed = c.omega / c.wavenumber;  // phase speed
  const double t = 2.0;
  EXPECT_NEAR(sea.Height(0.0, -speed * t, t), 1.0, 1e-9);
  EXPECT_NEAR(sea.Height(0.0, +speed * t, t), std::cos(2.0 * c.wavenumber * speed * t), 1e-9);
}

TEST(Gerstner, SwellFromEastRunsWest) {
  SeaParams p;
  p.swell.push_back(Swell(1.0, 6.0, 90.0, 0.5));
  const WaveComponent c = Sea(p).components()[0];
  EXPECT_NEAR(c.dir_x, -1.0, 1e-15);
  EXPECT_NEAR(c.dir_y, 0.0, 1e-15);
}

TEST(Gerstner, CalmSeaIsFlatWithCurrent) {
  SeaParams p;
  p.current_east_mps = 0.5;
  p.current_north_mps = -0.25;
  const Sea sea(p);
  EXPECT_TRUE(sea.IsCalm());
  EXPECT_EQ(sea.Height(12.0, -3.0, 5.0), 0.0);
  EXPECT_EQ(sea.HeightReference(12.0, -3.0, 5.0), 0.0);
  EXPECT_EQ(sea.ParticleVelocity({1, 2, -3}, 1.0), Eigen::Vector3d(0.5, -0.25, 0.0));
  EXPECT_EQ(sea.PeakWavenumber(), 0.0);
  EXPECT_TRUE(std::isinf(sea.MinWavelength()));
  // WMO 0 and zero-height swell are calm too.
  EXPECT_TRUE(Sea(WmoSea(0)).IsCalm());
  SeaParams z;
  z.swell.push_back(Swell(0.0, 8.0, 0.0, 1.0));
  EXPECT_TRUE(Sea(z).IsCalm());
}

TEST(Gerstner, SteepnessBudgetPreventsLoops) {
  // Three steep swells whose own Q k A add up to > 1 get scaled to sum exactly 1.
  SeaParams p;
  p.swell.push_back(Swell(3.0, 4.0, 0.0, 1.0));
  p.swell.push_back(Swell(2.5, 3.5, 40.0, 1.0));
  p.swell.push_back(Swell(2.0, 3.0, 320.0, 1.0));
  const Sea sea(p);
  double s = 0.0;
  for (const WaveComponent& c : sea.components()) s += c.q * c.wavenumber * c.amplitude_m;
  EXPECT_NEAR(s, 1.0, 1e-12);
  EXPECT_NEAR(sea.TotalSteepness(), 1.0, 1e-12);
  // A sea state's budget caps its own components.
  for (double budget : {0.0, 0.1, 0.3}) {
    const Sea st(WmoSea(6, 3, budget));
    double sum = 0.0;
    for (const WaveComponent& c : st.components()) sum += c.q * c.wavenumber * c.amplitude_m;
    EXPECT_LE(sum, budget + 1e-12);
  }
}

TEST(Gerstner, HeightReferenceLandsOnDisplacedParticles) {
  // The reference itself: a displaced particle's height is the surface height there.
  SeaParams p = WmoSea(6, 11, 1.0);
  p.swell.push_back(Swell(2.0, 7.0, 200.0, 1.0));
  const Sea sea(p);
  double worst = 0.0;
  for (int i = 0; i < 400; ++i) {
    const double x0 = -100.0 + 0.5 * i, y0 = 40.0 - 0.3 * i, t = 0.05 * i;
    const Eigen::Vector3d q = sea.Displace(x0, y0, t);
    worst = std::max(worst, std::abs(sea.HeightReference(q.x(), q.y(), t) - q.z()));
  }
  EXPECT_LT(worst, 1e-8);
}

// Max |Height - HeightReference| over a dense grid and several times.
double MaxInversionError(const Sea& sea) {
  double worst = 0.0;
  for (double t : {0.0, 1.3, 17.0, 611.9}) {
    for (int j = 0; j < 120; ++j) {
      for (int i = 0; i < 120; ++i) {
        const double x = -60.0 + 1.003 * i, y = -60.0 + 0.997 * j;
        worst = std::max(worst, std::abs(sea.Height(x, y, t) - sea.HeightReference(x, y, t)));
      }
    }
  }
  return worst;
}

TEST(Gerstner, HeightWithinOneCentimetreOfReferenceInSteepSeas) {
  for (int code = 5; code <= 7; ++code) {
    const double err = MaxInversionError(Sea(WmoSea(code, 5, 1.0)));
    std::printf("[ inversion ] WMO %d, steepness 1: max |Height - reference| = %.3g m\n", code,
                err);
    EXPECT_LT(err, 0.01) << "wmo " << code;
  }
}

TEST(Gerstner, HeightWithinOneCentimetreAtTheSteepnessLimit) {
  // Explicit steep swell stacks at S = 0.9 and at the no-loop limit S = 1 (cusped crests).
  for (double target : {0.9, 1.0}) {
    SeaParams p = WmoSea(5, 9, 1.0);
    p.swell.push_back(Swell(2.0, 4.0, 10.0, 1.0));
    p.swell.push_back(Swell(1.5, 3.0, 60.0, 1.0));
    const Sea probe(p);
    // Scale the swell heights until the total steepness hits the target.
    double lo = 0.0, hi = 3.0;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (lo + hi);
      SeaParams q = p;
      for (SwellComponent& s : q.swell) s.height_m *= m;
      (Sea(q).TotalSteepness() < target ? lo : hi) = m;
    }
    SeaParams q = p;
    for (SwellComponent& s : q.swell) s.height_m *= hi;
    const Sea sea(q);
    ASSERT_NEAR(sea.TotalSteepness(), target, 1e-6);
    const double err = MaxInversionError(sea);
    std::printf("[ inversion ] WMO 5 + steep swell, S = %.2f: max |Height - reference| = %.3g m\n",
                sea.TotalSteepness(), err);
    EXPECT_LT(err, 0.01) << "S " << target;
  }
}

TEST(Gerstner, SurfaceVelocityIsTheParticleTimeDerivative) {
  SeaParams p = WmoSea(5, 21, 1.0);
  p.swell.push_back(Swell(1.5, 9.0, 120.0, 1.0));
  p.current_east_mps = 0.7;
  p.current_north_mps = -0.3;
  const Sea sea(p);
  double worst = 0.0, worst_pv = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double x0 = -40.0 + 0.31 * i, y0 = 25.0 - 0.17 * i, t = 3.0 + 0.07 * i;
    // Central difference of the displaced particle position, plus the current.
    const double h = 1e-4;
    const Eigen::Vector3d fd =
        (sea.Displace(x0, y0, t + h) - sea.Displace(x0, y0, t - h)) / (2 * h) + sea.Current();
    const Eigen::Vector3d at = sea.Displace(x0, y0, t);
    double z = 0.0;
    Eigen::Vector3d v;
    sea.SurfaceSample(at.x(), at.y(), t, &z, &v);
    EXPECT_NEAR(z, at.z(), 1e-3);
    worst = std::max(worst, (v - fd).norm());
    // ParticleVelocity at (or above) the surface is the surface value (it
    // re-evaluates at the polished rest point; SurfaceSample extrapolates).
    EXPECT_LT((sea.ParticleVelocity({at.x(), at.y(), at.z() + 0.5}, t) - v).norm(), 1e-3);
    worst_pv = std::max(worst_pv, (sea.ParticleVelocity({at.x(), at.y(), at.z()}, t) - fd).norm());
  }
  std::printf(
      "[ velocity  ] max |v - d/dt particle|: SurfaceSample %.3g m/s, "
      "ParticleVelocity %.3g m/s\n",
      worst, worst_pv);
  EXPECT_LT(worst, 2e-3);
  EXPECT_LT(worst_pv, 2e-3);
}

TEST(Gerstner, WarmStartedSampleMatchesColdOneFromAnyGuess) {
  const Sea sea(WmoSea(6, 4, 1.0));
  for (int i = 0; i < 200; ++i) {
    const double x = -30.0 + 0.7 * i, y = 11.0 - 0.4 * i, t = 0.1 * i;
    double z0 = 0, z1 = 0;
    Eigen::Vector3d v0, v1;
    sea.SurfaceSample(x, y, t, &z0, &v0);
    // Good guesses (a neighbour's) and bad ones (metres off) both converge.
    Eigen::Vector2d offset(i % 2 ? 0.0 : 6.0 * std::sin(i), i % 2 ? 0.0 : -4.0);
    sea.SurfaceSample(x, y, t, &z1, &v1, &offset);
    EXPECT_NEAR(z1, sea.HeightReference(x, y, t), 1e-3);
    EXPECT_NEAR(z1, z0, 2e-3);
    EXPECT_LT((v1 - v0).norm(), 2e-3);
    // The offset written back is the rest point: displacing it lands on (x, y).
    const Eigen::Vector3d q = sea.Displace(x + offset.x(), y + offset.y(), t);
    EXPECT_NEAR(q.x(), x, 0.05);
    EXPECT_NEAR(q.y(), y, 0.05);
  }
}

TEST(Gerstner, VelocityDecaysExponentiallyWithDepthAndKeepsCurrent) {
  SeaParams p;
  p.swell.push_back(Swell(2.0, 8.0, 45.0, 1.0));
  p.current_east_mps = 0.5;
  const Sea sea(p);
  const double k = sea.components()[0].wavenumber;
  for (int i = 0; i < 50; ++i) {
    const double x = 3.7 * i, y = -2.1 * i, t = 0.4 * i;
    const double eta = sea.Height(x, y, t);
    const Eigen::Vector3d vs = sea.ParticleVelocity({x, y, eta}, t) - sea.Current();
    for (double d : {1.0, 5.0, 20.0}) {
      const Eigen::Vector3d v = sea.ParticleVelocity({x, y, eta - d}, t);
      EXPECT_NEAR(v.x() - 0.5, vs.x() * std::exp(-k * d), 1e-6);
      EXPECT_NEAR(v.y(), vs.y() * std::exp(-k * d), 1e-6);
      EXPECT_NEAR(v.z(), vs.z() * std::exp(-k * d), 1e-6);
    }
    // Far below, only the current is left.
    EXPECT_LT((sea.ParticleVelocity({x, y, -2000.0}, t) - sea.Current()).norm(), 1e-9);
  }
}

TEST(Gerstner, OrbitalSpeedOfASwellIsOmegaTimesAmplitude) {
  // Q = 1: circular orbits, |v| = A omega at the surface everywhere.
  SeaParams p;
  p.swell.push_back(Swell(2.0, 8.0, 200.0, 1.0));
  const Sea sea(p);
  const WaveComponent& c = sea.components()[0];
  for (int i = 0; i < 40; ++i) {
    double z = 0.0;
    Eigen::Vector3d v;
    sea.SurfaceSample(2.3 * i, 1.1 * i, 0.3 * i, &z, &v);
    EXPECT_NEAR(v.norm(), c.amplitude_m * c.omega, 1e-3);
  }
}

}  // namespace
}  // namespace cox::sea
