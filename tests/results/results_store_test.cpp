// The SQLite results store: a new file gets the current schema, results
// come back newest first or as a leaderboard, they survive reopening, and a
// file from a newer schema is refused naming the file and both versions.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "results/results_store.h"

namespace cox::results {
namespace {

class ResultsStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("cox-results-" + std::to_string(std::random_device{}()) + "-" + std::to_string(::getpid()));
    path_ = (dir_ / "state" / "results.sqlite").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static wire::DrillResult Result(const std::string& trainee, const std::string& drill, double pct, double t) {
    wire::DrillResult r;
    r.set_finished("2026-12-15T15:00:00.000Z");
    r.set_trainee(trainee);
    r.set_boat("red");
    r.set_boat_type("Duarry Brio 620 + Suzuki DF140");
    r.set_scenario("seed 000 drills");
    r.set_drill(drill);
    r.set_attempt(1);
    r.set_status(wire::DRILL_FINISHED);
    r.set_total_pct(pct);
    r.set_elapsed_s(t);
    r.mutable_score()->set_total_pct(pct);
    r.mutable_score()->set_gates_passed(7);
    auto* l = r.mutable_score()->add_breakdown();
    l->set_what("gates missed");
    l->set_points(100 - pct);
    return r;
  }

  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(ResultsStoreTest, ResultsComeBackNewestFirstAndSurviveReopening) {
  {
    ResultsStore s(path_);  // creates the folder and the file
    EXPECT_EQ(s.schema_version(), kSchemaVersion);
    EXPECT_EQ(s.Insert(Result("alice", "slalom", 80, 60)), 1);
    EXPECT_EQ(s.Insert(Result("bob", "slalom", 95, 55)), 2);
    s.Insert(Result("alice", "cruise", 70, 40));
  }
  ResultsStore again(path_);
  wire::ListResults q;
  auto all = again.Query(q);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].drill(), "cruise");  // newest first
  EXPECT_EQ(all[2].trainee(), "alice");
  EXPECT_EQ(all[2].score().gates_passed(), 7u);  // the whole breakdown is kept
  ASSERT_EQ(all[2].score().breakdown_size(), 1);
  EXPECT_EQ(all[2].score().breakdown(0).what(), "gates missed");
  q.set_trainee("alice");
  EXPECT_EQ(again.Query(q).size(), 2u);
  q.set_drill("slalom");
  ASSERT_EQ(again.Query(q).size(), 1u);
  EXPECT_DOUBLE_EQ(again.Query(q)[0].total_pct(), 80.0);
}

TEST_F(ResultsStoreTest, TheLeaderboardKeepsEachTraineesBestPerDrillBestFirst) {
  ResultsStore s(path_);
  s.Insert(Result("alice", "slalom", 80, 60));
  s.Insert(Result("alice", "slalom", 90, 70));
  s.Insert(Result("bob", "slalom", 85, 50));
  s.Insert(Result("carol", "slalom", 90, 65));  // ties alice on score, faster
  s.Insert(Result("bob", "cruise", 99, 40));
  wire::ListResults q;
  q.set_leaderboard(true);
  q.set_drill("slalom");
  const auto board = s.Query(q);
  ASSERT_EQ(board.size(), 3u);
  EXPECT_EQ(board[0].trainee(), "carol");
  EXPECT_EQ(board[1].trainee(), "alice");
  EXPECT_DOUBLE_EQ(board[1].total_pct(), 90.0);
  EXPECT_EQ(board[2].trainee(), "bob");
  q.set_drill("");
  EXPECT_EQ(s.Query(q).size(), 4u);  // cruise: bob; slalom: three
  q.set_limit(2);
  EXPECT_EQ(s.Query(q).size(), 2u);
}

TEST_F(ResultsStoreTest, AFileFromANewerSchemaIsRefusedAndLeftAlone) {
  { ResultsStore s(path_); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "PRAGMA user_version = 99;", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  try {
    ResultsStore s(path_);
    FAIL() << "a schema-99 file was accepted";
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), path_ + ": schema version 99 is newer than this server's (1); use a newer "
                                              "coxswain-server or another file");
  }
}

TEST_F(ResultsStoreTest, AFileThatIsNotADatabaseIsRefusedNamingIt) {
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path());
  { std::ofstream(path_) << "not a database, just text that is long enough to have a header page......"; }
  try {
    ResultsStore s(path_);
    FAIL() << "a text file was accepted";
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path_ + ":", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace cox::results
