#pragma once
/// Trainee results that last: every drill that ended, in a store behind one
/// interface (docs/exercise.md "Results"): an SQLite file by default
/// (sqlite_store.h) or a PostgreSQL database for a training centre
/// (pg_store.h), same schema (schema.h), versioned and migrated forward in
/// order when the store is opened; a store from a newer server is refused
/// rather than guessed at. Not thread-safe by itself: ResultsControl
/// serialises the calls.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "coxswain.pb.h"

namespace cox::results {

/// A store that cannot be opened, migrated, written or read: "WHERE: what: why".
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr uint32_t kDefaultLimit = 200;
inline constexpr uint32_t kMaxLimit = 5000;

class ResultsStore {
 public:
  virtual ~ResultsStore() = default;

  /// Stores one result (its id and any other fields as given; id is assigned). Throws StoreError.
  virtual int64_t Insert(const wire::DrillResult& r) = 0;
  /// The results a query asks for (ListResults). Throws StoreError.
  virtual std::vector<wire::DrillResult> Query(const wire::ListResults& q) const = 0;

  /// The schema version the store is at (kSchemaVersion once opened).
  virtual int schema_version() const = 0;
  /// Where the results are, for people: "sqlite:/path" or "postgresql://user@host:port/db"
  /// (never a password).
  virtual std::string where() const = 0;
};

/// True for a PostgreSQL connection URI (postgresql:// or postgres://).
bool IsPostgresUrl(const std::string& s);

/// Opens (creating and migrating) the store `location` names: a PostgreSQL
/// URI, else an SQLite file path. Throws StoreError.
std::unique_ptr<ResultsStore> OpenResultsStore(const std::string& location);

}  // namespace cox::results
