// A boat type's hull on the wire: the voxel runs give back the same cubes
// (cells, materials, mass, exposed faces), the outline spans the hull, and a
// bad BoatHull is refused naming the type and what is wrong.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "hull/voxel_hull.h"
#include "wire/hull_convert.h"

namespace cox::wire {
namespace {

TEST(HullWire, TheRunsGiveBackTheSameCubesAndTheOutlineSpansTheHull) {
  const hull::VoxelHull rib = hull::MakeRib(hull::RibDef{});
  BoatHull w;
  ToWire("brio", rib, &w);
  EXPECT_EQ(w.boat_type(), "brio");
  EXPECT_EQ(w.runs_size() % 5, 0);
  EXPECT_LT(w.runs_size() / 5, static_cast<int>(rib.cubes.size()) / 5);  // runs, not cubes
  EXPECT_LT(w.ByteSizeLong(), 4096u);
  const hull::VoxelHull back = FromWire(w);
  ASSERT_EQ(back.cubes.size(), rib.cubes.size());
  std::set<std::tuple<int, int, int, int>> a, b;
  for (const auto& c : rib.cubes) a.emplace(c.ix, c.iy, c.iz, static_cast<int>(c.material));
  for (const auto& c : back.cubes) b.emplace(c.ix, c.iy, c.iz, static_cast<int>(c.material));
  EXPECT_EQ(a, b);
  EXPECT_NEAR(back.Mass(), rib.Mass(), 1e-9 * rib.Mass());
  EXPECT_EQ(back.ExposedFaceCount(), rib.ExposedFaceCount());
  EXPECT_TRUE(back.MinCorner().isApprox(rib.MinCorner(), 1e-12));
  EXPECT_TRUE(back.MaxCorner().isApprox(rib.MaxCorner(), 1e-12));
  // The plan outline reaches both ends and both sides of the hull.
  ASSERT_GE(w.outline_xy_size(), 8);
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
  for (int i = 0; i + 1 < w.outline_xy_size(); i += 2) {
    x0 = std::min(x0, w.outline_xy(i));
    x1 = std::max(x1, w.outline_xy(i));
    y0 = std::min(y0, w.outline_xy(i + 1));
    y1 = std::max(y1, w.outline_xy(i + 1));
  }
  EXPECT_NEAR(x0, rib.MinCorner().x(), 1e-4);
  EXPECT_NEAR(x1, rib.MaxCorner().x(), 1e-4);
  EXPECT_NEAR(y0, rib.MinCorner().y(), 1e-4);
  EXPECT_NEAR(y1, rib.MaxCorner().y(), 1e-4);
  // Counter-clockwise (positive area), close to the hull's plan area.
  double area = 0;
  const int n = w.outline_xy_size() / 2;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    area += w.outline_xy(2 * i) * w.outline_xy(2 * j + 1) - w.outline_xy(2 * j) * w.outline_xy(2 * i + 1);
  }
  area /= 2;
  EXPECT_GT(area, 0.7 * 6.5 * 2.5);
  EXPECT_LT(area, 6.5 * 2.6);
}

TEST(HullWire, ABadHullIsRefusedNamingTheTypeAndWhatIsWrong) {
  BoatHull w;
  w.set_boat_type("patrol");
  w.set_cube_size_m(0.1);
  for (int v : {0, 0, 0, 3, 1}) w.add_runs(v);
  EXPECT_EQ(FromWire(w).cubes.size(), 3u);
  auto what = [](const BoatHull& h) {
    try {
      FromWire(h);
    } catch (const HullWireError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  BoatHull torn = w;
  torn.add_runs(7);
  EXPECT_EQ(what(torn), "hull 'patrol': runs: 6 numbers, not whole runs of 5");
  BoatHull empty_run = w;
  empty_run.set_runs(3, 0);
  EXPECT_EQ(what(empty_run), "hull 'patrol': runs[0]: count 0 < 1");
  BoatHull material = w;
  material.set_runs(4, 2);
  EXPECT_EQ(what(material), "hull 'patrol': runs[0]: material 2 is not 0 (rigid) or 1 (inflatable)");
  BoatHull size = w;
  size.set_cube_size_m(0);
  EXPECT_EQ(what(size).rfind("hull 'patrol': cube_size_m", 0), 0u) << what(size);
  BoatHull huge = w;
  huge.set_runs(3, 2'000'001);
  EXPECT_EQ(what(huge), "hull 'patrol': more than 2,000,000 cubes");
}

}  // namespace
}  // namespace cox::wire
