// Admission and overload against the real server over real sockets (issue 18
// item 8): the refusals a user meets at the door (no such boat, server full,
// a Hello without who or what), a command flood answered with ERROR_OVERLOADED
// per command, a client that stops reading closed for its send queue while
// the others stream on, and the whole server on two io threads.
#include <boost/asio/connect.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <array>
#include <map>
#include <set>

#include "test_server.h"
#include "wire/framing.h"

namespace cox::testing {
namespace {

namespace asio = boost::asio;

class Admission : public ServerTest {};

/// Connects and returns the refusal (code, reason), or fails the test if admitted.
std::pair<wire::RefusalCode, std::string> Refusal(const client::ConnectOptions& o) {
  try {
    client::Connection c(o);
    ADD_FAILURE() << "admitted " << o.identity;
  } catch (const client::ConnectError& e) {
    return {e.code(), e.what()};
  }
  return {wire::REFUSAL_UNSPECIFIED, ""};
}

TEST_F(Admission, ATraineeClaimingNoSuchBoatIsRefusedWithTheBoatsThereAre) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 40, 0, 0}}));
  auto o = Options(wire::ROLE_TRAINEE, "tess");
  o.boat_name = "green";
  const auto [code, why] = Refusal(o);
  EXPECT_EQ(code, wire::REFUSAL_NO_SUCH_BOAT);
  EXPECT_NE(why.find("no boat named 'green'"), std::string::npos) << why;
  EXPECT_NE(why.find("red"), std::string::npos) << "the refusal lists the boats: " << why;
  EXPECT_NE(why.find("blue"), std::string::npos) << why;
  auto by_id = Options(wire::ROLE_TRAINEE, "tess");
  by_id.boat_id = 77;
  const auto [code2, why2] = Refusal(by_id);
  EXPECT_EQ(code2, wire::REFUSAL_NO_SUCH_BOAT);
  EXPECT_NE(why2.find("no boat 77"), std::string::npos) << why2;
  // The refused trainee changed nothing: red is still free and claimable.
  auto red = Connect(wire::ROLE_TRAINEE, "tess", "red");
  EXPECT_NE(red->welcome().boat_id(), 0u);
}

TEST_F(Admission, AHelloWithoutARoleOrATraineeWithoutAnIdentityIsRefused) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  auto nobody = Options(wire::ROLE_TRAINEE, "");
  nobody.boat_name = "red";
  const auto [code, why] = Refusal(nobody);
  EXPECT_EQ(code, wire::REFUSAL_BAD_HELLO);
  EXPECT_NE(why.find("a trainee needs an identity"), std::string::npos) << why;
  const auto [code2, why2] = Refusal(Options(wire::ROLE_UNSPECIFIED, "x"));
  EXPECT_EQ(code2, wire::REFUSAL_BAD_HELLO);
  EXPECT_NE(why2.find("Hello without a role"), std::string::npos) << why2;
}

TEST_F(Admission, AFullServerRefusesTheNextClientAndTheOthersStreamOn) {
  app::ServerConfig c;
  c.max_clients = 2;  // the instructor of StartServer and one more
  StartServer(c, 4.0);
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  auto olga = Connect(wire::ROLE_OBSERVER, "olga");
  const auto [code, why] = Refusal(Options(wire::ROLE_OBSERVER, "third"));
  EXPECT_EQ(code, wire::REFUSAL_SERVER_FULL);
  EXPECT_NE(why.find("server full (2 clients)"), std::string::npos) << why;
  // Both admitted clients still get States after the refusal.
  ASSERT_TRUE(AfterSim(1.0, olga.get()));
  ASSERT_TRUE(AfterSim(1.0));
  // Once one leaves there is room again.
  olga.reset();
  std::unique_ptr<client::Connection> later;
  for (int i = 0; i < 100 && !later; ++i) {
    try {
      later = Connect(wire::ROLE_OBSERVER, "later");
    } catch (const client::ConnectError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  EXPECT_TRUE(later) << "no room after a client left";
}

// 3,000 commands in one write, while paused (the loop drains them at the
// state rate): more than the queue's 1,024 pending, so some are refused with
// ERROR_OVERLOADED; every command gets exactly one answer with its request id.
TEST_F(Admission, ACommandFloodIsAnsweredPerCommandWithOverloadedAndTheServerGoesOn) {
  app::ServerConfig c;
  c.start_paused = true;
  c.max_frame_bytes = 64 * 1024;
  StartServer(c, 1.0);
  asio::io_context ioc;
  asio::ip::tcp::socket s(ioc);
  s.connect({asio::ip::make_address("127.0.0.1"), server_->port()});
  wire::ClientMessage h;
  h.mutable_hello()->set_protocol_version(wire::kProtocolVersion);
  h.mutable_hello()->set_role(wire::ROLE_INSTRUCTOR);
  h.mutable_hello()->set_identity("flood");
  h.mutable_hello()->set_token(kToken);
  std::string burst = wire::EncodeMessage(h);
  const uint64_t n = 3000;
  for (uint64_t id = 1; id <= n; ++id) {
    wire::ClientMessage m;
    m.mutable_command()->set_request_id(id);
    m.mutable_command()->mutable_send_text()->set_text("x");  // to nobody: refused, cheaply
    burst += wire::EncodeMessage(m);
  }
  asio::write(s, asio::buffer(burst));
  wire::FrameDecoder decoder(4u << 20);
  std::array<char, 64 * 1024> buf{};
  std::string payload;
  std::map<uint64_t, int> answers;
  uint64_t overloaded = 0, overloaded_with_id = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (answers.size() < n && std::chrono::steady_clock::now() < until) {
    boost::system::error_code ec;
    const size_t got = s.read_some(asio::buffer(buf), ec);
    ASSERT_FALSE(ec) << "closed after " << answers.size() << " answers: " << ec.message();
    decoder.Feed(buf.data(), got);
    while (decoder.Next(&payload) == wire::FrameDecoder::Status::kFrame) {
      wire::ServerMessage m;
      ASSERT_TRUE(m.ParseFromString(payload));
      if (!m.has_result()) continue;
      ++answers[m.result().request_id()];
      if (m.result().code() == wire::ERROR_OVERLOADED) {
        ++overloaded;
        if (m.result().request_id() != 0) ++overloaded_with_id;
        EXPECT_NE(m.result().reason().find("too many commands pending"), std::string::npos)
            << m.result().reason();
      }
    }
  }
  std::printf("command flood: %zu of %llu answered, %llu overloaded\n", answers.size(),
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(overloaded));
  EXPECT_EQ(answers.size(), n) << "every command gets an answer";
  for (const auto& [id, count] : answers) {
    EXPECT_EQ(count, 1) << "request " << id;
    EXPECT_TRUE(id >= 1 && id <= n) << "an answer to no command: " << id;
  }
  EXPECT_GT(overloaded, 0u) << "3,000 at once never overflowed the queue";
  EXPECT_EQ(overloaded_with_id, overloaded) << "an overload refusal without its request id";
  // The server goes on: the instructor's command works.
  wire::Command ok;
  ok.mutable_wind()->set_speed_mps(5);
  EXPECT_TRUE(Run(ok).ok());
}

// A client that stops reading while a flood of Events is broadcast is closed
// once its send queue passes max_queue_bytes; nobody else is.
TEST_F(Admission, AClientThatStopsReadingIsClosedForItsQueueAndTheOthersStreamOn) {
  app::ServerConfig c;
  c.max_queue_bytes = 64 * 1024;
  StartServer(c, 4.0);
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  asio::io_context ioc;
  asio::ip::tcp::socket stalled = RawObserver(ioc, server_->port(), "stalled");
  auto olga = Connect(wire::ROLE_OBSERVER, "olga");
  ASSERT_TRUE(olga->WaitState(0));
  // 1,000 wind changes in batches of 40 (each batch's Events, ~4 KB, drain
  // at once to a client that reads): 1,000 Events of ~100 bytes each, far
  // over 64 KiB for the one that does not.
  uint64_t id = 0;
  size_t seen = 0;
  olga->TakeEvents();
  for (int batch = 0; batch < 25; ++batch) {
    for (int k = 0; k < 40; ++k) {
      wire::ClientMessage m;
      m.mutable_command()->set_request_id(++id);
      m.mutable_command()->mutable_wind()->set_speed_mps(1.0 + static_cast<double>(id % 20));
      ASSERT_TRUE(instructor_->Send(m));
    }
    wire::Command sync;
    sync.mutable_wind()->set_speed_mps(3.0);
    const auto r = Run(sync);
    ASSERT_TRUE(r.ok()) << "batch " << batch << ": " << r.reason();
    // The reading clients have this batch's Events before the next one comes.
    const size_t want = static_cast<size_t>(41 * (batch + 1));
    for (int i = 0; i < 400 && seen < want; ++i) {
      seen += olga->TakeEvents().size();
      if (seen < want) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_GE(seen, want) << "olga fell behind at batch " << batch;
    instructor_->TakeEvents();
  }
  // The stalled one reads what its buffers held, then the end of the stream.
  std::array<char, 64 * 1024> buf{};
  boost::system::error_code ec;
  size_t total = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!ec && std::chrono::steady_clock::now() < until) total += stalled.read_some(asio::buffer(buf), ec);
  EXPECT_TRUE(ec == asio::error::eof || ec == asio::error::connection_reset) << ec.message();
  EXPECT_LT(total, 1000u * 80u) << "it was sent everything";
  // Olga was not closed and still streams.
  EXPECT_FALSE(olga->closed());
  ASSERT_TRUE(AfterSim(0.5, olga.get()));
}

// The server on two io threads (io_threads 2): two trainees drive, the
// instructor commands, observers stream, each as on one thread.
TEST_F(Admission, TwoIoThreadsServeTraineesInstructorAndObservers) {
  app::ServerConfig c;
  c.io_threads = 2;
  StartServer(c, 4.0);
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 40, 0, 0}}));
  auto alice = Connect(wire::ROLE_TRAINEE, "alice", "red");
  auto bob = Connect(wire::ROLE_TRAINEE, "bob", "blue");
  std::vector<std::unique_ptr<client::Connection>> watchers;
  for (int i = 0; i < 4; ++i) watchers.push_back(Connect(wire::ROLE_OBSERVER, "w" + std::to_string(i)));
  const auto start = instructor_->WaitState(0);
  ASSERT_TRUE(start);
  // Commands from the instructor while both trainees drive, for 6 s of sim time.
  for (int i = 0; i < 20; ++i) {
    alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
    bob->SendControls(1.0, wire::GEAR_FORWARD, 20.0);
    wire::Command w;
    w.mutable_wind()->set_speed_mps(i);
    EXPECT_TRUE(Run(w).ok());
  }
  const double until = start->sim_time_s() + 6.0;
  const auto end = instructor_->WaitFor(
      [&](const wire::State& s) {
        alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
        bob->SendControls(1.0, wire::GEAR_FORWARD, 20.0);
        return s.sim_time_s() >= until;
      },
      60.0);
  ASSERT_TRUE(end);
  EXPECT_GT(Boat(*end, "red")->speed_kn(), 10.0);
  EXPECT_GT(Boat(*end, "blue")->speed_kn(), 5.0);
  EXPECT_DOUBLE_EQ(Boat(*end, "blue")->helm_deg(), 20.0);
  EXPECT_EQ(end->environment().wind().speed_mps(), 19.0);
  for (auto& w : watchers) {
    const auto s = w->WaitState(end->tick());
    ASSERT_TRUE(s) << "an observer fell off";
    EXPECT_GE(s->tick(), end->tick());
  }
}

}  // namespace
}  // namespace cox::testing
