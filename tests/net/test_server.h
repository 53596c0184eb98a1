#pragma once
// A REAL coxswain-server (World, loop, sessions) in-process on a free
// loopback port, for the integration tests; plus client helpers.

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>

#include "app/server.h"
#include "common/connection.h"
#include "wire/framing.h"

namespace cox::testing {

struct RunResult {
  int status{-1};
  std::string out;
};

/// Runs a shell command, capturing stdout; returns the exit status.
inline RunResult Shell(const std::string& cmd) {
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline constexpr const char* kToken = "test-token";

/// A channel's frame of `jpeg_bytes` stand-in bytes, sequence `seq`.
inline wire::ClientMessage FrameMessage(const std::string& channel, uint64_t seq,
                                        size_t jpeg_bytes) {
  wire::ClientMessage m;
  auto* f = m.mutable_channel_frame();
  f->set_channel(channel);
  f->set_boat_id(1);
  f->set_camera("helm");
  f->set_sim_time_s(0.1 * static_cast<double>(seq));
  f->set_width(640);
  f->set_height(480);
  // Stand-in bytes (the decoding is checked with the real channel, tests/channel).
  std::string jpeg(jpeg_bytes, static_cast<char>('A' + seq % 26));
  f->set_jpeg(jpeg);
  f->set_sequence(seq);
  return m;
}

/// This process's resident memory [KiB] (server and clients in one process).
inline long RssKiB() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

/// The shell command running the real coxswain-instructor against `port`
/// (stderr dropped), for Shell().
inline std::string InstructorCommand(uint16_t port, const std::string& args,
                                     const std::string& token = kToken) {
  // Built with append: GCC 12 warns falsely (-Wrestrict) on chained operator+.
  std::string cmd = "COXSWAIN_TOKEN=";
  cmd.append(token).append(" ").append(COXSWAIN_BINARY_DIR "/client/coxswain-instructor -p ");
  cmd.append(std::to_string(port)).append(" ").append(args).append(" 2>/dev/null");
  return cmd;
}

/// A raw observer socket on loopback `port` with a 4 KiB receive buffer that
/// has said Hello as `identity` and reads only when the test does: a client
/// that stalls or reads slowly.
inline boost::asio::ip::tcp::socket RawObserver(boost::asio::io_context& ioc, uint16_t port,
                                                const std::string& identity) {
  namespace asio = boost::asio;
  asio::ip::tcp::socket s(ioc);
  s.open(asio::ip::tcp::v4());
  s.set_option(asio::socket_base::receive_buffer_size(4096));
  s.connect({asio::ip::make_address("127.0.0.1"), port});
  wire::ClientMessage h;
  h.mutable_hello()->set_protocol_version(wire::kProtocolVersion);
  h.mutable_hello()->set_role(wire::ROLE_OBSERVER);
  h.mutable_hello()->set_identity(identity);
  asio::write(s, asio::buffer(wire::EncodeMessage(h)));
  return s;
}

/// Scenario JSON with boats given as {name, x, y, heading}.
struct TestBoat {
  std::string name;
  double x_m{0}, y_m{0}, heading_deg{0};
};

inline std::string ScenarioJson(const std::vector<TestBoat>& boats, const std::string& env = "{}") {
  // Built with append: GCC 12 warns falsely (-Wrestrict) on chained operator+.
  std::string out = "{\"name\": \"test\", \"environment\": ";
  out.append(env).append(", \"boats\": [");
  for (size_t i = 0; i < boats.size(); ++i) {
    const auto& b = boats[i];
    out.append(i ? "," : "").append("{\"name\":\"").append(b.name);
    out.append("\",\"spawn\":{\"x_m\":").append(std::to_string(b.x_m));
    out.append(",\"y_m\":").append(std::to_string(b.y_m));
    out.append(",\"heading_deg\":").append(std::to_string(b.heading_deg)).append("}}");
  }
  return out.append("]}");
}

/// The events `c` receives until `pred` holds of them all (or 10 s pass).
inline std::vector<wire::Event> EventsUntil(client::Connection* c,
                                            const std::function<bool(const std::vector<wire::Event>&)>& pred) {
  std::vector<wire::Event> all;
  for (int i = 0; i < 200 && !pred(all); ++i) {
    for (auto& e : c->TakeEvents()) all.push_back(std::move(e));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return all;
}

/// Is there an event `what` whose new value contains `text`?
inline bool Has(const std::vector<wire::Event>& es, const std::string& what, const std::string& text) {
  for (const auto& e : es) {
    if (e.what() == what && e.new_value().find(text) != std::string::npos) return true;
  }
  return false;
}

class ServerTest : public ::testing::Test {
 protected:
  /// Starts the server: 120 Hz physics (the envelopes hold there too) at a
  /// fast-forward time scale to keep the tests short.
  void StartServer(double time_scale = 4.0) { StartServer(app::ServerConfig{}, time_scale); }
  /// The same with `c`'s other fields (e.g. a motion config) kept.
  void StartServer(app::ServerConfig c, double time_scale) {
    c.listen_address = "127.0.0.1";
    c.port = 0;
    c.web_port = 0;
    c.physics_rate_hz = 120;
    c.state_rate_hz = 60;
    c.time_scale = time_scale;
    c.instructor_token = kToken;
    c.max_frame_bytes = 64 * 1024;
    c.log_level = "warn";
    spdlog::set_level(spdlog::level::warn);
    server_ = std::make_unique<app::Server>(c);
    server_->Start();
    instructor_ = Connect(wire::ROLE_INSTRUCTOR, "ines");
  }
  void TearDown() override {
    instructor_.reset();
    if (server_) server_->Stop();
  }

  client::ConnectOptions Options(wire::Role role, const std::string& identity) {
    client::ConnectOptions o;
    o.port = server_->port();
    o.role = role;
    o.identity = identity;
    if (role == wire::ROLE_INSTRUCTOR) o.token = kToken;
    return o;
  }
  std::unique_ptr<client::Connection> Connect(wire::Role role, const std::string& identity,
                                              const std::string& boat = "") {
    auto o = Options(role, identity);
    if (!boat.empty()) o.boat_name = boat;
    return std::make_unique<client::Connection>(o);
  }

  /// Loads a scenario through the instructor and checks it was applied.
  void Load(const std::string& json) {
    wire::Command cmd;
    cmd.mutable_load_scenario()->set_json(json);
    const auto r = instructor_->Execute(cmd);
    ASSERT_TRUE(r.ok()) << r.reason();
  }
  wire::CommandResult Run(wire::Command cmd) { return instructor_->Execute(std::move(cmd)); }

  /// The newest state after sim time has advanced by `sim_s` from now.
  std::shared_ptr<const wire::State> AfterSim(double sim_s, client::Connection* c = nullptr) {
    c = c ? c : instructor_.get();
    auto now = c->WaitState(0);
    if (!now) return nullptr;
    const double until = now->sim_time_s() + sim_s;
    return c->WaitFor([&](const wire::State& s) { return s.sim_time_s() >= until; },
                      30.0 + 4.0 * sim_s);
  }

  /// Calls fn on every state for `sim_s` seconds of sim time.
  void ForEachState(double sim_s, const std::function<void(const wire::State&)>& fn) {
    auto now = instructor_->WaitState(0);
    ASSERT_TRUE(now);
    const double until = now->sim_time_s() + sim_s;
    instructor_->WaitFor(
        [&](const wire::State& s) {
          fn(s);
          return s.sim_time_s() >= until;
        },
        30.0 + 4.0 * sim_s);
  }

  static const wire::BoatState* Boat(const wire::State& s, const std::string& name) {
    for (const auto& b : s.boats()) {
      if (b.name() == name) return &b;
    }
    return nullptr;
  }

  std::unique_ptr<app::Server> server_;
  std::unique_ptr<client::Connection> instructor_;
};

}  // namespace cox::testing
