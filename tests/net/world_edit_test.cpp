// The instructor's edits of the live world over the real server on a
// loopback port (issue 13): buoys placed and dragged on the map, a boat's
// reset pose, and the live world saved as a scenario file that a fresh
// server loads to the same world.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "test_server.h"

namespace cox::testing {
namespace {

namespace fs = std::filesystem;

std::string TempDir() {
  std::string t = (fs::temp_directory_path() / "cox-world-edit-XXXXXX").string();
  if (!mkdtemp(t.data())) return "";
  return t;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A world with something of everything a scenario holds: two boat types,
/// a vessel on a looping route, the seed 000 corridor with a drill on it, a
/// wind, a swell and a sea state, shadowing off, a casualty still to come.
std::string RichScenario() {
  return R"({
    "name": "rich",
    "environment": {
      "wind": {"speed_mps": 6.5, "from_deg": 200.0, "gust_mps": 1.5, "gust_period_s": 9.0, "seed": 11},
      "sea": {"swell": [{"height_m": 0.4, "period_s": 5.0, "from_deg": 190.0, "steepness": 0.3}],
              "sea_state": {"wmo_code": 2, "from_deg": 200.0, "components": 8},
              "current_east_mps": 0.2, "current_north_mps": -0.1},
      "shadow": {"enabled": false, "reach_m": 120.0},
      "time_scale": 4,
      "squall": {"from_deg": 300, "speed_mps": 6, "x_m": 10, "y_m": 20, "arrive_s": 600, "ramp_m": 120,
                 "wind": {"speed_mps": 18, "from_deg": 310, "gust_mps": 7, "gust_period_s": 6, "seed": 3}}
    },
    "boats": [
      {"name": "red", "spawn": {"x_m": -10.0, "y_m": 0.0, "heading_deg": 0.0}},
      {"name": "patrol", "boat_file": ")" COXSWAIN_SOURCE_DIR R"(/deploy/boats/patrol870.json",
       "spawn": {"x_m": 30.0, "y_m": -20.0, "heading_deg": 90.0}}
    ],
    "traffic": [{"name": "ferry", "length_m": 80.0, "beam_m": 14.0, "height_m": 18.0, "speed_mps": 4.0,
                 "loop": true, "waypoints": [{"x_m": -300.0, "y_m": 300.0}, {"x_m": 300.0, "y_m": 300.0}]}],
    "course": {"name": "corridor", "corridor": {"x_m": 0.0, "y_m": 40.0, "buoys_per_line": 4}},
    "exercise": {"drills": [{"name": "through", "gates": [
        {"name": "in", "between": ["P1", "S1"], "direction_deg": 0},
        {"name": "out", "between": ["P4", "S4"], "direction_deg": 0}]}]},
    "casualties": [{"at_s": 3000, "boat": "red", "failure": "stall"}]
  })";
}

class WorldEdit : public ServerTest {
 protected:
  void SetUp() override {
    dir_ = TempDir();
    ASSERT_FALSE(dir_.empty());
  }
  void TearDown() override {
    ServerTest::TearDown();
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void Start() {
    app::ServerConfig c;
    c.scenarios_dir = dir_ + "/scenarios";
    c.recordings_dir = dir_ + "/recordings";
    c.results_file = "";
    StartServer(c, 4.0);
  }
  /// A State carrying the course at revision > `after`.
  std::shared_ptr<const wire::State> CourseAfter(uint32_t after) {
    return instructor_->WaitFor(
        [&](const wire::State& s) { return s.course_revision() > after && s.has_course(); }, 20.0);
  }
  wire::CommandResult Save(const std::string& name, bool overwrite = false) {
    wire::Command c;
    c.mutable_save_scenario()->set_name(name);
    c.mutable_save_scenario()->set_overwrite(overwrite);
    return Run(c);
  }
  std::string dir_;
};

TEST_F(WorldEdit, ABuoyPlacedOnTheMapIsInEveryClientsCourseAndFloatsThere) {
  Start();
  Load(RichScenario());
  auto st = CourseAfter(0);
  ASSERT_TRUE(st);
  const uint32_t rev = st->course_revision();
  ASSERT_EQ(st->course().buoys_size(), 8);
  auto watcher = Connect(wire::ROLE_OBSERVER, "olga");
  wire::Command add;
  add.mutable_set_buoy()->set_x_m(-40.0);
  add.mutable_set_buoy()->set_y_m(90.0);
  auto r = Run(add);
  ASSERT_TRUE(r.ok()) << r.reason();
  // The observer's course has it (a new revision), a mark named B9.
  auto seen = watcher->WaitFor([&](const wire::State& s) { return s.course_revision() > rev && s.has_course(); }, 20.0);
  ASSERT_TRUE(seen);
  ASSERT_EQ(seen->course().buoys_size(), 9);
  EXPECT_EQ(seen->course().buoys(8).name(), "B9");
  EXPECT_EQ(seen->course().buoys(8).side(), wire::BUOY_MARK);
  EXPECT_DOUBLE_EQ(seen->course().buoys(8).x_m(), -40.0);
  // Its floating body is moored there (State.buoys follows the course).
  ASSERT_EQ(seen->buoys_size(), 9);
  EXPECT_NEAR(seen->buoys(8).position_m().x(), -40.0, 1.0);
  EXPECT_NEAR(seen->buoys(8).position_m().y(), 90.0, 1.0);
  // Dragged: buoy 0 (P1) moves, keeps its name and side; the event says from where to where.
  wire::Command move;
  move.mutable_set_buoy()->set_index(0);
  move.mutable_set_buoy()->set_x_m(-25.0);
  move.mutable_set_buoy()->set_y_m(35.0);
  r = Run(move);
  ASSERT_TRUE(r.ok()) << r.reason();
  auto moved = CourseAfter(seen->course_revision());
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->course().buoys(0).name(), "P1");
  EXPECT_EQ(moved->course().buoys(0).side(), wire::BUOY_PORT);
  EXPECT_DOUBLE_EQ(moved->course().buoys(0).x_m(), -25.0);
  EXPECT_DOUBLE_EQ(moved->course().buoys(0).y_m(), 35.0);
  EXPECT_NEAR(moved->buoys(0).position_m().x(), -25.0, 1.0);
  EXPECT_NEAR(moved->buoys(0).position_m().y(), 35.0, 1.0);
  const auto events = EventsUntil(watcher.get(), [](const auto& es) { return Has(es, "buoy moved", "P1"); });
  EXPECT_TRUE(Has(events, "buoy added", "B9"));
  EXPECT_TRUE(Has(events, "buoy moved", "(-25.0, 35.0)"));
}

TEST_F(WorldEdit, BadBuoyEditsAreRefusedByNameAndChangeNothing) {
  Start();
  Load(RichScenario());
  auto st = CourseAfter(0);
  ASSERT_TRUE(st);
  wire::Command c;
  c.mutable_set_buoy()->set_index(99);
  auto r = Run(c);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.code(), wire::ERROR_NOT_FOUND);
  EXPECT_NE(r.reason().find("no buoy 99"), std::string::npos) << r.reason();
  c.mutable_set_buoy()->clear_index();
  c.mutable_set_buoy()->set_x_m(1e9);
  r = Run(c);
  EXPECT_EQ(r.code(), wire::ERROR_OUT_OF_RANGE);
  EXPECT_NE(r.reason().find("buoy x"), std::string::npos) << r.reason();
  // P1 is a gate's buoy: removing it would break the drill.
  wire::Command rm;
  rm.mutable_remove_buoy()->set_index(0);
  r = Run(rm);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason().find("'P1' is used by the drills"), std::string::npos) << r.reason();
  auto after = AfterSim(0.5);
  EXPECT_EQ(after->course_revision(), st->course_revision());
  EXPECT_EQ(after->buoys_size(), 8);
  // A buoy no drill names can go.
  rm.mutable_remove_buoy()->set_index(1);  // P2
  r = Run(rm);
  ASSERT_TRUE(r.ok()) << r.reason();
  auto gone = CourseAfter(st->course_revision());
  ASSERT_EQ(gone->course().buoys_size(), 7);
  EXPECT_EQ(gone->course().buoys(1).name(), "P3");
}

TEST_F(WorldEdit, AResetReturnsTheBoatToTheResetPoseSetForIt) {
  Start();
  Load(RichScenario());
  auto st = AfterSim(0.1);
  const uint32_t red = Boat(*st, "red")->id();
  EXPECT_DOUBLE_EQ(Boat(*st, "red")->reset_pose().x_m(), -10.0);
  wire::Command set;
  set.mutable_set_reset_pose()->set_boat_id(red);
  set.mutable_set_reset_pose()->mutable_pose()->set_x_m(60.0);
  set.mutable_set_reset_pose()->mutable_pose()->set_y_m(-35.0);
  set.mutable_set_reset_pose()->mutable_pose()->set_heading_deg(135.0);
  auto r = Run(set);
  ASSERT_TRUE(r.ok()) << r.reason();
  st = AfterSim(0.1);
  // The boat stays where it was; the State says where its reset goes.
  EXPECT_NEAR(Boat(*st, "red")->position_m().x(), -10.0, 1.0);
  EXPECT_DOUBLE_EQ(Boat(*st, "red")->reset_pose().x_m(), 60.0);
  EXPECT_DOUBLE_EQ(Boat(*st, "red")->reset_pose().heading_deg(), 135.0);
  wire::Command reset;
  reset.mutable_reset_boat()->set_boat_id(red);
  r = Run(reset);
  ASSERT_TRUE(r.ok()) << r.reason();
  st = AfterSim(0.1);
  // The pose places the centre of mass; the hull origin (transom) is a few metres aft.
  EXPECT_NEAR(Boat(*st, "red")->position_m().x(), 60.0, 4.0);
  EXPECT_NEAR(Boat(*st, "red")->position_m().y(), -35.0, 4.0);
  EXPECT_NEAR(Boat(*st, "red")->heading_deg(), 135.0, 2.0);
  // Out of range: refused, nothing changes.
  set.mutable_set_reset_pose()->mutable_pose()->set_heading_deg(400.0);
  r = Run(set);
  EXPECT_EQ(r.code(), wire::ERROR_OUT_OF_RANGE);
  EXPECT_NE(r.reason().find("reset pose heading"), std::string::npos) << r.reason();
  EXPECT_DOUBLE_EQ(AfterSim(0.1)->boats(0).reset_pose().heading_deg(), 135.0);
}

/// The world a saved scenario must bring back: what a client sees of it.
void ExpectSameWorld(const wire::State& a, const wire::State& b) {
  ASSERT_EQ(a.boats_size(), b.boats_size());
  for (const auto& x : a.boats()) {
    const wire::BoatState* y = nullptr;
    for (const auto& c : b.boats()) {
      if (c.name() == x.name()) y = &c;
    }
    ASSERT_TRUE(y) << x.name();
    SCOPED_TRACE(x.name());
    EXPECT_EQ(y->boat_type(), x.boat_type());
    // Level again after the load: the heel and trim of the moment move the
    // hull origin a few cm about the centre of mass the pose places.
    EXPECT_NEAR(y->position_m().x(), x.position_m().x(), 0.15);
    EXPECT_NEAR(y->position_m().y(), x.position_m().y(), 0.15);
    EXPECT_NEAR(y->heading_deg(), x.heading_deg(), 0.2);
    EXPECT_DOUBLE_EQ(y->reset_pose().x_m(), x.reset_pose().x_m());
    EXPECT_DOUBLE_EQ(y->reset_pose().y_m(), x.reset_pose().y_m());
    EXPECT_DOUBLE_EQ(y->reset_pose().heading_deg(), x.reset_pose().heading_deg());
    EXPECT_EQ(y->failures().SerializeAsString(), x.failures().SerializeAsString());
  }
  ASSERT_EQ(a.traffic_size(), b.traffic_size());
  for (int i = 0; i < a.traffic_size(); ++i) {
    EXPECT_EQ(b.traffic(i).name(), a.traffic(i).name());
    EXPECT_NEAR(b.traffic(i).pose().x_m(), a.traffic(i).pose().x_m(), 0.01);
    EXPECT_NEAR(b.traffic(i).pose().y_m(), a.traffic(i).pose().y_m(), 0.01);
    EXPECT_NEAR(b.traffic(i).pose().heading_deg(), a.traffic(i).pose().heading_deg(), 0.01);
  }
  // Environment: byte for byte (wind, sea, shadow; both paused, same time
  // scale), but for the squall's pass time: the same time from now.
  wire::Environment ea = a.environment(), eb = b.environment();
  ASSERT_TRUE(ea.has_squall() && eb.has_squall());
  EXPECT_NEAR(eb.squall().pass_s() - b.sim_time_s(), ea.squall().pass_s() - a.sim_time_s(), 1e-6);
  ea.mutable_squall()->clear_pass_s();
  eb.mutable_squall()->clear_pass_s();
  EXPECT_EQ(eb.SerializeAsString(), ea.SerializeAsString()) << ea.DebugString() << "\nvs\n" << eb.DebugString();
  ASSERT_EQ(a.course().buoys_size(), b.course().buoys_size());
  for (int i = 0; i < a.course().buoys_size(); ++i) {
    EXPECT_EQ(b.course().buoys(i).SerializeAsString(), a.course().buoys(i).SerializeAsString()) << i;
  }
  ASSERT_EQ(a.course().drills_size(), b.course().drills_size());
  for (int i = 0; i < a.course().drills_size(); ++i) {
    EXPECT_EQ(b.course().drills(i).name(), a.course().drills(i).name());
  }
}

TEST_F(WorldEdit, TheSavedWorldLoadsIntoAFreshServerAsTheSameWorld) {
  Start();
  Load(RichScenario());
  auto st = AfterSim(0.2);
  const uint32_t red = Boat(*st, "red")->id();
  // The instructor's changes since the load: red put elsewhere with its reset
  // pose moved, a buoy dragged and one added, a failure on the patrol boat.
  wire::Command c;
  c.mutable_reset_boat()->set_boat_id(red);
  c.mutable_reset_boat()->mutable_pose()->set_x_m(-60.0);
  c.mutable_reset_boat()->mutable_pose()->set_y_m(20.0);
  c.mutable_reset_boat()->mutable_pose()->set_heading_deg(300.0);
  ASSERT_TRUE(Run(c).ok());
  c.Clear();
  c.mutable_set_reset_pose()->set_boat_id(red);
  c.mutable_set_reset_pose()->mutable_pose()->set_x_m(5.0);
  c.mutable_set_reset_pose()->mutable_pose()->set_y_m(-50.0);
  c.mutable_set_reset_pose()->mutable_pose()->set_heading_deg(45.0);
  ASSERT_TRUE(Run(c).ok());
  c.Clear();
  c.mutable_set_buoy()->set_index(3);
  c.mutable_set_buoy()->set_x_m(-14.0);
  c.mutable_set_buoy()->set_y_m(101.0);
  ASSERT_TRUE(Run(c).ok());
  c.Clear();
  c.mutable_set_buoy()->set_x_m(50.0);
  c.mutable_set_buoy()->set_y_m(50.0);
  c.mutable_set_buoy()->set_side(wire::BUOY_STARBOARD);
  c.mutable_set_buoy()->set_name("extra");
  ASSERT_TRUE(Run(c).ok());
  c.Clear();
  c.mutable_set_failure()->set_boat_id(Boat(*st, "patrol")->id());
  c.mutable_set_failure()->set_kind(wire::FAILURE_POWER_LOSS);
  c.mutable_set_failure()->set_value(0.4);
  ASSERT_TRUE(Run(c).ok());
  // Let the ferry get along its route, then hold the world still and save it.
  AfterSim(5.0);
  c.Clear();
  c.mutable_pause();
  ASSERT_TRUE(Run(c).ok());
  const uint32_t rev = AfterSim(0)->course_revision();
  auto held = instructor_->WaitFor([&](const wire::State& s) {
    return s.environment().paused() && s.has_course() && s.course_revision() == rev;
  }, 20.0);
  ASSERT_TRUE(held);
  auto r = Save("after the drill");
  ASSERT_TRUE(r.ok()) << r.reason();
  const std::string file = dir_ + "/scenarios/after the drill.json";
  EXPECT_EQ(r.saved_path(), file);
  ASSERT_TRUE(fs::exists(file));
  const std::string text = ReadFile(file);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["casualties"].size(), 2u) << text;  // the power loss now, the stall to come
  // A fresh server paused from the start on that file: the same world.
  instructor_.reset();
  server_->Stop();
  server_.reset();
  app::ServerConfig fresh;
  fresh.scenario = file;
  fresh.start_paused = true;
  fresh.scenarios_dir = dir_ + "/scenarios";
  fresh.results_file = "";
  StartServer(fresh, 4.0);
  auto loaded = instructor_->WaitFor([](const wire::State& s) { return s.has_course(); }, 20.0);
  ASSERT_TRUE(loaded);
  ExpectSameWorld(*held, *loaded);
  // And a LoadScenario of the bare name on the live server finds it too.
  wire::Command load;
  load.mutable_load_scenario()->set_path("after the drill");
  r = Run(load);
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_EQ(r.boat_ids_size(), 2);
}

TEST_F(WorldEdit, ASaveNeedsAPlainNameAndOverwritesOnlyWhenAsked) {
  Start();
  Load(RichScenario());
  for (const std::string bad : {"../escape", "a/b", "", ".hidden", "semi;colon"}) {
    auto r = Save(bad);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.code(), wire::ERROR_INVALID) << bad;
    EXPECT_NE(r.reason().find("scenario name"), std::string::npos) << r.reason();
  }
  EXPECT_FALSE(fs::exists(dir_ + "/escape.json"));
  ASSERT_TRUE(Save("mine").ok());
  const std::string file = dir_ + "/scenarios/mine.json";
  const std::string first = ReadFile(file);
  wire::Command wind;
  wind.mutable_wind()->set_speed_mps(12.0);
  ASSERT_TRUE(Run(wind).ok());
  auto r = Save("mine");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason().find("exists"), std::string::npos) << r.reason();
  EXPECT_EQ(ReadFile(file), first) << "a refused save changed the file";
  r = Save("mine", true);
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_NE(ReadFile(file), first);
  EXPECT_EQ(nlohmann::json::parse(ReadFile(file))["environment"]["wind"]["speed_mps"], 12.0);
}

TEST_F(WorldEdit, TheCliSavesTheScenarioAndSetsAResetPoseAndABuoy) {
  Start();
  Load(RichScenario());
  AfterSim(0.1);
  const uint16_t port = server_->port();
  auto out = Shell(InstructorCommand(port, "save-scenario cli-save"));
  EXPECT_EQ(out.status, 0) << out.out;
  EXPECT_NE(out.out.find("saved " + dir_ + "/scenarios/cli-save.json"), std::string::npos) << out.out;
  out = Shell(InstructorCommand(port, "save-scenario cli-save"));
  EXPECT_EQ(out.status, 1) << "an existing name must be refused";
  out = Shell(InstructorCommand(port, "save-scenario cli-save --overwrite"));
  EXPECT_EQ(out.status, 0);
  out = Shell(InstructorCommand(port, "reset-pose red --x 12 --y 34 --heading 270"));
  EXPECT_EQ(out.status, 0);
  out = Shell(InstructorCommand(port, "buoy-add 7 8 --side starboard --name cli"));
  EXPECT_EQ(out.status, 0);
  auto st = instructor_->WaitFor([](const wire::State& s) {
    for (const auto& b : s.course().buoys()) {
      if (b.name() == "cli") return true;
    }
    return false;
  }, 20.0);
  ASSERT_TRUE(st);
  EXPECT_DOUBLE_EQ(Boat(*st, "red")->reset_pose().y_m(), 34.0);
  EXPECT_DOUBLE_EQ(Boat(*st, "red")->reset_pose().heading_deg(), 270.0);
}

}  // namespace
}  // namespace cox::testing
