// Cost of the contacts: the same world (8 boats at ~25 kn among the 40 buoys
// of the seed 000 corridor, 16-wave sea, wind, shadowing) stepped with the
// contacts off and on, in one run. Boats run 3 m inside the buoy lines, so
// the narrow phase works on every pass; two boats lie rafted together
// (touching all the time) in the "rafted" variant. The buoys float in every
// variant (they are bodies, not contacts); "no buoys" shows what they cost.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "physics/world.h"

namespace cox::physics {
namespace {

sea::SeaParams SixteenWaveSea() {
  sea::SeaParams p;
  sea::SeaStateDef s;
  s.hs_m = 1.0;
  s.tp_s = 6.0;
  s.components = 16;
  p.sea_state = s;
  return p;
}

enum Variant { kOff = 0, kOn = 1, kRafted = 2, kNoBuoys = 3 };

void BM_WorldStepContacts(benchmark::State& st) {
  const auto v = static_cast<Variant>(st.range(0));
  WorldParams p;
  p.rate_hz = 240.0;
  p.sea = SixteenWaveSea();
  p.wind.speed_mps = 10.0;
  p.shadow.enabled = true;
  p.contacts.enabled = v != kOff;
  World w(p);
  if (v != kNoBuoys) {
    // The seed 000 corridor: two lines of 20 buoys, 20 m apart, 30 m spacing.
    for (int line = 0; line < 2; ++line) {
      for (int i = 0; i < 20; ++i) {
        BuoyDef b;
        b.name.assign(1, line == 0 ? 'P' : 'S');
        b.name.append(std::to_string(i + 1));
        b.x_m = line == 0 ? -10.0 : 10.0;
        b.y_m = 40.0 + 30.0 * i;
        w.AddBuoy(b);
      }
    }
  }
  for (int i = 0; i < 8; ++i) {
    BoatDef d;
    d.config.hull.cube_size_m = 0.122;
    const bool raft = v == kRafted && i < 2;
    // Up the corridor 3 m inside either line, staggered; rafted pair abeam, 0.1 m apart.
    d.spawn = raft ? Pose2{-100.0 + 2.6 * i, 0.0, 0.0} : Pose2{(i % 2 ? 7.0 : -7.0), 30.0 + 25.0 * i, 0.0};
    d.controls = raft ? Controls{0.0, Gear::kNeutral, 0.0} : Controls{0.8, Gear::kForward, 0.0};
    w.AddBoat(d);
  }
  w.StepFor(1.0);  // warm up: engines running, patches sized
  std::vector<double> us;
  us.reserve(200000);
  int touching = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    w.Step();
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    touching = std::max(touching, w.touching_pairs());
  }
  double mean = 0.0;
  for (double u : us) mean += u;
  mean /= static_cast<double>(us.size());
  std::sort(us.begin(), us.end());
  st.counters["mean_us"] = mean;
  st.counters["p50_us"] = us[us.size() / 2];
  st.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  st.counters["touching_max"] = touching;
  st.SetLabel(v == kOff ? "contacts off" : v == kOn ? "contacts on" : v == kRafted ? "on, 2 rafted" : "no buoys, on");
}
BENCHMARK(BM_WorldStepContacts)->Arg(kOff)->Arg(kOn)->Arg(kRafted)->Arg(kNoBuoys)
    ->Unit(benchmark::kMicrosecond)->MinTime(3.0);

// The narrow phase alone: one boat's surface points against another's hull field.
void BM_HeadOnPair(benchmark::State& st) {
  World w;
  BoatDef a, b;
  a.spawn = {0.0, -3.2, 0.0};
  b.spawn = {0.0, 3.2, 180.0};
  a.controls = b.controls = {0.0, Gear::kNeutral, 0.0};
  w.AddBoat(a);
  w.AddBoat(b);
  for (auto _ : st) w.Step();
  st.counters["touching"] = w.touching_pairs();
}
BENCHMARK(BM_HeadOnPair)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cox::physics

BENCHMARK_MAIN();
