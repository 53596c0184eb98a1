#include "app/debrief_jobs.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>

#include "app/child_process.h"
#include "recording/format.h"
#include "wire/framing.h"

namespace cox::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

wire::CommandResult Refuse(uint64_t request, wire::ErrorCode code, const std::string& why) {
  wire::CommandResult r;
  r.set_request_id(request);
  r.set_ok(false);
  r.set_code(code);
  r.set_reason(why);
  return r;
}

// Letters, digits, '-' and '_' of s (for folder names), "" -> "first".
std::string Slug(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') out += ch;
  }
  return out.empty() ? "first" : out.substr(0, 40);
}

bool Finished(wire::DebriefJobStatus s) {
  return s == wire::DEBRIEF_DONE || s == wire::DEBRIEF_FAILED || s == wire::DEBRIEF_CANCELLED;
}

// The last line of the child's log that says what went wrong.
std::string LastError(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("error: ", 0) == 0) last = line.substr(7);
    else if (last.empty() && !line.empty()) last = line;
  }
  return last;
}

}  // namespace

DebriefJobs::DebriefJobs(DebriefJobsOptions o,
                         std::function<void(std::shared_ptr<const std::string>)> broadcast)
    : opts_(std::move(o)), broadcast_(std::move(broadcast)) {
  worker_ = std::thread([this] { Run(); });
}

DebriefJobs::~DebriefJobs() { Stop(); }

void DebriefJobs::Stop() {
  {
    std::lock_guard<std::mutex> l(mu_);
    if (stop_ && !worker_.joinable()) return;
    stop_ = true;
    cv_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
}

std::string DebriefJobs::FindProgram(const std::string& server_exe) {
  std::error_code ec;
  const fs::path dir = fs::path(server_exe).parent_path();
  for (const fs::path& p : {dir / "coxswain-debrief", dir / ".." / "client" / "coxswain-debrief"}) {
    if (fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0) return fs::weakly_canonical(p, ec).string();
  }
  // On PATH (an installed system).
  if (const char* path = std::getenv("PATH")) {
    std::string s(path);
    size_t a = 0;
    while (a <= s.size()) {
      const size_t b = s.find(':', a);
      const fs::path p = fs::path(s.substr(a, b == std::string::npos ? std::string::npos : b - a)) / "coxswain-debrief";
      if (access(p.c_str(), X_OK) == 0) return p.string();
      if (b == std::string::npos) break;
      a = b + 1;
    }
  }
  return "";
}

wire::CommandResult DebriefJobs::HandleDebrief(const std::string& who, const wire::Command& c) {
  if (c.cmd_case() == wire::Command::kMakeDebrief) return Make(who, c);
  return Cancel(c);
}

wire::CommandResult DebriefJobs::Make(const std::string& who, const wire::Command& c) {
  const wire::MakeDebrief& m = c.make_debrief();
  const uint64_t rq = c.request_id();
  const std::string& name = m.recording();
  // Only names the server writes: never a path out of the folder.
  const std::string stem = name.size() > 7 && name.substr(name.size() - 7) == recording::kExtension
                               ? name.substr(0, name.size() - 7) : "";
  if (stem.empty() || !recording::ValidRecordingName(stem)) {
    return Refuse(rq, wire::ERROR_INVALID,
                  "debrief: recording '" + name + "' is not a recording's file name (NAME.coxrec)");
  }
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(opts_.recordings_dir) / name, ec)) {
    return Refuse(rq, wire::ERROR_NOT_FOUND, "debrief: no recording '" + name + "' in the recordings folder");
  }
  const std::string camera = m.camera().empty() ? "chase" : m.camera();
  if (camera != "helm" && camera != "chase" && camera != "top" && camera != "2x2") {
    return Refuse(rq, wire::ERROR_INVALID, "debrief: camera '" + camera + "' is not helm, chase, top or 2x2");
  }
  if (!std::isfinite(m.from_s()) || !std::isfinite(m.to_s()) || m.from_s() < 0 ||
      (m.to_s() != 0 && m.to_s() <= m.from_s())) {
    return Refuse(rq, wire::ERROR_OUT_OF_RANGE,
                  "debrief: the range must have 0 <= from_s < to_s (sim time s), or both 0 for the whole recording");
  }
  const uint32_t w = m.width() ? m.width() : 1280, h = m.height() ? m.height() : 720;
  if (w % 2 || h % 2 || w < 64 || h < 64 || static_cast<int>(w) > opts_.max_width ||
      static_cast<int>(h) > opts_.max_height) {
    return Refuse(rq, wire::ERROR_OUT_OF_RANGE,
                  "debrief: video size " + std::to_string(w) + "x" + std::to_string(h) +
                      " must be even, 64x64 to " + std::to_string(opts_.max_width) + "x" +
                      std::to_string(opts_.max_height));
  }
  for (char ch : m.boat()) {
    if (!std::isprint(static_cast<unsigned char>(ch))) {
      return Refuse(rq, wire::ERROR_INVALID, "debrief: the boat name has unprintable characters");
    }
  }
  wire::DebriefJob j;
  {
    std::lock_guard<std::mutex> l(mu_);
    size_t queued = 0;
    for (const auto& x : jobs_) queued += x.status() == wire::DEBRIEF_QUEUED;
    if (queued >= opts_.max_queued) {
      return Refuse(rq, wire::ERROR_OVERLOADED,
                    "debrief: " + std::to_string(queued) + " jobs are waiting already; cancel one or wait");
    }
    j.set_id(next_id_++);
    j.set_recording(name);
    j.set_boat(m.boat());
    j.set_camera(camera);
    j.set_from_s(m.from_s());
    j.set_to_s(m.to_s());
    j.set_width(w);
    j.set_height(h);
    j.set_status(wire::DEBRIEF_QUEUED);
    j.set_eta_s(-1);
    j.set_who(who);
    j.set_request_id(rq);
    jobs_.push_back(j);
    // Keep the newest finished jobs only.
    size_t finished = 0;
    for (const auto& x : jobs_) finished += Finished(x.status());
    while (finished > opts_.max_kept) {
      for (auto it = jobs_.begin(); it != jobs_.end(); ++it) {
        if (Finished(it->status())) {
          jobs_.erase(it);
          --finished;
          break;
        }
      }
    }
    cv_.notify_all();
  }
  spdlog::info("debrief job {} queued by {}: {} boat '{}' {} {}x{}", j.id(), who, name, m.boat(),
               camera, w, h);
  Publish();
  wire::CommandResult r;
  r.set_request_id(rq);
  r.set_ok(true);
  r.set_recording(name);
  return r;
}

wire::CommandResult DebriefJobs::Cancel(const wire::Command& c) {
  const uint64_t id = c.cancel_debrief().job_id();
  {
    std::lock_guard<std::mutex> l(mu_);
    wire::DebriefJob* j = Find(id);
    if (!j) return Refuse(c.request_id(), wire::ERROR_NOT_FOUND, "debrief: no job " + std::to_string(id));
    if (Finished(j->status())) {
      return Refuse(c.request_id(), wire::ERROR_INVALID,
                    "debrief: job " + std::to_string(id) + " has finished already; nothing to cancel");
    }
    if (j->status() == wire::DEBRIEF_QUEUED) {
      j->set_status(wire::DEBRIEF_CANCELLED);
    } else {
      cancel_running_ = id;  // the job thread stops the child
    }
  }
  spdlog::info("debrief job {} cancelled", id);
  Publish();
  wire::CommandResult r;
  r.set_request_id(c.request_id());
  r.set_ok(true);
  return r;
}

wire::DebriefJobs DebriefJobs::DebriefJobList() {
  std::lock_guard<std::mutex> l(mu_);
  wire::DebriefJobs out;
  for (const auto& j : jobs_) *out.add_jobs() = j;
  return out;
}

wire::DebriefJob* DebriefJobs::Find(uint64_t id) {
  for (auto& j : jobs_) {
    if (j.id() == id) return &j;
  }
  return nullptr;
}

void DebriefJobs::Publish() {
  wire::ServerMessage m;
  *m.mutable_debrief_jobs() = DebriefJobList();
  {
    std::lock_guard<std::mutex> l(mu_);
    last_publish_ = Clock::now();
  }
  if (broadcast_) broadcast_(std::make_shared<const std::string>(wire::EncodeMessage(m)));
}

void DebriefJobs::Update(uint64_t id, const std::function<void(wire::DebriefJob&)>& f, bool force) {
  bool send = force;
  {
    std::lock_guard<std::mutex> l(mu_);
    if (wire::DebriefJob* j = Find(id)) f(*j);
    // Progress at most 4 times a second: a job never floods the clients.
    send = send || Clock::now() - last_publish_ > std::chrono::milliseconds(250);
  }
  if (send) Publish();
}

void DebriefJobs::Run() {
  while (true) {
    uint64_t id = 0;
    {
      std::unique_lock<std::mutex> l(mu_);
      cv_.wait(l, [&] {
        if (stop_) return true;
        for (const auto& j : jobs_) {
          if (j.status() == wire::DEBRIEF_QUEUED) return true;
        }
        return false;
      });
      if (stop_) return;
      for (auto& j : jobs_) {
        if (j.status() == wire::DEBRIEF_QUEUED) {
          id = j.id();
          j.set_status(wire::DEBRIEF_RUNNING);
          break;
        }
      }
    }
    Publish();
    RunJob(id);
  }
}

void DebriefJobs::RunJob(uint64_t id) {
  wire::DebriefJob job;
  {
    std::lock_guard<std::mutex> l(mu_);
    job = *Find(id);
  }
  // The folder: RECORDING-BOAT-CAMERA-N, N the first free number.
  const fs::path base = fs::path(opts_.recordings_dir) / "debrief";
  const std::string stem = job.recording().substr(0, job.recording().size() - 7);
  std::error_code ec;
  fs::create_directories(base, ec);
  std::string folder;
  for (int n = 1; n < 100000; ++n) {
    folder = stem + "-" + Slug(job.boat()) + "-" + Slug(job.camera()) + "-" + std::to_string(n);
    if (fs::create_directory(base / folder, ec) && !ec) break;
    folder.clear();
  }
  const auto fail = [&](const std::string& why) {
    spdlog::warn("debrief job {} failed: {}", id, why);
    Update(id, [&](wire::DebriefJob& j) {
      j.set_status(wire::DEBRIEF_FAILED);
      j.set_error(why);
    }, true);
  };
  if (folder.empty()) {
    fail(base.string() + ": cannot create the job's folder (" + ec.message() + ")");
    return;
  }
  const fs::path out = base / folder;
  std::vector<std::string> argv = {opts_.program,
                                   (fs::path(opts_.recordings_dir) / job.recording()).string(),
                                   "--out", out.string(), "--camera", job.camera(),
                                   "--size", std::to_string(job.width()) + "x" + std::to_string(job.height()),
                                   "--progress-json", "--log-level", "warn"};
  if (!job.boat().empty()) argv.insert(argv.end(), {"--boat", job.boat()});
  if (job.to_s() > 0) {
    argv.insert(argv.end(), {"--from", std::to_string(job.from_s()), "--to", std::to_string(job.to_s())});
  }
  ChildLimits lim;
  lim.nice = opts_.nice;
  lim.idle_priority = opts_.sched_idle;
  lim.cpu_limit_s = 2.5 * opts_.timeout_s;  // all threads together; the wall limit comes first
  lim.log_path = (out / "debrief.log").string();
  Update(id, [&](wire::DebriefJob& j) { j.set_folder("debrief/" + folder + "/"); }, true);
  std::unique_ptr<ChildProcess> child;
  try {
    child = std::make_unique<ChildProcess>(argv, lim);
  } catch (const std::exception& e) {
    fs::remove_all(out, ec);
    fail(e.what());
    return;
  }
  spdlog::info("debrief job {} running: pid {}, folder {}", id, child->pid(), out.string());
  const auto started = Clock::now();
  bool cancelled = false, timed_out = false;
  std::optional<Clock::time_point> term_sent;
  std::vector<std::string> files;
  std::string line;
  while (true) {
    // Cancel, shutdown or timeout: SIGTERM, then SIGKILL after 5 s.
    bool want_stop;
    {
      std::lock_guard<std::mutex> l(mu_);
      want_stop = stop_ || cancel_running_ == id;
      cancelled = cancelled || cancel_running_ == id || stop_;
    }
    if (Clock::now() - started > std::chrono::duration<double>(opts_.timeout_s)) {
      want_stop = true;
      timed_out = !cancelled;
    }
    if (want_stop && !term_sent) {
      child->Terminate();
      term_sent = Clock::now();
    }
    if (term_sent && Clock::now() - *term_sent > std::chrono::seconds(5)) child->Kill();
    if (child->ReadLine(&line, 0.2)) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (!j.is_object()) continue;
      if (j.value("phase", "") == "done") {
        files = j.value("files", std::vector<std::string>{});
        continue;
      }
      Update(id, [&](wire::DebriefJob& dj) {
        dj.set_phase(j.value("phase", ""));
        dj.set_progress(j.value("fraction", 0.0));
        dj.set_eta_s(j.value("eta_s", -1.0));
      }, false);
    } else if (child->eof()) {
      break;
    }
  }
  const int code = child->Wait();
  {
    std::lock_guard<std::mutex> l(mu_);
    if (cancel_running_ == id) cancel_running_ = 0;
  }
  if (cancelled || timed_out) {
    fs::remove_all(out, ec);
    if (timed_out) {
      fail("took longer than " + std::to_string(static_cast<int>(opts_.timeout_s)) + " s; stopped");
    } else {
      Update(id, [&](wire::DebriefJob& j) { j.set_status(wire::DEBRIEF_CANCELLED); }, true);
    }
    return;
  }
  if (code != 0) {
    std::string why = LastError(lim.log_path);
    if (why.empty()) why = "coxswain-debrief exited with status " + std::to_string(code);
    fs::remove_all(out, ec);
    fail(why);
    return;
  }
  fs::remove(lim.log_path, ec);
  spdlog::info("debrief job {} done in {:.1f} s: {}", id,
               std::chrono::duration<double>(Clock::now() - started).count(), out.string());
  Update(id, [&](wire::DebriefJob& j) {
    j.set_status(wire::DEBRIEF_DONE);
    j.set_progress(1.0);
    j.set_eta_s(0);
    for (const auto& f : files) j.add_files(f);
  }, true);
}

}  // namespace cox::app
