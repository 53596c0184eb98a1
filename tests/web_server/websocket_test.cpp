// The wire protocol over WebSocket (ws://HOST:WEB_PORT/ws) against the real
// server: the same handshake, roles, commands, states and errors as TCP, one
// binary WebSocket message per protobuf message.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "web_test.h"

namespace cox::testing {
namespace {

using namespace std::chrono_literals;

bool IsState(const wire::ServerMessage& m) { return m.has_state(); }

wire::ClientMessage WindCommand(uint64_t request_id, double speed_mps, double from_deg) {
  wire::ClientMessage m;
  m.mutable_command()->set_request_id(request_id);
  m.mutable_command()->mutable_wind()->set_speed_mps(speed_mps);
  m.mutable_command()->mutable_wind()->set_from_deg(from_deg);
  return m;
}

class WebSocketTest : public WebTest {
 protected:
  void SetUp() override {
    StartWebServer();
    Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 30, 0, 0}}));
  }
};

TEST_F(WebSocketTest, ObserverGetsWelcomeThenStatesWithTheBoats) {
  WsClient ws(web_port());
  auto welcome = ws.Hello(wire::ROLE_OBSERVER, "browser");
  ASSERT_TRUE(welcome && welcome->has_welcome()) << (welcome ? welcome->DebugString() : "closed");
  EXPECT_EQ(welcome->welcome().role(), wire::ROLE_OBSERVER);
  EXPECT_EQ(welcome->welcome().protocol_version(), wire::kProtocolVersion);
  EXPECT_GT(welcome->welcome().session_id(), 0u);
  EXPECT_DOUBLE_EQ(welcome->welcome().state_rate_hz(), 60.0);
  // States follow, each a binary message with both boats, ticks increasing.
  auto first = ws.ReadUntil(IsState);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->state().boats_size(), 2);
  EXPECT_EQ(first->state().boats(0).name(), "red");
  EXPECT_EQ(first->state().boats(1).name(), "blue");
  auto later = ws.ReadUntil(IsState);
  ASSERT_TRUE(later);
  EXPECT_GT(later->state().tick(), first->state().tick());
  EXPECT_EQ(ws.text_messages(), 0u);
  EXPECT_EQ(ws.unparsed(), 0u);
}

TEST_F(WebSocketTest, InstructorWithTheTokenSetsTheWind) {
  auto ws = WsConnect(wire::ROLE_INSTRUCTOR, "ines-web", kToken);
  ws->Send(WindCommand(7, 12.0, 90.0));
  auto result = ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_result(); });
  ASSERT_TRUE(result);
  EXPECT_EQ(result->result().request_id(), 7u);
  EXPECT_TRUE(result->result().ok()) << result->result().reason();
  // Later states carry the new wind, to the browser and to a TCP client alike.
  auto st = ws->ReadUntil([](const wire::ServerMessage& m) {
    return m.has_state() && m.state().environment().wind().speed_mps() == 12.0;
  });
  ASSERT_TRUE(st);
  EXPECT_DOUBLE_EQ(st->state().environment().wind().from_deg(), 90.0);
  const auto tcp = AfterSim(0.1);
  ASSERT_TRUE(tcp);
  EXPECT_DOUBLE_EQ(tcp->environment().wind().speed_mps(), 12.0);
}

TEST_F(WebSocketTest, ObserverCommandIsUnauthorisedAndNothingChanges) {
  const double wind0 = AfterSim(0.05)->environment().wind().speed_mps();
  auto ws = WsConnect(wire::ROLE_OBSERVER, "browser");
  ws->Send(WindCommand(3, 25.0, 180.0));
  auto err = ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_error(); });
  ASSERT_TRUE(err);
  EXPECT_EQ(err->error().code(), wire::ERROR_UNAUTHORISED);
  EXPECT_EQ(err->error().request_id(), 3u);
  EXPECT_NE(err->error().reason().find("instructor"), std::string::npos) << err->error().reason();
  // Still connected and watching; the wind is what it was.
  auto st = ws->ReadUntil(IsState);
  ASSERT_TRUE(st);
  EXPECT_FALSE(ws->closed());
  EXPECT_DOUBLE_EQ(AfterSim(0.2)->environment().wind().speed_mps(), wind0);
  EXPECT_DOUBLE_EQ(st->state().environment().wind().speed_mps(), wind0);
}

TEST_F(WebSocketTest, WrongTokenIsRefusedAndClosed) {
  WsClient ws(web_port());
  auto m = ws.Hello(wire::ROLE_INSTRUCTOR, "mallory", "not-the-token");
  ASSERT_TRUE(m && m->has_refused()) << (m ? m->DebugString() : "closed");
  EXPECT_EQ(m->refused().code(), wire::REFUSAL_BAD_TOKEN);
  EXPECT_FALSE(ws.Read());
  EXPECT_TRUE(ws.closed());
  EXPECT_EQ(ws.error(), websocket::error::closed) << ws.error().message();
}

TEST_F(WebSocketTest, TraineeOverWebSocketDrivesItsBoat) {
  WsClient ws(web_port());
  auto welcome = ws.Hello(wire::ROLE_TRAINEE, "alice", "", "red");
  ASSERT_TRUE(welcome && welcome->has_welcome()) << (welcome ? welcome->DebugString() : "closed");
  EXPECT_EQ(welcome->welcome().boat_name(), "red");
  const auto start = AfterSim(0.0);
  ASSERT_TRUE(start);
  wire::ClientMessage c;
  c.mutable_controls()->set_throttle(1.0);
  c.mutable_controls()->set_gear(wire::GEAR_FORWARD);
  ws.Send(c);
  const auto end = AfterSim(8.0);
  ASSERT_TRUE(end);
  const auto *r0 = Boat(*start, "red"), *r1 = Boat(*end, "red");
  const auto *b0 = Boat(*start, "blue"), *b1 = Boat(*end, "blue");
  ASSERT_TRUE(r0 && r1 && b0 && b1);
  EXPECT_DOUBLE_EQ(r1->throttle(), 1.0);
  EXPECT_EQ(r1->gear(), wire::GEAR_FORWARD);
  EXPECT_EQ(r1->owner(), "alice");
  EXPECT_GT(r1->speed_kn(), 3.0);
  // Red made way under its throttle; blue (nobody at its helm) stayed idle.
  const auto moved = [](const wire::BoatState& a, const wire::BoatState& b) {
    return std::hypot(a.position_m().x() - b.position_m().x(),
                      a.position_m().y() - b.position_m().y());
  };
  EXPECT_GT(moved(*r0, *r1), 5.0);
  EXPECT_GT(moved(*r0, *r1), moved(*b0, *b1) + 3.0);
  EXPECT_DOUBLE_EQ(b1->throttle(), 0.0);
}

TEST_F(WebSocketTest, TextMessageGetsAnErrorAndClosesOnlyThatClient) {
  auto bystander = WsConnect(wire::ROLE_OBSERVER, "bystander");
  auto ws = WsConnect(wire::ROLE_OBSERVER, "typist");
  ws->SendText("{\"hello\": {}}");
  auto err = ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_error(); });
  ASSERT_TRUE(err);
  EXPECT_EQ(err->error().code(), wire::ERROR_MALFORMED_FRAME);
  EXPECT_NE(err->error().reason().find("text messages are not part of the protocol"),
            std::string::npos)
      << err->error().reason();
  // Then the close frame (1003: a data type the endpoint cannot accept).
  EXPECT_FALSE(ws->ReadUntil([](const wire::ServerMessage&) { return false; }, 5.0));
  EXPECT_EQ(ws->error(), websocket::error::closed) << ws->error().message();
  EXPECT_EQ(ws->close_code(), websocket::close_code::unknown_data);
  // The other client keeps receiving.
  auto a = bystander->ReadUntil(IsState);
  auto b = bystander->ReadUntil(IsState);
  ASSERT_TRUE(a && b);
  EXPECT_GT(b->state().tick(), a->state().tick());
}

TEST_F(WebSocketTest, GarbageBinaryIsMalformedAndCloses) {
  WsClient ws(web_port());
  ws.SendBinary(std::string("\xff\xff\xff\xff garbage", 12));
  auto err = ws.Read();
  ASSERT_TRUE(err && err->has_error()) << (err ? err->DebugString() : "closed");
  EXPECT_EQ(err->error().code(), wire::ERROR_MALFORMED_FRAME);
  EXPECT_FALSE(ws.Read());
  EXPECT_EQ(ws.error(), websocket::error::closed) << ws.error().message();
  // The server took no harm.
  EXPECT_TRUE(AfterSim(0.1));
  EXPECT_TRUE(WsConnect(wire::ROLE_OBSERVER, "next")->ReadUntil(IsState));
}

TEST_F(WebSocketTest, MessageWithALengthPrefixIsMalformedAfterHello) {
  // A TCP-style frame (prefix + payload) is not what /ws carries.
  auto ws = WsConnect(wire::ROLE_OBSERVER, "browser");
  wire::ClientMessage ping;
  ping.mutable_ping()->set_client_stamp_ns(1);
  ws->SendBinary(wire::EncodeMessage(ping));
  auto err = ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_error(); });
  ASSERT_TRUE(err);
  EXPECT_EQ(err->error().code(), wire::ERROR_MALFORMED_FRAME);
}

TEST_F(WebSocketTest, FirstMessageMustBeHello) {
  WsClient ws(web_port());
  wire::ClientMessage ping;
  ping.mutable_ping()->set_client_stamp_ns(1);
  ws.Send(ping);
  auto err = ws.Read();
  ASSERT_TRUE(err && err->has_error()) << (err ? err->DebugString() : "closed");
  EXPECT_EQ(err->error().code(), wire::ERROR_UNEXPECTED);
  EXPECT_FALSE(ws.Read());
}

TEST_F(WebSocketTest, PingIsAnsweredWithPong) {
  auto ws = WsConnect(wire::ROLE_OBSERVER, "browser");
  wire::ClientMessage ping;
  ping.mutable_ping()->set_client_stamp_ns(12345);
  ws->Send(ping);
  auto pong = ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_pong(); });
  ASSERT_TRUE(pong);
  EXPECT_EQ(pong->pong().client_stamp_ns(), 12345u);
}

TEST_F(WebSocketTest, OversizedMessageGetsTheErrorAndCloses) {
  // The test server accepts 64 KiB messages.
  auto ws = WsConnect(wire::ROLE_CHANNEL, "cam");
  ws->Send(FrameMessage("big", 1, 100 * 1024));
  auto err = ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_error(); });
  ASSERT_TRUE(err);
  EXPECT_EQ(err->error().code(), wire::ERROR_OVERSIZED_FRAME);
  EXPECT_NE(err->error().reason().find("65536"), std::string::npos) << err->error().reason();
  EXPECT_FALSE(ws->ReadUntil([](const wire::ServerMessage&) { return false; }, 5.0));
  EXPECT_TRUE(ws->closed());
  EXPECT_EQ(ws->close_code(), websocket::close_code::too_big);
  // Nothing was relayed: no channel went live.
  auto list = instructor_->ListChannels();
  ASSERT_TRUE(list);
  EXPECT_EQ(list->channels_size(), 0);
}

TEST_F(WebSocketTest, ChannelFramesReachAWebSocketSubscriber) {
  auto ws = WsConnect(wire::ROLE_OBSERVER, "browser");
  wire::ClientMessage sub;
  sub.mutable_subscribe_video()->set_channel("cam0");
  ws->Send(sub);
  ASSERT_TRUE(ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_channel_list(); }));
  auto channel = Connect(wire::ROLE_CHANNEL, "cam");
  ASSERT_TRUE(channel->Send(FrameMessage("cam0", 1, 20 * 1000)));
  auto f = ws->ReadUntil([](const wire::ServerMessage& m) { return m.has_channel_frame(); });
  ASSERT_TRUE(f);
  EXPECT_EQ(f->channel_frame().sequence(), 1u);
  EXPECT_EQ(f->channel_frame().jpeg().size(), 20u * 1000);
}

// Newest State, not a backlog, over WebSocket (issue 18 item 2): a tab that
// stops reading for 4 s reaches the newest State after at most what the
// socket buffers held, with a jump in ticks. Catches "server queues every
// State" (tests/mutation/mutants.txt).
TEST_F(WebSocketTest, ASlowTabGetsTheNewestStateNotABacklog) {
  WsClient slow(web_port(), 4096);
  ASSERT_TRUE(slow.Hello(wire::ROLE_OBSERVER, "slow-tab"));
  const auto first = slow.ReadUntil(IsState);
  ASSERT_TRUE(first);
  std::this_thread::sleep_for(4s);
  const uint64_t newest = instructor_->LatestState()->tick();
  std::vector<uint64_t> ticks;
  for (;;) {
    const auto m = slow.ReadUntil(IsState);
    ASSERT_TRUE(m) << "the slow tab was closed after " << ticks.size() << " States";
    ticks.push_back(m->state().tick());
    if (m->state().tick() >= newest) break;
    ASSERT_LT(ticks.size(), 2000u);
  }
  uint64_t max_gap = 0;
  for (size_t i = 1; i < ticks.size(); ++i) max_gap = std::max(max_gap, ticks[i] - ticks[i - 1]);
  const uint64_t published = newest - first->state().tick();
  std::printf("slow tab: %zu States of %llu published to reach the newest; largest jump %llu\n",
              ticks.size(), static_cast<unsigned long long>(published),
              static_cast<unsigned long long>(max_gap));
  ASSERT_GT(published, 60u) << "the loop published too few States to tell";
  EXPECT_LT(ticks.size(), published / 2) << "States were queued for the slow tab";
  EXPECT_GT(max_gap, published / 4) << "no jump: the slow tab got a backlog";
}

TEST_F(WebSocketTest, ClientThatNeverReadsDoesNotSlowTheOthersOrGrowMemory) {
  // A browser tab that subscribed and froze: tiny receive buffer, never reads.
  WsClient stalled(web_port(), 4096);
  ASSERT_TRUE(stalled.Hello(wire::ROLE_OBSERVER, "frozen-tab"));
  wire::ClientMessage sub;
  sub.mutable_subscribe_video()->set_channel("cam0");
  stalled.Send(sub);
  // A browser that reads, on its own thread, counting what it gets.
  auto reader = WsConnect(wire::ROLE_OBSERVER, "reader");
  reader->Send(sub);
  std::atomic<bool> stop{false};
  std::atomic<uint64_t> states{0}, frames{0}, newest{0};
  std::thread t([&] {
    while (!stop) {
      auto m = reader->Read(1.0);
      if (!m) break;
      if (m->has_state()) ++states;
      if (m->has_channel_frame()) {
        ++frames;
        newest = m->channel_frame().sequence();
      }
    }
  });
  auto channel = Connect(wire::ROLE_CHANNEL, "cam");
  std::this_thread::sleep_for(200ms);

  // 60 KB frames at ~200 Hz for 2 s: 24 MB, were anything queued for the frozen tab.
  const long rss0 = RssKiB();
  const uint64_t states0 = states;
  const uint64_t tick0 = instructor_->LatestState()->tick();
  const auto t0 = std::chrono::steady_clock::now();
  const uint64_t n = 400;
  for (uint64_t s = 1; s <= n; ++s) {
    ASSERT_TRUE(channel->Send(FrameMessage("cam0", s, 60 * 1000)));
    std::this_thread::sleep_for(5ms);
  }
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (newest < n && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long rss1 = RssKiB();
  const uint64_t got_states = states - states0;
  // What the loop published meanwhile (a slow build publishes fewer).
  const uint64_t published = instructor_->LatestState()->tick() - tick0;
  stop = true;
  t.join();
  // The reading browser kept up: the newest frame, most frames, states at the rate.
  EXPECT_EQ(newest.load(), n);
  EXPECT_GT(frames.load(), n / 4);
  EXPECT_GT(published, 0u);
  EXPECT_GT(static_cast<double>(got_states), 0.7 * static_cast<double>(published))
      << got_states << " of " << published << " states in " << wall_s << " s";
  // Server, channel and browsers in this process: far below the 24 MB sent.
  EXPECT_LT(rss1 - rss0, 8 * 1024) << "RSS " << rss0 << " -> " << rss1 << " KiB";
  EXPECT_FALSE(channel->closed());
  EXPECT_TRUE(channel->TakeErrors().empty());
  // The frozen tab was kept (replaced, not queued): reading again, it gets
  // the newest frame after far fewer than were sent.
  uint64_t stalled_frames = 0, stalled_newest = 0;
  while (stalled_newest < n) {
    auto m = stalled.Read(10.0);
    ASSERT_TRUE(m) << "frozen tab was disconnected: " << stalled.error().message();
    ASSERT_FALSE(m->has_error()) << m->error().reason();
    if (m->has_channel_frame()) {
      ++stalled_frames;
      stalled_newest = m->channel_frame().sequence();
    }
  }
  EXPECT_LT(stalled_frames, n / 2) << "frames were queued for the frozen tab";
  std::printf(
      "frozen tab: %llu of %llu frames; reader: %llu frames, %llu of %llu states in %.1f s; "
      "RSS %+ld KiB\n",
      static_cast<unsigned long long>(stalled_frames), static_cast<unsigned long long>(n),
      static_cast<unsigned long long>(frames.load()), static_cast<unsigned long long>(got_states),
      static_cast<unsigned long long>(published), wall_s, rss1 - rss0);
}

}  // namespace
}  // namespace cox::testing

namespace cox::testing {
namespace {

/// The upgrade request a browser on `origin` sends for /ws.
HttpReply Upgrade(uint16_t port, const std::string& origin) {
  namespace http = beast::http;
  boost::asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> req{http::verb::get, "/ws", 11};
  const std::string host = "127.0.0.1:" + std::to_string(port);
  req.set(http::field::host, host);
  req.set(http::field::upgrade, "websocket");
  req.set(http::field::connection, "Upgrade");
  req.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  req.set(http::field::sec_websocket_version, "13");
  if (!origin.empty()) req.set(http::field::origin, origin == "self" ? "http://" + host : origin);
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  http::read_header(stream, buffer, parser);
  HttpReply r;
  r.status = parser.get().result_int();
  if (r.status != 101) http::read(stream, buffer, parser);
  r.body = parser.get().body();
  return r;
}

TEST_F(WebSocketTest, APageOfAnotherSiteCannotOpenTheProtocol) {
  StartWebServer();
  // Another site's page in the instructor's browser (cross-site WebSocket).
  const auto evil = Upgrade(web_port(), "http://evil.example");
  EXPECT_EQ(evil.status, 403u);
  EXPECT_NE(evil.body.find("origin http://evil.example refused"), std::string::npos) << evil.body;
  // The console's own origin and non-browser clients (no Origin) are fine.
  EXPECT_EQ(Upgrade(web_port(), "self").status, 101u);
  EXPECT_EQ(Upgrade(web_port(), "").status, 101u);
}

TEST_F(WebSocketTest, AnOriginListedInTheConfigMayOpenTheProtocol) {
  app::ServerConfig c;
  c.allowed_origins = {"https://console.centre.example"};
  StartWebServer(true, 4.0, c);
  EXPECT_EQ(Upgrade(web_port(), "https://console.centre.example").status, 101u);
  EXPECT_EQ(Upgrade(web_port(), "https://console.centre.example.evil").status, 403u);
}

}  // namespace
}  // namespace cox::testing
