#include "results/sqlite_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>

#include "results/schema.h"

namespace cox::results {

namespace {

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

SqliteResultsStore::SqliteResultsStore(const std::string& path) : path_(path) {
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

SqliteResultsStore::~SqliteResultsStore() { sqlite3_close(db_); }

void SqliteResultsStore::Exec(const char* sql, const char* what) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw StoreError(path_ + ": " + what + ": " + why);
  }
}

int SqliteResultsStore::schema_version() const {
  Statement st(db_, "PRAGMA user_version;", path_);
  return sqlite3_step(st.get()) == SQLITE_ROW ? sqlite3_column_int(st.get(), 0) : 0;
}

void SqliteResultsStore::Migrate() {
  const int have = schema_version();
  if (have > kSchemaVersion) {
    throw StoreError(path_ + ": schema version " + std::to_string(have) + " is newer than this server's (" +
                     std::to_string(kSchemaVersion) + "); use a newer coxswain-server or another file");
  }
  for (int v = have; v < kSchemaVersion; ++v) {
    // Each step in one transaction with its version bump: a crash leaves the old version whole.
    const std::string sql = std::string("BEGIN;") + kSqliteMigrations[v] + "PRAGMA user_version = " +
                            std::to_string(v + 1) + ";COMMIT;";
    try {
      Exec(sql.c_str(), ("migration to schema version " + std::to_string(v + 1)).c_str());
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
      throw;
    }
  }
}

int64_t SqliteResultsStore::Insert(const wire::DrillResult& r) {
  const std::string sql =
      std::string("INSERT INTO results (") + kInsertColumns + ") VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?);";
  Statement st(db_, sql.c_str(), path_);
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

std::vector<wire::DrillResult> SqliteResultsStore::Query(const wire::ListResults& q) const {
  const uint32_t limit = q.limit() == 0 ? kDefaultLimit : std::min(q.limit(), kMaxLimit);
  const std::string sql = QuerySql(q.leaderboard()) + ";";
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
