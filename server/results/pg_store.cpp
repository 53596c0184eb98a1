#include "results/pg_store.h"

#include <libpq-fe.h>

#include <algorithm>
#include <charconv>
#include <memory>

#include <spdlog/spdlog.h>

#include "results/schema.h"

namespace cox::results {

namespace {

/// Any key of ours for pg_advisory_lock: "cox" and the schema.
constexpr long long kMigrationLock = 0x636f78'0001;

/// A result that clears itself.
using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;

std::string Why(const pg_conn* c) {
  std::string s = c ? PQerrorMessage(c) : "out of memory";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  // libpq's messages may span lines ("connection to server ... failed: ...\n\tIs the server running"):
  // one line, single spaces.
  std::string out;
  for (char ch : s) {
    if (ch == '\n' || ch == '\t') ch = ' ';
    if (ch == ' ' && (out.empty() || out.back() == ' ')) continue;
    out.push_back(ch);
  }
  return out;
}

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string Num(double v) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string Text(const PGresult* r, int row, int col) { return PQgetvalue(r, row, col); }

long long Int(const PGresult* r, int row, int col) { return std::stoll(PQgetvalue(r, row, col)); }

double Real(const PGresult* r, int row, int col) { return std::stod(PQgetvalue(r, row, col)); }

}  // namespace

bool IsPostgresUrl(const std::string& s) {
  return s.rfind("postgresql://", 0) == 0 || s.rfind("postgres://", 0) == 0;
}

std::string RedactPostgresUrl(const std::string& url) {
  std::string s = url;
  // userinfo: scheme://user:secret@host -> scheme://user@host
  const size_t start = s.find("://");
  if (start != std::string::npos) {
    const size_t auth = start + 3;
    const size_t end = s.find_first_of("/?", auth);
    const size_t at = s.rfind('@', end == std::string::npos ? std::string::npos : end);
    if (at != std::string::npos && at >= auth) {
      const size_t colon = s.find(':', auth);
      if (colon != std::string::npos && colon < at) s.erase(colon, at - colon);
    }
  }
  // ?password=secret&... -> ?password=***&...
  for (size_t p = s.find("password="); p != std::string::npos; p = s.find("password=", p + 1)) {
    if (p == 0 || (s[p - 1] != '?' && s[p - 1] != '&')) continue;
    const size_t v = p + 9;
    const size_t e = std::min(s.find('&', v), s.size());
    s.replace(v, e - v, "***");
  }
  return s;
}

PgResultsStore::PgResultsStore(const std::string& url) : where_(RedactPostgresUrl(url)) {
  // The URI's own connect_timeout, if any, comes later and wins.
  const char* keys[] = {"connect_timeout", "dbname", nullptr};
  const char* values[] = {"5", url.c_str(), nullptr};
  conn_ = PQconnectdbParams(keys, values, 1);
  if (!conn_ || PQstatus(conn_) != CONNECTION_OK) {
    const std::string why = Why(conn_);
    PQfinish(conn_);
    conn_ = nullptr;
    throw StoreError(where_ + ": cannot connect: " + why);
  }
  // The server's notices ("terminating connection ...") go to the log, not stderr.
  PQsetNoticeProcessor(
      conn_, [](void*, const char* msg) { spdlog::warn("results: postgresql: {}", Trim(msg)); }, nullptr);
  try {
    Exec("SET client_min_messages = warning", "session");
    Migrate();
  } catch (...) {
    PQfinish(conn_);
    conn_ = nullptr;
    throw;
  }
}

PgResultsStore::~PgResultsStore() { PQfinish(conn_); }

void PgResultsStore::EnsureConnected() const {
  if (PQstatus(conn_) == CONNECTION_OK) return;
  PQreset(conn_);
  if (PQstatus(conn_) != CONNECTION_OK) throw StoreError(where_ + ": cannot connect: " + Why(conn_));
}

void PgResultsStore::Exec(const std::string& sql, const std::string& what) const {
  Result r(PQexec(conn_, sql.c_str()), &PQclear);
  const auto st = PQresultStatus(r.get());
  if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) throw StoreError(where_ + ": " + what + ": " + Why(conn_));
}

int PgResultsStore::schema_version() const {
  EnsureConnected();
  Result r(PQexec(conn_, "SELECT version FROM coxswain_schema"), &PQclear);
  if (PQresultStatus(r.get()) != PGRES_TUPLES_OK) throw StoreError(where_ + ": schema version: " + Why(conn_));
  return PQntuples(r.get()) > 0 ? static_cast<int>(Int(r.get(), 0, 0)) : 0;
}

void PgResultsStore::Migrate() {
  // One server migrates at a time; the lock goes with the session if we die.
  Exec("SELECT pg_advisory_lock(" + std::to_string(kMigrationLock) + ")", "migration lock");
  try {
    Exec("CREATE TABLE IF NOT EXISTS coxswain_schema (version INTEGER NOT NULL)", "schema table");
    Exec("INSERT INTO coxswain_schema (version) SELECT 0 WHERE NOT EXISTS (SELECT 1 FROM coxswain_schema)",
         "schema table");
    const int have = schema_version();
    if (have > kSchemaVersion) {
      throw StoreError(where_ + ": schema version " + std::to_string(have) + " is newer than this server's (" +
                       std::to_string(kSchemaVersion) + "); use a newer coxswain-server or another database");
    }
    for (int v = have; v < kSchemaVersion; ++v) {
      // Each step in one transaction with its version bump: a crash leaves the old version whole.
      const std::string sql = std::string("BEGIN;") + kPostgresMigrations[v] +
                              ";UPDATE coxswain_schema SET version = " + std::to_string(v + 1) + ";COMMIT;";
      try {
        Exec(sql, "migration to schema version " + std::to_string(v + 1));
      } catch (...) {
        Result rb(PQexec(conn_, "ROLLBACK"), &PQclear);
        throw;
      }
    }
  } catch (...) {
    Result un(PQexec(conn_, ("SELECT pg_advisory_unlock(" + std::to_string(kMigrationLock) + ")").c_str()),
              &PQclear);
    throw;
  }
  Exec("SELECT pg_advisory_unlock(" + std::to_string(kMigrationLock) + ")", "migration unlock");
}

int64_t PgResultsStore::Insert(const wire::DrillResult& r) {
  EnsureConnected();
  const wire::DrillScore& sc = r.score();
  const std::string blob = sc.SerializeAsString();
  const std::string v[20] = {r.finished(),
                             Num(r.sim_time_s()),
                             r.trainee(),
                             r.boat(),
                             r.boat_type(),
                             r.scenario(),
                             r.drill(),
                             std::to_string(r.attempt()),
                             std::to_string(static_cast<int>(r.status())),
                             Num(r.total_pct()),
                             Num(r.elapsed_s()),
                             std::to_string(sc.gates_passed()),
                             std::to_string(sc.gates_missed()),
                             std::to_string(sc.wrong_way()),
                             std::to_string(sc.buoy_contacts()),
                             std::to_string(sc.boat_contacts()),
                             std::to_string(sc.corridor_exits()),
                             Num(sc.speed_rms_kn()),
                             r.recording(),
                             blob};
  const char* values[20];
  int lengths[20];
  int formats[20];
  for (int i = 0; i < 20; ++i) {
    values[i] = v[i].data();
    lengths[i] = static_cast<int>(v[i].size());
    formats[i] = i == 19 ? 1 : 0;  // the score as raw bytes, the rest as text
  }
  std::string sql = std::string("INSERT INTO results (") + kInsertColumns + ") VALUES (";
  for (int i = 1; i <= 20; ++i) {
    sql += '$';
    sql += std::to_string(i);
    sql += i < 20 ? "," : ") RETURNING id";
  }
  Result res(PQexecParams(conn_, sql.c_str(), 20, nullptr, values, lengths, formats, 0), &PQclear);
  if (PQresultStatus(res.get()) != PGRES_TUPLES_OK || PQntuples(res.get()) != 1) {
    throw StoreError(where_ + ": insert: " + Why(conn_));
  }
  return Int(res.get(), 0, 0);
}

std::vector<wire::DrillResult> PgResultsStore::Query(const wire::ListResults& q) const {
  EnsureConnected();
  const uint32_t limit = q.limit() == 0 ? kDefaultLimit : std::min(q.limit(), kMaxLimit);
  const std::string lim = std::to_string(limit);
  const char* values[3] = {q.trainee().c_str(), q.drill().c_str(), lim.c_str()};
  const unsigned int types[3] = {25, 25, 23};  // text, text, int4
  const std::string sql = QuerySql(q.leaderboard());
  Result res(PQexecParams(conn_, sql.c_str(), 3, types, values, nullptr, nullptr, 0), &PQclear);
  if (PQresultStatus(res.get()) != PGRES_TUPLES_OK) throw StoreError(where_ + ": query: " + Why(conn_));
  const PGresult* p = res.get();
  std::vector<wire::DrillResult> out;
  out.reserve(static_cast<size_t>(PQntuples(p)));
  for (int i = 0; i < PQntuples(p); ++i) {
    wire::DrillResult r;
    r.set_id(Int(p, i, 0));
    r.set_finished(Text(p, i, 1));
    r.set_sim_time_s(Real(p, i, 2));
    r.set_trainee(Text(p, i, 3));
    r.set_boat(Text(p, i, 4));
    r.set_boat_type(Text(p, i, 5));
    r.set_scenario(Text(p, i, 6));
    r.set_drill(Text(p, i, 7));
    r.set_attempt(static_cast<uint32_t>(Int(p, i, 8)));
    r.set_status(static_cast<wire::DrillStatus>(Int(p, i, 9)));
    r.set_total_pct(Real(p, i, 10));
    r.set_elapsed_s(Real(p, i, 11));
    r.set_recording(Text(p, i, 12));
    size_t n = 0;
    unsigned char* bytes = PQunescapeBytea(reinterpret_cast<const unsigned char*>(PQgetvalue(p, i, 13)), &n);
    if (bytes) {
      r.mutable_score()->ParseFromArray(bytes, static_cast<int>(n));
      PQfreemem(bytes);
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace cox::results
