#include "results/results_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>

namespace cox::results {

namespace {

/// Migrations, in order: migration i takes the schema from version i to i + 1.
/// Never edit one that shipped; add the next.
const char* const kMigrations[] = {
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
static_assert(sizeof(kMigrations) / sizeof(kMigrations[0]) == kSchemaVersion);

/// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) {
    if (sqlite3_prepare_v2(db, sql, -1, &st_, nullptr) != SQLITE_OK) {
      throw StoreError(path + ": prepare: " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(st_); }
  sqlite3_stmt* get() const { return st_; }

 private:
  sqlite3_stmt* st_{nullptr};
};

std::string Text(sqlite3_stmt* st, int col) {
  const unsigned char* t = sqlite3_column_text(st, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

void Bind(sqlite3_stmt* st, int i, const std::string& s) {
  sqlite3_bind_text(st, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
}

}  // namespace

ResultsStore::ResultsStore(const std::string& path) : path_(path) {
  std::error_code ec;
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(path + ": cannot open: " + why);
  }
  // Another server process on the same file waits up to 5 s instead of failing at once.
  sqlite3_busy_timeout(db_, 5000);
  try {
    Exec("PRAGMA journal_mode=WAL;", "journal mode");
    Migrate();
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

ResultsStore::~ResultsStore() { sqlite3_close(db_); }

void ResultsStore::Exec(const char* sql, const char* what) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw StoreError(path_ + ": " + what + ": " + why);
  }
}

int ResultsStore::schema_version() const {
  Statement st(db_, "PRAGMA user_version;", path_);
  return sqlite3_step(st.get()) == SQLITE_ROW ? sqlite3_column_int(st.get(), 0) : 0;
}

void ResultsStore::Migrate() {
  const int have = schema_version();
  if (have > kSchemaVersion) {
    throw StoreError(path_ + ": schema version " + std::to_string(have) + " is newer than this server's (" +
                     std::to_string(kSchemaVersion) + "); use a newer coxswain-server or another file");
  }
  for (int v = have; v < kSchemaVersion; ++v) {
    // Each step in one transaction with its version bump: a crash leaves the old version whole.
    const std::string sql = std::string("BEGIN;") + kMigrations[v] + "PRAGMA user_version = " +
                            std::to_string(v + 1) + ";COMMIT;";
    try {
      Exec(sql.c_str(), ("migration to schema version " + std::to_string(v + 1)).c_str());
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
      throw;
    }
  }
}

int64_t ResultsStore::Insert(const wire::DrillResult& r) {
  Statement st(db_,
               "INSERT INTO results (finished, sim_time_s, trainee, boat, boat_type, scenario, drill, attempt, "
               "status, total_pct, elapsed_s, gates_passed, gates_missed, wrong_way, buoy_contacts, "
               "boat_contacts, corridor_exits, speed_rms_kn, recording, score) "
               "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?);",
               path_);
  sqlite3_stmt* s = st.get();
  const wire::DrillScore& sc = r.score();
  Bind(s, 1, r.finished());
  sqlite3_bind_double(s, 2, r.sim_time_s());
  Bind(s, 3, r.trainee());
  Bind(s, 4, r.boat());
  Bind(s, 5, r.boat_type());
  Bind(s, 6, r.scenario());
  Bind(s, 7, r.drill());
  sqlite3_bind_int(s, 8, static_cast<int>(r.attempt()));
  sqlite3_bind_int(s, 9, r.status());
  sqlite3_bind_double(s, 10, r.total_pct());
  sqlite3_bind_double(s, 11, r.elapsed_s());
  sqlite3_bind_int(s, 12, static_cast<int>(sc.gates_passed()));
  sqlite3_bind_int(s, 13, static_cast<int>(sc.gates_missed()));
  sqlite3_bind_int(s, 14, static_cast<int>(sc.wrong_way()));
  sqlite3_bind_int(s, 15, static_cast<int>(sc.buoy_contacts()));
  sqlite3_bind_int(s, 16, static_cast<int>(sc.boat_contacts()));
  sqlite3_bind_int(s, 17, static_cast<int>(sc.corridor_exits()));
  sqlite3_bind_double(s, 18, sc.speed_rms_kn());
  Bind(s, 19, r.recording());
  const std::string blob = sc.SerializeAsString();
  sqlite3_bind_blob(s, 20, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
  if (sqlite3_step(s) != SQLITE_DONE) throw StoreError(path_ + ": insert: " + sqlite3_errmsg(db_));
  return sqlite3_last_insert_rowid(db_);
}

std::vector<wire::DrillResult> ResultsStore::Query(const wire::ListResults& q) const {
  const uint32_t limit = q.limit() == 0 ? kDefaultLimit : std::min(q.limit(), kMaxLimit);
  static const char* const kCols =
      "id, finished, sim_time_s, trainee, boat, boat_type, scenario, drill, attempt, status, total_pct, "
      "elapsed_s, recording, score";
  // Empty filters match everything (?1 = '' OR trainee = ?1).
  std::string sql = std::string("SELECT ") + kCols + " FROM results r WHERE (?1 = '' OR trainee = ?1) AND "
                    "(?2 = '' OR drill = ?2)";
  if (q.leaderboard()) {
    // The best run of each trainee in each drill; ties go to the faster.
    sql += " AND id = (SELECT id FROM results b WHERE b.trainee = r.trainee AND b.drill = r.drill "
           "ORDER BY total_pct DESC, elapsed_s ASC, id ASC LIMIT 1) ORDER BY drill, total_pct DESC, elapsed_s ASC";
  } else {
    sql += " ORDER BY id DESC";
  }
  sql += " LIMIT ?3;";
  Statement st(db_, sql.c_str(), path_);
  sqlite3_stmt* s = st.get();
  Bind(s, 1, q.trainee());
  Bind(s, 2, q.drill());
  sqlite3_bind_int(s, 3, static_cast<int>(limit));
  std::vector<wire::DrillResult> out;
  int rc;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    wire::DrillResult r;
    r.set_id(sqlite3_column_int64(s, 0));
    r.set_finished(Text(s, 1));
    r.set_sim_time_s(sqlite3_column_double(s, 2));
    r.set_trainee(Text(s, 3));
    r.set_boat(Text(s, 4));
    r.set_boat_type(Text(s, 5));
    r.set_scenario(Text(s, 6));
    r.set_drill(Text(s, 7));
    r.set_attempt(static_cast<uint32_t>(sqlite3_column_int(s, 8)));
    r.set_status(static_cast<wire::DrillStatus>(sqlite3_column_int(s, 9)));
    r.set_total_pct(sqlite3_column_double(s, 10));
    r.set_elapsed_s(sqlite3_column_double(s, 11));
    r.set_recording(Text(s, 12));
    const void* blob = sqlite3_column_blob(s, 13);
    if (blob) r.mutable_score()->ParseFromArray(blob, sqlite3_column_bytes(s, 13));
    out.push_back(std::move(r));
  }
  if (rc != SQLITE_DONE) throw StoreError(path_ + ": query: " + sqlite3_errmsg(db_));
  return out;
}

}  // namespace cox::results
