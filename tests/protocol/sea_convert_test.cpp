// The sea crosses the wire losslessly, so clients regenerate the server's sea.
#include "wire/sea_convert.h"

#include <gtest/gtest.h>

namespace cox::wire {
namespace {

TEST(SeaConvert, ExplicitSwellAndSeaStateRoundTrip) {
  sea::SeaParams p;
  p.swell.push_back({1.5, 9.0, 250.0, 0.4, 0.3});
  p.swell.push_back({0.5, 4.0, 10.0, 0.0, -1.0});
  sea::SeaStateDef s;
  s.wmo_code = 4;
  s.hs_m = 2.0;
  s.tp_s = 7.5;
  s.spectrum = sea::Spectrum::kPiersonMoskowitz;
  s.gamma = 2.0;
  s.from_deg = 200;
  s.spreading_deg = 15;
  s.components = 32;
  s.seed = 99;
  s.steepness = 0.3;
  p.sea_state = s;
  p.current_east_mps = 0.4;
  p.current_north_mps = -0.2;

  SeaParams w;
  ToWire(p, &w);
  const std::string bytes = w.SerializeAsString();
  SeaParams w2;
  ASSERT_TRUE(w2.ParseFromString(bytes));
  const sea::SeaParams q = FromWire(w2);

  ASSERT_EQ(q.swell.size(), 2u);
  EXPECT_EQ(q.swell[0].height_m, 1.5);
  EXPECT_EQ(q.swell[0].period_s, 9.0);
  EXPECT_EQ(q.swell[0].from_deg, 250.0);
  EXPECT_EQ(q.swell[0].steepness, 0.4);
  EXPECT_EQ(q.swell[0].phase_rad, 0.3);
  EXPECT_EQ(q.swell[1].phase_rad, -1.0);
  ASSERT_TRUE(q.sea_state.has_value());
  EXPECT_EQ(q.sea_state->wmo_code, 4);
  EXPECT_EQ(q.sea_state->hs_m, 2.0);
  EXPECT_EQ(q.sea_state->tp_s, 7.5);
  EXPECT_EQ(q.sea_state->spectrum, sea::Spectrum::kPiersonMoskowitz);
  EXPECT_EQ(q.sea_state->gamma, 2.0);
  EXPECT_EQ(q.sea_state->from_deg, 200);
  EXPECT_EQ(q.sea_state->spreading_deg, 15);
  EXPECT_EQ(q.sea_state->components, 32);
  EXPECT_EQ(q.sea_state->seed, 99u);
  EXPECT_EQ(q.sea_state->steepness, 0.3);
  EXPECT_EQ(q.current_east_mps, 0.4);
  EXPECT_EQ(q.current_north_mps, -0.2);
}

TEST(SeaConvert, NoSeaStateStaysAbsent) {
  sea::SeaParams p;  // calm
  SeaParams w;
  ToWire(p, &w);
  EXPECT_FALSE(w.has_sea_state());
  EXPECT_FALSE(FromWire(w).sea_state.has_value());
  EXPECT_TRUE(FromWire(w).swell.empty());
}

TEST(SeaConvert, JonswapIsTheWireDefault) {
  sea::SeaStateDef s;
  s.spectrum = sea::Spectrum::kJonswap;
  SeaState w;
  ToWire(s, &w);
  EXPECT_EQ(FromWire(w).spectrum, sea::Spectrum::kJonswap);
}

}  // namespace
}  // namespace cox::wire
