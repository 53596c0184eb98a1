// The real programs against the real server: coxswain-instructor exit codes
// (one-shot and interactive) and coxswain-helm driving a boat.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "test_server.h"

namespace cox::testing {
namespace {


class Cli : public ServerTest {
 protected:
  std::string Instructor(const std::string& args, const std::string& token = kToken) {
    return InstructorCommand(server_->port(), args, token);
  }
  std::string Helm(const std::string& args) {
    std::string cmd = COXSWAIN_BINARY_DIR "/client/coxswain-helm -q -p ";
    cmd.append(std::to_string(server_->port())).append(" ").append(args);
    return cmd;
  }
};

TEST_F(Cli, InstructorOneShotExitCodes) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  // Applied: 0, and the world changed.
  EXPECT_EQ(Shell(Instructor("wind --speed 10 --from 270")).status, 0);
  auto s = AfterSim(0.1);
  EXPECT_NEAR(s->environment().wind().speed_mps(), 10 * 1852.0 / 3600.0, 1e-9);
  EXPECT_DOUBLE_EQ(s->environment().wind().from_deg(), 270);
  // Refused by the server: 1, and nothing changed.
  EXPECT_EQ(Shell(Instructor("wind --speed 500")).status, 1);
  EXPECT_EQ(Shell(Instructor("reset 42")).status, 1);
  EXPECT_EQ(Shell(Instructor("reset nosuchboat")).status, 1);
  s = AfterSim(0.1);
  EXPECT_DOUBLE_EQ(s->environment().wind().from_deg(), 270);
  // Usage errors never reach the server: 2.
  EXPECT_EQ(Shell(Instructor("winds --speed 3")).status, 2);
  EXPECT_EQ(Shell(Instructor("wind --speed fast")).status, 2);
  // A wrong token cannot connect: 3.
  EXPECT_EQ(Shell(Instructor("pause", "wrong")).status, 3);
  // Named boats resolve; spawn reports the id.
  const auto spawn = Shell(Instructor("spawn green --x 30"));
  EXPECT_EQ(spawn.status, 0);
  EXPECT_NE(spawn.out.find("ok boat"), std::string::npos) << spawn.out;
  EXPECT_EQ(Shell(Instructor("reset green --x 5 --y 5 --heading 90")).status, 0);
  // state --json is JSON with the boats in it.
  const auto st = Shell(Instructor("state --json"));
  ASSERT_EQ(st.status, 0);
  const auto j = nlohmann::json::parse(st.out);
  EXPECT_EQ(j["boats"].size(), 2u);
  EXPECT_TRUE(j["environment"].contains("sea"));
}

TEST_F(Cli, InstructorReadsCommandsFromStdin) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  const std::string script =
      "printf 'shadow off --reach 80\\n# a comment\\ncurrent --east 0.5 --north 0\\n"
      "swell --component 1,8,270\\nstate\\n' | ";
  const auto ok = Shell(std::string(script).append(Instructor("")));
  EXPECT_EQ(ok.status, 0) << ok.out;
  auto s = AfterSim(0.1);
  EXPECT_FALSE(s->environment().shadow().enabled());
  EXPECT_DOUBLE_EQ(s->environment().shadow().reach_m(), 80);
  EXPECT_DOUBLE_EQ(s->environment().sea().current_east_mps(), 0.5);
  EXPECT_EQ(s->environment().sea().swell_size(), 1);
  // A refusal stops a piped script with status 1 (the next line is not run).
  std::string bad_cmd = "printf 'time-scale 1000\\npause\\n' | ";
  const auto bad = Shell(bad_cmd.append(Instructor("")));
  EXPECT_EQ(bad.status, 1);
  EXPECT_FALSE(AfterSim(0.1)->environment().paused());
}

TEST_F(Cli, HelmAutopilotDrivesItsBoatToTheWaypoint) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 30, 0, 0}}));
  const auto r = Shell(Helm("-i alice -b red --autopilot 0,60 --speed 12 --duration 5"));
  EXPECT_EQ(r.status, 0) << r.out;
  const auto s = AfterSim(0.1);
  const auto* red = Boat(*s, "red");
  const auto* blue = Boat(*s, "blue");
  ASSERT_TRUE(red && blue);
  // Red went north under the autopilot; blue (idling, nobody at its helm) did not.
  EXPECT_GT(red->position_m().y(), blue->position_m().y() + 15.0)
      << "red y " << red->position_m().y() << ", blue y " << blue->position_m().y();
  EXPECT_DOUBLE_EQ(blue->throttle(), 0.0);
  EXPECT_EQ(blue->owner(), "");
  // Once it stopped, the helm left the boat in neutral.
  EXPECT_EQ(red->gear(), wire::GEAR_NEUTRAL);
}

TEST_F(Cli, HelmRefusedForABoatThatIsTaken) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  auto alice = Connect(wire::ROLE_TRAINEE, "alice", "red");
  const auto r = Shell(Helm("-i bob -b red --autopilot 0,60 --duration 1 2>&1"));
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.out.find("alice"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace cox::testing
