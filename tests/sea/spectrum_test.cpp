// Spectra and their discretisation: Hs preserved, peak in place, seeded spread.

#include "sea/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "math/units.h"
#include "sea/gerstner.h"

namespace cox::sea {
namespace {

// m0 of a density by trapezoids over (0.05, 20) wp.
template <class F>
double M0(F density, double tp) {
  const double wp = 2.0 * kPi / tp, lo = 0.05 * wp, hi = 20.0 * wp;
  constexpr int n = 20000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double f = density(lo + (hi - lo) * i / n);
    sum += (i == 0 || i == n) ? 0.5 * f : f;
  }
  return sum * (hi - lo) / n;
}

TEST(Spectrum, DensitiesIntegrateToHsSquaredOver16) {
  for (double hs : {0.3, 2.0, 7.5}) {
    const double tp = 5.0 * std::sqrt(hs);
    EXPECT_NEAR(M0([&](double w) { return PiersonMoskowitzDensity(w, hs, tp); }, tp),
                hs * hs / 16.0, 1e-4 * hs * hs / 16.0);
    for (double gamma : {1.0, 3.3, 7.0}) {
      EXPECT_NEAR(M0([&](double w) { return JonswapDensity(w, hs, tp, gamma); }, tp),
                  hs * hs / 16.0, 1e-3 * hs * hs / 16.0)
          << "gamma " << gamma;
    }
  }
}

TEST(Spectrum, JonswapPeaksAtTpAndIsSharperThanPm) {
  const double tp = 8.0, wp = 2.0 * kPi / tp;
  const double pm = PiersonMoskowitzDensity(wp, 2.0, tp);
  const double js = JonswapDensity(wp, 2.0, tp, 3.3);
  EXPECT_GT(js, 1.5 * pm);
  EXPECT_GT(js, JonswapDensity(0.95 * wp, 2.0, tp, 3.3));
  EXPECT_GT(js, JonswapDensity(1.05 * wp, 2.0, tp, 3.3));
}

TEST(Spectrum, ComponentEnergiesGiveHsWithinFivePercent) {
  for (Spectrum s : {Spectrum::kPiersonMoskowitz, Spectrum::kJonswap}) {
    for (int n : {1, 4, 16, 64, 256}) {
      for (double hs : {0.5, 1.875, 11.5}) {
        SeaStateDef d;
        d.spectrum = s;
        d.components = n;
        const double tp = 5.0 * std::sqrt(hs);
        const auto comps = DiscretiseSeaState(d, hs, tp);
        ASSERT_EQ(static_cast<int>(comps.size()), n);
        double m0 = 0.0;
        for (const WaveComponent& c : comps) m0 += 0.5 * c.amplitude_m * c.amplitude_m;
        const double hs_back = 4.0 * std::sqrt(m0);
        EXPECT_NEAR(hs_back, hs, 0.05 * hs) << SpectrumName(s) << " n " << n;
        if (n == 16 && hs == 1.875) {
          std::printf("[ spectrum  ] %s, 16 components: Hs %.4f -> %.4f m (%.2f%%)\n",
                      SpectrumName(s), hs, hs_back, 100.0 * (hs_back - hs) / hs);
        }
      }
    }
  }
}

TEST(Spectrum, ComponentsSpanTheBandAroundThePeak) {
  SeaStateDef d;
  d.components = 16;
  const double tp = 7.0, wp = 2.0 * kPi / tp;
  const auto comps = DiscretiseSeaState(d, 2.0, tp);
  double prev = 0.0;
  for (const WaveComponent& c : comps) {
    EXPECT_GT(c.omega, kBandLo * wp);
    EXPECT_LT(c.omega, kBandHi * wp);
    EXPECT_GT(c.omega, prev);  // bins in increasing frequency
    prev = c.omega;
  }
  // Equal energy: equal amplitudes.
  for (const WaveComponent& c : comps) EXPECT_NEAR(c.amplitude_m, comps[0].amplitude_m, 1e-9);
}

TEST(Spectrum, SpreadingScattersDirectionsAroundTheMean) {
  SeaStateDef d;
  d.components = 256;
  d.from_deg = 270.0;  // from the west: waves run east (+x)
  d.spreading_deg = 30.0;
  const auto comps = DiscretiseSeaState(d, 2.0, 7.0);
  double sx = 0, sy = 0, var = 0;
  for (const WaveComponent& c : comps) {
    EXPECT_NEAR(std::hypot(c.dir_x, c.dir_y), 1.0, 1e-12);
    EXPECT_GE(c.dir_x, -1e-12);  // never more than 90 deg off the mean: nothing runs west
    sx += c.dir_x;
    sy += c.dir_y;
    const double off = RadToDeg(std::atan2(c.dir_y, c.dir_x));
    var += off * off;
  }
  EXPECT_NEAR(RadToDeg(std::atan2(sy, sx)), 0.0, 5.0);
  EXPECT_NEAR(std::sqrt(var / comps.size()), 30.0, 5.0);
  // Long-crested: every component along the mean.
  d.spreading_deg = 0.0;
  for (const WaveComponent& c : DiscretiseSeaState(d, 2.0, 7.0)) {
    EXPECT_NEAR(c.dir_x, 1.0, 1e-12);
  }
}

TEST(Spectrum, PortableUniformIsFixedBySeed) {
  // mt19937_64's sequence is fixed by the standard: the 10000th output for the
  // default seed is 9981545732273789042 ([rand.predef]).
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
  std::mt19937_64 a(5), b(5);
  for (int i = 0; i < 1000; ++i) {
    const double u = Uniform01(a);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_EQ(u, Uniform01(b));
  }
}

}  // namespace
}  // namespace cox::sea
