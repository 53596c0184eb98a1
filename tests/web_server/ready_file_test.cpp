// The real coxswain-server program started on free ports: --ready-file tells
// the ports, the console and /ws answer there, SIGTERM stops it cleanly.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../common/child_process.h"
#include "test_server.h"
#include "web_client.h"

namespace cox::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kServerBin = std::string(COXSWAIN_BINARY_DIR) + "/server/coxswain-server";

/// The ready file's JSON once it exists (it appears whole, by a rename).
nlohmann::json WaitReady(const fs::path& path, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(timeout_s));
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(path)) return nlohmann::json::parse(std::ifstream(path));
    std::this_thread::sleep_for(20ms);
  }
  return nullptr;
}

class ReadyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("coxswain-ready-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "dist");
    std::ofstream(dir_ / "dist" / "index.html") << "<!doctype html><title>console</title>\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReadyFile, TellsBothPortsAndTheServerAnswersOnThem) {
  const fs::path ready = dir_ / "ready.json";
  Child server({kServerBin, "--listen", "127.0.0.1", "--port", "0", "--web-port", "0", "--web-root",
                (dir_ / "dist").string(), "--ready-file", ready.string(), "--log-level", "info"},
               (dir_ / "server.log").string());
  const auto j = WaitReady(ready, 20.0);
  ASSERT_TRUE(j.is_object()) << "no ready file; server log:\n"
                             << std::ifstream(dir_ / "server.log").rdbuf();
  EXPECT_FALSE(fs::exists(ready.string() + ".tmp"));
  const auto port = j.at("port").get<uint16_t>();
  const auto web_port = j.at("web_port").get<uint16_t>();
  EXPECT_GT(port, 0);
  EXPECT_GT(web_port, 0);
  EXPECT_NE(port, web_port);
  // TCP clients on one port; the console and /ws on the other.
  client::ConnectOptions o;
  o.port = port;
  o.role = wire::ROLE_OBSERVER;
  o.identity = "tcp";
  client::Connection tcp(o);
  EXPECT_TRUE(tcp.WaitState(0));
  const auto page = HttpRequest(web_port, beast::http::verb::get, "/");
  EXPECT_EQ(page.status, 200u);
  EXPECT_NE(page.body.find("console"), std::string::npos);
  WsClient ws(web_port);
  auto welcome = ws.Hello(wire::ROLE_OBSERVER, "browser");
  ASSERT_TRUE(welcome && welcome->has_welcome());
  EXPECT_TRUE(ws.ReadUntil([](const wire::ServerMessage& m) { return m.has_state(); }));
  // SIGTERM: a clean stop; the log said where the console is.
  EXPECT_EQ(server.Stop(), 0);
  std::stringstream log;
  log << std::ifstream(dir_ / "server.log").rdbuf();
  EXPECT_NE(log.str().find("console: http://127.0.0.1:" + std::to_string(web_port) + "/"),
            std::string::npos)
      << log.str();
}

TEST_F(ReadyFile, NoWebMeansNoWebPort) {
  const fs::path ready = dir_ / "ready.json";
  Child server({kServerBin, "--listen", "127.0.0.1", "--port", "0", "--no-web", "--ready-file",
                ready.string(), "--log-level", "warn"},
               (dir_ / "server.log").string());
  const auto j = WaitReady(ready, 20.0);
  ASSERT_TRUE(j.is_object());
  EXPECT_GT(j.at("port").get<int>(), 0);
  EXPECT_TRUE(j.at("web_port").is_null());
  EXPECT_EQ(server.Stop(), 0);
}

TEST(WebConfig, HelpDescribesTheWebFlagsAndPrintConfigShowsTheFields) {
  const auto help = Shell(kServerBin + " --help");
  EXPECT_EQ(help.status, 0);
  for (const char* flag : {"--web-port", "--web-root", "--no-web", "--ready-file"}) {
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag << " missing from --help:\n"
                                                      << help.out;
  }
  const auto printed =
      Shell(kServerBin + " --web-port 9090 --web-root /srv/console --print-config");
  ASSERT_EQ(printed.status, 0) << printed.out;
  const auto j = nlohmann::json::parse(printed.out);
  EXPECT_EQ(j.at("web_port"), 9090);
  EXPECT_EQ(j.at("web_root"), "/srv/console");
  // The default is where the console's build writes it; -1 and --no-web turn it off.
  const auto defaults = nlohmann::json::parse(Shell(kServerBin + " --print-config").out);
  EXPECT_EQ(defaults.at("web_port"), 8080);
  EXPECT_EQ(defaults.at("web_root"), std::string(COXSWAIN_BINARY_DIR) + "/web/dist");
  EXPECT_EQ(
      nlohmann::json::parse(Shell(kServerBin + " --no-web --print-config").out).at("web_port"), -1);
  EXPECT_EQ(
      nlohmann::json::parse(Shell(kServerBin + " --web-port -1 --print-config").out).at("web_port"),
      -1);
  // Out of range: exit status 2, naming the field.
  const auto bad = Shell(kServerBin + " --web-port 70000 2>&1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("web_port"), std::string::npos) << bad.out;
}

TEST(WebConfig, WebRootInAConfigFileIsRelativeToTheFile) {
  const auto j = nlohmann::json::parse(R"({"web_port": 0, "web_root": "console"})");
  EXPECT_EQ(app::ParseServerConfig(j, "x.json").web_port, 0);
  const fs::path dir = fs::temp_directory_path() / ("coxswain-webcfg-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "server.json") << R"({"web_root": "console", "web_port": 8181})";
  const auto c = app::LoadServerConfig((dir / "server.json").string());
  EXPECT_EQ(c.web_root, (dir / "console").string());
  EXPECT_EQ(c.web_port, 8181);
  fs::remove_all(dir);
  EXPECT_THROW(app::ParseServerConfig(nlohmann::json::parse(R"({"web_port": -2})"), "x.json"),
               app::ConfigFileError);
  EXPECT_THROW(app::ParseServerConfig(nlohmann::json::parse(R"({"port": 7000, "web_port": 7000})"),
                                      "x.json"),
               app::ConfigFileError);
}

}  // namespace
}  // namespace cox::testing
