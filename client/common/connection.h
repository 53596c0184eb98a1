#pragma once
/// A client's connection to coxswain-server: connect, handshake (Hello ->
/// Welcome or Refused), then a reader thread that keeps the newest State and
/// collects events, command results and errors. Send() is thread-safe.
/// Shared by coxswain-helm, coxswain-instructor, the tests and the benchmark.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "coxswain.pb.h"

namespace cox::client {

/// Default TCP port of coxswain-server (docs/server.md).
inline constexpr uint16_t kDefaultPort = 7700;

/// Called on the reader thread for each relayed channel frame (subscribers).
using VideoCallback = std::function<void(const wire::ChannelFrame&)>;

struct ConnectOptions {
  std::string host{"127.0.0.1"};
  uint16_t port{kDefaultPort};
  wire::Role role{wire::ROLE_OBSERVER};
  std::string token;                      ///< instructor
  std::string identity;                   ///< trainee (required), others optional
  std::optional<uint32_t> boat_id;        ///< trainee claim by id
  std::optional<std::string> boat_name;   ///< trainee claim by name
  std::string claim_key;                  ///< trainee: the key of the boat held (Welcome.claim_key)
  std::string software{"coxswain-client"};
  double timeout_s{5.0};                  ///< connect + handshake
  VideoCallback on_video;                 ///< subscriber: each ChannelFrame received
};

/// Connecting failed: the server refused (code set), or the network did.
class ConnectError : public std::runtime_error {
 public:
  ConnectError(const std::string& what, wire::RefusalCode code = wire::REFUSAL_UNSPECIFIED)
      : std::runtime_error(what), code_(code) {}
  wire::RefusalCode code() const { return code_; }

 private:
  wire::RefusalCode code_;
};

/// Called on the reader thread for each State, with the receipt time
/// (steady clock ns, taken before parsing).
using StateCallback = std::function<void(const wire::State&, uint64_t received_ns)>;

class Connection {
 public:
  /// Connects and completes the handshake. Throws ConnectError.
  explicit Connection(const ConnectOptions& options, StateCallback on_state = {});
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  const wire::Welcome& welcome() const { return welcome_; }

  /// Sends one message. Returns false if the connection is gone.
  bool Send(const wire::ClientMessage& m);
  /// Sends raw bytes as they are (tests of malformed input).
  bool SendRaw(const std::string& bytes);
  /// Trainee: sends controls for the claimed boat.
  bool SendControls(double throttle, wire::Gear gear, double helm_deg);

  /// Sends a command (request id filled in) and waits for its CommandResult;
  /// an Error answering it becomes a failed result. On timeout returns a
  /// failed result with code ERROR_INTERNAL and reason "timeout".
  wire::CommandResult Execute(wire::Command command, double timeout_s = 10.0);

  /// Newest State received (nullptr before the first).
  std::shared_ptr<const wire::State> LatestState() const;
  /// Waits for a State with tick > after_tick. nullptr on timeout or close.
  std::shared_ptr<const wire::State> WaitState(uint64_t after_tick, double timeout_s = 5.0);
  /// Waits until some State satisfies pred (checked on each new one).
  std::shared_ptr<const wire::State> WaitFor(
      const std::function<bool(const wire::State&)>& pred, double timeout_s);

  std::vector<wire::Event> TakeEvents();
  std::vector<wire::Error> TakeErrors();
  /// The instructor's text messages to this helm since the last call (the newest 100).
  std::vector<wire::TextMessage> TakeTextMessages();
  /// Waits for an Error (e.g. after a bad frame). nullopt on timeout.
  std::optional<wire::Error> WaitError(double timeout_s = 5.0);

  /// Observer / instructor: asks for a channel's frames (or stops them).
  bool SubscribeVideo(const std::string& channel, bool unsubscribe = false);
  /// Asks for the live channels and waits for the answer. nullopt on timeout.
  std::optional<wire::ChannelList> ListChannels(double timeout_s = 5.0);
  /// Instructor / observer: asks for the server's recordings and waits for
  /// the list. nullopt on timeout (or for a role that may not list).
  std::optional<wire::RecordingList> ListRecordings(double timeout_s = 5.0);
  /// Asks for stored trainee results; nullopt on timeout.
  std::optional<wire::ResultList> ListResults(const wire::ListResults& q, double timeout_s = 5.0);
  /// Newest frame received of `channel` (nullptr before the first).
  /// Asks for the debrief jobs (ListDebriefs) and waits for the answer.
  std::optional<wire::DebriefJobs> ListDebriefs(double timeout_s = 5.0);
  /// Waits until the newest DebriefJobs the server sent (it sends one on
  /// every change) satisfies pred; nullopt on timeout or close.
  std::optional<wire::DebriefJobs> WaitDebriefJobs(
      const std::function<bool(const wire::DebriefJobs&)>& pred, double timeout_s);
  std::shared_ptr<const wire::ChannelFrame> LatestVideo(const std::string& channel) const;
  /// Waits for a frame of `channel` with sequence > after. nullptr on timeout or close.
  std::shared_ptr<const wire::ChannelFrame> WaitVideo(const std::string& channel,
                                                      uint64_t after_sequence,
                                                      double timeout_s = 5.0);
  /// Channel frames received so far.
  uint64_t video_frames_received() const;

  /// Seconds since the last message arrived (or since the handshake): the
  /// server sends States at its state rate, paused or not, so a long silence
  /// means a dead link that TCP has not noticed (an outage, a stalled peer).
  double SilentSeconds() const;

  /// True once the server closed the connection (or it failed).
  bool closed() const;
  /// Waits for the server to close the connection.
  bool WaitClosed(double timeout_s = 5.0);
  void Close();

 private:
  void ReadLoop();
  /// Sends `m`, waits until `*answers` (guarded by mu_) grows, and returns
  /// `*slot` then. nullopt on timeout or close.
  template <typename T>
  std::optional<T> Ask(const wire::ClientMessage& m, const uint64_t* answers,
                       const std::optional<T>* slot, double timeout_s);
  void Dispatch(wire::ServerMessage& m, uint64_t received_ns);

  boost::asio::io_context ioc_;
  boost::asio::ip::tcp::socket socket_;
  std::mutex write_mu_;
  StateCallback on_state_;
  wire::Welcome welcome_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool handshake_done_{false};
  std::optional<wire::Refused> refused_;
  bool closed_{false};
  uint64_t last_received_ns_{0};
  std::shared_ptr<const wire::State> latest_;
  std::deque<wire::Event> events_;
  std::deque<wire::Error> errors_;
  std::deque<wire::TextMessage> texts_;
  std::map<uint64_t, wire::CommandResult> results_;
  VideoCallback on_video_;
  std::map<std::string, std::shared_ptr<const wire::ChannelFrame>> video_;
  uint64_t video_received_{0};
  uint64_t lists_received_{0};
  std::optional<wire::ChannelList> channel_list_;
  uint64_t recording_lists_received_{0};
  std::optional<wire::RecordingList> recording_list_;
  uint64_t debrief_lists_received_{0};
  std::optional<wire::DebriefJobs> debrief_jobs_;
  uint64_t result_lists_received_{0};
  std::optional<wire::ResultList> result_list_;
  uint64_t next_request_{1};
  std::thread reader_;
};

}  // namespace cox::client
