// A squall line over the real server on a loopback port (issue 13): the CLI
// sends a front that reaches the boats later, the State carries it, and an
// idle boat the front has not reached yet still drifts with the old wind;
// bad fronts are refused by name; a scenario brings its own squall line.
#include <gtest/gtest.h>

#include "test_server.h"

namespace cox::testing {
namespace {

class Squall : public ServerTest {};

TEST_F(Squall, TheCliSendsAFrontThatTheStateCarriesAndClears) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}, R"({"wind": {"speed_mps": 4, "from_deg": 90}, "shadow": {"enabled": false}})"));
  const double t0 = AfterSim(0.1)->sim_time_s();
  const uint16_t port = server_->port();
  auto out = Shell(InstructorCommand(port, "squall --from 270 --wind 30 --gust 10 --front-speed 20 --in 120 --x 5 --y 6 --ramp 80"));
  ASSERT_EQ(out.status, 0) << out.out;
  auto st = instructor_->WaitFor([](const wire::State& s) { return s.environment().has_squall(); }, 20.0);
  ASSERT_TRUE(st);
  const auto& f = st->environment().squall();
  EXPECT_DOUBLE_EQ(f.from_deg(), 270.0);
  EXPECT_NEAR(f.speed_mps(), 20 * 1852.0 / 3600.0, 1e-9);
  EXPECT_DOUBLE_EQ(f.x_m(), 5.0);
  EXPECT_DOUBLE_EQ(f.y_m(), 6.0);
  EXPECT_DOUBLE_EQ(f.ramp_m(), 80.0);
  EXPECT_NEAR(f.wind().speed_mps(), 30 * 1852.0 / 3600.0, 1e-9);
  EXPECT_DOUBLE_EQ(f.wind().from_deg(), 270.0);  // the front's direction by default
  EXPECT_GT(f.pass_s(), t0 + 119.0);
  EXPECT_LT(f.pass_s(), t0 + 140.0);
  // Ahead of it the old wind: the State's wind is unchanged and red drifts west.
  EXPECT_DOUBLE_EQ(st->environment().wind().speed_mps(), 4.0);
  auto later = AfterSim(10.0);
  EXPECT_LT(Boat(*later, "red")->air_force_n().x(), 0.0) << "the front a kilometre away already blows on red";
  // Refused by name, nothing changed.
  out = Shell(InstructorCommand(port, "squall --from 270 --wind 30 --front-speed 0"));
  EXPECT_EQ(out.status, 1);
  wire::Command bad;
  bad.mutable_set_squall()->set_from_deg(270);
  bad.mutable_set_squall()->set_speed_mps(0.1);
  auto r = Run(bad);
  EXPECT_EQ(r.code(), wire::ERROR_OUT_OF_RANGE);
  EXPECT_NE(r.reason().find("squall front speed"), std::string::npos) << r.reason();
  EXPECT_DOUBLE_EQ(AfterSim(0.1)->environment().squall().pass_s(), f.pass_s());
  out = Shell(InstructorCommand(port, "squall clear"));
  ASSERT_EQ(out.status, 0);
  EXPECT_TRUE(instructor_->WaitFor([](const wire::State& s) { return !s.environment().has_squall(); }, 20.0));
}

TEST_F(Squall, AScenarioBringsItsSquallLineAndAnotherClearsIt) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}},
                    R"({"wind": {"speed_mps": 3, "from_deg": 180},
                        "squall": {"from_deg": 0, "speed_mps": 5, "arrive_s": 30,
                                   "wind": {"speed_mps": 15, "from_deg": 20}}})"));
  auto st = instructor_->WaitFor([](const wire::State& s) { return s.environment().has_squall(); }, 20.0);
  ASSERT_TRUE(st);
  EXPECT_DOUBLE_EQ(st->environment().squall().ramp_m(), 150.0);  // the default
  EXPECT_NEAR(st->environment().squall().pass_s() - st->sim_time_s(), 30.0, 2.0);
  // A bad squall in a scenario: refused naming the field, before anything changes.
  wire::Command load;
  load.mutable_load_scenario()->set_json(
      ScenarioJson({{"blue", 0, 0, 0}}, R"({"squall": {"from_deg": 0, "speed_mps": 5, "ramp_m": 0,
                                                       "wind": {"speed_mps": 15}}})"));
  auto r = Run(load);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason().find("environment.squall"), std::string::npos) << r.reason();
  EXPECT_NE(r.reason().find("ramp_m"), std::string::npos) << r.reason();
  EXPECT_TRUE(Boat(*AfterSim(0.1), "red"));
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  EXPECT_TRUE(instructor_->WaitFor([](const wire::State& s) { return !s.environment().has_squall(); }, 20.0));
}

}  // namespace
}  // namespace cox::testing
