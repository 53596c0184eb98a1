// Motion platforms in the real server (docs/motion.md, docs/server.md): a boat
// with a platform carries its command in the State stream and its datagrams go
// to the controller address; a boat without one has none; a bad motion config
// stops the server at start-up with the field named.
#include <sys/wait.h>

#include <array>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "motion_udp/platform_datagram.h"
#include "test_server.h"

namespace cox::testing {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;

/// A platform controller stand-in: a UDP socket on 127.0.0.1:0 that decodes
/// every datagram on its own thread.
class FakeController {
 public:
  FakeController() : socket_(io_, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) {
    socket_.non_blocking(true);
    thread_ = std::thread([this] { Run(); });
  }
  ~FakeController() {
    stop_ = true;
    thread_.join();
  }
  uint16_t port() const { return socket_.local_endpoint().port(); }
  std::vector<motion::PlatformDatagram> Received() {
    std::lock_guard lock(mu_);
    return got_;
  }
  int bad() const { return bad_; }

 private:
  void Run() {
    std::array<uint8_t, 2048> buf;
    while (!stop_) {
      boost::system::error_code ec;
      udp::endpoint from;
      const size_t n = socket_.receive_from(asio::buffer(buf), from, 0, ec);
      if (ec) {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
        continue;
      }
      motion::PlatformDatagram d;
      if (motion::DecodePlatformDatagram(buf.data(), n, d) != motion::DecodeStatus::kOk) {
        ++bad_;
        continue;
      }
      std::lock_guard lock(mu_);
      got_.push_back(d);
    }
  }

  asio::io_context io_;
  udp::socket socket_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> bad_{0};
  std::mutex mu_;
  std::vector<motion::PlatformDatagram> got_;
};

/// A fresh temp dir for this test's files.
std::filesystem::path TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("coxswain-motion-" + std::string(info->name()) + "-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}


class Platform : public ServerTest {
 protected:
  /// The server of ServerTest::StartServer, plus a motion config file.
  void StartWithMotion(const std::string& motion_file, double time_scale = 4.0) {
    const nlohmann::json j = {{"motion", motion_file}};
    StartServer(app::ParseServerConfig(j, "test"), time_scale);
  }
};

// Seed 000 Table 1 and the default stroke (deploy/motion/default.json).
constexpr double kMaxTranslation_m = 0.085;
constexpr double kMaxRollPitch_deg = 25.0;
constexpr double kMaxYaw_deg = 30.0;

TEST_F(Platform, FullThrottleStreamsPlatformCommandsWithinLimitsAndDatagramsAt100Hz) {
  FakeController controller;
  const auto dir = TempDir();
  const std::string motion = Write(dir / "motion.json", R"({"platforms": [
      {"name": "bay-1", "boat": "red",
       "udp": {"enabled": true, "host": "127.0.0.1", "port": )" +
                                                            std::to_string(controller.port()) +
                                                            R"(, "rate_hz": 100, "platform_id": 7}}]})");
  StartWithMotion(motion);
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 40, 0, 0}}));
  auto alice = Connect(wire::ROLE_TRAINEE, "alice", "red");

  // Full throttle for 8 s of sim time (0 -> ~25 kn): every state checked.
  int with_platform = 0;
  double max_pitch_deg = 0, max_abs_x_m = 0;
  double first_t = -1, last_t = 0;
  ForEachState(8.0, [&](const wire::State& s) {
    alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
    const wire::BoatState* red = Boat(s, "red");
    const wire::BoatState* blue = Boat(s, "blue");
    ASSERT_TRUE(red && blue);
    EXPECT_FALSE(blue->has_platform()) << "a boat without a platform has none";
    ASSERT_TRUE(red->has_platform());
    const wire::Platform& p = red->platform();
    EXPECT_EQ(p.name(), "bay-1");
    EXPECT_EQ(p.platform_id(), 7u);
    ASSERT_EQ(p.lengths_m_size(), 6);
    for (double l : p.lengths_m()) {
      EXPECT_GE(l, p.min_length_m());
      EXPECT_LE(l, p.max_length_m());
    }
    for (double v : {p.x_m(), p.y_m(), p.z_m()}) EXPECT_LE(std::abs(v), kMaxTranslation_m + 1e-12);
    EXPECT_LE(std::abs(p.roll_deg()), kMaxRollPitch_deg + 1e-9);
    EXPECT_LE(std::abs(p.pitch_deg()), kMaxRollPitch_deg + 1e-9);
    EXPECT_LE(std::abs(p.yaw_deg()), kMaxYaw_deg + 1e-9);
    max_pitch_deg = std::max(max_pitch_deg, p.pitch_deg());
    max_abs_x_m = std::max(max_abs_x_m, std::abs(p.x_m()));
    if (first_t < 0) first_t = s.sim_time_s();
    last_t = s.sim_time_s();
    ++with_platform;
  });
  EXPECT_GT(with_platform, 20);
  // The platform cued the acceleration: a surge onset and a nose-up tilt.
  EXPECT_GT(max_abs_x_m, 0.005);
  EXPECT_GT(max_pitch_deg, 2.0);
  const auto final_state = instructor_->LatestState();
  ASSERT_TRUE(final_state);
  // Measured, not left at its default: a platform ran for every step.
  EXPECT_GT(final_state->loop().motion_cost_us(), 0.0);
  std::printf("motion cueing in the loop: %.2f us per step (1 platform); physics step %.0f us\n",
              final_state->loop().motion_cost_us(), final_state->loop().step_cost_us());

  // The controller got the same stream: ~100 datagrams per second of sim
  // time, sequence +1 each, sim time increasing, all decodable.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto got = controller.Received();
  EXPECT_EQ(controller.bad(), 0);
  ASSERT_GT(got.size(), 100u);
  int gaps = 0;
  for (size_t i = 1; i < got.size(); ++i) {
    EXPECT_EQ(got[i].platform_id, 7u);
    EXPECT_GT(got[i].sequence, got[i - 1].sequence);
    EXPECT_GT(got[i].sim_time_s, got[i - 1].sim_time_s);
    gaps += got[i].sequence != got[i - 1].sequence + 1;
    for (float l : got[i].lengths_m) {
      EXPECT_GE(l, 0.62f - 1e-6f);
      EXPECT_LE(l, 1.22f + 1e-6f);
    }
  }
  EXPECT_LE(gaps, 1) << "loopback should lose no datagrams";
  const double span_s = got.back().sim_time_s - got.front().sim_time_s;
  const double rate_hz = static_cast<double>(got.back().sequence - got.front().sequence) / span_s;
  std::printf("datagrams: %zu over %.2f s of sim time = %.2f Hz (sim time %.2f..%.2f in states)\n",
              got.size(), span_s, rate_hz, first_t, last_t);
  EXPECT_NEAR(rate_hz, 100.0, 1.0);
  std::filesystem::remove_all(dir);
}

TEST_F(Platform, ResetGlidesBackAndARemovedBoatDropsItsPlatform) {
  const auto dir = TempDir();
  StartWithMotion(Write(dir / "motion.json", R"({"name": "bay-1", "boat": "red"})"));
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  auto alice = Connect(wire::ROLE_TRAINEE, "alice", "red");
  ForEachState(5.0, [&](const wire::State&) { alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0); });
  alice->SendControls(0.0, wire::GEAR_NEUTRAL, 0.0);
  auto before = AfterSim(0.05);
  ASSERT_TRUE(before);
  const double pitch0 = Boat(*before, "red")->platform().pitch_deg();
  EXPECT_GT(pitch0, 2.0) << "tilted nose up while accelerating";

  // Reset: the platform glides back (no jump beyond the 60 deg/s rate limit).
  wire::Command reset;
  reset.mutable_reset_boat()->set_boat_id(Boat(*before, "red")->id());
  ASSERT_TRUE(Run(reset).ok());
  double last_pitch = pitch0, last_t = before->sim_time_s();
  ForEachState(4.0, [&](const wire::State& s) {
    const wire::BoatState* red = Boat(s, "red");
    ASSERT_TRUE(red && red->has_platform());
    const double dt = s.sim_time_s() - last_t;
    EXPECT_LE(std::abs(red->platform().pitch_deg() - last_pitch), 60.0 * dt + 1e-6);
    last_pitch = red->platform().pitch_deg();
    last_t = s.sim_time_s();
  });
  EXPECT_LT(std::abs(last_pitch), 1.0) << "back near neutral after the reset";

  // Removed: no platform data for it; respawned by name: the platform follows it again.
  const uint32_t id = Boat(*AfterSim(0.0), "red")->id();
  wire::Command remove;
  remove.mutable_remove_boat()->set_boat_id(id);
  ASSERT_TRUE(Run(remove).ok());
  auto s = AfterSim(0.1);
  ASSERT_TRUE(s);
  EXPECT_EQ(Boat(*s, "red"), nullptr);
  wire::Command spawn;
  spawn.mutable_spawn_boat()->set_name("red");
  ASSERT_TRUE(Run(spawn).ok());
  s = AfterSim(0.1);
  ASSERT_TRUE(s && Boat(*s, "red"));
  EXPECT_TRUE(Boat(*s, "red")->has_platform());
  spawn.mutable_spawn_boat()->set_name("green");
  ASSERT_TRUE(Run(spawn).ok());
  s = AfterSim(0.1);
  ASSERT_TRUE(s && Boat(*s, "green"));
  EXPECT_FALSE(Boat(*s, "green")->has_platform());
  std::filesystem::remove_all(dir);
}

TEST_F(Platform, TwoPlatformsOnOneBoatAreRefused) {
  const auto dir = TempDir();
  const std::string f = Write(dir / "motion.json", R"({"platforms": [
      {"name": "a", "boat": "red"}, {"name": "b", "boat": "red"}]})");
  try {
    StartWithMotion(f);
    FAIL() << "started";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("platforms[1] 'b': boat: 'red' already has platform 0"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST_F(Platform, InstructorStateShowsThePlatformPoseAndLengths) {
  const auto dir = TempDir();
  StartWithMotion(Write(dir / "motion.json", R"({"name": "bay-1", "boat": "red"})"));
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 40, 0, 0}}));
  ASSERT_TRUE(AfterSim(0.2));
  std::string cmd = "COXSWAIN_TOKEN=";
  cmd.append(kToken).append(" " COXSWAIN_BINARY_DIR "/client/coxswain-instructor -p ");
  cmd.append(std::to_string(server_->port())).append(" state");
  RunResult r = Shell(cmd + " 2>/dev/null");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("platform bay-1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lengths 0."), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("platform", r.out.find("platform bay-1") + 1), std::string::npos)
      << "only red has a platform:\n" << r.out;
  r = Shell(cmd + " --json 2>/dev/null");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  int platforms = 0;
  for (const auto& b : j["boats"]) {
    if (!b.contains("platform")) continue;
    ++platforms;
    EXPECT_EQ(b["name"], "red");
    EXPECT_EQ(b["platform"]["lengths_m"].size(), 6u);
    EXPECT_TRUE(b["platform"].contains("pitch_deg"));
  }
  EXPECT_EQ(platforms, 1);
  std::filesystem::remove_all(dir);
}

TEST(PlatformConfig, ABadMotionConfigStopsTheServerNamingTheField) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("coxswain-motion-bad-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string server = COXSWAIN_BINARY_DIR "/server/coxswain-server --listen 127.0.0.1 -p 0 ";
  // --motion FILE with a bad value.
  const std::string bad =
      Write(dir / "bad.json", R"({"name": "bay", "boat": "red", "washout": {"tilt": {"zeta": -1}}})");
  RunResult r = Shell(server + "--motion " + bad + " 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("bad.json: washout.tilt.zeta: must be > 0"), std::string::npos) << r.out;
  // Inline in the server config, an unknown key.
  const std::string cfg =
      Write(dir / "server.json", R"({"motion": {"boat": "red", "udp": {"prot": 7600}}})");
  r = Shell(server + "--config " + cfg + " 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("server.json: motion: udp.prot: unknown key"), std::string::npos) << r.out;
  // A file next to the config that does not exist.
  const std::string missing = Write(dir / "missing.json", R"({"motion": "nowhere.json"})");
  r = Shell(server + "--config " + missing + " 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("nowhere.json: (file): cannot be opened"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(PlatformConfig, TheExampleServerConfigWithAPlatformLoads) {
  const app::ServerConfig c =
      app::LoadServerConfig(COXSWAIN_SOURCE_DIR "/deploy/server-with-platform.json");
  ASSERT_EQ(c.motion.size(), 1u);
  EXPECT_EQ(c.motion[0].boat, "red");
  EXPECT_TRUE(c.motion[0].udp.enabled);
  EXPECT_DOUBLE_EQ(c.motion[0].udp.rate_hz, 100.0);
}

}  // namespace
}  // namespace cox::testing
