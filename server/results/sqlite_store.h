#pragma once
/// The results store in an SQLite file (the default): the schema version is
/// PRAGMA user_version, the journal WAL, and a second server on the same
/// file waits up to 5 s for the lock instead of failing.

#include "results/results_store.h"

struct sqlite3;

namespace cox::results {

class SqliteResultsStore : public ResultsStore {
 public:
  /// Opens (creating it and its folder if missing) and migrates. Throws StoreError.
  explicit SqliteResultsStore(const std::string& path);
  ~SqliteResultsStore() override;
  SqliteResultsStore(const SqliteResultsStore&) = delete;
  SqliteResultsStore& operator=(const SqliteResultsStore&) = delete;

  int64_t Insert(const wire::DrillResult& r) override;
  std::vector<wire::DrillResult> Query(const wire::ListResults& q) const override;
  int schema_version() const override;
  std::string where() const override { return "sqlite:" + path_; }
  const std::string& path() const { return path_; }

 private:
  void Exec(const char* sql, const char* what) const;
  void Migrate();

  std::string path_;
  sqlite3* db_{nullptr};
};

}  // namespace cox::results
