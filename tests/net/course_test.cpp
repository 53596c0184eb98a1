// The scenario's course reaches every client: State.course after a change
// and once a second, State.course_revision in every State.
#include <gtest/gtest.h>

#include "test_server.h"

namespace cox::testing {
namespace {

class CourseTest : public ServerTest {};

TEST_F(CourseTest, ScenarioBuoysReachClientsAndALoadReplacesThem) {
  StartServer();
  auto observer = Connect(wire::ROLE_OBSERVER, "olga");
  Load(R"({"name": "corridor", "boats": [{"name": "red"}],
           "course": {"buoys": [{"name": "start", "x_m": 0, "y_m": 20, "side": "mark"}],
                      "corridor": {"x_m": 0, "y_m": 40}}})");
  auto s = observer->WaitFor(
      [](const wire::State& st) { return st.has_course() && st.course().buoys_size() == 41; }, 20.0);
  ASSERT_TRUE(s) << "no State with the scenario's 41 buoys";
  EXPECT_EQ(s->course().name(), "corridor");  // the scenario's name when the course has none
  EXPECT_EQ(s->course().buoys(0).name(), "start");
  EXPECT_EQ(s->course().buoys(0).side(), wire::BUOY_MARK);
  EXPECT_EQ(s->course().buoys(1).side(), wire::BUOY_PORT);
  EXPECT_DOUBLE_EQ(s->course().buoys(1).x_m(), -10.0);
  EXPECT_EQ(s->course().buoys(21).side(), wire::BUOY_STARBOARD);
  const uint32_t rev = s->course_revision();

  // Not in every State (it is static), but again within about a second.
  int with = 0, all = 0;
  observer->WaitFor(
      [&](const wire::State& st) {
        ++all;
        with += st.has_course() ? 1 : 0;
        return with >= 2;
      },
      20.0);
  EXPECT_GE(with, 2);
  EXPECT_LT(with * 4, all) << with << " of " << all << " States carried the course";

  // A scenario without a course clears the buoys, with a new revision.
  Load(R"({"name": "open sea", "boats": [{"name": "red"}]})");
  auto cleared = observer->WaitFor(
      [&](const wire::State& st) { return st.course_revision() != rev && st.has_course(); }, 20.0);
  ASSERT_TRUE(cleared);
  EXPECT_EQ(cleared->course().buoys_size(), 0);
}

TEST_F(CourseTest, ABadCourseIsRefusedNamingTheFieldAndChangesNothing) {
  StartServer();
  Load(R"({"name": "ok", "boats": [{"name": "red"}], "course": {"corridor": {}}})");
  wire::Command cmd;
  cmd.mutable_load_scenario()->set_json(
      R"({"name": "bad", "boats": [{"name": "blue"}], "course": {"buoys": [{"x_m": 1}]}})");
  const auto r = Run(cmd);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason().find("course.buoys[0]: needs x_m and y_m"), std::string::npos) << r.reason();
  auto s = instructor_->WaitFor([](const wire::State& st) { return st.has_course(); }, 20.0);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->course().buoys_size(), 40);
  ASSERT_EQ(s->boats_size(), 1);
  EXPECT_EQ(s->boats(0).name(), "red");
}

}  // namespace
}  // namespace cox::testing
