// The sea shader's packed waves give the server's surface (gerstner.cpp).

#include "channel/sea_terms.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cox::channel {
namespace {

sea::Sea TestSea() {
  sea::SeaParams p;
  p.swell.push_back({1.5, 9.0, 250.0, 0.6, 0.3});
  sea::SeaStateDef d;
  d.wmo_code = 4;
  d.components = 16;
  d.seed = 11;
  p.sea_state = d;
  return sea::Sea(p);
}

// Far from the world origin and an hour into the run the float shader still
// lands within 2 mm of the double-precision surface: the origin phases are
// folded in double on the CPU.
TEST(SeaTerms, ShaderDisplacementMatchesTheServersSea) {
  const sea::Sea s = TestSea();
  const Eigen::Vector2d origin(1234.5, -3456.25);
  const double t = 3600.0 + 0.37;
  const PackedWaves w = PackWaves(s, t, origin);
  ASSERT_EQ(w.a.size(), s.components().size());
  for (double dx : {-30.0, -2.5, 0.0, 4.0, 55.0}) {
    for (double dy : {-40.0, 0.0, 7.5, 25.0}) {
      const Eigen::Vector3d exact = s.Displace(origin.x() + dx, origin.y() + dy, t);
      const Eigen::Vector3f p = ShaderDisplace(w, Eigen::Vector2f(dx, dy));
      EXPECT_NEAR(p.x() + origin.x(), exact.x(), 2e-3);
      EXPECT_NEAR(p.y() + origin.y(), exact.y(), 2e-3);
      EXPECT_NEAR(p.z(), exact.z(), 2e-3);
    }
  }
}

TEST(SeaTerms, CalmSeaPacksNothing) {
  const PackedWaves w = PackWaves(sea::Sea(), 10.0, {0, 0});
  EXPECT_TRUE(w.a.empty());
  EXPECT_EQ(ShaderDisplace(w, {3, 4}), Eigen::Vector3f(3, 4, 0));
}

TEST(SeaTerms, MoreWavesThanTheShaderHoldsKeepsTheLargest) {
  sea::SeaParams p;
  for (int i = 0; i < kMaxShaderWaves + 6; ++i) {
    p.swell.push_back({0.1 + 0.01 * i, 6.0 + 0.05 * i, std::fmod(10.0 * i, 360.0), 0.1, 0.0});
  }
  const sea::Sea s(p);
  const PackedWaves w = PackWaves(s, 0.0, {0, 0});
  EXPECT_EQ(static_cast<int>(w.a.size()), kMaxShaderWaves);
  EXPECT_EQ(w.dropped, 6);
  for (const auto& a : w.a) EXPECT_GE(a.w(), 0.5f * (0.1f + 0.01f * 6) - 1e-6f);
}

// Level of detail: a grid carries a wave fully down to 4 spacings per
// wavelength and not at all at 2 (Nyquist).
TEST(SeaTerms, LodWeightFadesShortWavesOnCoarseGrids) {
  const float k = 6.2831853f / 10.0f;  // 10 m wavelength
  EXPECT_FLOAT_EQ(LodWeight(k, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(LodWeight(k, 2.5f), 1.0f);
  EXPECT_NEAR(LodWeight(k, 3.75f), 0.5f, 1e-5);
  EXPECT_FLOAT_EQ(LodWeight(k, 5.0f), 0.0f);
}

}  // namespace
}  // namespace cox::channel
