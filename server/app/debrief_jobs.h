#pragma once
/// Debrief jobs (docs/debrief.md): an instructor's MakeDebrief queues a run
/// of coxswain-debrief on a recording; one job runs at a time, on this
/// class's own thread, as a bounded child process (child_process.h: nice,
/// CPU limit, wall-clock timeout) — the server links no renderer and the
/// real-time loop never waits for a job. The outputs go into
/// RECORDINGS/debrief/FOLDER/ (served by the web port under /debrief/);
/// progress, completion and failures reach every client as DebriefJobs.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "coxswain.pb.h"
#include "net/hub.h"

namespace cox::app {

struct DebriefJobsOptions {
  std::string program;         ///< coxswain-debrief (a path)
  std::string recordings_dir;  ///< recordings are read here; outputs go to its debrief/
  size_t max_queued{8};        ///< waiting jobs; more are refused
  size_t max_kept{50};         ///< finished jobs kept in the list
  double timeout_s{3600.0};    ///< wall clock per job, then it is killed
  int nice{19};                ///< CPU niceness of the child
  bool sched_idle{false};      ///< also SCHED_IDLE (only idle CPU time; may starve on a busy machine)
  int max_width{1920}, max_height{1080};
};

class DebriefJobs : public net::DebriefService {
 public:
  /// `broadcast` sends a framed ServerMessage to every client (Hub::Broadcast).
  DebriefJobs(DebriefJobsOptions o, std::function<void(std::shared_ptr<const std::string>)> broadcast);
  /// Stop().
  ~DebriefJobs() override;
  /// Cancels the running job (SIGTERM, then SIGKILL) and joins the thread.
  void Stop();

  wire::CommandResult HandleDebrief(const std::string& who, const wire::Command& c) override;
  wire::DebriefJobs DebriefJobList() override;

  /// The default program: coxswain-debrief beside `server_exe`, or in
  /// ../client (the build tree), else on PATH; "" if none is found.
  static std::string FindProgram(const std::string& server_exe);

 private:
  wire::CommandResult Make(const std::string& who, const wire::Command& c);
  wire::CommandResult Cancel(const wire::Command& c);
  void Run();
  void RunJob(uint64_t id);
  void Update(uint64_t id, const std::function<void(wire::DebriefJob&)>& f, bool force_send);
  void Publish();
  wire::DebriefJob* Find(uint64_t id);  // mu_ held

  DebriefJobsOptions opts_;
  std::function<void(std::shared_ptr<const std::string>)> broadcast_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<wire::DebriefJob> jobs_;  ///< every job, by id (queued, running, finished)
  uint64_t next_id_{1};
  uint64_t cancel_running_{0};  ///< id of the running job to cancel
  bool stop_{false};
  std::chrono::steady_clock::time_point last_publish_{};
  std::thread worker_;
};

}  // namespace cox::app
