// The results store, the same tests against an SQLite file and against a
// real PostgreSQL server the test starts (tests/common/pg_server.h): a new
// store gets the current schema, results come back newest first or as a
// leaderboard, they survive reopening, and a store from a newer schema is
// refused naming where it is and both versions.
#include <gtest/gtest.h>

#include <libpq-fe.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <unistd.h>

#include "../common/pg_server.h"
#include "results/pg_store.h"
#include "results/results_store.h"
#include "results/schema.h"

namespace cox::results {
namespace {

wire::DrillResult Result(const std::string& trainee, const std::string& drill, double pct, double t) {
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

enum class Backend { kSqlite, kPostgres };

class ResultsStoreTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("cox-results-" + std::to_string(std::random_device{}()) + "-" + std::to_string(::getpid()));
    if (GetParam() == Backend::kSqlite) {
      location_ = (dir_ / "state" / "results.sqlite").string();
      return;
    }
    pg_ = std::make_unique<testing::PgServer>();
    if (!pg_->Available()) GTEST_SKIP() << "PostgreSQL's initdb is not installed (deploy/install-deps.sh installs it)";
    ASSERT_EQ(pg_->error(), "");
    location_ = pg_->url();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::unique_ptr<ResultsStore> Open() const { return OpenResultsStore(location_); }

  /// Sets the stored schema version behind the store's back.
  void ForceVersion(int v) const {
    if (GetParam() == Backend::kSqlite) {
      sqlite3* db = nullptr;
      ASSERT_EQ(sqlite3_open(location_.c_str(), &db), SQLITE_OK);
      ASSERT_EQ(sqlite3_exec(db, ("PRAGMA user_version = " + std::to_string(v)).c_str(), nullptr, nullptr, nullptr),
                SQLITE_OK);
      sqlite3_close(db);
    } else {
      PGconn* c = PQconnectdb(location_.c_str());
      ASSERT_EQ(PQstatus(c), CONNECTION_OK) << PQerrorMessage(c);
      PGresult* r = PQexec(c, ("UPDATE coxswain_schema SET version = " + std::to_string(v)).c_str());
      EXPECT_EQ(PQresultStatus(r), PGRES_COMMAND_OK) << PQerrorMessage(c);
      PQclear(r);
      PQfinish(c);
    }
  }

  std::filesystem::path dir_;
  std::string location_;
  std::unique_ptr<testing::PgServer> pg_;
};

TEST_P(ResultsStoreTest, ResultsComeBackNewestFirstAndSurviveReopening) {
  {
    auto s = Open();  // creates the folder and the file, or the tables
    EXPECT_EQ(s->schema_version(), kSchemaVersion);
    EXPECT_EQ(s->Insert(Result("alice", "slalom", 80, 60)), 1);
    EXPECT_EQ(s->Insert(Result("bob", "slalom", 95, 55)), 2);
    s->Insert(Result("alice", "cruise", 70, 40));
  }
  auto again = Open();
  EXPECT_EQ(again->schema_version(), kSchemaVersion);  // migrated once, not again
  wire::ListResults q;
  auto all = again->Query(q);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].drill(), "cruise");  // newest first
  EXPECT_EQ(all[2].trainee(), "alice");
  EXPECT_EQ(all[2].boat_type(), "Duarry Brio 620 + Suzuki DF140");
  EXPECT_EQ(all[2].finished(), "2026-12-15T15:00:00.000Z");
  EXPECT_DOUBLE_EQ(all[2].elapsed_s(), 60.0);
  EXPECT_EQ(all[2].status(), wire::DRILL_FINISHED);
  EXPECT_EQ(all[2].score().gates_passed(), 7u);  // the whole breakdown is kept
  ASSERT_EQ(all[2].score().breakdown_size(), 1);
  EXPECT_EQ(all[2].score().breakdown(0).what(), "gates missed");
  q.set_trainee("alice");
  EXPECT_EQ(again->Query(q).size(), 2u);
  q.set_drill("slalom");
  ASSERT_EQ(again->Query(q).size(), 1u);
  EXPECT_DOUBLE_EQ(again->Query(q)[0].total_pct(), 80.0);
}

TEST_P(ResultsStoreTest, TheLeaderboardKeepsEachTraineesBestPerDrillBestFirst) {
  auto s = Open();
  s->Insert(Result("alice", "slalom", 80, 60));
  s->Insert(Result("alice", "slalom", 90, 70));
  s->Insert(Result("bob", "slalom", 85, 50));
  s->Insert(Result("carol", "slalom", 90, 65));  // ties alice on score, faster
  s->Insert(Result("bob", "cruise", 99, 40));
  wire::ListResults q;
  q.set_leaderboard(true);
  q.set_drill("slalom");
  const auto board = s->Query(q);
  ASSERT_EQ(board.size(), 3u);
  EXPECT_EQ(board[0].trainee(), "carol");
  EXPECT_EQ(board[1].trainee(), "alice");
  EXPECT_DOUBLE_EQ(board[1].total_pct(), 90.0);
  EXPECT_EQ(board[2].trainee(), "bob");
  q.set_drill("");
  EXPECT_EQ(s->Query(q).size(), 4u);  // cruise: bob; slalom: three
  q.set_limit(2);
  EXPECT_EQ(s->Query(q).size(), 2u);
}

TEST_P(ResultsStoreTest, AStoreFromANewerSchemaIsRefusedAndLeftAlone) {
  { auto s = Open(); }
  ForceVersion(99);
  const std::string other = GetParam() == Backend::kSqlite ? "file" : "database";
  try {
    auto s = Open();
    FAIL() << "a schema-99 store was accepted";
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), location_ + ": schema version 99 is newer than this server's (1); use a newer "
                                                 "coxswain-server or another " + other);
  }
  ForceVersion(kSchemaVersion);
  EXPECT_EQ(Open()->schema_version(), kSchemaVersion);  // nothing was changed
}

INSTANTIATE_TEST_SUITE_P(Stores, ResultsStoreTest, ::testing::Values(Backend::kSqlite, Backend::kPostgres),
                         [](const ::testing::TestParamInfo<Backend>& p) { return p.param == Backend::kSqlite ? "SQLite" : "PostgreSQL"; });

TEST(SqliteStore, AFileThatIsNotADatabaseIsRefusedNamingIt) {
  const auto dir = std::filesystem::temp_directory_path() / ("cox-results-txt-" + std::to_string(::getpid()));
  const std::string path = (dir / "results.sqlite").string();
  std::filesystem::create_directories(dir);
  { std::ofstream(path) << "not a database, just text that is long enough to have a header page......"; }
  try {
    auto s = OpenResultsStore(path);
    FAIL() << "a text file was accepted";
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(PgStore, ADatabaseThatIsDownIsRefusedNamingItWithoutThePassword) {
  const int port = testing::FreeLoopbackPort();
  const std::string url = "postgresql://ines:s3cret@127.0.0.1:" + std::to_string(port) + "/results";
  const std::string shown = "postgresql://ines@127.0.0.1:" + std::to_string(port) + "/results";
  try {
    auto s = OpenResultsStore(url);
    FAIL() << "nobody listens on " << port;
  } catch (const StoreError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(shown + ": cannot connect: ", 0), 0u) << what;
    EXPECT_EQ(what.find("s3cret"), std::string::npos) << what;
  }
  EXPECT_EQ(RedactPostgresUrl("postgres://u@h/db?password=x&sslmode=disable"),
            "postgres://u@h/db?password=***&sslmode=disable");
}

}  // namespace
}  // namespace cox::results
