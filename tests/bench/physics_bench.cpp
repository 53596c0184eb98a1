// Physics benchmarks (issue 2): voxel-force throughput against the
// straightforward per-cube Simbody implementation, world steps for 1/8/32
// boats x 2,000 cubes with shadowing on (serial and on the step pool), and how many cubes fit at 60/240/1000 Hz.
// Run: build/release/tests/bench_physics   (numbers in docs/physics.md)

#include <Simbody.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "app/step_pool.h"
#include "physics/boat_model.h"
#include "physics/hull_forces.h"
#include "physics/sea_sampler.h"
#include "physics/world.h"

namespace cox::physics {
namespace {

sea::SeaParams SixteenWaveSea() {
  sea::SeaParams p;
  sea::SeaStateDef ss;
  ss.wmo_code = 4;
  ss.components = 16;
  p.sea_state = ss;
  return p;
}

BoatModel DefaultModel(double cube) {
  boat::BoatConfig c = boat::DefaultBoatConfig();
  c.hull.cube_size_m = cube;
  return BuildBoatModel(c);
}

HullKinematics Cruising(double z) {
  HullKinematics k;
  k.com_m = {3.0, 4.0, z};
  k.velocity_mps = {10.0, 2.0, 0.1};
  k.angular_velocity_radps = {0.01, 0.02, 0.05};
  return k;
}

// One fresh patch of the sea per evaluation (the cost at the first step after
// a resample), then the cube loop.
void BM_VoxelForces_Patch(benchmark::State& st) {
  const BoatModel m = DefaultModel(0.1);
  const sea::Sea sea(SixteenWaveSea());
  sea::SeaPatch patch;
  const HullKinematics k = Cruising(0.3);
  HullForces f;
  double t = 0.0;
  for (auto _ : st) {
    patch.Sample(sea, t, k.com_m.x(), k.com_m.y(), m.bounding_radius_m + 0.5);
    ComputeHullForces(m, k, patch, {5, 0, 0}, nullptr, &f);
    benchmark::DoNotOptimize(f.force_n);
    t += 1.0 / 240.0;
  }
  st.SetItemsProcessed(st.iterations() * m.cube_count);
  st.counters["cubes"] = m.cube_count;
  st.counters["patch_points"] = patch.points();
}
BENCHMARK(BM_VoxelForces_Patch)->Unit(benchmark::kMicrosecond);

// As the world runs it at 240 Hz: the patch pair resampled at 20 Hz and
// blended each step (docs/physics.md), then the cube loop.
void BM_VoxelForces_Sampled240Hz(benchmark::State& st) {
  const BoatModel m = DefaultModel(0.1);
  const sea::Sea sea(SixteenWaveSea());
  SeaSampler sampler;
  HullKinematics k = Cruising(0.3);
  HullForces f;
  double t = 0.0, wet = 0.0;
  for (auto _ : st) {
    const auto& patch = sampler.At(sea, 1, t, k.com_m.x(), k.com_m.y(), k.velocity_mps.x(),
                                   k.velocity_mps.y(), m.bounding_radius_m);
    ComputeHullForces(m, k, patch, {5, 0, 0}, nullptr, &f);
    benchmark::DoNotOptimize(f.force_n);
    wet += f.wet_cubes;
    t += 1.0 / 240.0;
    k.com_m += k.velocity_mps / 240.0;
  }
  st.SetItemsProcessed(st.iterations() * m.cube_count);
  st.counters["cubes"] = m.cube_count;
  // The pose is held through the waves, not floated: on average this many
  // cubes are in the water (the rest take the dry-cube path).
  st.counters["wet_cubes"] = wet / std::max<double>(1.0, static_cast<double>(st.iterations()));
}
BENCHMARK(BM_VoxelForces_Sampled240Hz)->Unit(benchmark::kMicrosecond);

// Same laws, every cube its own inverted 16-wave query.
void BM_VoxelForces_DirectSea(benchmark::State& st) {
  const BoatModel m = DefaultModel(0.1);
  const sea::Sea sea(SixteenWaveSea());
  const HullKinematics k = Cruising(0.3);
  HullForces f;
  double t = 0.0;
  for (auto _ : st) {
    ComputeHullForcesDirect(m, k, sea, t, {5, 0, 0}, nullptr, &f);
    benchmark::DoNotOptimize(f.force_n);
    t += 1.0 / 240.0;
  }
  st.SetItemsProcessed(st.iterations() * m.cube_count);
}
BENCHMARK(BM_VoxelForces_DirectSea)->Unit(benchmark::kMicrosecond);

// The straightforward implementation: per cube its own sea query,
// findStationVelocityInGround and applyForceToBodyPoint (buoyancy and a
// quadratic water drag along the relative velocity: the cost baseline).
void BM_VoxelForces_SimbodyPerCube(benchmark::State& st) {
  const BoatModel m = DefaultModel(0.1);
  const sea::Sea sea(SixteenWaveSea());
  SimTK::MultibodySystem sys;
  SimTK::SimbodyMatterSubsystem matter(sys);
  SimTK::Body::Rigid body(SimTK::MassProperties(m.mass_kg, SimTK::Vec3(0), SimTK::Inertia(1000, 2000, 2000)));
  SimTK::MobilizedBody::Free free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  SimTK::State s = sys.realizeTopology();
  free.setQToFitTranslation(s, SimTK::Vec3(3, 4, 0.3));
  free.setUToFitLinearVelocity(s, SimTK::Vec3(10, 2, 0.1));
  sys.realize(s, SimTK::Stage::Velocity);
  SimTK::Vector_<SimTK::SpatialVec> forces(matter.getNumBodies());
  const double area = m.cube_size_m * m.cube_size_m, vol = area * m.cube_size_m;
  double t = 0.0;
  for (auto _ : st) {
    forces.setToZero();
    for (int i = 0; i < m.cube_count; ++i) {
      const SimTK::Vec3 station(m.px[i], m.py[i], m.pz[i]);
      const SimTK::Vec3 pw = free.findStationLocationInGround(s, station);
      double h;
      Eigen::Vector3d vs;
      sea.SurfaceSample(pw[0], pw[1], t, &h, &vs);
      const double f = std::clamp((h - pw[2]) / m.cube_size_m + 0.5, 0.0, 1.0);
      const SimTK::Vec3 v = free.findStationVelocityInGround(s, station);
      const SimTK::Vec3 u = v - SimTK::Vec3(vs.x(), vs.y(), vs.z());
      const SimTK::Vec3 fw = -0.5 * 1025.0 * area * f * u.norm() * u + SimTK::Vec3(0, 0, 1025.0 * 9.81 * vol * f);
      free.applyForceToBodyPoint(s, station, fw, forces);
    }
    benchmark::DoNotOptimize(forces[1]);
    t += 1.0 / 240.0;
  }
  st.SetItemsProcessed(st.iterations() * m.cube_count);
}
BENCHMARK(BM_VoxelForces_SimbodyPerCube)->Unit(benchmark::kMicrosecond);

// World step, N boats x ~2,000 cubes (0.122 m cubes), 16-wave sea, wind,
// shadowing on; p50/p99 of the step time in microseconds; the boats stepped
// on T threads (the server's StepPool; T = 1 is the serial step, the
// baseline in the same run). Wall-clock time (UseRealTime).
void BM_WorldStep(benchmark::State& st) {
  app::StepPool pool(static_cast<int>(st.range(1)));
  WorldParams p;
  p.sea = SixteenWaveSea();
  p.wind.speed_mps = 10.0;
  p.wind.from_deg = 0.0;
  p.shadow.enabled = true;
  World w(p);
  w.SetExecutor(&pool);
  const int n = static_cast<int>(st.range(0));
  int cubes = 0;
  for (int i = 0; i < n; ++i) {
    BoatDef d;
    d.config.hull.cube_size_m = 0.122;
    d.spawn = {15.0 * (i % 8), -15.0 * (i / 8), 90.0};
    d.controls = {0.8, Gear::kForward, 5.0};  // planing, ~25 kn: the usual training case
    const BoatId id = w.AddBoat(d);
    (void)id;
    cubes += BuildBoatModel(d.config).cube_count;
  }
  w.StepFor(1.0);  // warm up: engines running, patches sized
  std::vector<double> us;
  us.reserve(100000);
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    w.Step();
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(us.begin(), us.end());
  st.counters["cubes_total"] = cubes;
  st.counters["threads"] = pool.threads();
  st.counters["p50_us"] = us[us.size() / 2];
  st.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  st.counters["realtime_240Hz"] = us[us.size() * 99 / 100] < 1e6 / 240.0 ? 1 : 0;
  st.SetItemsProcessed(st.iterations() * cubes);
}
BENCHMARK(BM_WorldStep)
    ->ArgNames({"boats", "threads"})
    ->Args({1, 1})->Args({8, 1})->Args({8, 2})->Args({32, 1})->Args({32, 2})
    ->UseRealTime()->Unit(benchmark::kMicrosecond);

// How many cubes fit in one core's budget at 60, 240 and 1000 Hz: one boat's
// whole world step (Simbody, engine, sea patch, cube loop) per cube count.
void BM_CubesThatFit(benchmark::State& st) {
  WorldParams p;
  p.sea = SixteenWaveSea();
  World w(p);
  BoatDef d;
  d.config.hull.cube_size_m = st.range(0) / 1000.0;
  d.controls = {0.6, Gear::kForward, 0.0};
  w.AddBoat(d);
  const int cubes = BuildBoatModel(d.config).cube_count;
  w.StepFor(0.5);
  for (auto _ : st) w.Step();
  st.SetItemsProcessed(st.iterations() * cubes);
  st.counters["cubes"] = cubes;
  // Filled in by the reporter from items/s: cubes/s / rate = cubes per step.
}
BENCHMARK(BM_CubesThatFit)->Arg(200)->Arg(100)->Arg(60)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cox::physics

BENCHMARK_MAIN();
