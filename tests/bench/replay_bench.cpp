// Seek in a one-hour recording (docs/replay.md): the file is written once in
// the server's format — 108,000 States of the two-boat exercise (2 boats and
// a ferry, built by the server's own BuildState from a stepped World, ~1 KB
// each) at 30 per sim second, an Event a minute — then:
//   BM_IndexOneHour  the one pass a replay start makes (the index);
//   BM_SeekOneHour   one seek as the loop runs it: binary search, one read at
//                    an offset, the replayed frame built (recorded bytes + suffix).
//
//   bench_replay [--benchmark_filter=...]   (file in $TMPDIR, removed at exit)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "app/replay.h"
#include "app/state_builder.h"
#include "recording/format.h"
#include "recording/replay_index.h"
#include "wire/framing.h"

namespace {

using namespace cox;

constexpr double kHour_s = 3600.0;
constexpr double kRate_hz = 30.0;

struct OneHourFile {
  std::string path;
  uint64_t bytes{0};
  size_t state_bytes{0};
  OneHourFile() {
    path = (std::filesystem::temp_directory_path() /
            ("coxswain-bench-hour-" + std::to_string(getpid()) + ".coxrec"))
               .string();
    physics::World world;
    for (auto [name, x] : {std::pair{"red", 0.0}, std::pair{"blue", 40.0}}) {
      physics::BoatDef d;
      d.name = name;
      d.spawn.x_m = x;
      d.controls.throttle = 0.6;
      world.AddBoat(d);
    }
    physics::TrafficDef ferry;
    ferry.name = "ferry";
    ferry.waypoints = {{-300, 200, 0}, {300, 200, 0}};
    world.AddTraffic(ferry);
    world.StepFor(1.0);
    app::LoopControl control;
    net::ClaimRegistry claims;
    wire::ServerMessage m;
    app::BuildState(world, control, claims, m.mutable_state());
    recording::RecordingHeader h;
    h.name = "hour.coxrec";
    h.record_state_rate_hz = kRate_hz;
    std::ofstream out(path, std::ios::binary);
    out << recording::EncodeHeader(h);
    const auto n = static_cast<int>(kHour_s * kRate_hz);
    for (int i = 0; i < n; ++i) {
      const double t = i / kRate_hz;
      m.mutable_state()->set_sim_time_s(t);
      m.mutable_state()->set_tick(static_cast<uint64_t>(i + 1));
      const std::string frame = wire::EncodeMessage(m);
      state_bytes = frame.size();
      out << frame << recording::EncodeTrailer(frame, recording::RecordType::kState, t);
      if (i % 1800 == 900) {
        wire::ServerMessage e;
        e.mutable_event()->set_what("wind");
        e.mutable_event()->set_sim_time_s(t);
        const std::string ef = wire::EncodeMessage(e);
        out << ef << recording::EncodeTrailer(ef, recording::RecordType::kEvent, t);
      }
    }
    out.close();
    bytes = std::filesystem::file_size(path);
  }
  ~OneHourFile() { std::filesystem::remove(path); }
};

OneHourFile& File() {
  static OneHourFile f;
  return f;
}

void BM_IndexOneHour(benchmark::State& state) {
  const OneHourFile& f = File();
  uint32_t states = 0;
  for (auto _ : state) {
    recording::ReplayIndex ix(f.path);
    states = ix.states();
    benchmark::DoNotOptimize(states);
  }
  state.counters["states"] = states;
  state.counters["file_MB"] = static_cast<double>(f.bytes) / 1e6;
  state.counters["state_bytes"] = static_cast<double>(f.state_bytes);
}
BENCHMARK(BM_IndexOneHour)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SeekOneHour(benchmark::State& state) {
  const OneHourFile& f = File();
  const auto now = std::chrono::steady_clock::now();
  app::ReplayPlayer player(f.path, 1.0, true, now, 1);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> when(0.0, kHour_s);
  std::string why;
  size_t bytes = 0;
  uint64_t tick = 0;
  for (auto _ : state) {
    player.SeekTo(player.index().FirstStateAtOrAfter(when(rng)), now);
    auto frame = player.Frame(++tick, 0, false, &why);
    bytes += frame ? frame->size() : 0;
    benchmark::DoNotOptimize(frame);
  }
  state.counters["frame_bytes"] = static_cast<double>(bytes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SeekOneHour)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
