// Spectra (PM, JONSWAP) and their equal-energy discretisation.

#include "sea/spectrum.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "math/units.h"
#include "sea/gerstner.h"

// Bit-identical seas on every machine: never fuse a*b+c into an FMA (GCC
// contracts by default when the target has FMA, e.g. -march=native).
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace cox::sea {
namespace {

// JONSWAP shape without the normalising constant.
double JonswapShape(double omega, double hs_m, double tp_s, double gamma) {
  const double wp = 2.0 * kPi / tp_s;
  // DNV-RP-C205 sec. 3.5.5: sigma 0.07 below the peak, 0.09 above.
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double u = (omega - wp) / (sigma * wp);
  return PiersonMoskowitzDensity(omega, hs_m, tp_s) * std::pow(gamma, std::exp(-0.5 * u * u));
}

// Normalising constant C(gamma): m0 of the shape must be Hs^2/16. The
// enhancement is 1 to 1e-15 outside [0.2, 5] wp, so integrate that band with
// 4000 trapezoids (the peak, width 0.07 wp, gets ~55 of them) and add the PM
// tails analytically (PM cumulative energy is m0 exp(-5/4 (wp/w)^4)).
double JonswapNorm(double gamma) {
  constexpr int kSteps = 4000;
  constexpr double lo = 0.2, hi = 5.0;  // in units of wp, with hs = 4 (m0 = 1), tp = 2 pi
  double sum = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double w = lo + (hi - lo) * i / kSteps;
    const double f = JonswapShape(w, 4.0, 2.0 * kPi, gamma);
    sum += (i == 0 || i == kSteps) ? 0.5 * f : f;
  }
  const double band = sum * (hi - lo) / kSteps;
  const double tails =
      std::exp(-1.25 / std::pow(lo, 4)) + (1.0 - std::exp(-1.25 / std::pow(hi, 4)));
  return 1.0 / (band + tails);
}

double Density(const SeaStateDef& def, double omega, double hs_m, double tp_s, double norm) {
  if (def.spectrum == Spectrum::kPiersonMoskowitz)
    return PiersonMoskowitzDensity(omega, hs_m, tp_s);
  return norm * JonswapShape(omega, hs_m, tp_s, def.gamma);
}

}  // namespace

double PiersonMoskowitzDensity(double omega, double hs_m, double tp_s) {
  if (omega <= 0.0) return 0.0;
  const double wp = 2.0 * kPi / tp_s;
  const double r4 = std::pow(wp / omega, 4);
  // ITTC/Bretschneider two-parameter form.
  return 5.0 / 16.0 * hs_m * hs_m * r4 / omega * std::exp(-1.25 * r4);
}

double JonswapDensity(double omega, double hs_m, double tp_s, double gamma) {
  // C(gamma) costs 4000 evaluations: remember the last one (per thread).
  thread_local double last_gamma = -1.0, last_norm = 0.0;
  if (gamma != last_gamma) {
    last_norm = JonswapNorm(gamma);
    last_gamma = gamma;
  }
  return last_norm * JonswapShape(omega, hs_m, tp_s, gamma);
}

std::vector<WaveComponent> DiscretiseSeaState(const SeaStateDef& def, double hs_m, double tp_s) {
  std::vector<WaveComponent> out;
  if (!(hs_m > 0.0) || def.components < 1) return out;
  const int n = def.components;
  const double wp = 2.0 * kPi / tp_s;
  const double norm = def.spectrum == Spectrum::kJonswap ? JonswapNorm(def.gamma) : 1.0;

  // Cumulative energy on a fine grid over the band: 4096 trapezoids resolve the
  // JONSWAP peak (width 0.07 wp) with ~115 steps, plenty for bin edges.
  constexpr int kGrid = 4096;
  const double w_lo = kBandLo * wp, w_hi = kBandHi * wp, dw = (w_hi - w_lo) / kGrid;
  std::vector<double> cum(kGrid + 1, 0.0), cum_w(kGrid + 1, 0.0);
  double f_prev = Density(def, w_lo, hs_m, tp_s, norm);
  for (int i = 1; i <= kGrid; ++i) {
    const double w = w_lo + dw * i;
    const double f = Density(def, w, hs_m, tp_s, norm);
    cum[i] = cum[i - 1] + 0.5 * (f + f_prev) * dw;
    cum_w[i] = cum_w[i - 1] + 0.5 * (f * w + f_prev * (w - dw)) * dw;  // first moment
    f_prev = f;
  }
  const double total = cum[kGrid];

  // Value of a cumulative array at energy level e, interpolated on the grid.
  auto at_level = [&](const std::vector<double>& c, double e) {
    auto it = std::lower_bound(cum.begin(), cum.end(), e);
    const int i = std::clamp(static_cast<int>(it - cum.begin()), 1, kGrid);
    const double span = cum[i] - cum[i - 1];
    const double f = span > 0.0 ? (e - cum[i - 1]) / span : 0.0;
    return c[i - 1] + f * (c[i] - c[i - 1]);
  };

  // Equal-energy bins: every component gets m0/N, so equal amplitudes, and the
  // bins crowd where the energy is (a stable choice: no component is tiny).
  std::mt19937_64 rng(def.seed);
  const double mean_from = DegToRad(def.from_deg);
  const double spread = DegToRad(def.spreading_deg);
  out.reserve(n);
  for (int b = 0; b < n; ++b) {
    const double e0 = total * b / n, e1 = total * (b + 1) / n;
    // Representative frequency: the bin's energy centroid m1/m0.
    const double omega = (at_level(cum_w, e1) - at_level(cum_w, e0)) / (e1 - e0);
    WaveComponent c;
    c.amplitude_m = std::sqrt(2.0 * (e1 - e0));  // energy A^2/2 per component
    c.omega = omega;
    c.wavenumber = omega * omega / kGravity_mps2;  // deep water omega^2 = g k
    // Seeded phase and direction; draw order (phase, then 4 for the spread) is fixed.
    c.phase_rad = 2.0 * kPi * Uniform01(rng);
    const double off = std::clamp(spread * Normalish(rng), -0.5 * kPi, 0.5 * kPi);
    const double from = mean_from + off;
    // Nautical FROM direction -> propagation unit vector (world x east, y north).
    c.dir_x = -std::sin(from);
    c.dir_y = -std::cos(from);
    c.q = 1.0;
    out.push_back(c);
  }
  return out;
}

}  // namespace cox::sea
