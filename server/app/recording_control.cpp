#include "app/recording_control.h"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <filesystem>

#include "wire/framing.h"

namespace cox::app {

namespace {

void ToWire(const recording::RecordingSummary& s, bool active, wire::RecordingInfo* out) {
  out->set_name(s.header.name.empty() ? std::filesystem::path(s.path).filename().string()
                                      : s.header.name);
  out->set_size_bytes(s.size_bytes);
  out->set_started(s.header.started);
  out->set_duration_s(s.duration_s());
  out->set_sim_start_s(s.sim_start_s);
  out->set_sim_end_s(s.sim_end_s);
  out->set_states(s.states);
  out->set_events(s.events);
  for (const auto& b : s.boats) out->add_boats(b);
  out->set_complete(s.complete);
  out->set_active(active);
  out->set_scenario(s.header.scenario);
  out->set_problem(active ? std::string() : s.problem);
  out->set_dropped_states(s.dropped_states);
  out->set_parent(s.header.parent);
  out->set_parent_sim_time_s(s.header.parent_sim_time_s);
}

}  // namespace

RecordingControl::RecordingControl(RecordingOptions options)
    : options_(std::move(options)),
      catalog_(options_.dir),
      decimator_(options_.record_state_rate_hz) {
  writer_ = std::make_unique<recording::RecordingWriter>(
      [this](recording::WriterReport r) {
        std::lock_guard lock(reports_mu_);
        reports_.push_back(std::move(r));
      },
      options_.writer);
}

RecordingControl::~RecordingControl() { Shutdown(); }

void RecordingControl::Shutdown() { writer_->Shutdown(); }

std::string RecordingControl::Start(const std::string& who, uint64_t session, uint64_t request,
                                    const std::string& name, double sim_time_s, double time_scale,
                                    const std::string& scenario, const std::string& parent,
                                    double parent_sim_time_s) {
  if (phase_ != Phase::kIdle) {
    return fmt::format("already recording '{}'; stop it first (record stop)", file_);
  }
  if (!name.empty() && !recording::ValidRecordingName(name)) {
    return fmt::format(
        "recording name '{}' is not allowed: use 1..100 letters, digits, '.', '_' "
        "or '-' (no path, not starting with '.'); '.coxrec' is appended",
        name);
  }
  // The header, from what the loop knows now; the file is created on the writer thread.
  const int64_t now_ms = recording::UnixNowMs();
  recording::RecordingHeader h = options_.base;
  h.started = recording::IsoTime(now_ms);
  h.sim_time_s = sim_time_s;
  h.time_scale = time_scale;
  h.scenario = scenario;
  h.record_state_rate_hz = options_.record_state_rate_hz;
  h.parent = parent;
  h.parent_sim_time_s = parent_sim_time_s;
  std::string base = name;
  if (base.empty() && !parent.empty()) {
    std::string stem = std::filesystem::path(parent).stem().string();
    if (stem.size() > 70) stem.resize(70);
    base = fmt::format("{}-takeover-{:.1f}s", stem, parent_sim_time_s);
  }
  file_ = recording::WithExtension(base.empty() ? recording::AutoRecordingName(now_ms, scenario)
                                                : base);
  writer_->Open(options_.dir, file_, h, /*unique=*/name.empty(), ++tag_);
  queued_.reset();
  pending_ = {who, session, request};
  phase_ = Phase::kStarting;
  return "";
}

void RecordingControl::StartAfterStop(const std::string& who, double sim_time_s,
                                      double time_scale, const std::string& scenario,
                                      const std::string& parent, double parent_sim_time_s) {
  queued_ = std::make_unique<QueuedStart>(
      QueuedStart{who, scenario, parent, sim_time_s, time_scale, parent_sim_time_s});
}

std::string RecordingControl::CanStop() const {
  if (phase_ == Phase::kStarting) return "the recording is still starting; try again";
  if (phase_ != Phase::kActive) return "not recording; nothing to stop";
  return "";
}

void RecordingControl::Stop(const std::string& who, uint64_t session, uint64_t request,
                            const wire::Event& last_event) {
  if (!CanStop().empty()) return;
  wire::ServerMessage m;
  *m.mutable_event() = last_event;
  writer_->PushEvent(std::make_shared<const std::string>(wire::EncodeMessage(m)),
                     last_event.sim_time_s());
  writer_->Close(++tag_);
  pending_ = {who, session, request};
  phase_ = Phase::kStopping;
  active_.clear();
}

void RecordingControl::OfferState(const std::shared_ptr<const std::string>& frame,
                                  double sim_time_s) {
  if (phase_ == Phase::kActive && decimator_.Take(sim_time_s))
    writer_->PushState(frame, sim_time_s);
}

void RecordingControl::OfferEvent(const std::shared_ptr<const std::string>& frame,
                                  double sim_time_s) {
  if (phase_ == Phase::kActive) writer_->PushEvent(frame, sim_time_s);
}

std::vector<RecordingNews> RecordingControl::TakeNews() {
  std::vector<recording::WriterReport> reports;
  {
    std::lock_guard lock(reports_mu_);
    reports.swap(reports_);
  }
  std::vector<RecordingNews> out;
  for (auto& r : reports) {
    RecordingNews n;
    n.who = pending_.who;
    n.session = pending_.session;
    n.request = pending_.request;
    n.name = std::filesystem::path(r.path).filename().string();
    switch (r.kind) {
      case recording::WriterReport::Kind::kOpened:
        n.kind = RecordingNews::Kind::kStarted;
        phase_ = Phase::kActive;
        active_ = file_ = n.name;
        decimator_.Reset();
        break;
      case recording::WriterReport::Kind::kOpenFailed:
        n.kind = RecordingNews::Kind::kStartRefused;
        n.code = r.name_taken ? wire::ERROR_INVALID : wire::ERROR_INTERNAL;
        n.reason = r.name_taken
                       ? fmt::format("a recording named '{}' exists; choose another name", n.name)
                       : r.error;
        phase_ = Phase::kIdle;
        break;
      case recording::WriterReport::Kind::kClosed:
        n.kind = RecordingNews::Kind::kStopped;
        phase_ = Phase::kIdle;
        break;
      case recording::WriterReport::Kind::kFailed:
        // A disk error: the file ends at its last whole record; the server goes on.
        n.kind = RecordingNews::Kind::kFailed;
        n.code = wire::ERROR_INTERNAL;
        n.reason = r.error;
        // It answers a start or stop still waiting; mid-recording nobody asked.
        if (phase_ == Phase::kActive) n.session = n.request = 0;
        phase_ = Phase::kIdle;
        active_.clear();
        break;
    }
    out.push_back(std::move(n));
  }
  // A take-over's new file, once the old one is closed (or failed).
  if (queued_ && phase_ == Phase::kIdle) {
    const QueuedStart q = *queued_;
    queued_.reset();
    const std::string why = Start(q.who, 0, 0, "", q.sim_time_s, q.time_scale, q.scenario,
                                  q.parent, q.parent_sim_time_s);
    if (!why.empty()) {
      RecordingNews n;
      n.kind = RecordingNews::Kind::kFailed;
      n.who = q.who;
      n.reason = why;
      n.code = wire::ERROR_INTERNAL;
      out.push_back(std::move(n));
    }
  }
  return out;
}

wire::RecordingList RecordingControl::ListRecordings() {
  wire::RecordingList list;
  // The file being written: the writer's live summary, not a half-written file.
  const auto live = writer_->Live();
  const std::string live_name =
      live ? std::filesystem::path(live->path).filename().string() : std::string();
  for (const auto& s : catalog_.List(live_name)) ToWire(s, false, list.add_recordings());
  if (live) {
    ToWire(*live, true, list.add_recordings());
    list.set_active(live_name);
    // By name, like the rest.
    std::sort(list.mutable_recordings()->begin(), list.mutable_recordings()->end(),
              [](const auto& a, const auto& b) { return a.name() < b.name(); });
  }
  return list;
}

}  // namespace cox::app
