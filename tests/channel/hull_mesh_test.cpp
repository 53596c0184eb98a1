// Boat meshes from voxel hulls, and the scene helpers (corridor, poses, JSON).

#include "channel/hull_mesh.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "channel/scene.h"
#include "channel_test_util.h"

namespace cox::channel {
namespace {

double QuadArea(const Mesh& m, size_t q) {
  const auto p = [&](int k) {
    const float* v = m.vertices[m.indices[6 * q] + static_cast<uint32_t>(k)].position;
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  return (p(1) - p(0)).cross(p(3) - p(0)).norm();
}

// Merging changes the number of quads, never the surface: the merged area is
// the exposed face count times the face area, in far fewer quads.
TEST(HullMesh, MergedQuadsCoverExactlyTheExposedFaces) {
  const hull::VoxelHull h = testing::DefaultHull();
  const Mesh m = BuildHullMesh(h);
  double area = 0.0;
  for (size_t q = 0; q < m.QuadCount(); ++q) area += QuadArea(m, q);
  const double face = h.cube_size_m * h.cube_size_m;
  EXPECT_NEAR(area, h.ExposedFaceCount() * face, 1e-3 * h.ExposedFaceCount() * face);
  EXPECT_LT(m.QuadCount() * 4, static_cast<size_t>(h.ExposedFaceCount()));
}

TEST(HullMesh, TubesAndRigidHullKeepTheirMaterials) {
  const Mesh m = BuildHullMesh(testing::DefaultHull());
  int tube = 0, rigid = 0;
  for (const MeshVertex& v : m.vertices) {
    (v.material == static_cast<float>(MeshMaterial::kTube) ? tube : rigid)++;
  }
  EXPECT_GT(tube, 0);
  EXPECT_GT(rigid, 0);
}

TEST(HullMesh, SingleCubeIsSixQuads) {
  hull::VoxelHull h;
  h.cubes.push_back({});
  const Mesh m = BuildHullMesh(h);
  EXPECT_EQ(m.QuadCount(), 6u);
}

// Seed 000 §4.2: two lines of 20 buoys, 20 m apart, 30 m between buoys.
TEST(Scene, CorridorIsTheSeedCourse) {
  CorridorDef d;
  d.x_m = 10.0;
  d.y_m = 50.0;
  d.heading_deg = 0.0;
  const std::vector<Buoy> b = CorridorSceneBuoys(d);
  ASSERT_EQ(b.size(), 40u);
  EXPECT_EQ(b[0].side, BuoySide::kPort);
  EXPECT_EQ(b[20].side, BuoySide::kStarboard);
  EXPECT_NEAR(b[0].position_m.x(), 0.0, 1e-9);  // port = west of a northbound corridor
  EXPECT_NEAR(b[20].position_m.x(), 20.0, 1e-9);
  EXPECT_NEAR((b[1].position_m - b[0].position_m).norm(), 30.0, 1e-9);
  EXPECT_NEAR(b[19].position_m.y(), 50.0 + 19 * 30.0, 1e-9);
}

TEST(Scene, HullOrientationFollowsTheConventions) {
  // Heading 90: bow east. Pitch > 0: bow up. Roll > 0: starboard down.
  const Eigen::Vector3d bow = HullOrientation(90, 0, 0) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(bow.x(), 1.0, 1e-12);
  EXPECT_GT((HullOrientation(0, 0, 10) * Eigen::Vector3d::UnitX()).z(), 0.1);
  EXPECT_LT((HullOrientation(0, 10, 0) * -Eigen::Vector3d::UnitY()).z(), -0.1);
}

TEST(Scene, ParsesASceneFileAndNamesBadFields) {
  const auto j = nlohmann::json::parse(R"({"sim_time_s": 3, "boats": [{"id": 7, "x_m": 5}],
      "traffic": [{"length_m": 80}], "corridor": {"buoys_per_line": 3}})");
  const Scene s = ParseScene(j, "t.json");
  EXPECT_DOUBLE_EQ(s.sim_time_s, 3.0);
  ASSERT_EQ(s.boats.size(), 1u);
  EXPECT_EQ(s.boats[0].id, 7u);
  EXPECT_EQ(s.traffic[0].length_m, 80.0);
  EXPECT_EQ(s.buoys.size(), 6u);
  try {
    ParseScene(nlohmann::json::parse(R"({"boats": [{"x_m": "far"}]})"), "t.json");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t.json.boats[0].x_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cox::channel
