#pragma once
/// The server's recording (docs/recording.md): which file is being written,
/// starting and stopping it, and the recordings list. The real-time loop
/// calls the loop-thread half, which never touches the disk: it decides, and
/// hands frames and requests to the RecordingWriter's thread; what that
/// thread did (file created, closed, failed) comes back as news the loop
/// takes at its next tick, to answer the instructor and tell everyone.
/// ListRecordings is answered on the io threads (net::RecordingLister).

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "coxswain.pb.h"
#include "net/hub.h"
#include "recording/catalog.h"
#include "recording/state_decimator.h"
#include "recording/writer.h"

namespace cox::app {

struct RecordingOptions {
  std::string dir{"recordings"};      ///< where recordings are written (created if missing)
  double record_state_rate_hz{30.0};  ///< States per sim second in a file
  recording::RecordingHeader base;    ///< server and rates, for every header
  recording::WriterOptions writer;
};

/// A start, stop or failure the writer thread finished, for the loop.
struct RecordingNews {
  enum class Kind { kStarted, kStartRefused, kStopped, kFailed };
  Kind kind{Kind::kStarted};
  uint64_t session{0};  ///< who asked (0 = the server itself)
  uint64_t request{0};
  std::string who;
  std::string name;    ///< file name
  std::string reason;  ///< kStartRefused / kFailed
  wire::ErrorCode code{wire::ERROR_UNSPECIFIED};
};

class RecordingControl : public net::RecordingLister {
 public:
  explicit RecordingControl(RecordingOptions options);
  ~RecordingControl() override;

  // ---- Loop thread.
  /// Begins a start: "" if the file is being created (the answer comes as
  /// news), else why it is refused. `name` "" = date + scenario.
  /// `parent` (a take-over, docs/replay.md) goes into the header with its
  /// sim time; with `name` "" the file is then "<parent>-takeover-<t>s".
  std::string Start(const std::string& who, uint64_t session, uint64_t request,
                    const std::string& name, double sim_time_s, double time_scale,
                    const std::string& scenario, const std::string& parent = "",
                    double parent_sim_time_s = 0);
  /// A take-over's Start to run once the recording being stopped is closed
  /// (the writer's close news), answered to nobody.
  void StartAfterStop(const std::string& who, double sim_time_s, double time_scale,
                      const std::string& scenario, const std::string& parent,
                      double parent_sim_time_s);
  /// The recordings folder.
  const std::string& dir() const { return options_.dir; }
  /// "" if a recording can be stopped now, else why not (not recording).
  std::string CanStop() const;
  /// Records `last_event` as the file's last Event, then closes the file (the
  /// answer comes as news). Only after CanStop() said "".
  void Stop(const std::string& who, uint64_t session, uint64_t request,
            const wire::Event& last_event);
  /// A published State (the shared frame); recorded at the file's rate.
  void OfferState(const std::shared_ptr<const std::string>& frame, double sim_time_s);
  /// A broadcast Event; always recorded while a file is open.
  void OfferEvent(const std::shared_ptr<const std::string>& frame, double sim_time_s);
  /// What the writer finished since the last call.
  std::vector<RecordingNews> TakeNews();
  /// The file being written ("" = none): State.recording.
  const std::string& active() const { return active_; }

  // ---- Any thread.
  wire::RecordingList ListRecordings() override;
  /// Closes the open file with its end marker and stops the writer thread
  /// (server shutdown, after the loop stopped; waits for the disk).
  void Shutdown();

 private:
  enum class Phase { kIdle, kStarting, kActive, kStopping };
  struct Pending {
    std::string who;
    uint64_t session{0}, request{0};
  };

  RecordingOptions options_;
  recording::RecordingCatalog catalog_;
  std::unique_ptr<recording::RecordingWriter> writer_;

  // Loop thread.
  Phase phase_{Phase::kIdle};
  Pending pending_;
  std::string active_;
  std::string file_;  ///< name being created / written / closed
  recording::StateDecimator decimator_;
  struct QueuedStart {
    std::string who, scenario, parent;
    double sim_time_s{0}, time_scale{1}, parent_sim_time_s{0};
  };
  std::unique_ptr<QueuedStart> queued_;
  uint64_t tag_{0};

  // From the writer thread.
  std::mutex reports_mu_;
  std::vector<recording::WriterReport> reports_;
};

}  // namespace cox::app
