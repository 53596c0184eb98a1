// Encoding: the bounded queue drops (and counts) frames when encoding falls
// behind; the MP4 has a fixed frame rate sampled from sim time; the program's
// --record output is H.264 with the expected frames and duration (ffprobe).

#include "channel/encoder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "channel_process.h"
#include "channel_test_util.h"

namespace cox::channel {
namespace {

using testing::TempDir;

cv::Mat Grey(int level) { return cv::Mat(64, 80, CV_8UC3, cv::Scalar::all(level)); }

struct Probe {
  std::string codec;
  long frames{-1};
  double duration_s{-1};
};

Probe FfProbe(const std::string& path) {
  const std::string out = testing::Run(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,nb_read_frames,duration -of json '" +
      path + "'");
  Probe p;
  try {
    const auto j = nlohmann::json::parse(out);
    const auto& s = j.at("streams").at(0);
    p.codec = s.value("codec_name", "");
    p.frames = std::stol(s.value("nb_read_frames", "-1"));
    p.duration_s = std::stod(s.value("duration", "-1"));
  } catch (const std::exception&) {
  }
  return p;
}

TEST(Encoder, DropsTheOldestFramesWhenEncodingFallsBehindAndCountsThem) {
  EncoderOptions o;
  o.queue_capacity = 2;
  // A slow consumer: 20 ms per frame while frames arrive every ~1 ms.
  o.on_jpeg = [](const std::vector<uint8_t>&, const Frame&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  };
  Encoder e(o, 80, 64);
  int refused = 0;
  for (int i = 0; i < 30; ++i) {
    if (!e.Submit({Grey(i), 0.01 * i, static_cast<uint64_t>(i), SteadyNowNs()})) ++refused;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  e.Flush();
  const EncoderStats s = e.stats();
  EXPECT_EQ(s.submitted, 30u);
  EXPECT_GT(s.dropped, 10u);
  EXPECT_EQ(s.dropped, static_cast<uint64_t>(refused));
  EXPECT_EQ(s.encoded + s.dropped, s.submitted);
  EXPECT_GT(s.last_jpeg_bytes, 0u);
  EXPECT_GT(s.latency_ms_mean, 0.0);
}

TEST(VideoRecorder, FrameCountFollowsSimTimeNotRenderRate) {
  const std::string path = (TempDir() / "sim_time.mp4").string();
  {
    VideoRecorder r(path, 20.0, 80, 64);
    // 1 s rendered at 5 Hz (slow channel: frames repeat) ...
    for (int i = 0; i < 5; ++i) r.Add(Grey(40 * i), 0.2 * i);
    // ... then 0.94 s at 100 Hz (fast channel: frames skipped) ...
    for (int i = 0; i < 95; ++i) r.Add(Grey(100), 1.0 + 0.01 * i);
    // ... then paused for a while: sim time stands still, nothing is added.
    for (int i = 0; i < 50; ++i) r.Add(Grey(200), 1.94);
    // 0 .. 1.94 s at 20 fps: slots 0 .. 1.95 s (half a frame of slack), 40 frames.
    EXPECT_EQ(r.frames_written(), 40);
  }
  const Probe p = FfProbe(path);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.frames, 40);
  EXPECT_NEAR(p.duration_s, 2.0, 0.051);
}

TEST(VideoRecorder, SimTimeGoingBackContinuesTheVideo) {
  VideoRecorder r((TempDir() / "reset.mp4").string(), 10.0, 80, 64);
  for (int i = 0; i < 10; ++i) r.Add(Grey(10), 100.0 + 0.1 * i);  // 10 frames
  for (int i = 0; i < 10; ++i) r.Add(Grey(90), 0.1 * i);          // server restarted at 0
  EXPECT_EQ(r.frames_written(), 20);
}

TEST(VideoRecorder, RefusesAnUnwritablePath) {
  EXPECT_THROW(VideoRecorder("/nonexistent/dir/x.mp4", 30.0, 80, 64), std::runtime_error);
}

// The program offline: --record of --duration sim seconds.
TEST(ChannelProgram, RecordWritesH264WithFramesTiedToSimTime) {
  const auto dir = TempDir();
  const std::string scene = (dir / "scene.json").string();
  std::ofstream(scene) << R"({"sim_time_s": 5, "boats": [{"id": 1}],
      "sea": {"swell": [{"height_m": 1.0, "period_s": 7, "from_deg": 180}]}})";
  const std::string mp4 = (dir / "out.mp4").string();
  int rc = -1;
  testing::Run(testing::kChannelBin + " --scene " + scene + " --record " + mp4 +
                   " --duration 1.5 --fps 20 --size 160x128 2>&1",
               &rc);
  ASSERT_EQ(rc, 0);
  const Probe p = FfProbe(mp4);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.frames, 30);
  EXPECT_NEAR(p.duration_s, 1.5, 0.051);
}

TEST(ChannelProgram, BadFlagsExitWithAUsageError) {
  int rc = 0;
  const std::string out =
      testing::Run(testing::kChannelBin + " --camera bridge --scene x 2>&1", &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("bridge"), std::string::npos) << out;
  testing::Run(testing::kChannelBin + " --size 0x3 --scene x 2>&1", &rc);
  EXPECT_EQ(rc, 2);
  testing::Run(testing::kChannelBin + " 2>&1", &rc);  // neither --server nor --scene
  EXPECT_EQ(rc, 2);
}

}  // namespace
}  // namespace cox::channel
