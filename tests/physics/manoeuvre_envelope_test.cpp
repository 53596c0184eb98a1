// SPEC §1 manoeuvre envelopes for the default boat on calm water, at 120,
// 240 and 1000 Hz, and the top speed's robustness to the cube size.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>

#include "physics/manoeuvre.h"

namespace cox::physics {
namespace {

ManoeuvreResult RunNamed(const std::string& name, double rate_hz, double cube = 0.0) {
  ManoeuvreOptions opt;
  opt.rate_hz = rate_hz;
  opt.cube_size_m = cube;
  ManoeuvreResult r = RunManoeuvre(name, opt);
  for (const auto& [k, v] : r.figures) std::printf("  %s @%g Hz: %s = %.3f\n", name.c_str(), rate_hz, k.c_str(), v);
  return r;
}

class EnvelopeAtRate : public ::testing::TestWithParam<double> {};

TEST_P(EnvelopeAtRate, FloatsUprightAtSensibleDraftAndSettles) {
  const auto r = RunNamed("float", GetParam());
  EXPECT_LT(r.figures.at("roll_deg"), 2.0);
  EXPECT_LT(r.figures.at("pitch_deg"), 2.0);
  EXPECT_GT(r.figures.at("draft_m"), 0.15);
  EXPECT_LT(r.figures.at("draft_m"), 0.6);
  EXPECT_LT(r.figures.at("heave_range_m"), 0.01) << "heave has not settled";
}

TEST_P(EnvelopeAtRate, FullThrottleReaches25KnotsIn4To15sAndTopsOutAt28To45) {
  const auto r = RunNamed("accel", GetParam());
  EXPECT_GE(r.figures.at("time_to_25kn_s"), 4.0);
  EXPECT_LE(r.figures.at("time_to_25kn_s"), 15.0);
  EXPECT_GE(r.figures.at("top_speed_kn"), 28.0);
  EXPECT_LE(r.figures.at("top_speed_kn"), 45.0);
}

TEST_P(EnvelopeAtRate, AThrottleHolds20KnotsFor60sWithoutDrifting) {
  const auto r = RunNamed("cruise", GetParam());
  EXPECT_GE(r.figures.at("min_speed_kn"), 19.5);
  EXPECT_LE(r.figures.at("max_speed_kn"), 20.5);
  EXPECT_LT(r.figures.at("heading_drift_deg"), 2.0);
}

TEST_P(EnvelopeAtRate, ThrottleCutFrom25KnotsSlowsBelow3KnotsIn5To25s) {
  const auto r = RunNamed("brake", GetParam());
  EXPECT_GE(r.figures.at("time_to_3kn_s"), 5.0);
  EXPECT_LE(r.figures.at("time_to_3kn_s"), 25.0);
}

TEST_P(EnvelopeAtRate, FullRudderAt15KnotsTurns360In6To30sWithin10To60m) {
  const auto r = RunNamed("turn", GetParam());
  EXPECT_GE(r.figures.at("time_360_s"), 6.0);
  EXPECT_LE(r.figures.at("time_360_s"), 30.0);
  EXPECT_GE(r.figures.at("diameter_m"), 10.0);
  EXPECT_LE(r.figures.at("diameter_m"), 60.0);
}

TEST_P(EnvelopeAtRate, HeavesWithALongOneMetreSwell) {
  const auto r = RunNamed("swell", GetParam());
  EXPECT_GE(r.figures.at("heave_amplitude_ratio"), 0.6);
  EXPECT_LE(r.figures.at("heave_amplitude_ratio"), 1.2);
}

INSTANTIATE_TEST_SUITE_P(Rates, EnvelopeAtRate, ::testing::Values(120.0, 240.0, 1000.0),
                         [](const auto& param_info) { return std::to_string(static_cast<int>(param_info.param)) + "Hz"; });

class CubeSize : public ::testing::TestWithParam<double> {};

TEST_P(CubeSize, TopSpeedStaysWithin15PercentWhenTheCubeSizeChanges20Percent) {
  const double base = RunNamed("accel", 240.0, 0.1).figures.at("top_speed_kn");
  const double other = RunNamed("accel", 240.0, GetParam()).figures.at("top_speed_kn");
  EXPECT_NEAR(other / base, 1.0, 0.15) << "top speed " << other << " kn at cube " << GetParam()
                                       << " m vs " << base << " kn at 0.1 m";
}

INSTANTIATE_TEST_SUITE_P(PlusMinus20, CubeSize, ::testing::Values(0.08, 0.12),
                         [](const auto& param_info) { return param_info.param < 0.1 ? std::string("Minus20") : std::string("Plus20"); });

}  // namespace
}  // namespace cox::physics
