#include "results/pg_store.h"
#include "results/results_store.h"
#include "results/sqlite_store.h"

namespace cox::results {

std::unique_ptr<ResultsStore> OpenResultsStore(const std::string& location) {
  if (IsPostgresUrl(location)) return std::make_unique<PgResultsStore>(location);
  return std::make_unique<SqliteResultsStore>(location);
}

}  // namespace cox::results
