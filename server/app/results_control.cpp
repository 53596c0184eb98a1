#include "app/results_control.h"

#include <chrono>
#include <filesystem>
#include <ctime>
#include <google/protobuf/util/json_util.h>
#include <spdlog/spdlog.h>

#include "results/pg_store.h"

namespace cox::app {

namespace {

std::string NowIso() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", buf, static_cast<int>(ms));
  return out;
}

}  // namespace

wire::DrillResult MakeResult(const wire::Event& e, const std::string& scenario, const std::string& recording) {
  const wire::DrillScore& s = e.drill_score();
  wire::DrillResult r;
  r.set_finished(NowIso());
  r.set_sim_time_s(e.sim_time_s());
  r.set_trainee(s.trainee());
  r.set_boat(s.boat_name());
  r.set_boat_type(s.boat_type());
  r.set_scenario(scenario);
  r.set_drill(s.drill());
  r.set_attempt(s.attempt());
  r.set_status(s.status());
  r.set_total_pct(s.total_pct());
  r.set_elapsed_s(s.elapsed_s());
  r.set_recording(recording);
  *r.mutable_score() = s;
  return r;
}

ResultsControl::ResultsControl(const std::string& location, double retry_s)
    : path_(location), remote_(results::IsPostgresUrl(location)), retry_s_(retry_s) {
  thread_ = std::thread([this] { Run(); });
}

std::string ResultsControl::where() const {
  return remote_ ? results::RedactPostgresUrl(path_) : "sqlite:" + path_;
}

results::ResultsStore* ResultsControl::Store(bool create) {
  if (!store_ && (create || remote_ || std::filesystem::exists(path_))) {
    store_ = results::OpenResultsStore(path_);
    spdlog::info("results: {} (schema version {})", store_->where(), store_->schema_version());
  }
  return store_.get();
}

ResultsControl::~ResultsControl() { Shutdown(); }

void ResultsControl::Offer(wire::DrillResult r) {
  {
    std::lock_guard lock(mu_);
    queue_.push_back(std::move(r));
  }
  cv_.notify_one();
}

void ResultsControl::Shutdown() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

uint64_t ResultsControl::written() const {
  std::lock_guard lock(mu_);
  return written_;
}

size_t ResultsControl::pending() const {
  std::lock_guard lock(mu_);
  return queue_.size();
}

void ResultsControl::Run() {
  double wait_s = retry_s_;
  for (;;) {
    wire::DrillResult r;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, everything written
      r = queue_.front();  // stays queued until it is written
    }
    try {
      std::lock_guard lock(store_mu_);
      const int64_t id = Store(true)->Insert(r);
      spdlog::info("results: #{} {} '{}' on {}: {:.1f} %", id, r.trainee().empty() ? r.boat() : r.trainee(),
                   r.drill(), r.boat(), r.total_pct());
    } catch (const std::exception& ex) {
      // A database down or a full disk: the result stays queued and is tried again later.
      {
        std::lock_guard slock(store_mu_);
        store_.reset();  // reopened (reconnected) by the next try
      }
      std::unique_lock lock(mu_);
      if (problem_ != ex.what()) {
        spdlog::error("results: {} ({} result(s) queued, retrying)", ex.what(), queue_.size());
      }
      problem_ = ex.what();
      if (stop_) {
        lock.unlock();
        ReportUnwritten();
        return;
      }
      cv_.wait_for(lock, std::chrono::duration<double>(wait_s), [this] { return stop_; });
      wait_s = std::min(wait_s * 2, retry_s_ * 16);
      continue;
    }
    std::lock_guard lock(mu_);
    if (!problem_.empty()) spdlog::info("results: {} works again", where());
    problem_.clear();
    wait_s = retry_s_;
    queue_.pop_front();
    ++written_;
  }
}

void ResultsControl::ReportUnwritten() {
  std::lock_guard lock(mu_);
  for (const auto& r : queue_) {
    std::string json;
    (void)google::protobuf::util::MessageToJsonString(r, &json);
    spdlog::error("results: not written to {}: {}", where(), json);
  }
  queue_.clear();
}

wire::ResultList ResultsControl::ListResults(const wire::ListResults& q) {
  wire::ResultList out;
  *out.mutable_query() = q;
  out.set_store(where());
  try {
    std::lock_guard lock(store_mu_);
    if (results::ResultsStore* st = Store(false)) {
      for (auto& r : st->Query(q)) *out.add_results() = std::move(r);
    }
  } catch (const std::exception& ex) {
    out.set_problem(ex.what());
  }
  std::lock_guard lock(mu_);
  std::string p = out.problem().empty() ? problem_ : out.problem();
  if (!p.empty()) {
    // Finished drills the store has not taken yet are not in the list: say how many.
    if (!queue_.empty()) p += " (" + std::to_string(queue_.size()) + " result(s) queued, not yet written)";
    out.set_problem(p);
  }
  return out;
}

}  // namespace cox::app
