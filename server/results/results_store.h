#pragma once
/// Trainee results that last: every drill that ended, in an SQLite file
/// (docs/exercise.md "Results"). The schema is versioned (PRAGMA
/// user_version) and migrated forward in order when the file is opened; a
/// file from a newer server is refused rather than guessed at. Not
/// thread-safe by itself: ResultsControl serialises the calls.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "coxswain.pb.h"

struct sqlite3;

namespace cox::results {

/// A store that cannot be opened, migrated, written or read: "FILE: what: why".
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kSchemaVersion = 1;
inline constexpr uint32_t kDefaultLimit = 200;
inline constexpr uint32_t kMaxLimit = 5000;

class ResultsStore {
 public:
  /// Opens (creating it and its folder if missing) and migrates. Throws StoreError.
  explicit ResultsStore(const std::string& path);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  /// Stores one result (its id and any other fields as given; id is assigned). Throws StoreError.
  int64_t Insert(const wire::DrillResult& r);
  /// The results a query asks for (ListResults). Throws StoreError.
  std::vector<wire::DrillResult> Query(const wire::ListResults& q) const;

  int schema_version() const;
  const std::string& path() const { return path_; }

 private:
  void Exec(const char* sql, const char* what) const;
  void Migrate();

  std::string path_;
  sqlite3* db_{nullptr};
};

}  // namespace cox::results
