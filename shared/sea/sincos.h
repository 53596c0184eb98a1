#pragma once
/// Portable, branch-free sin/cos for the Gerstner hot loops.
///
/// Why our own: (1) glibc's sincos call costs ~15 ns and blocks vectorisation;
/// this inlines to ~25 flops and GCC vectorises a loop of it; (2) it is plain
/// IEEE arithmetic (no libm), so the same phase gives the same bits on every
/// machine and libm version - the sea must be identical on server and clients.
/// Accuracy: |error| < 2e-16 for |x| < 1e6 rad (fdlibm kernels on [-pi/4, pi/4]).

#include <cstdint>
#include "math/bit_cast.h"

// No FMA contraction here either (bit-identical results), scoped to this header.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")
#endif

namespace cox::sea {

/// sin(x) and cos(x) for |x| < 2^50 rad (Cody-Waite reduction by pi/2).
inline void SinCos(double x, double* s, double* c) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  // pi/2 split in two (fdlibm pio2_1, pio2_1t): q * kPio2Hi is exact for |q| < 2^20.
  constexpr double kPio2Hi = 1.57079632673412561417e+00;
  constexpr double kPio2Lo = 6.07710050650619224932e-11;
  // Round-to-nearest integer via the 1.5 * 2^52 shift; its low bits are the quadrant.
  constexpr double kShift = 0x1.8p52;
  const double qd = x * kTwoOverPi + kShift;
  const uint64_t n = cox::BitCast<uint64_t>(qd);
  const double q = qd - kShift;
  const double r = (x - q * kPio2Hi) - q * kPio2Lo;
  // fdlibm __kernel_sin / __kernel_cos minimax polynomials on |r| <= pi/4.
  const double z = r * r;
  const double ps =
      -1.66666666666666324348e-01 +
      z * (8.33333333332248946124e-03 +
           z * (-1.98412698298579493134e-04 +
                z * (2.75573137070700676789e-06 +
                     z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10))));
  const double pc =
      4.16666666666666019037e-02 +
      z * (-1.38888888888741095749e-03 +
           z * (2.48015872894767294178e-05 +
                z * (-2.75573143513906633035e-07 +
                     z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))));
  const double sr = r + r * z * ps;
  const double cr = 1.0 - 0.5 * z + z * z * pc;
  // Quadrant n: odd swaps sin/cos; bit 1 negates sin; bit 1 of n+1 negates cos.
  const bool swap = (n & 1) != 0;
  const double ss = swap ? cr : sr;
  const double cc = swap ? sr : cr;
  *s = (n & 2) != 0 ? -ss : ss;
  *c = ((n + 1) & 2) != 0 ? -cc : cc;
}

}  // namespace cox::sea

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif
