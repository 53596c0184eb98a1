// The channel against a real coxswain-server over loopback: it follows the
// State stream, and reconnects by itself when the server restarts.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "channel_process.h"
#include "channel_test_util.h"

namespace cox::channel {
namespace {

using testing::Child;
using testing::TempDir;

nlohmann::json ReadStats(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::object();
  try {
    if (in) in >> j;
  } catch (const std::exception&) {
  }
  return j;
}

// Polls the channel's --stats file until pred holds (or timeout).
bool WaitStats(const std::string& path, const std::function<bool(const nlohmann::json&)>& pred,
               double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    const nlohmann::json j = ReadStats(path);
    if (!j.empty() && pred(j)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

std::unique_ptr<Child> StartServer(int port, const std::string& log) {
  return std::make_unique<Child>(
      std::vector<std::string>{testing::kServerBin, "--listen", "127.0.0.1", "--port",
                               std::to_string(port), "--web-port", "0", "--log-level", "warn"},
      log);
}

TEST(ChannelLive, FollowsTheServerAndReconnectsAfterARestart) {
  if (access(testing::kServerBin.c_str(), X_OK) != 0) {
    GTEST_SKIP() << testing::kServerBin << " not built (build the coxswain-server target)";
  }
  const auto dir = TempDir();
  const int port = ::cox::testing::FreeLoopbackPort();
  const std::string stats = (dir / "stats.json").string();
  auto server = StartServer(port, (dir / "server1.log").string());
  Child channel({testing::kChannelBin, "--server", "127.0.0.1:" + std::to_string(port), "--size",
                 "96x64", "--camera", "chase", "--stats", stats},
                (dir / "channel.log").string());

  // Frames flow from the State stream.
  ASSERT_TRUE(WaitStats(
      stats,
      [](const nlohmann::json& j) {
        return j.value("connects", 0) == 1 && j.value("frames_rendered", 0) >= 3;
      },
      20.0))
      << "no frames; see " << dir;
  const long before = ReadStats(stats).value("frames_rendered", 0L);

  // The server goes away: the channel notices and keeps trying.
  server->Stop();
  ASSERT_TRUE(WaitStats(
      stats, [](const nlohmann::json& j) { return !j.value("connected", true); }, 10.0));

  // Back on the same port: the channel reconnects and renders again.
  server = StartServer(port, (dir / "server2.log").string());
  ASSERT_TRUE(WaitStats(
      stats,
      [&](const nlohmann::json& j) {
        return j.value("connects", 0) == 2 && j.value("frames_rendered", 0L) >= before + 3;
      },
      20.0))
      << "no reconnect; see " << dir;
  EXPECT_EQ(channel.Stop(), 0);
}

}  // namespace
}  // namespace cox::channel
