#pragma once
#include <string>
/// The results schema, one list of migrations per SQL dialect with the same
/// versions: migration i takes a store from version i to i + 1 in both
/// SQLite and PostgreSQL, so the two hold the same tables and columns.
/// Never edit a migration that shipped; add the next one to both lists.

namespace cox::results {

inline constexpr int kSchemaVersion = 1;

/// SQLite: the version is PRAGMA user_version.
inline const char* const kSqliteMigrations[] = {
    // 0 -> 1: the results table, one row per drill run that ended.
    R"sql(
    CREATE TABLE results (
      id INTEGER PRIMARY KEY AUTOINCREMENT,
      finished TEXT NOT NULL,          -- wall clock, ISO 8601 UTC
      sim_time_s REAL NOT NULL,
      trainee TEXT NOT NULL,
      boat TEXT NOT NULL,
      boat_type TEXT NOT NULL,
      scenario TEXT NOT NULL,
      drill TEXT NOT NULL,
      attempt INTEGER NOT NULL,
      status INTEGER NOT NULL,         -- wire DrillStatus
      total_pct REAL NOT NULL,
      elapsed_s REAL NOT NULL,
      gates_passed INTEGER NOT NULL,
      gates_missed INTEGER NOT NULL,
      wrong_way INTEGER NOT NULL,
      buoy_contacts INTEGER NOT NULL,
      boat_contacts INTEGER NOT NULL,
      corridor_exits INTEGER NOT NULL,
      speed_rms_kn REAL NOT NULL,
      recording TEXT NOT NULL,
      score BLOB NOT NULL              -- wire DrillScore: the whole breakdown
    );
    CREATE INDEX results_by_trainee ON results (trainee, id);
    CREATE INDEX results_by_drill ON results (drill, total_pct);
    )sql",
};

/// PostgreSQL: the version is the one row of coxswain_schema (created by the
/// store before the first migration).
inline const char* const kPostgresMigrations[] = {
    // 0 -> 1: the results table, one row per drill run that ended.
    R"sql(
    CREATE TABLE results (
      id BIGSERIAL PRIMARY KEY,
      finished TEXT NOT NULL,
      sim_time_s DOUBLE PRECISION NOT NULL,
      trainee TEXT NOT NULL,
      boat TEXT NOT NULL,
      boat_type TEXT NOT NULL,
      scenario TEXT NOT NULL,
      drill TEXT NOT NULL,
      attempt INTEGER NOT NULL,
      status INTEGER NOT NULL,
      total_pct DOUBLE PRECISION NOT NULL,
      elapsed_s DOUBLE PRECISION NOT NULL,
      gates_passed INTEGER NOT NULL,
      gates_missed INTEGER NOT NULL,
      wrong_way INTEGER NOT NULL,
      buoy_contacts INTEGER NOT NULL,
      boat_contacts INTEGER NOT NULL,
      corridor_exits INTEGER NOT NULL,
      speed_rms_kn DOUBLE PRECISION NOT NULL,
      recording TEXT NOT NULL,
      score BYTEA NOT NULL
    );
    CREATE INDEX results_by_trainee ON results (trainee, id);
    CREATE INDEX results_by_drill ON results (drill, total_pct);
    )sql",
};

static_assert(sizeof(kSqliteMigrations) / sizeof(kSqliteMigrations[0]) == kSchemaVersion);
static_assert(sizeof(kPostgresMigrations) / sizeof(kPostgresMigrations[0]) == kSchemaVersion);

/// The columns Insert writes, in the order of its parameters 1..20.
inline constexpr const char* kInsertColumns =
    "finished, sim_time_s, trainee, boat, boat_type, scenario, drill, attempt, status, total_pct, elapsed_s, "
    "gates_passed, gates_missed, wrong_way, buoy_contacts, boat_contacts, corridor_exits, speed_rms_kn, "
    "recording, score";

/// The query of ListResults in both dialects (SQLite reads $1 as a named
/// parameter numbered by first use, PostgreSQL as positional): $1 trainee,
/// $2 drill ('' = any), $3 the row limit. Columns: id, finished, sim_time_s,
/// trainee, boat, boat_type, scenario, drill, attempt, status, total_pct,
/// elapsed_s, recording, score.
inline std::string QuerySql(bool leaderboard) {
  std::string sql =
      "SELECT id, finished, sim_time_s, trainee, boat, boat_type, scenario, drill, attempt, status, total_pct, "
      "elapsed_s, recording, score FROM results r WHERE ($1 = '' OR trainee = $1) AND ($2 = '' OR drill = $2)";
  if (leaderboard) {
    // The best run of each trainee in each drill; ties go to the faster.
    sql += " AND id = (SELECT id FROM results b WHERE b.trainee = r.trainee AND b.drill = r.drill "
           "ORDER BY total_pct DESC, elapsed_s ASC, id ASC LIMIT 1) ORDER BY drill, total_pct DESC, elapsed_s ASC";
  } else {
    sql += " ORDER BY id DESC";
  }
  return sql + " LIMIT $3";
}

}  // namespace cox::results
