// Sessions over real loopback sockets, with a FAKE snapshot source and a fake
// command sink in place of the real-time loop (unit level; the server tests
// use the real World).
#include <boost/asio/connect.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "common/connection.h"
#include "net/hub.h"
#include "net/listener.h"
#include "wire/framing.h"

namespace cox::net {
namespace {

namespace asio = boost::asio;
using client::Connection;
using client::ConnectError;
using client::ConnectOptions;

class FakeSink : public CommandSink {
 public:
  bool PushCommand(uint64_t, const std::string& who, wire::Command cmd) override {
    std::lock_guard lock(mu);
    commands.push_back(std::move(cmd));
    whos.push_back(who);
    return true;
  }
  void PushControls(uint32_t boat, const wire::Controls& c) override {
    std::lock_guard lock(mu);
    controls.emplace_back(boat, c);
  }
  size_t command_count() {
    std::lock_guard lock(mu);
    return commands.size();
  }
  size_t controls_count() {
    std::lock_guard lock(mu);
    return controls.size();
  }
  std::mutex mu;
  std::vector<wire::Command> commands;
  std::vector<std::string> whos;
  std::vector<std::pair<uint32_t, wire::Controls>> controls;
};

/// A hub and listener on a free loopback port, and a fake loop publishing
/// states of two boats ('red' = 1, 'blue' = 2) at 200 Hz.
class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    HubOptions o;
    o.instructor_token = "s3cret";
    o.max_frame_bytes = 4096;
    o.close_linger_s = 1.0;
    hub_ = std::make_unique<Hub>(ioc_, o, &sink_);
    listener_ = std::make_shared<Listener>(ioc_, *hub_, "127.0.0.1", 0);
    listener_->Start();
    io_ = std::thread([this] { ioc_.run(); });
    publisher_ = std::thread([this] {
      while (!stop_) {
        Publish(std::string(padding_.load(), 'x'));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
    // The first snapshot is there before any client connects.
    while (!hub_->Latest()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  void TearDown() override {
    stop_ = true;
    publisher_.join();
    listener_->Stop();
    hub_->CloseAll();
    work_.reset();
    ioc_.stop();
    io_.join();
  }
  void Publish(const std::string& pad) {
    auto s = std::make_shared<Snapshot>();
    s->tick = ++tick_;
    s->boats = {{1, "red"}, {2, "blue"}};
    wire::ServerMessage m;
    m.mutable_state()->set_tick(s->tick);
    m.mutable_state()->set_server_stamp_ns(SteadyNowNs());
    for (const auto& b : s->boats) {
      auto* bs = m.mutable_state()->add_boats();
      bs->set_id(b.id);
      bs->set_name(b.name + pad);
    }
    s->frame = std::make_shared<const std::string>(wire::EncodeMessage(m));
    hub_->PublishSnapshot(std::move(s));
  }
  ConnectOptions Opts(wire::Role role, const std::string& identity = "") {
    ConnectOptions o;
    o.port = listener_->port();
    o.role = role;
    o.identity = identity;
    return o;
  }
  /// A raw socket for bytes no well-behaved client sends.
  asio::ip::tcp::socket Raw() {
    asio::ip::tcp::socket s(raw_ioc_);
    s.connect({asio::ip::make_address("127.0.0.1"), listener_->port()});
    return s;
  }
  static wire::ServerMessage ReadOne(asio::ip::tcp::socket& s) {
    unsigned char h[4];
    asio::read(s, asio::buffer(h));
    std::string body(wire::ReadFrameLength(h), '\0');
    asio::read(s, asio::buffer(body));
    wire::ServerMessage m;
    m.ParseFromString(body);
    return m;
  }
  static std::string HelloFrame(wire::Role role) {
    wire::ClientMessage m;
    m.mutable_hello()->set_protocol_version(wire::kProtocolVersion);
    m.mutable_hello()->set_role(role);
    return wire::EncodeMessage(m);
  }

  asio::io_context ioc_;
  asio::executor_work_guard<asio::io_context::executor_type> work_{ioc_.get_executor()};
  asio::io_context raw_ioc_;
  FakeSink sink_;
  std::unique_ptr<Hub> hub_;
  std::shared_ptr<Listener> listener_;
  std::thread io_, publisher_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> tick_{0};
  std::atomic<size_t> padding_{0};  // written by a test while the publisher runs
};

TEST_F(SessionTest, ObserverReceivesTheStateStream) {
  Connection c(Opts(wire::ROLE_OBSERVER));
  EXPECT_EQ(c.welcome().role(), wire::ROLE_OBSERVER);
  auto s = c.WaitState(0);
  ASSERT_TRUE(s);
  auto later = c.WaitState(s->tick() + 5);
  ASSERT_TRUE(later);
  EXPECT_EQ(later->boats_size(), 2);
}

TEST_F(SessionTest, TraineeClaimsABoatByNameAndSteersOnlyIt) {
  auto o = Opts(wire::ROLE_TRAINEE, "alice");
  o.boat_name = "blue";
  Connection c(o);
  EXPECT_EQ(c.welcome().boat_id(), 2u);
  EXPECT_EQ(c.welcome().boat_name(), "blue");
  ASSERT_TRUE(c.SendControls(0.5, wire::GEAR_FORWARD, 10));
  // Someone else's boat: refused, nothing reaches the loop.
  wire::ClientMessage m;
  m.mutable_controls()->set_boat_id(1);
  m.mutable_controls()->set_throttle(1.0);
  ASSERT_TRUE(c.Send(m));
  auto e = c.WaitError();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), wire::ERROR_UNAUTHORISED);
  EXPECT_NE(e->reason().find("boat 2 only"), std::string::npos) << e->reason();
  ASSERT_EQ(sink_.controls_count(), 1u);
  EXPECT_EQ(sink_.controls[0].first, 2u);
  EXPECT_DOUBLE_EQ(sink_.controls[0].second.throttle(), 0.5);
}

TEST_F(SessionTest, TraineeCommandsAreRefusedAndNeverReachTheLoop) {
  auto o = Opts(wire::ROLE_TRAINEE, "bob");
  o.boat_id = 1;
  Connection c(o);
  wire::Command cmd;
  cmd.mutable_wind()->set_speed_mps(20);
  const auto r = c.Execute(cmd, 3.0);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.code(), wire::ERROR_UNAUTHORISED);
  EXPECT_NE(r.reason().find("instructor role"), std::string::npos) << r.reason();
  EXPECT_EQ(sink_.command_count(), 0u);
}

TEST_F(SessionTest, ABoatHeldByAnotherIdentityIsRefused) {
  auto a = Opts(wire::ROLE_TRAINEE, "alice");
  a.boat_id = 1;
  Connection ca(a);
  auto b = Opts(wire::ROLE_TRAINEE, "bob");
  b.boat_id = 1;
  try {
    Connection cb(b);
    FAIL() << "bob got alice's boat";
  } catch (const ConnectError& e) {
    EXPECT_EQ(e.code(), wire::REFUSAL_BOAT_TAKEN);
    EXPECT_NE(std::string(e.what()).find("alice"), std::string::npos) << e.what();
  }
}

TEST_F(SessionTest, AReconnectingTraineeGetsItsBoatBack) {
  std::string key;
  {
    auto a = Opts(wire::ROLE_TRAINEE, "carol");
    a.boat_name = "red";
    Connection c(a);
    EXPECT_EQ(c.welcome().boat_id(), 1u);
    key = c.welcome().claim_key();
  }
  // No claim this time: the identity's boat, with the key its Welcome gave.
  auto o = Opts(wire::ROLE_TRAINEE, "carol");
  o.claim_key = key;
  Connection again(o);
  EXPECT_EQ(again.welcome().boat_id(), 1u);
  EXPECT_TRUE(again.SendControls(0.2, wire::GEAR_FORWARD, 0));
  auto none = again.WaitError(0.3);
  EXPECT_FALSE(none) << none->reason();
}

TEST_F(SessionTest, WrongTokenAndWrongVersionAreRefusedClearly) {
  auto o = Opts(wire::ROLE_INSTRUCTOR, "mallory");
  o.token = "guess";
  try {
    Connection c(o);
    FAIL();
  } catch (const ConnectError& e) {
    EXPECT_EQ(e.code(), wire::REFUSAL_BAD_TOKEN);
  }
  // An old client: raw Hello with version 0.
  auto s = Raw();
  wire::ClientMessage m;
  m.mutable_hello()->set_protocol_version(wire::kProtocolVersion + 1);
  m.mutable_hello()->set_role(wire::ROLE_OBSERVER);
  asio::write(s, asio::buffer(wire::EncodeMessage(m)));
  const auto r = ReadOne(s);
  ASSERT_TRUE(r.has_refused());
  EXPECT_EQ(r.refused().code(), wire::REFUSAL_VERSION);
  EXPECT_NE(r.refused().reason().find("speaks version 1"), std::string::npos)
      << r.refused().reason();
}

TEST_F(SessionTest, InstructorCommandsReachTheLoopWithWho) {
  auto o = Opts(wire::ROLE_INSTRUCTOR, "ines");
  o.token = "s3cret";
  Connection c(o);
  wire::ClientMessage m;
  m.mutable_command()->set_request_id(5);
  m.mutable_command()->mutable_pause();
  ASSERT_TRUE(c.Send(m));
  for (int i = 0; i < 200 && sink_.command_count() == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(sink_.command_count(), 1u);
  EXPECT_TRUE(sink_.commands[0].has_pause());
  EXPECT_NE(sink_.whos[0].find("instructor ines"), std::string::npos) << sink_.whos[0];
}

TEST_F(SessionTest, MalformedFrameClosesOnlyThatClient) {
  Connection good(Opts(wire::ROLE_OBSERVER));
  auto s = Raw();
  asio::write(s, asio::buffer(HelloFrame(wire::ROLE_OBSERVER)));
  ASSERT_TRUE(ReadOne(s).has_welcome());
  asio::write(s, asio::buffer(wire::EncodeFrame("\xff\xff\xff garbage")));
  // States may arrive first; the Error comes, then the close.
  wire::ServerMessage m;
  do m = ReadOne(s); while (m.has_state());
  ASSERT_TRUE(m.has_error());
  EXPECT_EQ(m.error().code(), wire::ERROR_MALFORMED_FRAME);
  boost::system::error_code ec;
  char b;
  asio::read(s, asio::buffer(&b, 1), ec);
  EXPECT_EQ(ec, asio::error::eof);
  // The other client is still served.
  auto now = good.LatestState();
  ASSERT_TRUE(now);
  EXPECT_TRUE(good.WaitState(now->tick()));
}

TEST_F(SessionTest, OversizedFrameGetsAnErrorBeforeItsPayloadIsRead) {
  auto s = Raw();
  const unsigned char h[4] = {0x00, 0x10, 0x00, 0x00};  // 1 MiB > 4096
  asio::write(s, asio::buffer(h));
  asio::write(s, asio::buffer(std::string(8192, 'z')));
  const auto m = ReadOne(s);
  ASSERT_TRUE(m.has_error());
  EXPECT_EQ(m.error().code(), wire::ERROR_OVERSIZED_FRAME);
  EXPECT_NE(m.error().reason().find("maximum of 4096"), std::string::npos) << m.error().reason();
}

TEST_F(SessionTest, TruncatedFrameAtEndOfStreamGetsAnError) {
  auto s = Raw();
  const std::string f = HelloFrame(wire::ROLE_OBSERVER);
  asio::write(s, asio::buffer(f.data(), f.size() - 2));
  s.shutdown(asio::ip::tcp::socket::shutdown_send);
  const auto m = ReadOne(s);
  ASSERT_TRUE(m.has_error());
  EXPECT_EQ(m.error().code(), wire::ERROR_TRUNCATED_FRAME);
}

TEST_F(SessionTest, FirstMessageMustBeHello) {
  auto s = Raw();
  wire::ClientMessage m;
  m.mutable_ping()->set_client_stamp_ns(1);
  asio::write(s, asio::buffer(wire::EncodeMessage(m)));
  const auto r = ReadOne(s);
  ASSERT_TRUE(r.has_error());
  EXPECT_EQ(r.error().code(), wire::ERROR_UNEXPECTED);
}

TEST_F(SessionTest, StalledClientGetsTheNewestStateNotABacklog) {
  padding_ = 2000;  // ~4 KB states fill the socket buffers quickly
  auto s = Raw();
  asio::write(s, asio::buffer(HelloFrame(wire::ROLE_OBSERVER)));
  Connection good(Opts(wire::ROLE_OBSERVER));
  // Do not read for a while: hundreds of states are published meanwhile.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  auto now = good.LatestState();
  ASSERT_TRUE(now);
  const uint64_t published = now->tick();
  EXPECT_TRUE(good.WaitState(published));
  // Drain what the kernel buffered; what follows is the newest, not a queue.
  uint64_t last = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (std::chrono::steady_clock::now() < until) {
    const auto m = ReadOne(s);
    if (m.has_state()) last = m.state().tick();
    if (last > published) break;
  }
  EXPECT_GT(last, published);
}

}  // namespace
}  // namespace cox::net
