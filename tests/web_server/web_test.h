#pragma once
// The real in-process server (tests/net/test_server.h) with its web port on
// 127.0.0.1:0 serving a temporary web_root: an index.html and an app.js, as
// the console's build would leave them.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test_server.h"
#include "web_client.h"

namespace cox::testing {

inline constexpr const char* kIndexHtml =
    "<!doctype html><html><head><script type=\"module\" src=\"/app.js\"></script></head>"
    "<body>coxswain console</body></html>\n";
inline constexpr const char* kAppJs = "export const console_version = 1;\n";

class WebTest : public ServerTest {
 protected:
  /// A fresh web_root; `built` = with the console in it; `c`'s other fields kept.
  void StartWebServer(bool built = true, double time_scale = 4.0, app::ServerConfig c = {}) {
    root_ = std::filesystem::temp_directory_path() /
            ("coxswain-web-" + std::to_string(getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "assets");
    if (built) {
      std::ofstream(root_ / "index.html") << kIndexHtml;
      std::ofstream(root_ / "app.js") << kAppJs;
      std::ofstream(root_ / "assets" / "style.css") << "body { margin: 0 }\n";
    }
    c.web_root = root_.string();
    StartServer(c, time_scale);
  }
  void TearDown() override {
    ServerTest::TearDown();
    if (!root_.empty()) std::filesystem::remove_all(root_);
  }
  uint16_t web_port() const { return static_cast<uint16_t>(server_->web_port()); }
  /// A WebSocket client that said Hello as `role` and was welcomed.
  std::unique_ptr<WsClient> WsConnect(wire::Role role, const std::string& identity,
                                      const std::string& token = "") {
    auto ws = std::make_unique<WsClient>(web_port());
    auto m = ws->Hello(role, identity, token);
    EXPECT_TRUE(m && m->has_welcome()) << (m ? m->DebugString() : "no answer");
    return ws;
  }

  std::filesystem::path root_;
};

}  // namespace cox::testing
