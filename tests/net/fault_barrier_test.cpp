// The real-time loop's exception barriers (issue 18 item 9) against the real
// server over real sockets: a boat whose state goes non-finite is reset alone
// with a "boat fault" Event naming the broken contract, the other boat keeps
// moving; motion cueing, scoring and the recorder that throw are switched off
// or retried with an Event; the loop never reaches std::terminate. The faults
// are injected with the server's own test-only --inject-fault (fault_injection.h).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/config.h"
#include "app/fault_injection.h"
#include "test_server.h"

namespace cox::testing {
namespace {

namespace fs = std::filesystem;

class FaultBarrier : public ServerTest {
 protected:
  /// A server with red at (0, 0) and blue at (40, 0) from its start-up
  /// scenario (so the boats exist before the faults' sim time) and `faults`.
  void StartWith(const std::vector<std::string>& faults, bool record = false) {
    dir_ = fs::temp_directory_path() /
           ("cox-faults-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path scenario = dir_ / "two.json";
    std::ofstream(scenario) << ScenarioJson({{"red", 0, 0, 0}, {"blue", 40, 0, 0}});
    app::ServerConfig c;
    c.scenario = scenario.string();
    c.inject_faults = faults;
    c.recordings_dir = (dir_ / "recordings").string();
    c.results_file = "";
    c.record_on_start = record;
    StartServer(c, 4.0);
  }
  void TearDown() override {
    ServerTest::TearDown();
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

const wire::Event* Find(const std::vector<wire::Event>& es, const std::string& what) {
  for (const auto& e : es) {
    if (e.what() == what) return &e;
  }
  return nullptr;
}

TEST_F(FaultBarrier, ABoatWhoseStateGoesNonFiniteIsResetAloneAndAnEventSaysWhy) {
  StartWith({"boat-nan:red@4"});
  auto alice = Connect(wire::ROLE_TRAINEE, "alice", "red");
  auto bob = Connect(wire::ROLE_TRAINEE, "bob", "blue");
  // Both full ahead until the fault has been announced.
  std::vector<wire::Event> events;
  for (int i = 0; i < 600 && !Find(events, "boat fault"); ++i) {
    alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
    bob->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
    for (auto& e : instructor_->TakeEvents()) events.push_back(std::move(e));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const wire::Event* fault = Find(events, "boat fault");
  ASSERT_TRUE(fault) << "no boat fault event in 30 s";
  EXPECT_EQ(fault->who(), "server");
  EXPECT_EQ(fault->boat_id(), alice->welcome().boat_id());
  EXPECT_NE(fault->new_value().find("boat 'red' reset to its spawn"), std::string::npos)
      << fault->new_value();
  EXPECT_NE(fault->new_value().find("contract violated: boat state finite"), std::string::npos)
      << fault->new_value();
  EXPECT_GE(fault->sim_time_s(), 4.0);

  // Right after: red is back at its spawn, counted; blue was never touched.
  const auto after = AfterSim(0.05);
  ASSERT_TRUE(after);
  const auto* red = Boat(*after, "red");
  const auto* blue = Boat(*after, "blue");
  ASSERT_TRUE(red && blue);
  EXPECT_EQ(red->resets(), 1);
  EXPECT_EQ(blue->resets(), 0);
  EXPECT_LT(std::hypot(red->position_m().x(), red->position_m().y()), 3.0)
      << "red at " << red->position_m().x() << ", " << red->position_m().y();
  EXPECT_TRUE(std::isfinite(red->velocity_mps().x()));
  EXPECT_GT(blue->speed_kn(), 8.0) << "blue had 4 s of full throttle before red's fault";

  // The loop goes on: blue keeps moving, red can be driven again.
  const double blue_x0 = blue->position_m().x(), blue_y0 = blue->position_m().y();
  std::shared_ptr<const wire::State> later;
  const double until = after->sim_time_s() + 3.0;
  later = instructor_->WaitFor(
      [&](const wire::State& s) {
        alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
        bob->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
        return s.sim_time_s() >= until;
      },
      60.0);
  ASSERT_TRUE(later) << "the server stopped streaming after the fault";
  const auto* blue2 = Boat(*later, "blue");
  const auto* red2 = Boat(*later, "red");
  ASSERT_TRUE(blue2 && red2);
  EXPECT_GT(std::hypot(blue2->position_m().x() - blue_x0, blue2->position_m().y() - blue_y0), 10.0);
  EXPECT_GT(red2->speed_kn(), 3.0) << "red is drivable again after its reset";
  EXPECT_EQ(red2->resets(), 1) << "one fault, one reset";
}

TEST_F(FaultBarrier, MotionScoringAndTheRecorderThatThrowAreContainedWithAnEvent) {
  StartWith({"motion@1", "scoring@1.5", "recording@2"}, /*record=*/true);
  const auto events = EventsUntil(instructor_.get(), [](const std::vector<wire::Event>& es) {
    return Find(es, "motion fault") && Find(es, "scoring fault") && Find(es, "recording fault");
  });
  const wire::Event* motion = Find(events, "motion fault");
  const wire::Event* scoring = Find(events, "scoring fault");
  const wire::Event* rec = Find(events, "recording fault");
  ASSERT_TRUE(motion && scoring && rec);
  for (const wire::Event* e : {motion, scoring, rec}) {
    EXPECT_EQ(e->who(), "server") << e->what();
    EXPECT_NE(e->new_value().find("injected fault (--inject-fault"), std::string::npos)
        << e->new_value();
  }
  // Each says what became of its subsystem.
  EXPECT_NE(motion->new_value().find("motion cueing is switched off"), std::string::npos);
  EXPECT_NE(scoring->new_value().find("updated again"), std::string::npos);
  EXPECT_NE(rec->new_value().find("recorder is switched off"), std::string::npos);
  // The recording in progress was ended rather than left open, and no new one starts.
  const auto stopped = EventsUntil(instructor_.get(), [](const std::vector<wire::Event>& es) {
    return Find(es, "recording stopped") != nullptr;
  });
  EXPECT_TRUE(Find(stopped, "recording stopped") || Find(events, "recording stopped"));
  wire::Command record;
  record.mutable_start_recording();
  const auto refused = Run(record);
  EXPECT_FALSE(refused.ok());
  EXPECT_EQ(refused.code(), wire::ERROR_INTERNAL);
  EXPECT_NE(refused.reason().find("recorder was switched off after a fault"), std::string::npos)
      << refused.reason();

  // The loop goes on: sim time advances, a trainee still drives.
  auto alice = Connect(wire::ROLE_TRAINEE, "alice", "red");
  const auto start = instructor_->WaitState(0);
  ASSERT_TRUE(start);
  const double until = start->sim_time_s() + 3.0;
  const auto end = instructor_->WaitFor(
      [&](const wire::State& s) {
        alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
        return s.sim_time_s() >= until;
      },
      60.0);
  ASSERT_TRUE(end);
  EXPECT_GT(Boat(*end, "red")->speed_kn(), 3.0);
  EXPECT_EQ(end->recording(), "") << "the recorder is off: no recording in progress";
}

TEST(FaultInjection, ABadSpecIsRefusedNamingItAndTheForms) {
  app::ServerConfig c;
  c.inject_faults = {"boat-nan:red@-1"};
  try {
    app::ValidateServerConfig(c, "flags");
    FAIL() << "accepted";
  } catch (const app::ConfigFileError& e) {
    EXPECT_STREQ(e.what(),
                 "flags: inject_fault: --inject-fault 'boat-nan:red@-1': the time must be >= 0 s "
                 "(boat-nan:NAME@T, motion@T, scoring@T or recording@T)");
  }
  EXPECT_THROW(app::ParseFaultSpec("meteor@3"), std::invalid_argument);
  EXPECT_THROW(app::ParseFaultSpec("motion"), std::invalid_argument);
  EXPECT_THROW(app::ParseFaultSpec("boat-nan:@3"), std::invalid_argument);
  EXPECT_THROW(app::ParseFaultSpec("motion@3x"), std::invalid_argument);
  const app::FaultSpec f = app::ParseFaultSpec("boat-nan:red@2.5");
  EXPECT_EQ(f.kind, app::FaultKind::kBoatNan);
  EXPECT_EQ(f.boat, "red");
  EXPECT_DOUBLE_EQ(f.at_s, 2.5);
}

}  // namespace
}  // namespace cox::testing
