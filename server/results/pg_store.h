#pragma once
/// The results store in a PostgreSQL database (a training centre's server),
/// by a connection URI (postgresql://user[:password]@host[:port]/db[?...]);
/// the schema is that of SQLite (schema.h), its version the one row of the
/// coxswain_schema table, migrations under an advisory lock so two servers
/// starting together migrate once. A connection that drops is reset by the
/// next call; a call that fails throws StoreError naming where (no password).

#include "results/results_store.h"

struct pg_conn;

namespace cox::results {

class PgResultsStore : public ResultsStore {
 public:
  /// Connects (5 s connect timeout unless the URI sets one) and migrates. Throws StoreError.
  explicit PgResultsStore(const std::string& url);
  ~PgResultsStore() override;
  PgResultsStore(const PgResultsStore&) = delete;
  PgResultsStore& operator=(const PgResultsStore&) = delete;

  int64_t Insert(const wire::DrillResult& r) override;
  std::vector<wire::DrillResult> Query(const wire::ListResults& q) const override;
  int schema_version() const override;
  std::string where() const override { return where_; }

 private:
  /// Resets a connection that dropped; throws if it cannot.
  void EnsureConnected() const;
  void Exec(const std::string& sql, const std::string& what) const;
  void Migrate();

  std::string where_;
  pg_conn* conn_{nullptr};
};

/// The URI without its password (userinfo ":secret" and a password= parameter).
std::string RedactPostgresUrl(const std::string& url);

}  // namespace cox::results
