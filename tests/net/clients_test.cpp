// Pure client pieces: autopilot, helm scripts, the instructor command language.
#include <gtest/gtest.h>

#include "helm/autopilot.h"
#include "helm/script.h"
#include "instructor/command_line.h"

namespace cox {
namespace {

TEST(Autopilot, SteersTowardsTheWaypointAndHoldsSpeed) {
  helm::Autopilot ap({{100, 0}}, 20);
  // Pointing north, waypoint due east: helm to starboard.
  auto o = ap.Update({0, 0, 0, 0}, 0.0);
  EXPECT_GT(o.helm_deg, 30.0);
  EXPECT_GT(o.throttle, 0.5);
  // Pointing east at speed: helm amidships, less throttle above target.
  o = ap.Update({0, 0, 90, 25}, 1.0);
  EXPECT_NEAR(o.helm_deg, 0.0, 1e-9);
  const double over = o.throttle;
  o = ap.Update({0, 0, 90, 15}, 2.0);
  EXPECT_GT(o.throttle, over);
}

TEST(Autopilot, AdvancesThroughWaypointsAndStopsAtTheLast) {
  helm::Autopilot ap(helm::ParseWaypoints("0,50:50,50"), 10);
  EXPECT_EQ(ap.Update({0, 0, 0, 0}, 0).target, 0u);
  EXPECT_EQ(ap.Update({0, 45, 0, 10}, 1).target, 1u);
  const auto o = ap.Update({48, 50, 90, 10}, 2);
  EXPECT_TRUE(o.done);
  EXPECT_EQ(o.throttle, 0.0);
}

TEST(Autopilot, HeadingErrorWrapsTheShortWay) {
  EXPECT_NEAR(helm::HeadingError(350, 10), 20, 1e-9);
  EXPECT_NEAR(helm::HeadingError(10, 350), -20, 1e-9);
  EXPECT_NEAR(helm::Bearing(0, 0, 1, 0), 90, 1e-9);
  EXPECT_NEAR(helm::Bearing(0, 0, 0, -1), 180, 1e-9);
  EXPECT_THROW(helm::ParseWaypoints("1,2:oops"), std::invalid_argument);
  EXPECT_THROW(helm::Autopilot({{0, 0}}, 99), std::invalid_argument);
}

TEST(HelmScript, LinesHoldUntilTheNext) {
  const auto s = helm::ParseScript("# t thr gear helm\n0 0.5 F 0\n\n2.5 1 F -10  # turn\n4 0 N 0\n",
                                   "test");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(helm::ScriptAt(s, -1), nullptr);
  EXPECT_DOUBLE_EQ(helm::ScriptAt(s, 1.0)->throttle, 0.5);
  EXPECT_DOUBLE_EQ(helm::ScriptAt(s, 3.0)->helm_deg, -10);
  EXPECT_EQ(helm::ScriptAt(s, 9.0)->gear, wire::GEAR_NEUTRAL);
}

TEST(HelmScript, BadLinesNameTheLine) {
  try {
    helm::ParseScript("0 0.5 F 0\n1 2.0 F 0\n", "drill.txt");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drill.txt:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(helm::ParseScript("0 0.5 X 0\n", "s"), std::invalid_argument);
  EXPECT_THROW(helm::ParseScript("2 0.5 F 0\n1 0.5 F 0\n", "s"), std::invalid_argument);
  EXPECT_THROW(helm::ParseScript("# nothing\n", "s"), std::invalid_argument);
}

TEST(InstructorCommands, WindInKnotsBecomesMetresPerSecond) {
  const auto p = instructor::ParseCommand({"wind", "--speed", "10", "--from", "270"});
  ASSERT_TRUE(p.command.has_wind());
  EXPECT_NEAR(p.command.wind().speed_mps(), 5.144, 1e-3);
  EXPECT_DOUBLE_EQ(p.command.wind().from_deg(), 270);
  EXPECT_FALSE(p.command.wind().has_gust_mps());  // unset keeps the server's value
}

TEST(InstructorCommands, EveryCommandParses) {
  using W = std::vector<std::string>;
  EXPECT_TRUE(instructor::ParseCommand(W{"swell", "--component", "1,8,270", "--component", "0.5,4,0,0.2"})
                  .command.swell().swell_size() == 2);
  const auto ss = instructor::ParseCommand(W{"swell", "--sea-state", "4", "--spectrum", "pm"});
  EXPECT_EQ(ss.command.swell().sea_state().wmo_code(), 4);
  EXPECT_EQ(ss.command.swell().sea_state().spectrum(), wire::SPECTRUM_PIERSON_MOSKOWITZ);
  EXPECT_FALSE(instructor::ParseCommand(W{"swell"}).command.swell().has_sea_state());
  EXPECT_FALSE(instructor::ParseCommand(W{"shadow", "off"}).command.shadow().enabled());
  EXPECT_DOUBLE_EQ(instructor::ParseCommand(W{"shadow", "--reach", "90"}).command.shadow().reach_m(), 90);
  EXPECT_DOUBLE_EQ(instructor::ParseCommand(W{"current", "--east", "0.3"}).command.current().east_mps(), 0.3);
  EXPECT_TRUE(instructor::ParseCommand(W{"pause"}).command.has_pause());
  EXPECT_TRUE(instructor::ParseCommand(W{"resume"}).command.has_resume());
  EXPECT_DOUBLE_EQ(instructor::ParseCommand(W{"time-scale", "4"}).command.time_scale().scale(), 4);
  EXPECT_EQ(instructor::ParseCommand(W{"reset", "3"}).command.reset_boat().boat_id(), 3u);
  EXPECT_EQ(*instructor::ParseCommand(W{"reset", "red"}).boat_name, "red");
  EXPECT_TRUE(instructor::ParseCommand(W{"reset", "3", "--x", "1"}).command.reset_boat().has_pose());
  EXPECT_EQ(instructor::ParseCommand(W{"spawn", "g", "--boat-file", "b.json"}).command.spawn_boat().boat_file(), "b.json");
  EXPECT_EQ(instructor::ParseCommand(W{"remove", "2"}).command.remove_boat().boat_id(), 2u);
  const auto t = instructor::ParseCommand(W{"traffic-add", "ferry", "--waypoints", "0,0:100,0", "--no-loop"});
  EXPECT_EQ(t.command.add_traffic().def().waypoints_size(), 2);
  EXPECT_FALSE(t.command.add_traffic().def().loop());
  EXPECT_EQ(instructor::ParseCommand(W{"traffic-move", "1", "--waypoints", "5,5"}).command.move_traffic().traffic_id(), 1u);
  EXPECT_EQ(instructor::ParseCommand(W{"traffic-remove", "7"}).command.remove_traffic().traffic_id(), 7u);
  EXPECT_EQ(instructor::ParseCommand(W{"scenario", "x.json", "--server-path"}).command.load_scenario().path(), "x.json");
  EXPECT_TRUE(instructor::ParseCommand(W{"state", "--json"}).json);
  EXPECT_EQ(instructor::ParseCommand(W{"wait", "0.5"}).kind, instructor::Parsed::Kind::kWait);
}

TEST(InstructorCommands, TyposAreUsageErrors) {
  using W = std::vector<std::string>;
  EXPECT_THROW(instructor::ParseCommand(W{"wnd"}), std::invalid_argument);
  EXPECT_THROW(instructor::ParseCommand(W{"wind", "--sped", "3"}), std::invalid_argument);
  EXPECT_THROW(instructor::ParseCommand(W{"swell", "--component", "1,2"}), std::invalid_argument);
  EXPECT_THROW(instructor::ParseCommand(W{"time-scale"}), std::invalid_argument);
  EXPECT_THROW(instructor::ParseCommand(W{"scenario", "/no/such/file.json"}), std::invalid_argument);
}

TEST(InstructorCommands, LinesSplitWithQuotesAndComments) {
  const auto w = instructor::SplitLine("spawn \"big boat\" --x 3   # the new one");
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[1], "big boat");
  EXPECT_TRUE(instructor::SplitLine("   # only a comment").empty());
}

}  // namespace
}  // namespace cox

// ---------------------------------------------------------------- Connection

#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <future>
#include <thread>

#include "common/connection.h"
#include "wire/framing.h"

namespace cox {
namespace {

namespace asio = boost::asio;

TEST(Connection, CloseNeverWaitsBehindASendTheServerDoesNotRead) {
  // A server that welcomes, then never reads again: the client's sends fill
  // the socket buffers and one blocks in write().
  asio::io_context ioc;
  asio::ip::tcp::acceptor acceptor(ioc, {asio::ip::make_address("127.0.0.1"), 0});
  const uint16_t port = acceptor.local_endpoint().port();
  std::promise<void> done_serving;
  std::thread server([&] {
    asio::ip::tcp::socket s(ioc);
    acceptor.accept(s);
    std::array<unsigned char, 4> len{};
    asio::read(s, asio::buffer(len));
    std::string hello((len[0] << 24) | (len[1] << 16) | (len[2] << 8) | len[3], '\0');
    asio::read(s, asio::buffer(hello));
    wire::ServerMessage w;
    w.mutable_welcome()->set_protocol_version(wire::kProtocolVersion);
    w.mutable_welcome()->set_role(wire::ROLE_OBSERVER);
    asio::write(s, asio::buffer(wire::EncodeMessage(w)));
    done_serving.get_future().wait();  // never reads: the client's writes back up
  });
  client::ConnectOptions o;
  o.port = port;
  auto c = std::make_unique<client::Connection>(o);
  std::atomic<bool> blocked_send_returned{false};
  std::thread sender([&] {
    const std::string big(256 * 1024, 'x');
    // Raw bytes of a valid frame length are enough: the server never parses them.
    while (c->SendRaw(wire::EncodeFrame(big))) {
    }
    blocked_send_returned = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the buffers fill
  auto closing = std::async(std::launch::async, [&] { c->Close(); });
  // A hang here is the bug; seconds of slack for a loaded machine.
  EXPECT_EQ(closing.wait_for(std::chrono::seconds(20)), std::future_status::ready)
      << "Close() waited behind a blocked send";
  sender.join();
  EXPECT_TRUE(blocked_send_returned);
  done_serving.set_value();
  server.join();
}

}  // namespace
}  // namespace cox
