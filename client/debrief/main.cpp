// coxswain-debrief: turns a recording into what an instructor shows the crew
// after an exercise (docs/debrief.md): for one boat, camera and time range,
// an H.264 MP4 with a HUD and event captions, a track plot of every boat, a
// telemetry plot, a CSV of the boat's States and a summary (JSON + table).
//
// Exit status: 0 done; 1 rendering or encoding failed; 2 bad input (not a
// recording, unknown boat, empty range, bad option): "FILE: reason";
// 3 cancelled (SIGINT / SIGTERM; partial outputs removed).

#include <csignal>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "debrief/exercise.h"
#include "debrief/plots.h"
#include "debrief/report.h"
#include "debrief/video.h"
#include "recording/format.h"

namespace {

using namespace cox::debrief;
namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

struct Options {
  std::string recording;
  std::string boat;
  std::string camera{"chase"};
  double from_s{NAN}, to_s{NAN};
  std::string size{"1280x720"};
  double fps{30.0};
  std::string out;
  bool no_video{false};
  int sea_segments{192};
  std::string preset{"veryfast"};
  int crf{23};
  int threads{0};
  std::string ffmpeg{"ffmpeg"};
  bool quiet{false};
  bool progress_json{false};
  std::string log_level{"info"};
};

using Clock = std::chrono::steady_clock;

// Progress on a terminal (a bar with time left), as JSON lines for the
// server (--progress-json), or as a log line every 10 % otherwise.
class Progress {
 public:
  Progress(bool quiet, bool json) : json_(json), bar_(!quiet && isatty(2)), log_(!quiet && !bar_) {}

  void Phase(const std::string& name) {
    phase_ = name;
    start_ = Clock::now();
    last_decile_ = -1;
    last_json_ = {};
  }
  void Update(double done, double total, const std::string& unit) {
    std::lock_guard<std::mutex> l(mu_);
    const double f = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 1.0;
    const double el = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta = f > 0.01 ? el * (1.0 - f) / f : -1.0;
    const auto now = Clock::now();
    if (json_ && (now - last_json_ > std::chrono::milliseconds(250) || f >= 1.0)) {
      last_json_ = now;
      std::printf("%s\n", nlohmann::json({{"phase", phase_}, {"done", done}, {"total", total},
                                          {"fraction", f}, {"eta_s", eta}})
                              .dump()
                              .c_str());
      std::fflush(stdout);
    }
    if (bar_ && (now - last_bar_ > std::chrono::milliseconds(100) || f >= 1.0)) {
      last_bar_ = now;
      const int width = 30, fill = static_cast<int>(f * width);
      std::string bar(static_cast<size_t>(fill), '#');
      bar.resize(width, '.');
      char eta_s[32] = "--:--";
      if (eta >= 0) std::snprintf(eta_s, sizeof eta_s, "%d:%02d", static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
      std::fprintf(stderr, "\r%-6s [%s] %3.0f%%  %.0f/%.0f %s  %s left ", phase_.c_str(), bar.c_str(),
                   100 * f, done, total, unit.c_str(), eta_s);
      if (f >= 1.0) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    }
    if (log_) {
      const int decile = static_cast<int>(f * 10);
      if (decile != last_decile_) {
        last_decile_ = decile;
        spdlog::info("{} {:.0f}% ({:.0f}/{:.0f} {})", phase_, 100 * f, done, total, unit);
      }
    }
  }

 private:
  bool json_, bar_, log_;
  std::mutex mu_;
  std::string phase_;
  Clock::time_point start_{Clock::now()}, last_json_{}, last_bar_{};
  int last_decile_{-1};
};

// Bad input: "FILE: reason" on stderr, exit 2.
int Refuse(const std::string& msg) {
  spdlog::error("{}", msg);
  return 2;
}

int Run(const Options& o) {
  int w = 0, h = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 7680 ||
      h > 4320 || w % 2 || h % 2) {
    return Refuse("--size: '" + o.size + "' is not WIDTHxHEIGHT with even sides, 64x64 to 7680x4320");
  }
  if (!(o.fps >= 1 && o.fps <= 120)) return Refuse("--fps: must be 1..120");
  Layout layout;
  try {
    layout = ParseLayout(o.camera);
  } catch (const std::exception& e) {
    return Refuse(std::string("--") + e.what());
  }
  if (!fs::is_regular_file(o.recording)) {
    return Refuse(o.recording + ": no such file");
  }

  Progress progress(o.quiet, o.progress_json);
  progress.Phase("read");
  Exercise ex;
  try {
    ex = LoadExercise(o.recording, [&](double f) { progress.Update(100 * f, 100, "%"); });
  } catch (const cox::recording::RecordingError& e) {
    return Refuse(e.what());
  }
  if (!ex.problem.empty()) {
    spdlog::warn("{}; debriefing up to sim time {:.2f} s", ex.problem, ex.end_s());
  }
  if (ex.states.empty()) return Refuse(o.recording + ": the recording holds no States");

  // The boat: by name or id; the first one seen by default.
  std::string names;
  for (const BoatInfo& b : ex.boats) names += (names.empty() ? "" : ", ") + b.name;
  if (ex.boats.empty()) return Refuse(o.recording + ": the recording holds no boats");
  const BoatInfo* boat = o.boat.empty() ? &ex.boats.front() : ex.FindBoat(o.boat);
  if (!boat) {
    return Refuse(o.recording + ": no boat '" + o.boat + "' in the recording (boats: " + names + ")");
  }

  // The range, clamped to the recording.
  const double from = std::isnan(o.from_s) ? ex.start_s() : std::max(o.from_s, ex.start_s());
  const double to = std::isnan(o.to_s) ? ex.end_s() : std::min(o.to_s, ex.end_s());
  char span[160];
  std::snprintf(span, sizeof span, "the recording spans sim time %.2f to %.2f s", ex.start_s(),
                ex.end_s());
  if (!(to - from >= 1.0 / o.fps)) {
    return Refuse(o.recording + ": empty range: --from " + (std::isnan(o.from_s) ? "start" : std::to_string(o.from_s)) +
                  " --to " + (std::isnan(o.to_s) ? "end" : std::to_string(o.to_s)) + " (" + span + ")");
  }
  const BoatSeries series = SeriesOf(ex, boat->id, from, to);
  if (series.size() == 0) {
    return Refuse(o.recording + ": boat '" + boat->name + "' is not in the range " +
                  std::to_string(from) + " to " + std::to_string(to) + " s");
  }

  // Outputs.
  std::string out = o.out;
  if (out.empty()) {
    fs::path p(o.recording);
    out = (p.parent_path() / (p.stem().string() + "-debrief")).string();
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return Refuse(out + ": cannot create the output folder (" + ec.message() + ")");
  const auto file = [&](const char* name) { return (fs::path(out) / name).string(); };

  DebriefSummary sum = Summarise(ex, boat->id, from, to);
  sum.camera = LayoutName(layout);
  try {
    WriteTrackPlot(ex, boat->id, from, to, file("track.png"));
    WriteTelemetryPlot(ex, series, from, to, file("telemetry.png"));
    WriteStatesCsv(ex, boat->id, from, to, file("states.csv"));
    sum.files = {"track.png", "telemetry.png", "states.csv"};
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }

  int rc = 0;
  if (!o.no_video) {
    VideoOptions vo;
    vo.path = file("video.mp4");
    vo.layout = layout;
    vo.width_px = w;
    vo.height_px = h;
    vo.fps = o.fps;
    vo.from_s = from;
    vo.to_s = to;
    vo.boat_id = boat->id;
    vo.sea_segments = o.sea_segments;
    vo.mp4.fps = o.fps;
    vo.mp4.preset = o.preset;
    vo.mp4.crf = o.crf;
    vo.mp4.threads = o.threads;
    vo.mp4.ffmpeg = o.ffmpeg;
    progress.Phase("video");
    try {
      const VideoStats vs = MakeVideo(ex, vo, [&](long d, long t) { progress.Update(d, t, "frames"); }, g_stop);
      sum.files.push_back("video.mp4");
      spdlog::info("{}: {} frames ({:.1f} s at {:g} fps) in {:.1f} s: {:.2f}x real time (render {:.1f} ms/frame)",
                   vo.path, vs.frames, vs.frames / o.fps, o.fps, vs.wall_s,
                   vs.frames / o.fps / std::max(1e-9, vs.wall_s), vs.render_ms_mean);
    } catch (const std::exception& e) {
      if (g_stop) {
        spdlog::warn("cancelled; no video written");
        return 3;
      }
      spdlog::error("{}", e.what());
      rc = 1;
    }
  }
  sum.files.push_back("summary.json");
  {
    std::ofstream js(file("summary.json"));
    js << SummaryJson(sum).dump(2) << "\n";
    if (!js) {
      spdlog::error("{}: cannot write the summary", file("summary.json"));
      return 1;
    }
  }
  if (!o.quiet) std::fputs(SummaryTable(sum).c_str(), stdout);
  if (o.progress_json) {
    std::printf("%s\n", nlohmann::json({{"phase", "done"}, {"folder", out}, {"files", sum.files}, {"ok", rc == 0}}).dump().c_str());
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "coxswain-debrief: the debrief of a recording (*.coxrec) for one boat: an H.264 MP4 with a\n"
      "HUD and event captions (helm, chase, top camera or a 2x2 of all three and live plots),\n"
      "a track plot of every boat, a telemetry plot, a CSV of the boat's States and a summary.\n"
      "Exit 0 done, 1 render/encode failure, 2 bad input (FILE: reason), 3 cancelled."};
  app.add_option("recording", o.recording, "the recording (*.coxrec)")->required();
  app.add_option("--boat", o.boat, "boat name or id (default: the first boat recorded)");
  app.add_option("--camera", o.camera, "helm | chase | top | 2x2")->capture_default_str();
  app.add_option("--from", o.from_s, "start, sim time s (default: the recording's start)");
  app.add_option("--to", o.to_s, "end, sim time s (default: the recording's end)");
  app.add_option("--size", o.size, "video WIDTHxHEIGHT (even)")->capture_default_str();
  app.add_option("--fps", o.fps, "video frames per sim second")->capture_default_str();
  app.add_option("--out", o.out, "output folder (default: RECORDING-debrief beside the recording)");
  app.add_flag("--no-video", o.no_video, "plots, CSV and summary only");
  app.add_option("--sea-segments", o.sea_segments, "sea grid segments per ring (detail against speed)")
      ->capture_default_str()->check(CLI::Range(32, 512));
  app.add_option("--preset", o.preset, "x264 preset (ultrafast .. veryslow)")->capture_default_str();
  app.add_option("--crf", o.crf, "x264 quality, 0..51 (lower = better)")->capture_default_str()->check(CLI::Range(0, 51));
  app.add_option("--threads", o.threads, "x264 threads (0 = ffmpeg's choice)")->capture_default_str()->check(CLI::Range(0, 64));
  app.add_option("--ffmpeg", o.ffmpeg, "the ffmpeg program")->capture_default_str();
  app.add_flag("-q,--quiet", o.quiet, "no progress bar, no table; warnings and errors only");
  app.add_flag("--progress-json", o.progress_json, "progress as JSON lines on stdout (for the server)");
  app.add_option("--log-level", o.log_level, "trace, debug, info, warn, error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto logger = spdlog::stderr_color_mt("debrief");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");
  spdlog::set_level(o.quiet ? spdlog::level::warn : spdlog::level::from_str(o.log_level));
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    return Run(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
