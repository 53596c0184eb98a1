// Gain and phase of the washout per axis against sinusoids, printed as a
// table (docs/motion.md quotes it) and checked against the continuous
// transfer functions and the high-pass limits (gain -> 1 fast, -> 0 slow).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "motion/washout.h"

namespace cox::motion {
namespace {

constexpr double kG = 9.80665;
using cd = std::complex<double>;

// Amplitude and phase of y against x = sin(w t) by least squares over whole periods.
cd Fit(const std::vector<double>& t, const std::vector<double>& y, double w) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double s = std::sin(w * t[i]), c = std::cos(w * t[i]);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y[i] * s;
    yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return {a, b};  // y ~ a sin + b cos = Im[(a + i b) e^{iwt}]
}

double PhaseDeg(cd h) { return std::arg(h) * 180.0 / M_PI; }

struct Response {
  cd platform;  // platform acceleration / input (translation), platform rate / input (rotation)
  cd felt;      // felt specific force / input (translation only)
};

// axis 0..2: specific force sinusoid of amplitude amp [m/s^2]; 3..5: angular rate [rad/s].
Response Measure(int axis, double freq_hz, double amp, double rate_hz) {
  Washout wo(WashoutParams{});
  WashoutState st;
  const double w = 2 * M_PI * freq_hz, dt = 1.0 / rate_hz, period = 1.0 / freq_hz;
  const double settle = std::max(20.0, 3 * period), measure = 4 * period;
  std::vector<double> ts, yp, yf;
  const int n = static_cast<int>(std::lround((settle + measure) * rate_hz));
  double prev_angle = 0;
  for (int k = 1; k <= n; ++k) {
    // Input held over the step ending at t: sample it mid-step so the fit
    // sees the ZOH's half-step delay as part of the input, not of the filter.
    const double t = k * dt, u = amp * std::sin(w * (t - 0.5 * dt));
    WashoutInput in;
    // Rotations are driven in the attitude convention: bow-up pitch and
    // bow-to-starboard yaw are negative body rates about y and z.
    if (axis < 3) {
      in.specific_force_mps2[axis] += u;
    } else {
      in.angular_velocity_radps[axis - 3] = axis == kRoll ? u : -u;
    }
    const WashoutOutput o = wo.Step(in, dt, st);
    const double angle = axis < 3 ? 0.0 : ToVector(o.pose)[axis];
    if (t > settle) {
      ts.push_back(t - 0.5 * dt);
      if (axis < 3) {
        yp.push_back(o.acceleration_mps2[axis]);
        yf.push_back(o.felt_specific_force_mps2[axis] - (axis == 2 ? kG : 0.0));
      } else {
        yp.push_back((angle - prev_angle) / dt);  // rate over the step, centred at t - dt/2
      }
    }
    prev_angle = angle;
  }
  Response r;
  r.platform = Fit(ts, yp, w) / amp;
  if (axis < 3) r.felt = Fit(ts, yf, w) / amp;
  return r;
}

cd TranslationalHp(double w) {
  const cd s(0, w);
  return s * s * s / ((s * s + 8.0 * s + 16.0) * (s + 1.0));  // zeta 1, wn 4, wb 1
}
cd TiltLowPass(double w) {
  const cd s(0, w);
  return 25.0 / (s * s + 10.0 * s + 25.0);  // zeta 1, wn 5
}
// Surge and sway: the high-pass acts on f minus the gravity share the tilt
// already renders (Reid & Nahon's a = R(beta) f + g), so the platform's own
// acceleration is HP (1 - LP) and the felt force adds the tilt's LP.
cd PlatformModel(int axis, double w) {
  return axis < 2 ? TranslationalHp(w) * (1.0 - TiltLowPass(w)) : TranslationalHp(w);
}
cd FeltModel(int axis, double w) {
  return axis < 2 ? PlatformModel(axis, w) + TiltLowPass(w) : TranslationalHp(w);
}
cd RotationalHp(double w) {
  const cd s(0, w);
  return s * s / (s * s + 2.0 * s + 1.0);  // zeta 1, wn 1
}

TEST(FrequencyResponse, GainAndPhasePerAxisMatchTheHighPassFilters) {
  const double freqs[] = {0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0};
  // Why 1 kHz: the measurement then resolves the filters, not the sampling.
  const double rate = 1000.0;
  std::printf(
      "\n  axis  f[Hz] | platform gain phase[deg] | model gain phase | felt gain phase | "
      "felt model\n");
  for (int axis = 0; axis < 6; ++axis) {
    // Small amplitudes keep the tilt below its 3 deg/s rate limit (linear range).
    const double amp = 0.05;
    for (double f : freqs) {
      const Response r = Measure(axis, f, amp, rate);
      const double w = 2 * M_PI * f;
      const cd h = axis < 3 ? PlatformModel(axis, w) : RotationalHp(w);
      std::printf("  %-5s %5.2f | %8.4f  %+8.1f   | %8.4f  %+8.1f   ", kAxisNames[axis], f,
                  std::abs(r.platform), PhaseDeg(r.platform), std::abs(h), PhaseDeg(h));
      if (axis < 3) {
        const cd hf = FeltModel(axis, w);
        std::printf("| %6.3f %+7.1f | %6.3f %+7.1f", std::abs(r.felt), PhaseDeg(r.felt),
                    std::abs(hf), PhaseDeg(hf));
        EXPECT_NEAR(std::abs(r.felt), std::abs(hf), 0.01 + 0.02 * std::abs(hf))
            << kAxisNames[axis] << " felt " << f << " Hz";
      }
      std::printf("\n");
      EXPECT_NEAR(std::abs(r.platform), std::abs(h), 0.01 + 0.02 * std::abs(h))
          << kAxisNames[axis] << " " << f << " Hz";
      if (std::abs(h) > 0.01) {
        EXPECT_NEAR(std::remainder(PhaseDeg(r.platform) - PhaseDeg(h), 360.0), 0.0, 3.0)
            << kAxisNames[axis] << " " << f << " Hz";
      }
      // High-pass sanity: passes fast motion, washes out slow motion.
      if (f >= 5.0) {
        EXPECT_GT(std::abs(r.platform), 0.9) << kAxisNames[axis];
      }
      if (f <= 0.02) {
        EXPECT_LT(std::abs(r.platform), 0.05) << kAxisNames[axis];
      }
      // Tilt coordination renders slow surge and sway through gravity; heave has none.
      if (f <= 0.05 && axis < 2) {
        EXPECT_GT(std::abs(r.felt), 0.9) << kAxisNames[axis];
      }
      if (f <= 0.05 && axis == 2) {
        EXPECT_LT(std::abs(r.felt), 0.05);
      }
    }
  }
}

}  // namespace
}  // namespace cox::motion
