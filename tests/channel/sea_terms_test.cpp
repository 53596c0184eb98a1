// Packing the sea for the shader: a calm sea packs nothing, a sea with more
// components than the shader holds keeps the largest. (What the shader makes
// of the packed waves is tests/channel/sea_shader_test.cpp, on the GLSL itself.)

#include "channel/sea_terms.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cox::channel {
namespace {

TEST(SeaTerms, CalmSeaPacksNothing) {
  const PackedWaves w = PackWaves(sea::Sea(), 10.0, {0, 0});
  EXPECT_TRUE(w.a.empty());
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

}  // namespace
}  // namespace cox::channel
