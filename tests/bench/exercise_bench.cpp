// What scoring costs the loop: one ExerciseSession::Update (touches of 8
// boats among the 40 seed 000 buoys and each other, and 8 running drills)
// as the loop calls it after each batch of physics steps.
#include <benchmark/benchmark.h>

#include <cmath>

#include "exercise/exercise_session.h"

namespace {

using namespace cox::exercise;

void BM_ExerciseUpdate(benchmark::State& state) {
  const int boats = static_cast<int>(state.range(0));
  cox::course::CorridorDef cd;
  cd.x_m = 0;
  cd.y_m = 40;
  cox::course::Course course;
  course.buoys = cox::course::CorridorBuoys(cd);
  Exercise ex;
  Drill d;
  d.name = "cruise";
  for (int i = 0; i < 20; i += 4) {
    d.gates.push_back({"g", {-10, 40.0 + 30 * i}, {10, 40.0 + 30 * i}, 0.0, 0.0, 0.0});
  }
  d.windows.push_back({0, 4, 20.0, 2.0});
  d.inside = {{-10, 40}, {-10, 610}, {10, 610}, {10, 40}};
  ex.drills.push_back(d);
  ExerciseSession s;
  s.Load(ex, course);
  std::vector<BoatInput> in(static_cast<size_t>(boats));
  for (int i = 0; i < boats; ++i) {
    in[i].id = static_cast<uint32_t>(i + 1);
    in[i].name.assign(1, 'b').append(std::to_string(i));  // append: GCC 12's false -Wrestrict
    in[i].outline.cx_m = -8 + 16.0 * i / std::max(1, boats - 1);
    in[i].vy_mps = 10;
    in[i].speed_kn = 20;
  }
  std::vector<ExerciseNews> news;
  s.Start("cruise", in, 0.0, &news);
  double t = 0;
  for (auto _ : state) {
    t += 1.0 / 240;
    // Staggered 12 m apart along the corridor: close, not touching.
    for (size_t i = 0; i < in.size(); ++i) in[i].outline.cy_m = std::fmod(10 * t, 700.0) + 12.0 * static_cast<double>(i);
    news.clear();
    s.Update(t, in, &news);
    benchmark::DoNotOptimize(news.data());
  }
  state.SetLabel(std::to_string(boats).append(" boats, 40 buoys"));
}
BENCHMARK(BM_ExerciseUpdate)->Arg(2)->Arg(8)->Arg(32);

}  // namespace

BENCHMARK_MAIN();
