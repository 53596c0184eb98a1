#pragma once
/// Wave spectra and their discretisation into Gerstner components.
///
/// Pierson-Moskowitz in its two-parameter (Hs, Tp) form and JONSWAP
/// (gamma, sigma 0.07 below / 0.09 above the peak), both as one-sided
/// spectral densities S(omega) in m^2 s/rad with m0 = integral S = Hs^2/16.
/// The discretisation is equal-energy bins over [0.5, 3] omega_p, one
/// component per bin at the bin's energy centroid, with seeded phases and
/// directions from a portable PRNG (docs/sea.md).

#include <cstdint>
#include <random>
#include <vector>

#include "sea/sea_params.h"

namespace cox::sea {

struct WaveComponent;

/// Pierson-Moskowitz (ITTC two-parameter) density, m^2 s/rad:
///   S(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4),  wp = 2 pi/Tp.
double PiersonMoskowitzDensity(double omega, double hs_m, double tp_s);

/// JONSWAP density, m^2 s/rad: C(gamma) S_PM(w) gamma^r,
///   r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma = 0.07 (w <= wp) / 0.09 (w > wp),
/// with C(gamma) computed numerically so that m0 = Hs^2/16 (the usual
/// 1 - 0.287 ln(gamma) fit is 1-2% off).
double JonswapDensity(double omega, double hs_m, double tp_s, double gamma);

/// Frequency band discretised, as multiples of omega_p. Below 0.5 the PM
/// energy is ~1e-9 of m0; above 3 it is 1.5% (so Hs from the components is
/// ~0.8% low, which we accept rather than spend components on the tail).
inline constexpr double kBandLo = 0.5;
inline constexpr double kBandHi = 3.0;

/// Portable uniform double in [0, 1) from the top 53 bits of a mt19937_64
/// draw. mt19937_64's output sequence is fixed by the C++ standard;
/// std::uniform_real_distribution's is not, so we never use it.
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Approximately standard-normal deviate (Irwin-Hall: sum of 4 uniforms,
/// centred and scaled to unit variance). Pure arithmetic, so bit-identical on
/// every machine, and bounded to +-3.46, which keeps spread waves from
/// running backwards.
inline double Normalish(std::mt19937_64& rng) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += Uniform01(rng);
  return (s - 2.0) * 1.7320508075688772;  // sqrt(3): variance of the sum is 4/12
}

/// Discretises a sea state of height hs_m and peak period tp_s into
/// def.components Gerstner waves (amplitude, wavenumber, omega, direction,
/// phase; q set to 1, the caller applies the steepness budget). Empty if hs_m <= 0.
std::vector<WaveComponent> DiscretiseSeaState(const SeaStateDef& def, double hs_m, double tp_s);

}  // namespace cox::sea
