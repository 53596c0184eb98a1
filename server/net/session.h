#pragma once
/// One connected client (Boost.Beast chat-multi style): the protocol state
/// machine of a session — handshake, roles, controls, commands, video, the
/// write queue with one write in flight — on the session's own strand.
/// Reliable messages (results, events, errors) are queued up to a byte cap;
/// State frames are never queued: a newer one REPLACES the one waiting, so a
/// client that stops reading costs one frame of memory and never stalls
/// anyone. Video frames likewise: one waiting per subscribed channel.
/// Handlers take error_code and never throw out.
///
/// The transport is a small layer under this class: TcpSession
/// (net/tcp_session.h: length-prefixed frames on a TCP stream) and
/// web::WsSession (web/ws_session.h: one binary WebSocket message per
/// protobuf message). Both speak exactly the same protocol.

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/system/error_code.hpp>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "coxswain.pb.h"
#include "net/hub.h"
#include "wire/framing.h"

namespace cox::net {

class Session : public std::enable_shared_from_this<Session> {
 public:
  virtual ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Joins the hub and starts reading. Call once.
  void Start();
  /// Any thread: the newest state frame (replaces a waiting one).
  void DeliverState(std::shared_ptr<const std::string> frame);
  /// Any thread: the newest video frame of `channel` (replaces the one of
  /// that channel waiting; frames are never queued).
  void DeliverVideo(const std::string& channel, std::shared_ptr<const std::string> frame);
  /// Any thread: a reliable frame (queued in order).
  void Deliver(std::shared_ptr<const std::string> frame);
  /// Any thread: close now (server shutdown).
  void Close();

  uint64_t id() const { return id_; }

 protected:
  /// `executor` is the session's strand (accept with make_strand); every
  /// handler of the session and its transport runs on it. `remote` is
  /// "address:port" for the logs.
  Session(boost::asio::any_io_executor executor, Hub& hub, std::string remote);

  // ---- The transport, implemented by the subclass (all on the strand).
  /// Reads messages and hands each to HandlePayload() until that returns
  /// false or the stream ends (then OnReadEnd()).
  virtual void StartRead() = 0;
  /// Writes one framed message (4-byte prefix + payload, as the hub shares
  /// it); calls OnWrite() when done. Never called with a write in flight.
  virtual void AsyncWriteFrame(const std::string& frame) = 0;
  /// After the last message of a closing session went out: end the
  /// connection gracefully so the peer reads that message, then CloseNow().
  virtual void BeginLinger() = 0;
  /// Closes the socket at once (idempotent).
  virtual void CloseTransport() = 0;

  // ---- What the transport calls.
  /// One complete payload (a serialised ClientMessage). Returns whether the
  /// session still wants input.
  bool HandlePayload(std::string_view payload);
  /// The peer sent a message above max_frame_bytes; `what` says how big
  /// ("frame of 70000 bytes"). Sends ERROR_OVERSIZED_FRAME and closes.
  void RefuseOversized(const std::string& what);
  /// The read side ended (`ec`): logs unless expected, and closes.
  void OnReadEnd(boost::system::error_code ec);
  /// A write completed.
  void OnWrite(boost::system::error_code ec);
  /// Sends `m`, then shuts down gracefully (drains input so the peer reads it).
  void SendAndClose(const wire::ServerMessage& m);
  void CloseNow();
  /// True while the session reads input (handshake or admitted).
  bool reading() const { return phase_ == Phase::kHandshake || phase_ == Phase::kActive; }
  bool closed() const { return phase_ == Phase::kClosed; }
  /// Logs an error unless it is an expected close.
  void fail(boost::system::error_code ec, const char* what);

  Hub& hub_;
  const uint64_t id_;
  const std::string remote_;

 private:
  enum class Phase { kHandshake, kActive, kClosing, kClosed };
  bool admitted_{false};  ///< a Hello was admitted (its leaving is an event)
  bool announce_{false};  ///< its join and leave are events (not the instructor CLI)

  void HandleHello(const wire::Hello& hello);
  void HandleControls(const wire::Controls& controls);
  void HandleCommand(const wire::Command& command);
  void HandleChannelFrame(wire::ChannelFrame* frame);
  void HandleSubscribe(const wire::SubscribeVideo& sub);
  void SendChannelList();

  void Enqueue(std::shared_ptr<const std::string> frame);
  void Send(const wire::ServerMessage& m);
  void MaybeWrite();

  /// Not admitted yet: waits in the hub's ConnectionGate (evicted when the
  /// oldest of too many) and must say Hello within hello_timeout_s.
  void WaitForHello();
  void StopWaiting();

  boost::asio::any_io_executor executor_;
  boost::asio::steady_timer linger_;
  boost::asio::steady_timer hello_timer_;
  uint64_t gate_ticket_{0};
  Phase phase_{Phase::kHandshake};

  // Write side: one write in flight; reliable queue; one waiting State.
  std::deque<std::shared_ptr<const std::string>> queue_;
  size_t queued_bytes_{0};
  std::shared_ptr<const std::string> pending_state_;
  std::shared_ptr<const std::string> in_flight_;
  bool writing_{false};
  // One waiting video frame per subscribed channel, replaced by a newer one;
  // sent round-robin after the State.
  std::map<std::string, std::shared_ptr<const std::string>> pending_video_;
  std::string last_video_;
  // Previews (SubscribeVideo.max_fps > 0): the least time between two frames
  // of that channel taken for this session, and when the last one was taken.
  struct VideoCap {
    double min_interval_s{0.0};
    std::chrono::steady_clock::time_point last{};
  };
  std::map<std::string, VideoCap> video_caps_;
  std::chrono::steady_clock::time_point last_replay_error_{};  ///< Controls refused in replay

  // Who this is once admitted.
  wire::Role role_{wire::ROLE_UNSPECIFIED};
  uint32_t boat_{0};
  std::string who_;
  uint64_t states_sent_{0}, states_replaced_{0};
  uint64_t video_sent_{0}, video_replaced_{0}, video_capped_{0};
};

}  // namespace cox::net
