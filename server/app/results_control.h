#pragma once
/// Trainee results on the server: each drill that ends (from the loop) is
/// written to the ResultsStore (SQLite or PostgreSQL) on a writer thread of
/// its own, so the real-time loop never waits on the disk or the network;
/// ListResults is answered on the io threads (net::ResultsLister). A store
/// that fails (a database down, a full disk) keeps the results queued in
/// memory and retried, says so in every ResultList's problem, and whatever is
/// still queued when the server stops is logged whole at error level.
/// docs/exercise.md "Results".

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "coxswain.pb.h"
#include "net/hub.h"
#include "results/results_store.h"

namespace cox::app {

class ResultsControl : public net::ResultsLister {
 public:
  /// The store at `location` (an SQLite file or a postgresql:// URI): an
  /// SQLite file is opened (created, migrated) by the first result, or by a
  /// query if the file exists, so a server that scores nothing leaves no file;
  /// a database is connected to by the first result or query.
  /// `retry_s`: the first wait before a failed write is tried again (doubling to 16×).
  explicit ResultsControl(const std::string& location, double retry_s = 1.0);
  ~ResultsControl() override;

  /// Loop thread: a drill that ended. Never blocks on the disk.
  void Offer(wire::DrillResult r);
  /// Writes what is queued and stops the writer (idempotent).
  void Shutdown();

  /// io threads: the stored results a query asks for.
  wire::ResultList ListResults(const wire::ListResults& q) override;
  /// Where results are kept, for people ("sqlite:/path", "postgresql://user@host/db"; no password).
  std::string where() const;
  /// Results written so far by this server (for tests and logs).
  uint64_t written() const;
  /// Results waiting to be written (the store failing).
  size_t pending() const;

 private:
  void Run();
  /// The open store (opening it if `create` or the file exists), or null. Under store_mu_.
  results::ResultsStore* Store(bool create);
  /// Logs each result still queued at stop, whole (never lost silently).
  void ReportUnwritten();

  std::string path_;
  bool remote_{false};  ///< a database (always opened), not a file
  double retry_s_;
  std::unique_ptr<results::ResultsStore> store_;
  mutable std::mutex store_mu_;  ///< one SQLite connection: one caller at a time
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<wire::DrillResult> queue_;
  bool stop_{false};
  uint64_t written_{0};
  std::string problem_;  ///< why the last write failed ("" = it did not)
  std::thread thread_;
};

/// A drill's final score (from its Event) as a result row; `finished` is the wall clock now.
wire::DrillResult MakeResult(const wire::Event& e, const std::string& scenario, const std::string& recording);

}  // namespace cox::app
