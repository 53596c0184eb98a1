// The server's results writer against a PostgreSQL that goes down: drills
// that end meanwhile stay queued, every ResultList says why and how many wait,
// and when the database is back they are written, none lost; a new writer
// (a restarted server) reads them back.
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "../common/pg_server.h"
#include "app/results_control.h"

namespace cox::app {
namespace {

wire::DrillResult Finished(const std::string& trainee, double pct) {
  wire::DrillResult r;
  r.set_finished("2026-12-15T16:00:00.000Z");
  r.set_trainee(trainee);
  r.set_boat("red");
  r.set_boat_type("Patrol RIB 870 + 2 x Yamaha F200");
  r.set_drill("slalom");
  r.set_status(wire::DRILL_FINISHED);
  r.set_total_pct(pct);
  r.mutable_score()->set_total_pct(pct);
  return r;
}

template <typename F>
bool Eventually(F f, double seconds = 30.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return f();
}

TEST(ResultsOnPostgres, ADatabaseDownQueuesTheResultsSaysSoAndWritesThemWhenItIsBack) {
  spdlog::set_level(spdlog::level::off);
  testing::PgServer pg;
  if (!pg.Available()) GTEST_SKIP() << "PostgreSQL's initdb is not installed (deploy/install-deps.sh installs it)";
  ASSERT_EQ(pg.error(), "");
  const std::string url = "postgresql://coxswain:pw@127.0.0.1:" + std::to_string(pg.port()) + "/postgres";
  {
    ResultsControl rc(url, 0.05);
    EXPECT_EQ(rc.where(), "postgresql://coxswain@127.0.0.1:" + std::to_string(pg.port()) + "/postgres");
    rc.Offer(Finished("alice", 81));
    ASSERT_TRUE(Eventually([&] { return rc.written() == 1; }));

    pg.Stop();
    rc.Offer(Finished("bob", 72));
    rc.Offer(Finished("carol", 93));
    wire::ResultList down;
    ASSERT_TRUE(Eventually([&] {
      down = rc.ListResults({});
      return down.problem().find("2 result(s) queued, not yet written") != std::string::npos;
    })) << down.problem();
    // "...: cannot connect: ..." or "...: query: server closed the connection ...".
    EXPECT_EQ(down.problem().rfind(rc.where() + ": ", 0), 0u) << down.problem();
    EXPECT_EQ(down.problem().find(":pw@"), std::string::npos);
    EXPECT_EQ(down.results_size(), 0);
    EXPECT_EQ(rc.written(), 1u);
    EXPECT_EQ(rc.pending(), 2u);

    ASSERT_TRUE(pg.Start()) << pg.error();
    ASSERT_TRUE(Eventually([&] { return rc.written() == 3; }));
    const auto up = rc.ListResults({});
    EXPECT_EQ(up.problem(), "");
    EXPECT_EQ(up.results_size(), 3);
  }
  // A restarted server (a new writer on the same database) finds them all.
  ResultsControl again(url);
  wire::ListResults q;
  q.set_leaderboard(true);
  const auto board = again.ListResults(q);
  ASSERT_EQ(board.results_size(), 3) << board.problem();
  EXPECT_EQ(board.results(0).trainee(), "carol");
  EXPECT_EQ(board.results(0).boat_type(), "Patrol RIB 870 + 2 x Yamaha F200");
  EXPECT_EQ(board.store(), again.where());
}

}  // namespace
}  // namespace cox::app
