// Camera placement and projection (the model the renderer's matrices follow).

#include "channel/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include "math/units.h"

namespace cox::channel {
namespace {

Scene OneBoat(double heading_deg) {
  Scene s;
  s.boats.push_back(LevelBoat(1, 100.0, 200.0, heading_deg, -0.3));
  return s;
}

TEST(Camera, HelmEyeIsTheHelmPointOfTheBoat) {
  CameraDef c;
  const Scene s = OneBoat(90.0);  // bow east: hull x = east, hull y (port) = north
  const CameraPose p = PlaceCamera(c, s);
  EXPECT_NEAR(p.eye_m.x(), 100.0 + c.helm_point_m.x(), 1e-9);
  EXPECT_NEAR(p.eye_m.y(), 200.0 + c.helm_point_m.y(), 1e-9);
  EXPECT_NEAR(p.eye_m.z(), -0.3 + c.helm_point_m.z(), 1e-9);
  EXPECT_NEAR(p.forward.x(), 1.0, 1e-9);
}

TEST(Camera, YawOffsetTurnsToStarboard) {
  CameraDef c;
  c.yaw_offset_deg = 90.0;
  const CameraPose p = PlaceCamera(c, OneBoat(0.0));  // bow north, starboard east
  EXPECT_NEAR(p.forward.x(), 1.0, 1e-9);
  EXPECT_NEAR(p.forward.y(), 0.0, 1e-9);
}

// The default screen: three 90 deg channels side by side cover 270 deg with
// no gap or overlap: the right edge of one is the left edge of the next.
TEST(Camera, DefaultScreenChannelsTile270Degrees) {
  const Scene s = OneBoat(0.0);
  for (int i = 0; i < 2; ++i) {
    const CameraDef a = DefaultScreenChannel(i, 1), b = DefaultScreenChannel(i + 1, 1);
    EXPECT_EQ(a.width_px, 1280);
    EXPECT_EQ(a.height_px, 1024);
    const CameraPose pa = PlaceCamera(a, s), pb = PlaceCamera(b, s);
    // A far point on the shared edge direction.
    const Eigen::Vector3d dir = (pa.forward + pa.right).normalized();
    const auto qa = Project(a, pa, pa.eye_m + 1000.0 * dir);
    const auto qb = Project(b, pb, pb.eye_m + 1000.0 * dir);
    ASSERT_TRUE(qa && qb);
    EXPECT_NEAR(qa->x(), 1280.0, 1e-6);
    EXPECT_NEAR(qb->x(), 0.0, 1e-6);
  }
}

TEST(Camera, SquarePixelsByDefault) {
  CameraDef c;  // 90 deg over 1280 x 1024
  EXPECT_NEAR(FovVDeg(c), 2.0 * std::atan(0.8) * 180.0 / cox::kPi, 1e-9);
  c.fov_v_deg = 60.0;
  EXPECT_DOUBLE_EQ(FovVDeg(c), 60.0);
}

TEST(Camera, ProjectsTheViewCentreToTheImageCentreAndRejectsPointsBehind) {
  CameraDef c;
  const Scene s = OneBoat(0.0);
  const CameraPose p = PlaceCamera(c, s);
  const auto q = Project(c, p, p.eye_m + 50.0 * p.forward);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->x(), 640.0, 1e-9);
  EXPECT_NEAR(q->y(), 512.0, 1e-9);
  EXPECT_FALSE(Project(c, p, p.eye_m - 5.0 * p.forward));
  // Above the view axis is up in the image (smaller y).
  EXPECT_LT(Project(c, p, p.eye_m + 50.0 * p.forward + p.up)->y(), 512.0);
}

TEST(Camera, TopDownHasNorthUpAndEastRight) {
  CameraDef c;
  c.mode = CameraMode::kTop;
  const Scene s = OneBoat(37.0);
  const CameraPose p = PlaceCamera(c, s);
  EXPECT_NEAR(p.forward.z(), -1.0, 1e-12);
  EXPECT_NEAR(p.right.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.up.y(), 1.0, 1e-12);
}

TEST(Camera, ChaseStaysBehindAndAboveWithALevelHorizon) {
  CameraDef c;
  c.mode = CameraMode::kChase;
  Scene s = OneBoat(0.0);
  s.boats[0].orientation = HullOrientation(0.0, 20.0, 0.0);  // heavily rolled
  const CameraPose p = PlaceCamera(c, s);
  EXPECT_LT(p.eye_m.y(), 200.0 - 5.0);
  EXPECT_GT(p.eye_m.z(), 3.0);
  EXPECT_NEAR(p.right.z(), 0.0, 1e-9);  // no roll
}

TEST(Camera, ParsesModeNames) {
  EXPECT_EQ(ParseCameraMode("helm"), CameraMode::kHelm);
  EXPECT_EQ(ParseCameraMode("chase"), CameraMode::kChase);
  EXPECT_EQ(ParseCameraMode("top"), CameraMode::kTop);
  EXPECT_THROW(ParseCameraMode("bridge"), std::invalid_argument);
}

}  // namespace
}  // namespace cox::channel
