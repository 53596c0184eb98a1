// bench_debrief: how fast coxswain-debrief makes a video, and what a debrief
// job costs the real-time loop (docs/debrief.md).
//
// 1. Records the two-boat test exercise with the real in-process server
//    (8x time scale), then runs the real coxswain-debrief on 10 sim s of it
//    at 1280x720 and 1920x1080 (chase camera; the helm camera at 720p too)
//    and prints the ratio of sim seconds to wall seconds (>= 1.5 wanted at 720p).
// 2. A real server at 1x with the two-boat scenario: the loop's tick
//    jitter p99 (State.loop, p99 over ~2 s) sampled in alternating rounds:
//    8 s without a job, 8 s while a debrief job (MakeDebrief, 2x2 at 720p)
//    renders beside it (then cancelled), three times.
//
// Its own main: `bench_debrief` runs both, `bench_debrief speed` or
// `bench_debrief loop` one. Numbers depend on what else the machine runs.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "../debrief/exercise_recording.h"

namespace {

using namespace cox::testing;
using Clock = std::chrono::steady_clock;

double Ratio(const std::string& rec, double from, double to, const std::string& camera,
             const std::string& size, const std::string& out, double* render_ms) {
  const auto t0 = Clock::now();
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd, "%s '%s' --boat red --camera %s --size %s --from %.3f --to %.3f --out %s --log-level info",
                kDebriefProgram, rec.c_str(), camera.c_str(), size.c_str(), from, to, out.c_str());
  const ProgramRun r = RunProgram(cmd, out + ".run");
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const size_t at = r.err.find("render ");
  *render_ms = at == std::string::npos ? 0 : std::atof(r.err.c_str() + at + 7);
  if (r.status != 0) std::fprintf(stderr, "coxswain-debrief failed: %s\n", r.err.c_str());
  return (to - from) / wall;
}

// p99 of the loop's tick jitter as the States report it, over `s` wall seconds.
std::vector<double> SampleJitter(cox::client::Connection& c, double s) {
  std::vector<double> v;
  const auto end = Clock::now() + std::chrono::duration<double>(s);
  uint64_t last = 0;
  while (Clock::now() < end) {
    auto st = c.WaitState(last, 1.0);
    if (!st) continue;
    last = st->tick();
    v.push_back(st->loop().tick_jitter_p99_us());
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  return v;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  spdlog::set_level(spdlog::level::warn);
  const auto& ex = ExerciseFile::Get();
  const auto& t = ex.times();
  std::printf("recording: %s, sim %.1f-%.1f s\n", ex.path().c_str(), t.start_s, t.end_s);
  const double from = t.start_s, to = std::min(t.end_s, t.start_s + 10.0);
  std::printf("\n%-8s %-10s %10s %14s\n", "camera", "size", "x real", "render ms/frame");
  for (const auto& [cam, size] : only == "loop" ? std::vector<std::pair<std::string, std::string>>{} : std::vector<std::pair<std::string, std::string>>{
           {"chase", "1280x720"}, {"helm", "1280x720"}, {"2x2", "1280x720"}, {"chase", "1920x1080"}}) {
    double ms = 0;
    const double ratio = Ratio(ex.path(), from, to, cam, size, (ex.dir() / ("bench-" + cam + size)).string(), &ms);
    std::printf("%-8s %-10s %9.2fx %14.1f\n", cam.c_str(), size.c_str(), ratio, ms);
    std::fflush(stdout);
  }

  if (only == "speed") return 0;
  // The loop while a job renders.
  auto cfg = DebriefServerConfig(ex.dir().string());
  cfg.time_scale = 1.0;
  cfg.physics_rate_hz = 240;
  cox::app::Server server(cfg);
  server.Start();
  auto ines = ConnectAs(server.port(), cox::wire::ROLE_INSTRUCTOR, "ines");
  cox::wire::Command load;
  load.mutable_load_scenario()->set_json(kExerciseScenario);
  ines->Execute(load);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  // Alternating rounds, so the load others put on the machine falls on both
  // sides alike: 8 s without a job, then 8 s with one rendering (cancelled after).
  std::vector<double> idle, busy;
  uint64_t id = 0;
  for (int round = 0; round < 3; ++round) {
    const auto a = SampleJitter(*ines, 8.0);
    idle.insert(idle.end(), a.begin(), a.end());
    cox::wire::Command make;
    make.mutable_make_debrief()->set_recording("exercise.coxrec");
    make.mutable_make_debrief()->set_camera("2x2");
    const auto r = ines->Execute(make);
    if (!r.ok()) std::fprintf(stderr, "MakeDebrief refused: %s\n", r.reason().c_str());
    ++id;
    ines->WaitDebriefJobs([id](const cox::wire::DebriefJobs& l) {
      for (const auto& j : l.jobs()) {
        if (j.id() == id) return j.status() == cox::wire::DEBRIEF_RUNNING && j.phase() == "video";
      }
      return false;
    }, 30);
    const auto b = SampleJitter(*ines, 8.0);
    busy.insert(busy.end(), b.begin(), b.end());
    cox::wire::Command cancel;
    cancel.mutable_cancel_debrief()->set_job_id(id);
    ines->Execute(cancel);
    ines->WaitDebriefJobs([id](const cox::wire::DebriefJobs& l) {
      for (const auto& j : l.jobs()) {
        if (j.id() == id) return j.status() != cox::wire::DEBRIEF_RUNNING;
      }
      return true;
    }, 30);
    // The jitter is a p99 over ~2 s: let the job's last seconds leave the window.
    std::this_thread::sleep_for(std::chrono::seconds(3));
  }
  std::printf("\ntick jitter p99 [us] (State.loop, sampled 4/s, 3 x 8 s each): without a job median %.0f "
              "p90 %.0f; while a 2x2 720p job renders median %.0f p90 %.0f\n",
              Quantile(idle, 0.5), Quantile(idle, 0.9), Quantile(busy, 0.5), Quantile(busy, 0.9));
  server.Stop();
  return 0;
}
