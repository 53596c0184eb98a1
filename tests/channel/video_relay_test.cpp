// The real coxswain-channel streaming JPEG frames through the real
// coxswain-server to an observer over loopback: the frames decode, have the
// channel's size, and arrive in increasing sequence.

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <fstream>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <thread>
#include <vector>

#include "channel_process.h"
#include "channel_test_util.h"
#include "common/connection.h"

namespace cox::channel {
namespace {

using testing::Child;
using testing::TempDir;

// Connects as an observer, retrying while the server starts.
std::unique_ptr<client::Connection> ConnectObserver(client::ConnectOptions o) {
  for (int i = 0; i < 100; ++i) {
    try {
      return std::make_unique<client::Connection>(o);
    } catch (const client::ConnectError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  return nullptr;
}

TEST(ChannelVideo, ObserverReceivesTheChannelsJpegFramesThroughTheServer) {
  if (access(testing::kServerBin.c_str(), X_OK) != 0) {
    GTEST_SKIP() << testing::kServerBin << " not built (build the coxswain-server target)";
  }
  const int port = ::cox::testing::FreeLoopbackPort();
  const auto dir = TempDir();
  Child server({testing::kServerBin, "--listen", "127.0.0.1", "--port", std::to_string(port),
                "--web-port", "0", "--log-level", "warn"},
               (dir / "server.log").string());
  client::ConnectOptions o;
  o.port = static_cast<uint16_t>(port);
  o.role = wire::ROLE_OBSERVER;
  o.identity = "web";
  std::mutex mu;
  std::vector<uint64_t> seqs;
  o.on_video = [&](const wire::ChannelFrame& f) {
    std::lock_guard lock(mu);
    seqs.push_back(f.sequence());
  };
  auto watcher = ConnectObserver(o);
  ASSERT_TRUE(watcher) << "server did not start on port " << port;
  ASSERT_TRUE(watcher->SubscribeVideo("bow"));

  Child channel({testing::kChannelBin, "--server", "127.0.0.1:" + std::to_string(port), "--size",
                 "160x128", "--name", "bow", "--send-fps", "30", "--no-corridor"},
                (dir / "channel.log").string());

  // Frames arrive, decode, and have the channel's size.
  auto first = watcher->WaitVideo("bow", 0, 20.0);
  ASSERT_TRUE(first) << "no frame from the channel; see " << dir;
  auto last = watcher->WaitVideo("bow", first->sequence() + 5, 10.0);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->width(), 160u);
  EXPECT_EQ(last->height(), 128u);
  EXPECT_EQ(last->camera(), "helm");
  EXPECT_EQ(last->boat_id(), 1u);
  const std::vector<uint8_t> bytes(last->jpeg().begin(), last->jpeg().end());
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 160);
  EXPECT_EQ(img.rows, 128);
  EXPECT_GE(last->sim_time_s(), first->sim_time_s());

  // The list names it as live.
  auto list = watcher->ListChannels();
  ASSERT_TRUE(list);
  ASSERT_EQ(list->channels_size(), 1);
  EXPECT_EQ(list->channels(0).channel(), "bow");
  {
    std::lock_guard lock(mu);
    for (size_t i = 1; i < seqs.size(); ++i) EXPECT_GT(seqs[i], seqs[i - 1]);
  }
  EXPECT_EQ(channel.Stop(), 0);
}

TEST(ChannelVideo, AFrameOverTheServersCapLowersTheQualityNotTheConnection) {
  if (access(testing::kServerBin.c_str(), X_OK) != 0) {
    GTEST_SKIP() << testing::kServerBin << " not built (build the coxswain-server target)";
  }
  // A server that takes messages of 12 KiB at most: a 480x384 sea at
  // quality 80 is well over it (the issue: the channel was closed, came
  // back, sent the same frame, and looped).
  const int port = ::cox::testing::FreeLoopbackPort();
  const auto dir = TempDir();
  {
    std::ofstream cfg(dir / "server.json");
    cfg << R"({"listen_address": "127.0.0.1", "port": )" << port
        << R"(, "web_port": -1, "max_frame_bytes": 12288, "log_level": "info"})";
  }
  Child server({testing::kServerBin, "--config", (dir / "server.json").string()}, (dir / "server.log").string());
  client::ConnectOptions o;
  o.port = static_cast<uint16_t>(port);
  o.role = wire::ROLE_OBSERVER;
  o.identity = "web";
  auto watcher = ConnectObserver(o);
  ASSERT_TRUE(watcher) << "server did not start on port " << port;
  ASSERT_TRUE(watcher->SubscribeVideo("wide"));
  const std::string stats = (dir / "stats.json").string();
  Child channel({testing::kChannelBin, "--server", "127.0.0.1:" + std::to_string(port), "--size", "480x384",
                 "--name", "wide", "--send-fps", "30", "--jpeg-quality", "95", "--stats", stats},
                (dir / "channel.log").string());
  auto first = watcher->WaitVideo("wide", 0, 30.0);
  ASSERT_TRUE(first) << "no frame from the channel; see " << dir;
  auto later = watcher->WaitVideo("wide", first->sequence() + 10, 20.0);
  ASSERT_TRUE(later);
  EXPECT_LE(later->jpeg().size(), 12288u - 1024u);
  const std::vector<uint8_t> bytes(later->jpeg().begin(), later->jpeg().end());
  EXPECT_FALSE(cv::imdecode(bytes, cv::IMREAD_COLOR).empty());
  EXPECT_EQ(channel.Stop(), 0);
  // One connection all along; the channel said why its quality went down.
  std::ifstream in(stats);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("connects").get<int>(), 1) << j.dump();
  EXPECT_LT(j.at("jpeg_quality").get<int>(), 95) << j.dump();
  std::ifstream log(dir / "channel.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("over the server's frame cap of 11264 bytes: quality lowered"), std::string::npos) << text;
  std::ifstream slog(dir / "server.log");
  const std::string stext((std::istreambuf_iterator<char>(slog)), std::istreambuf_iterator<char>());
  EXPECT_EQ(stext.find("oversized"), std::string::npos) << stext;
}

}  // namespace
}  // namespace cox::channel
