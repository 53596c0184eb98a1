// Faults between the real clients and a real server (issue 14, "Faults"):
// through the fault proxy (tests/net/fault_proxy.h) each client's stream is
// cut, stalled, delayed and dropped mid-stream and the client recovers by
// itself, while the clients on healthy links never stop; and clients killed
// with -9 leave the server serving everyone else.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

#include "fault_clients.h"
#include "fault_proxy.h"
#include "test_server.h"

namespace cox::testing {
namespace {

using namespace std::chrono_literals;

class Faults : public ServerTest {
 protected:
  void SetUp() override {
    StartServer(2.0);
    // Load() waits 10 s; a loaded machine running the suite can take longer.
    wire::Command cmd;
    cmd.mutable_load_scenario()->set_json(ScenarioJson({{"red", 0, 0, 0}, {"blue", 60, 0, 0}}));
    const auto r = instructor_->Execute(cmd, 60.0);
    ASSERT_TRUE(r.ok()) << r.reason();
    script_ = WriteSwingScript(dir_);
  }

  std::map<std::string, Swings> Watch(const std::string& boat, const std::string& who, double timeout_s,
                                      const std::vector<std::string>& also = {}) {
    return WatchSwings(instructor_.get(), boat, who, timeout_s, also);
  }
  /// `who`'s helm steers `boat`: its commands reach the boat (both swings seen).
  bool Steers(const std::string& boat, const std::string& who, double timeout_s = 60) {
    return Watch(boat, who, timeout_s)[boat].both();
  }

  /// The subscriber's newest frame of `channel` with a sequence above `after` (0 on timeout).
  uint64_t NextFrame(const std::string& channel, uint64_t after, double timeout_s = 60) {
    auto f = instructor_->WaitVideo(channel, after, timeout_s);
    return f ? f->sequence() : 0;
  }
  bool ChannelListed(const std::string& name) {
    auto l = instructor_->ListChannels();
    if (!l) return false;
    for (const auto& c : l->channels()) {
      if (c.channel() == name) return true;
    }
    return false;
  }

  TempDir dir_;
  std::string script_;
};

// The helm (the real coxswain-helm, --silence 2) through a fault proxy; bob
// on blue connects directly and must swing on through every fault of red's link.
TEST_F(Faults, TheHelmSteersAgainAfterItsLinkIsCutStalledDelayedAndDropped) {
  FaultProxy proxy(server_->port());
  const std::string claim = dir_.File("alice.key");
  auto alice = StartHelm(proxy.port(), "alice", "red", script_, claim, dir_.File("alice.log"), {"--silence", "2"});
  auto bob = StartHelm(server_->port(), "bob", "blue", script_, dir_.File("bob.key"), dir_.File("bob.log"));
  ASSERT_TRUE(Steers("red", "alice")) << ReadFileBytes(dir_.File("alice.log"));
  ASSERT_TRUE(Steers("blue", "bob"));
  const std::string key = ReadFileBytes(claim);
  ASSERT_FALSE(key.empty());

  // Cut: the helm sees the close, reconnects through the proxy with its key.
  proxy.Cut();
  EXPECT_TRUE(Steers("red", "alice")) << ReadFileBytes(dir_.File("alice.log"));
  EXPECT_GE(proxy.accepted(), 2) << "the helm did not reconnect";
  EXPECT_EQ(ReadFileBytes(claim), key) << "the same claim, not a new one";

  // Stall (under --silence): red's helm holds while blue swings both ways; then red steers again.
  proxy.SetStall(true);
  std::this_thread::sleep_for(200ms);  // what was in flight lands
  auto during = Watch("blue", "bob", 30, {"red"});
  proxy.SetStall(false);
  EXPECT_TRUE(during["blue"].both()) << "blue stopped while red's link stalled";
  EXPECT_FALSE(during["red"].both()) << "red swung through a stalled link: the stall did not bite";
  EXPECT_TRUE(Steers("red", "alice"));

  // Delay: 300 ms each way, the helm still steers.
  proxy.SetDelay(300ms);
  EXPECT_TRUE(Steers("red", "alice"));
  proxy.SetDelay(0ms);

  // A short drop (held, delivered when it ends): the same connection goes on.
  proxy.SetDrop(true);
  std::this_thread::sleep_for(200ms);
  during = Watch("blue", "bob", 30, {"red"});
  proxy.SetDrop(false);
  EXPECT_TRUE(during["blue"].both());
  EXPECT_FALSE(during["red"].both()) << "the drop did not bite";
  EXPECT_TRUE(Steers("red", "alice"));

  // A long drop (past --silence): the helm gives up the dead link and
  // reconnects; once the link is back it steers red again, same claim.
  const int before = proxy.accepted();
  proxy.SetDrop(true);
  for (int i = 0; i < 400 && proxy.accepted() == before; ++i) std::this_thread::sleep_for(50ms);
  EXPECT_GT(proxy.accepted(), before) << "no reconnect on a silent link";
  proxy.SetDrop(false);
  EXPECT_TRUE(Steers("red", "alice")) << ReadFileBytes(dir_.File("alice.log"));
  EXPECT_EQ(ReadFileBytes(claim), key);
  const std::string log = ReadFileBytes(dir_.File("alice.log"));
  EXPECT_NE(log.find("closed the connection; reconnecting"), std::string::npos) << log;
  EXPECT_NE(log.find("nothing from the server for"), std::string::npos) << log;
  EXPECT_TRUE(Steers("blue", "bob"));
}

// The channel (the real coxswain-channel, small frames) through a fault
// proxy: its frames reach the server again after each fault.
TEST_F(Faults, TheChannelsFramesReachTheServerAgainAfterItsLinkIsCutStalledDelayedAndDropped) {
  FaultProxy proxy(server_->port());
  auto channel = StartChannel(proxy.port(), "red-0", dir_.File("channel.log"));
  for (int i = 0; i < 600 && !ChannelListed("red-0"); ++i) std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(ChannelListed("red-0")) << ReadFileBytes(dir_.File("channel.log"));
  ASSERT_TRUE(instructor_->SubscribeVideo("red-0"));
  uint64_t seq = NextFrame("red-0", 0);
  ASSERT_GT(seq, 0u);

  proxy.Cut();
  seq = NextFrame("red-0", seq);
  EXPECT_GT(seq, 0u) << ReadFileBytes(dir_.File("channel.log"));
  EXPECT_GE(proxy.accepted(), 2);

  for (const bool stall : {true, false}) {  // a stall, then a short drop
    stall ? proxy.SetStall(true) : proxy.SetDrop(true);
    std::this_thread::sleep_for(500ms);  // what was in flight lands
    const auto held = instructor_->LatestVideo("red-0");
    ASSERT_TRUE(held);
    EXPECT_TRUE(AfterSim(1.0)) << "the server stopped while a channel's link was down";
    EXPECT_FALSE(instructor_->WaitVideo("red-0", held->sequence(), 1.0))
        << (stall ? "stall" : "drop") << " did not bite: frames went on";
    stall ? proxy.SetStall(false) : proxy.SetDrop(false);
    seq = NextFrame("red-0", held->sequence());
    EXPECT_GT(seq, 0u) << (stall ? "after the stall" : "after the drop");
  }

  proxy.SetDelay(300ms);
  seq = NextFrame("red-0", seq);
  EXPECT_GT(seq, 0u) << "through a 300 ms delay";
  proxy.SetDelay(0ms);
}

// An observer through a fault proxy: States again after each fault (the
// same connection after a stall, a delay or a drop; a new one after a cut).
TEST_F(Faults, AnObserverReceivesStatesAgainAfterItsLinkIsCutStalledDelayedAndDropped) {
  FaultProxy proxy(server_->port());
  auto o = Options(wire::ROLE_OBSERVER, "watcher");
  o.port = proxy.port();
  auto watch = std::make_unique<client::Connection>(o);
  ASSERT_TRUE(watch->WaitState(0, 10));

  for (const bool stall : {true, false}) {
    stall ? proxy.SetStall(true) : proxy.SetDrop(true);
    std::this_thread::sleep_for(500ms);
    const uint64_t held = watch->LatestState()->tick();
    EXPECT_TRUE(AfterSim(1.0)) << "the instructor stopped while the observer's link was down";
    EXPECT_FALSE(watch->WaitState(held, 1.0)) << (stall ? "stall" : "drop") << " did not bite";
    stall ? proxy.SetStall(false) : proxy.SetDrop(false);
    EXPECT_TRUE(watch->WaitState(held, 10)) << (stall ? "after the stall" : "after the drop");
    EXPECT_FALSE(watch->closed());
  }

  proxy.SetDelay(300ms);
  const uint64_t t = watch->LatestState()->tick();
  EXPECT_TRUE(watch->WaitState(t + 30, 10)) << "through a 300 ms delay";
  proxy.SetDelay(0ms);

  proxy.Cut();
  EXPECT_TRUE(watch->WaitClosed(10)) << "the observer did not see its link cut";
  watch = std::make_unique<client::Connection>(o);
  EXPECT_TRUE(watch->WaitState(0, 10));
  EXPECT_TRUE(AfterSim(1.0));
}

// kill -9 of a channel, an observer and a helm mid-stream: the server serves
// the others on, says who left (and red's owner_connected goes false), and
// a restarted helm with the same claim file takes red back.
TEST_F(Faults, ClientsKilledMidStreamLeaveTheServerServingTheRest) {
  const std::string claim = dir_.File("alice.key");
  auto alice = StartHelm(server_->port(), "alice", "red", script_, claim, dir_.File("alice.log"));
  auto bob = StartHelm(server_->port(), "bob", "blue", script_, dir_.File("bob.key"), dir_.File("bob.log"));
  auto channel = StartChannel(server_->port(), "red-0", dir_.File("channel.log"));
  auto watcher = StartObserverProcess(server_->port(), "watcher", dir_);
  ASSERT_TRUE(Steers("red", "alice"));
  ASSERT_TRUE(Steers("blue", "bob"));
  for (int i = 0; i < 600 && !ChannelListed("red-0"); ++i) std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(ChannelListed("red-0")) << ReadFileBytes(dir_.File("channel.log"));
  auto es = EventsUntil(instructor_.get(), [](const auto& e) { return Has(e, "joined", "watcher"); });
  ASSERT_TRUE(Has(es, "joined", "watcher"));

  ASSERT_TRUE(channel->Kill());
  es = EventsUntil(instructor_.get(), [](const auto& e) { return Has(e, "left", "channel-chase-1"); });
  EXPECT_TRUE(Has(es, "left", "channel-chase-1"));
  for (int i = 0; i < 100 && ChannelListed("red-0"); ++i) std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(ChannelListed("red-0")) << "a killed channel is still listed";
  EXPECT_TRUE(Steers("red", "alice"));

  ASSERT_TRUE(watcher->Kill());
  es = EventsUntil(instructor_.get(), [](const auto& e) { return Has(e, "left", "watcher"); });
  EXPECT_TRUE(Has(es, "left", "watcher"));
  EXPECT_TRUE(Steers("blue", "bob"));

  ASSERT_TRUE(alice->Kill());
  es = EventsUntil(instructor_.get(), [](const auto& e) { return Has(e, "left", "alice"); });
  EXPECT_TRUE(Has(es, "left", "alice"));
  EXPECT_TRUE(instructor_->WaitFor(
      [](const wire::State& s) {
        const auto* b = Boat(s, "red");
        return b && b->owner() == "alice" && !b->owner_connected();
      },
      30))
      << "red's claim should wait for alice, her helm shown as gone";
  EXPECT_TRUE(Steers("blue", "bob")) << "blue stopped when red's helm died";

  alice = StartHelm(server_->port(), "alice", "red", script_, claim, dir_.File("alice2.log"));
  EXPECT_TRUE(Steers("red", "alice")) << ReadFileBytes(dir_.File("alice2.log"));
}

}  // namespace
}  // namespace cox::testing
