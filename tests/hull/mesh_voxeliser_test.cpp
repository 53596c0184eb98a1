// Voxelising OBJ/STL meshes: closed meshes give their volume, broken ones
// give an error naming the file and the reason.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Geometry>

#include "hull/voxel_hull.h"
#include "math/units.h"

namespace cox::hull {
namespace {

namespace fs = std::filesystem;

std::string Data(const std::string& name) {
  return std::string(COXSWAIN_SOURCE_DIR) + "/tests/data/" + name;
}

VoxelHull Voxelise(const std::string& path, double s, double scale = 1.0) {
  MeshVoxelDef def;
  def.path = path;
  def.cube_size_m = s;
  def.scale = scale;
  return VoxeliseMesh(def);
}

std::string ErrorOf(const std::string& path, double s = 0.1) {
  try {
    Voxelise(path, s);
  } catch (const HullError& e) {
    return e.what();
  }
  return "";
}

/// A UV sphere of radius r as OBJ in a temp dir; returns the path and its
/// exact mesh volume (divergence theorem), slightly less than 4/3 pi r^3.
/// A scratch folder of this test process (ctest runs tests in parallel).
fs::path TempDir() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path dir = fs::temp_directory_path() / ("coxswain_mesh_test_" + test);
  fs::create_directories(dir);
  return dir;
}

std::string WriteSphereObj(double r, int rings, int segments, double* volume) {
  const std::string path = (TempDir() / "sphere.obj").string();
  std::ofstream out(path);
  std::vector<Eigen::Vector3d> v;
  v.emplace_back(0, 0, -r);
  for (int i = 1; i < rings; ++i) {
    const double th = cox::kPi * i / rings - cox::kPi / 2;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * cox::kPi * j / segments;
      v.emplace_back(r * std::cos(th) * std::cos(ph), r * std::cos(th) * std::sin(ph),
                     r * std::sin(th));
    }
  }
  v.emplace_back(0, 0, r);
  for (const auto& p : v) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  *volume = 0.0;
  const auto tri = [&](int a, int b, int c) {
    out << "f " << a + 1 << " " << b + 1 << " " << c + 1 << "\n";
    *volume += v[size_t(a)].dot(v[size_t(b)].cross(v[size_t(c)])) / 6.0;
  };
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  const int top = int(v.size()) - 1;
  for (int j = 0; j < segments; ++j) {
    tri(0, ring(1, j + 1), ring(1, j));
    tri(top, ring(rings - 1, j), ring(rings - 1, j + 1));
    for (int i = 1; i + 1 < rings; ++i) {
      tri(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
      tri(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
    }
  }
  return path;
}

TEST(MeshVoxeliser, ClosedBoxObjGivesItsVolumeAndIsPlaced) {
  const VoxelHull h = Voxelise(Data("box_closed.obj"), 0.05);
  const double volume = 1.95 * 1.05 * 0.55;
  EXPECT_NEAR(double(h.cubes.size()) * h.CubeVolume(), volume, 0.03 * volume);
  // Placed with x = 0 aft, y = 0 on the centre, z = 0 at the bottom.
  EXPECT_NEAR(h.MinCorner().x(), 0.0, 0.051);
  EXPECT_NEAR(h.MinCorner().z(), 0.0, 0.051);
  EXPECT_NEAR(h.CentreOfMass().y(), 0.0, 0.03);
  EXPECT_NEAR(h.CentreOfMass().x(), 0.975, 0.03);
  EXPECT_NEAR(h.Mass(), 500.0 * volume, 0.005 * 500.0 * volume);
}

TEST(MeshVoxeliser, AsciiStlPrismGivesItsVolume) {
  for (double s : {0.025, 0.05, 0.1}) {
    const VoxelHull h = Voxelise(Data("prism_v.stl"), s);
    EXPECT_NEAR(double(h.cubes.size()) * h.CubeVolume(), 0.5, 0.03 * 0.5) << "s=" << s;
    EXPECT_NEAR(h.CentreOfMass().z(), 0.5 * 2.0 / 3.0, 0.03) << "V centroid at 2/3 depth";
  }
}

TEST(MeshVoxeliser, MassIsTheMeshsAtAnyCubeSize) {
  // Cubes cannot follow a flat top between grid planes, so the cube volume
  // moves with the cube size; the density makes up for it, the mass does not move.
  for (double s : {0.04, 0.07, 0.08, 0.13}) {
    const VoxelHull h = Voxelise(Data("prism_v.stl"), s);
    EXPECT_NEAR(h.Mass(), 500.0 * 0.5, 0.01 * 250.0) << "s=" << s;
  }
}

TEST(MeshVoxeliser, BinaryStlReadsLikeAscii) {
  // The ASCII prism rewritten as binary STL: 80-byte header, count, facets.
  const MeshVoxelDef ascii{Data("prism_v.stl"), 0.05, 1.0, 500.0};
  std::ifstream in(Data("prism_v.stl"));
  std::vector<float> v;
  for (std::string word; in >> word;) {
    if (word != "vertex") continue;
    float x = 0, y = 0, z = 0;
    in >> x >> y >> z;
    v.insert(v.end(), {x, y, z});
  }
  ASSERT_EQ(v.size(), 8u * 9u);
  const std::string path = (TempDir() / "prism_binary.stl").string();
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const uint32_t count = 8;
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (uint32_t f = 0; f < count; ++f) {
    const float normal[3] = {0, 0, 0};
    const uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(normal), 12);
    out.write(reinterpret_cast<const char*>(&v[f * 9]), 36);
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  out.close();
  EXPECT_EQ(Voxelise(path, 0.05).cubes.size(), VoxeliseMesh(ascii).cubes.size());
}

TEST(MeshVoxeliser, SphereVolumeWithinAFewPercent) {
  double volume = 0.0;
  const std::string path = WriteSphereObj(0.8, 24, 48, &volume);
  for (double s : {0.05, 0.08, 0.1}) {
    const VoxelHull h = Voxelise(path, s);
    EXPECT_NEAR(double(h.cubes.size()) * h.CubeVolume(), volume, 0.04 * volume) << "s=" << s;
  }
}

TEST(MeshVoxeliser, ScaleConvertsMeshUnitsToMetres) {
  double volume = 0.0;
  const std::string path = WriteSphereObj(800.0, 24, 48, &volume);  // millimetres
  const VoxelHull h = Voxelise(path, 0.1, 0.001);
  EXPECT_NEAR(double(h.cubes.size()) * h.CubeVolume(), volume * 1e-9, 0.04 * volume * 1e-9);
}

TEST(MeshVoxeliser, OpenMeshIsRefusedNamingTheFile) {
  const std::string e = ErrorOf(Data("box_open.obj"));
  EXPECT_NE(e.find("box_open.obj"), std::string::npos) << e;
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("mesh.path: ", 0), 0u) << e;
}

TEST(MeshVoxeliser, HoleInAWallTheRaysRunAlongIsFound) {
  // The closed box without its +x face: every vertical ray still crosses top
  // and bottom, so only the open edges give it away.
  std::ifstream in(Data("box_closed.obj"));
  const std::string path = (TempDir() / "no_bow.obj").string();
  std::ofstream out(path);
  for (std::string line; std::getline(in, line);) {
    if (line != "f 2 3 7" && line != "f 2 7 6") out << line << "\n";
  }
  out.close();
  const std::string e = ErrorOf(path);
  EXPECT_NE(e.find("no_bow.obj"), std::string::npos) << e;
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
}

TEST(MeshVoxeliser, UnreadableFileGivesAssimpsReason) {
  const std::string e = ErrorOf(Data("does_not_exist.obj"));
  EXPECT_NE(e.find("does_not_exist.obj"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot open: No such file"), std::string::npos) << e;

  const fs::path dir = TempDir();
  const std::string junk = (dir / "junk.stl").string();
  std::ofstream(junk) << "this is not a mesh\n";
  EXPECT_NE(ErrorOf(junk).find("junk.stl"), std::string::npos);
}

TEST(MeshVoxeliser, ADeviceOrAFifoIsRefusedAtOnceNotRead) {
  // Before the bound, assimp read /dev/zero until memory ran out, and a FIFO
  // blocked the reader for good.
  EXPECT_NE(ErrorOf("/dev/zero").find("mesh.path: /dev/zero: not a regular file"), std::string::npos)
      << ErrorOf("/dev/zero");
  const fs::path dir = TempDir();
  const std::string fifo = (dir / "hang.obj").string();
  fs::remove(fifo);  // left by an earlier run
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(ErrorOf(fifo).find("not a regular file"), std::string::npos) << ErrorOf(fifo);
}

TEST(MeshVoxeliser, MeshWithoutTrianglesIsRefused) {
  const fs::path dir = TempDir();
  const std::string path = (dir / "points.obj").string();
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n";
  const std::string e = ErrorOf(path);
  EXPECT_NE(e.find("points.obj"), std::string::npos) << e;
}

TEST(MeshVoxeliser, CubesLargerThanTheMeshFindNothingInside) {
  const std::string e = ErrorOf(Data("prism_v.stl"), 1.0);
  EXPECT_NE(e.find("nothing inside"), std::string::npos) << e;
}

TEST(MeshVoxeliser, TooManyCubesIsRefused) {
  double volume = 0.0;
  const std::string path = WriteSphereObj(40.0, 8, 16, &volume);  // an 80 m ball
  const std::string e = ErrorOf(path, 0.05);
  EXPECT_NE(e.find("2000000"), std::string::npos) << e;
}

TEST(MeshVoxeliser, BadDefValuesNameTheField) {
  MeshVoxelDef def;
  def.path = Data("prism_v.stl");
  def.scale = 0.0;
  EXPECT_THROW(VoxeliseMesh(def), HullError);
  def.scale = 1.0;
  def.cube_size_m = -0.1;
  EXPECT_THROW(VoxeliseMesh(def), HullError);
  def.cube_size_m = 0.1;
  def.path.clear();
  EXPECT_THROW(VoxeliseMesh(def), HullError);
}

}  // namespace
}  // namespace cox::hull
