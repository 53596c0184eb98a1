// Scenes from the State stream: the sea regenerated from the wire parameters
// (the server's own sea), poses and traffic carried over.

#include "channel/scene_wire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "wire/sea_convert.h"

namespace cox::channel {
namespace {

wire::State StateWithSwell(double height_m) {
  sea::SeaParams p;
  p.swell.push_back({height_m, 7.0, 90.0, 0.4, 0.2});
  wire::State st;
  st.set_tick(5);
  st.set_sim_time_s(12.25);
  wire::ToWire(p, st.mutable_environment()->mutable_sea());
  wire::BoatState* b = st.add_boats();
  b->set_id(3);
  b->mutable_position_m()->set_x(10);
  b->mutable_position_m()->set_y(-4);
  b->mutable_position_m()->set_z(-0.35);
  const Eigen::Quaterniond q = HullOrientation(45, 3, -2);
  b->mutable_orientation()->set_w(q.w());
  b->mutable_orientation()->set_x(q.x());
  b->mutable_orientation()->set_y(q.y());
  b->mutable_orientation()->set_z(q.z());
  wire::TrafficState* t = st.add_traffic();
  t->set_id(9);
  t->mutable_pose()->set_x_m(100);
  t->mutable_pose()->set_heading_deg(270);
  return st;
}

TEST(SceneWire, DrawsBuoysWhereThePhysicsSaysTheyFloat) {
  SeaCache cache;
  wire::State st = StateWithSwell(1.0);
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  wire::BuoyPose* bp = st.add_buoys();
  bp->set_index(1);
  bp->mutable_position_m()->set_x(11.5);
  bp->mutable_position_m()->set_y(-2.0);
  bp->mutable_position_m()->set_z(-0.4);
  bp->mutable_orientation()->set_w(tilt.w());
  bp->mutable_orientation()->set_x(tilt.x());
  bp->mutable_orientation()->set_y(tilt.y());
  bp->mutable_orientation()->set_z(tilt.z());
  st.add_buoys()->set_index(99);  // beyond the course: ignored
  std::vector<Buoy> chart(2);
  chart[1].position_m = {10.0, -2.0};
  const Scene s = SceneFromState(st, &cache, chart);
  ASSERT_EQ(s.buoys.size(), 2u);
  EXPECT_FALSE(s.buoys[0].live) << "no pose sent: drawn on the chart";
  ASSERT_TRUE(s.buoys[1].live);
  EXPECT_EQ(s.buoys[1].foot_m, Eigen::Vector3d(11.5, -2.0, -0.4));
  EXPECT_TRUE(s.buoys[1].orientation.isApprox(tilt, 1e-12));
  EXPECT_EQ(s.buoys[1].position_m, Eigen::Vector2d(10.0, -2.0)) << "the chart stays";
  // Halfway between two frames: halfway between the poses.
  Scene a = s;
  a.buoys[1].foot_m = {9.5, -2.0, -0.4};
  a.buoys[1].orientation.setIdentity();
  const Scene m = InterpolateScene(a, s, 0.5);
  EXPECT_NEAR(m.buoys[1].foot_m.x(), 10.5, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(m.buoys[1].orientation).angle(), 0.1, 1e-9);
}

TEST(SceneWire, RegeneratesTheServersSeaAndRebuildsOnlyOnChange) {
  SeaCache cache;
  const wire::State st = StateWithSwell(1.2);
  const Scene a = SceneFromState(st, &cache, {});
  const Scene b = SceneFromState(st, &cache, {});
  EXPECT_EQ(cache.rebuilds(), 1);
  EXPECT_EQ(a.sea.get(), b.sea.get());
  // The same surface the server computes from the parameters it put on the
  // wire (not from FromWire again, which would compare the decoder with itself).
  sea::SeaParams sent;
  sent.swell.push_back({1.2, 7.0, 90.0, 0.4, 0.2});
  const sea::Sea server(sent);
  for (const auto& [x, y] : {std::pair{3.0, 4.0}, std::pair{-20.0, 7.5}, std::pair{55.0, -31.0}}) {
    EXPECT_EQ(a.sea->Height(x, y, 12.25), server.Height(x, y, 12.25)) << x << ", " << y;
  }
  EXPECT_GT(std::fabs(server.Height(3, 4, 12.25)), 1e-3) << "a flat sea would match any decoder";
  // New parameters: a new sea.
  const Scene c = SceneFromState(StateWithSwell(2.0), &cache, {});
  EXPECT_EQ(cache.rebuilds(), 2);
  EXPECT_NE(c.sea->Height(3, 4, 12.25), a.sea->Height(3, 4, 12.25));
}

TEST(SceneWire, CarriesTimePosesTrafficAndBuoys) {
  SeaCache cache;
  const Scene s = SceneFromState(StateWithSwell(1.0), &cache, CorridorSceneBuoys({}));
  EXPECT_DOUBLE_EQ(s.sim_time_s, 12.25);
  ASSERT_NE(s.FindBoat(3), nullptr);
  EXPECT_EQ(s.FindBoat(3)->position_m, Eigen::Vector3d(10, -4, -0.35));
  EXPECT_TRUE(s.FindBoat(3)->orientation.isApprox(HullOrientation(45, 3, -2), 1e-12));
  ASSERT_EQ(s.traffic.size(), 1u);
  EXPECT_EQ(s.traffic[0].length_m, 60.0);  // unset on the wire: the server's default
  EXPECT_EQ(s.traffic[0].heading_deg, 270.0);
  EXPECT_EQ(s.buoys.size(), 40u);
}

TEST(SceneWire, AnUnsetOrientationFallsBackToHeadingRollPitch) {
  wire::State st;
  wire::BoatState* b = st.add_boats();
  b->set_id(1);
  b->set_heading_deg(90);
  SeaCache cache;
  const Scene s = SceneFromState(st, &cache, {});
  const Eigen::Vector3d bow = s.boats[0].orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(bow.x(), 1.0, 1e-12);
}

TEST(SceneWire, InterpolatesPosesBetweenTwoReplayedStates) {
  Scene a, b;
  a.sim_time_s = 10.0;
  b.sim_time_s = 10.1;
  a.boats = {LevelBoat(1, 0, 0, 350), LevelBoat(2, 5, 5, 0)};
  b.boats = {LevelBoat(1, 2, 4, 10), LevelBoat(3, 9, 9, 0)};
  a.traffic = {{7, 100, 0, 355, 60, 12, 15}};
  b.traffic = {{7, 101, 2, 5, 60, 12, 15}};
  const Scene m = InterpolateScene(a, b, 0.5);
  EXPECT_DOUBLE_EQ(m.sim_time_s, 10.05);
  ASSERT_EQ(m.boats.size(), 2u);  // b's boats
  EXPECT_TRUE(m.FindBoat(1)->position_m.isApprox(Eigen::Vector3d(1, 2, -0.3), 1e-12));
  // 350 -> 10 deg turns the short way, through north.
  EXPECT_LT(m.FindBoat(1)->orientation.angularDistance(HullOrientation(0, 0, 0)), 1e-9);
  EXPECT_EQ(m.FindBoat(3)->position_m, b.FindBoat(3)->position_m);  // only in b
  EXPECT_DOUBLE_EQ(m.traffic[0].x_m, 100.5);
  EXPECT_DOUBLE_EQ(m.traffic[0].y_m, 1.0);
  EXPECT_NEAR(m.traffic[0].heading_deg, 0.0, 1e-9);
  // The ends are the States themselves.
  EXPECT_TRUE(InterpolateScene(a, b, 0.0).FindBoat(1)->position_m.isApprox(a.FindBoat(1)->position_m));
  EXPECT_LT(InterpolateScene(a, b, 1.0).FindBoat(1)->orientation.angularDistance(b.FindBoat(1)->orientation), 1e-9);
}

}  // namespace
}  // namespace cox::channel
