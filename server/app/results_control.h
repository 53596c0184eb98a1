#pragma once
/// Trainee results on the server: each drill that ends (from the loop) is
/// written to the ResultsStore on a writer thread of its own, so the
/// real-time loop never waits on the disk; ListResults is answered on the io
/// threads (net::ResultsLister). docs/exercise.md "Results".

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
  /// The store at `path`: opened (created, migrated) by the first result, or
  /// by a query if the file exists, so a server that scores nothing leaves no file.
  explicit ResultsControl(const std::string& path);
  ~ResultsControl() override;

  /// Loop thread: a drill that ended. Never blocks on the disk.
  void Offer(wire::DrillResult r);
  /// Writes what is queued and stops the writer (idempotent).
  void Shutdown();

  /// io threads: the stored results a query asks for.
  wire::ResultList ListResults(const wire::ListResults& q) override;
  std::string where() const { return "sqlite:" + path_; }
  /// Results written so far by this server (for tests and logs).
  uint64_t written() const;

 private:
  void Run();
  /// The open store (opening it if `create` or the file exists), or null. Under store_mu_.
  results::ResultsStore* Store(bool create);

  std::string path_;
  std::unique_ptr<results::ResultsStore> store_;
  mutable std::mutex store_mu_;  ///< one SQLite connection: one caller at a time
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<wire::DrillResult> queue_;
  bool stop_{false};
  uint64_t written_{0};
  std::thread thread_;
};

/// A drill's final score (from its Event) as a result row; `finished` is the wall clock now.
wire::DrillResult MakeResult(const wire::Event& e, const std::string& scenario, const std::string& recording);

}  // namespace cox::app
