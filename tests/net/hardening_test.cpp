// The protocol port under attack, on a real server (issue 14): silent
// sockets, a full server, a stolen identity, oversized identities, channel
// hoarding, a command flood, bad scenarios, and the server out of file
// descriptors. Each test would pass against the server before the fix only
// if the hole were not there.
#include <gtest/gtest.h>
#include <spdlog/sinks/base_sink.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <atomic>
#include <boost/asio/connect.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "test_server.h"
#include "wire/framing.h"

namespace cox::testing {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;

/// A raw TCP connection to the server's protocol port.
class Raw {
 public:
  explicit Raw(uint16_t port) : socket_(ioc_) {
    socket_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  }
  void Write(const wire::ClientMessage& m) { asio::write(socket_, asio::buffer(wire::EncodeMessage(m))); }
  void WriteBytes(const std::string& b) { asio::write(socket_, asio::buffer(b)); }
  /// The next message, or nullopt when the server closed the connection.
  std::optional<wire::ServerMessage> Read() {
    std::array<unsigned char, 4> len{};
    boost::system::error_code ec;
    asio::read(socket_, asio::buffer(len), ec);
    if (ec) return std::nullopt;
    const uint32_t n = (uint32_t{len[0]} << 24) | (uint32_t{len[1]} << 16) | (uint32_t{len[2]} << 8) | len[3];
    std::string body(n, '\0');
    asio::read(socket_, asio::buffer(body), ec);
    if (ec) return std::nullopt;
    wire::ServerMessage m;
    if (!m.ParseFromString(body)) return std::nullopt;
    return m;
  }
  tcp::socket& socket() { return socket_; }

 private:
  asio::io_context ioc_;
  tcp::socket socket_;
};

wire::ClientMessage Hello(wire::Role role, const std::string& identity, const std::string& token = "") {
  wire::ClientMessage m;
  auto* h = m.mutable_hello();
  h->set_protocol_version(wire::kProtocolVersion);
  h->set_role(role);
  h->set_identity(identity);
  h->set_token(token);
  return m;
}

class HardeningTest : public ServerTest {
 protected:
  void Start(app::ServerConfig c) { StartServer(std::move(c), 4.0); }
};

TEST_F(HardeningTest, SilentSocketsCannotLockOutTheInstructor) {
  app::ServerConfig c;
  c.max_clients = 16;
  c.max_waiting_connections = 32;
  Start(c);
  // 300 connections that never say a word (the attack of the issue).
  std::vector<std::unique_ptr<Raw>> silent;
  for (int i = 0; i < 300; ++i) silent.push_back(std::make_unique<Raw>(server_->port()));
  // The instructor connects in the middle of it and is admitted.
  auto ines = Connect(wire::ROLE_INSTRUCTOR, "ines2");
  EXPECT_EQ(ines->welcome().role(), wire::ROLE_INSTRUCTOR);
  EXPECT_TRUE(ines->WaitState(0));
  // The oldest silent ones were told why and closed.
  const auto m = silent.front()->Read();
  ASSERT_TRUE(m.has_value());
  ASSERT_TRUE(m->has_error());
  EXPECT_EQ(m->error().code(), wire::ERROR_OVERLOADED);
  EXPECT_NE(m->error().reason().find("without a Hello"), std::string::npos) << m->error().reason();
  EXPECT_FALSE(silent.front()->Read().has_value());
}

TEST_F(HardeningTest, ASocketThatNeverSaysHelloIsClosedAfterTheTimeout) {
  app::ServerConfig c;
  c.hello_timeout_s = 0.5;
  Start(c);
  Raw r(server_->port());
  const auto t0 = std::chrono::steady_clock::now();
  const auto m = r.Read();
  ASSERT_TRUE(m.has_value());
  ASSERT_TRUE(m->has_error());
  EXPECT_NE(m->error().reason().find("no Hello within 0.5 s"), std::string::npos) << m->error().reason();
  EXPECT_FALSE(r.Read().has_value());
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(400));
}

TEST_F(HardeningTest, AFullServerStillAdmitsTheInstructor) {
  app::ServerConfig c;
  c.max_clients = 3;
  Start(c);  // the fixture's instructor is one of the 3
  auto a = Connect(wire::ROLE_OBSERVER, "a");
  auto b = Connect(wire::ROLE_OBSERVER, "b");
  try {
    auto d = Connect(wire::ROLE_OBSERVER, "d");
    FAIL() << "a fourth client was admitted to a server of 3";
  } catch (const client::ConnectError& e) {
    EXPECT_EQ(e.code(), wire::REFUSAL_SERVER_FULL) << e.what();
  }
  // An instructor with the token takes a reserved slot; a wrong token does not.
  auto ines = Connect(wire::ROLE_INSTRUCTOR, "ines2");
  EXPECT_TRUE(ines->WaitState(0));
  auto o = Options(wire::ROLE_INSTRUCTOR, "mallory");
  o.token = "guess";
  try {
    client::Connection m(o);
    FAIL();
  } catch (const client::ConnectError& e) {
    EXPECT_NE(e.code(), wire::REFUSAL_UNSPECIFIED) << e.what();
  }
  // A slot frees when one leaves (the reserved instructor counts too).
  a.reset();
  ines.reset();
  std::unique_ptr<client::Connection> e;
  for (int i = 0; i < 100 && !e; ++i) {
    try {
      e = Connect(wire::ROLE_OBSERVER, "e");
    } catch (const client::ConnectError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  EXPECT_TRUE(e);
}

TEST_F(HardeningTest, AnIdentityAloneDoesNotTakeATraineesBoat) {
  app::ServerConfig c;
  c.claim_hold_s = 1.0;
  Start(c);
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 50, 0, 0}}));
  auto alice = Connect(wire::ROLE_TRAINEE, "alice", "red");
  const std::string key = alice->welcome().claim_key();
  EXPECT_EQ(key.size(), 32u);
  // Mallory read "alice" in the State: same identity, no key, while alice steers.
  auto o = Options(wire::ROLE_TRAINEE, "alice");
  o.boat_name = "red";
  try {
    client::Connection m(o);
    FAIL() << "an identity string took a live trainee's boat";
  } catch (const client::ConnectError& e) {
    EXPECT_EQ(e.code(), wire::REFUSAL_BOAT_TAKEN);
    EXPECT_NE(std::string(e.what()).find("claim key"), std::string::npos) << e.what();
  }
  // Alice still steers.
  EXPECT_TRUE(alice->SendControls(0.5, wire::GEAR_FORWARD, 0));
  auto err = alice->WaitError(0.3);
  EXPECT_FALSE(err) << err->reason();
  // Her helm crashes: a wrong key still gets nothing, her key gets the boat back.
  alice.reset();
  o.claim_key = std::string(32, '0');
  EXPECT_THROW(client::Connection m(o), client::ConnectError);
  o.claim_key = key;
  {
    client::Connection back(o);
    EXPECT_EQ(back.welcome().claim_key(), key);
    EXPECT_EQ(back.welcome().boat_name(), "red");
  }
  // Nobody comes back within claim_hold_s: the boat is free for anyone.
  std::this_thread::sleep_for(std::chrono::milliseconds(1300));
  auto bob = Connect(wire::ROLE_TRAINEE, "bob", "red");
  EXPECT_EQ(bob->welcome().boat_name(), "red");
  EXPECT_NE(bob->welcome().claim_key(), key);
}

TEST_F(HardeningTest, IdentitiesAreShortAndPrintable) {
  StartServer();
  // Not UTF-8 at all: protobuf's string check refuses the frame itself.
  {
    Raw r(server_->port());
    r.Write(Hello(wire::ROLE_OBSERVER, "\xff\xfe"));
    const auto m = r.Read();
    ASSERT_TRUE(m.has_value());
    ASSERT_TRUE(m->has_error());
    EXPECT_EQ(m->error().code(), wire::ERROR_MALFORMED_FRAME);
  }
  for (const std::string& bad : {std::string(1000, 'x'), std::string("a\nb"), std::string("tab\there")}) {
    Raw r(server_->port());
    r.Write(Hello(wire::ROLE_OBSERVER, bad));
    const auto m = r.Read();
    ASSERT_TRUE(m.has_value());
    ASSERT_TRUE(m->has_refused()) << m->DebugString().substr(0, 200);
    EXPECT_EQ(m->refused().code(), wire::REFUSAL_BAD_HELLO);
    EXPECT_NE(m->refused().reason().find("identity"), std::string::npos) << m->refused().reason();
  }
  // 64 bytes of UTF-8 (32 two-byte letters) is fine.
  std::string ok;
  for (int i = 0; i < 32; ++i) ok += "\xc3\xa5";
  auto c = Connect(wire::ROLE_OBSERVER, ok);
  EXPECT_TRUE(c->WaitState(0));
}

TEST_F(HardeningTest, AChannelCannotHoardFramesUnderManyNames) {
  StartServer();
  auto ch = Connect(wire::ROLE_CHANNEL, "cam");
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(ch->Send(FrameMessage("cam-" + std::to_string(i), 1, 1000)));
  const auto e = ch->WaitError(5.0);
  ASSERT_TRUE(e);
  EXPECT_NE(e->reason().find("at most 4 channel names"), std::string::npos) << e->reason();
}

TEST_F(HardeningTest, EveryCommandOfAFloodIsAnsweredWithItsRequestId) {
  StartServer();
  Raw r(server_->port());
  r.Write(Hello(wire::ROLE_INSTRUCTOR, "flood", kToken));
  // 5,000 commands in one write: each an empty Command the server refuses.
  constexpr int kN = 5000;
  std::string burst;
  for (int i = 1; i <= kN; ++i) {
    wire::ClientMessage m;
    m.mutable_command()->set_request_id(static_cast<uint64_t>(i));
    burst += wire::EncodeMessage(m);
  }
  r.WriteBytes(burst);
  std::set<uint64_t> answered;
  int overloaded = 0;
  while (answered.size() < static_cast<size_t>(kN)) {
    const auto m = r.Read();
    ASSERT_TRUE(m.has_value()) << "the server closed after " << answered.size() << " results";
    if (!m->has_result()) continue;
    EXPECT_NE(m->result().request_id(), 0u) << m->result().reason();
    answered.insert(m->result().request_id());
    if (m->result().code() == wire::ERROR_OVERLOADED) {
      ++overloaded;
      EXPECT_NE(m->result().reason().find("too many commands pending"), std::string::npos);
    }
  }
  EXPECT_EQ(answered.size(), static_cast<size_t>(kN));
  EXPECT_EQ(*answered.begin(), 1u);
  EXPECT_EQ(*answered.rbegin(), static_cast<uint64_t>(kN));
  std::printf("flood: %d of %d commands refused as overloaded\n", overloaded, kN);
}

TEST_F(HardeningTest, ARefusedScenarioLeavesTheWorldAsItWas) {
  StartServer();
  wire::Command wind;
  wind.mutable_wind()->set_speed_mps(5);
  wind.mutable_wind()->set_from_deg(90);
  ASSERT_TRUE(Run(wind).ok());
  std::string traffic;
  for (int i = 0; i < 65; ++i) {
    traffic += std::string(i ? "," : "") + R"({"name": "t)" + std::to_string(i) +
               R"(", "waypoints": [{"x_m": 0, "y_m": )" + std::to_string(100 * i) + "}]}";
  }
  const std::string env = R"({"wind": {"speed_mps": 20, "from_deg": 200}})";
  for (const auto& [bad, why] : std::vector<std::pair<std::string, std::string>>{
           {R"({"name": "x", "environment": )" + env + R"(, "traffic": [)" + traffic + "]}", "at most 64"},
           {R"({"name": "x", "environment": )" + env + R"(, "boats": [{"name": ")" + std::string(70, 'n') + R"("}]})", "1..64"},
           {R"({"name": "x", "environment": {"wind": {"speed_mps": 20, "from_deg": 400}}})", "wind direction"}}) {
    wire::Command load;
    load.mutable_load_scenario()->set_json(bad);
    const auto r = Run(load);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.reason().find(why), std::string::npos) << r.reason();
    const auto s = AfterSim(0.2);
    ASSERT_TRUE(s);
    EXPECT_DOUBLE_EQ(s->environment().wind().speed_mps(), 5.0) << r.reason();
    EXPECT_DOUBLE_EQ(s->environment().wind().from_deg(), 90.0);
    EXPECT_EQ(s->traffic_size(), 0);
  }
}

TEST_F(HardeningTest, ScenarioFilesAreReadBesideTheLoopAndNeverQuoted) {
  StartServer();
  const auto dir = std::filesystem::temp_directory_path() / ("cox-harden-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "hang.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::ofstream(dir / "secret.json") << "root:x:0:0:TOPSECRET:/root:/bin/bash\n";
  for (const auto& [path, why] : std::vector<std::pair<std::string, std::string>>{
           {fifo, "not a regular file"},
           {"/etc/passwd", "ends in .json"},
           {(dir / "secret.json").string(), "not valid JSON (parse error at line 1, column"}}) {
    wire::Command load;
    load.mutable_load_scenario()->set_path(path);
    const auto r = Run(load);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.reason().find(why), std::string::npos) << r.reason();
    EXPECT_EQ(r.reason().find("TOPSECRET"), std::string::npos) << r.reason();
    EXPECT_EQ(r.reason().find("root:"), std::string::npos) << r.reason();
  }
  // The stream never stopped: States keep coming at their rate.
  EXPECT_TRUE(AfterSim(0.5));
  std::filesystem::remove_all(dir);
}

TEST_F(HardeningTest, BoatFilesAreReadBesideTheLoopBoundedAndNeverBlock) {
  StartServer();
  const auto dir = std::filesystem::temp_directory_path() / ("cox-harden-boat-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "hang.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string big = (dir / "big.json").string();
  std::ofstream(big) << "{\"name\": \"" << std::string(2u << 20, 'x') << "\"}";
  // Before the fix: a FIFO blocked the loop thread in open() for good, and
  // /dev/zero filled memory until the server died.
  for (const auto& [path, why] : std::vector<std::pair<std::string, std::string>>{
           {fifo, "not a regular file"},
           {"/dev/zero", "not a regular file"},
           {big, "bytes; at most 1 MiB"}}) {
    wire::Command spawn;
    spawn.mutable_spawn_boat()->set_name("intruder");
    spawn.mutable_spawn_boat()->set_boat_file(path);
    const auto r = Run(spawn);
    EXPECT_FALSE(r.ok()) << path;
    EXPECT_EQ(r.code(), wire::ERROR_INVALID);
    EXPECT_NE(r.reason().find(why), std::string::npos) << r.reason();
    EXPECT_NE(r.reason().find(path), std::string::npos) << "names the file: " << r.reason();
    EXPECT_LT(r.reason().size(), 400u) << "never quotes the file";
    // Inline scenario JSON whose boat names the file: read beside the loop too.
    wire::Command load;
    load.mutable_load_scenario()->set_json(R"({"name": "x", "boats": [{"name": "b", "boat_file": ")" + path + R"("}]})");
    const auto l = Run(load);
    EXPECT_FALSE(l.ok());
    EXPECT_NE(l.reason().find(why), std::string::npos) << l.reason();
  }
  // The stream never stopped, and no boat was added.
  const auto s = AfterSim(0.5);
  ASSERT_TRUE(s);
  for (const auto& b : s->boats()) EXPECT_NE(b.name(), "intruder");
  std::filesystem::remove_all(dir);
}

TEST_F(HardeningTest, ASessionsCommandsKeepTheirOrderBehindAFileRead) {
  StartServer();
  Raw r(server_->port());
  r.Write(Hello(wire::ROLE_INSTRUCTOR, "orderly", kToken));
  // Spawn "twin" from a boat file (read beside the loop), then at once spawn
  // "twin" again without a file: the second must be the one refused (the
  // name is taken). Had the fileless spawn overtaken the read, the file's
  // spawn would be the one refused.
  wire::ClientMessage a, b;
  a.mutable_command()->set_request_id(1);
  a.mutable_command()->mutable_spawn_boat()->set_name("twin");
  a.mutable_command()->mutable_spawn_boat()->set_boat_file(COXSWAIN_SOURCE_DIR "/deploy/boats/rib750.json");
  b.mutable_command()->set_request_id(2);
  b.mutable_command()->mutable_spawn_boat()->set_name("twin");
  r.WriteBytes(wire::EncodeMessage(a) + wire::EncodeMessage(b));
  std::map<uint64_t, wire::CommandResult> results;
  std::vector<uint64_t> order;
  while (results.size() < 2) {
    const auto m = r.Read();
    ASSERT_TRUE(m.has_value());
    if (!m->has_result()) continue;
    results[m->result().request_id()] = m->result();
    order.push_back(m->result().request_id());
  }
  EXPECT_TRUE(results[1].ok()) << results[1].reason();
  EXPECT_FALSE(results[2].ok());
  EXPECT_NE(results[2].reason().find("a boat named 'twin' exists"), std::string::npos) << results[2].reason();
  EXPECT_EQ(order, (std::vector<uint64_t>{1, 2}));
}

/// Counts log lines that contain a text.
class CountingSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  explicit CountingSink(std::string text) : text_(std::move(text)) {}
  std::atomic<int> count{0};

 protected:
  void sink_it_(const spdlog::details::log_msg& m) override {
    if (std::string_view(m.payload.data(), m.payload.size()).find(text_) != std::string_view::npos) ++count;
  }
  void flush_() override {}

 private:
  std::string text_;
};

TEST_F(HardeningTest, OutOfFileDescriptorsTheServerBacksOffAndRecovers) {
  StartServer();
  auto sink = std::make_shared<CountingSink>("accept on port");
  spdlog::default_logger()->sinks().push_back(sink);
  // Leave this process (server and clients) a few descriptors only.
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &old), 0);
  size_t open_fds = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) (void)e, ++open_fds;
  rlimit tight = old;
  tight.rlim_cur = open_fds + 24;
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &tight), 0);
  // Silent sockets until the process can open no more; the server's
  // accepts then fail with EMFILE while connections wait in its backlog.
  std::vector<std::unique_ptr<Raw>> silent;
  for (int i = 0; i < 60; ++i) {
    try {
      silent.push_back(std::make_unique<Raw>(server_->port()));
    } catch (const std::exception&) {
      break;
    }
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const int lines = sink->count.load();
  // Let go: the server answers again.
  silent.clear();
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &old), 0);
  auto& sinks = spdlog::default_logger()->sinks();
  sinks.erase(std::remove(sinks.begin(), sinks.end(), sink), sinks.end());
  // One report per 10 s, not one per failed accept (937 k in 5 s before).
  EXPECT_LE(lines, 2) << lines << " accept warnings in 2 s";
  std::unique_ptr<client::Connection> c;
  for (int i = 0; i < 100 && !c; ++i) {
    try {
      c = Connect(wire::ROLE_OBSERVER, "after");
    } catch (const client::ConnectError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->WaitState(0));
}

}  // namespace
}  // namespace cox::testing
