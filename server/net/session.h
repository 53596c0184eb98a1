#pragma once
/// One connected client (Boost.Beast chat-multi style): the session owns its
/// socket, read buffer and write queue, with one write in flight, all on its
/// own strand. Reliable messages (results, events, errors) are queued up to a
/// byte cap; State frames are never queued: a newer one REPLACES the one
/// waiting, so a client that stops reading costs one frame of memory and
/// never stalls anyone. Video frames likewise: one waiting per subscribed
/// channel. Handlers take error_code and never throw out.

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <array>
#include <deque>
#include <map>
#include <memory>
#include <string>

#include "coxswain.pb.h"
#include "net/hub.h"
#include "wire/framing.h"

namespace cox::net {

class Session : public std::enable_shared_from_this<Session> {
 public:
  /// `socket` must run on its own strand (accept with make_strand).
  Session(boost::asio::ip::tcp::socket socket, Hub& hub);
  ~Session();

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

 private:
  enum class Phase { kHandshake, kActive, kClosing, kClosed };

  void DoRead();
  void OnRead(boost::system::error_code ec, size_t n);
  void HandlePayload(const std::string& payload);
  void HandleHello(const wire::Hello& hello);
  void HandleControls(const wire::Controls& controls);
  void HandleCommand(const wire::Command& command);
  void HandleChannelFrame(wire::ChannelFrame* frame);
  void HandleSubscribe(const wire::SubscribeVideo& sub);
  void SendChannelList();

  void Enqueue(std::shared_ptr<const std::string> frame);
  void Send(const wire::ServerMessage& m);
  /// Sends `m`, then shuts down gracefully (drains input so the peer reads it).
  void SendAndClose(const wire::ServerMessage& m);
  void MaybeWrite();
  void OnWrite(boost::system::error_code ec);
  void BeginLinger();
  void Drain();
  void CloseNow();
  /// Logs an error unless it is an expected close.
  void fail(boost::system::error_code ec, const char* what);

  boost::asio::ip::tcp::socket socket_;
  boost::asio::steady_timer linger_;
  Hub& hub_;
  uint64_t id_;
  std::string remote_;
  Phase phase_{Phase::kHandshake};

  // Read side.
  std::array<char, 16 * 1024> rbuf_{};
  wire::FrameDecoder decoder_;
  std::string payload_;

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

  // Who this is once admitted.
  wire::Role role_{wire::ROLE_UNSPECIFIED};
  uint32_t boat_{0};
  std::string who_;
  uint64_t states_sent_{0}, states_replaced_{0};
  uint64_t video_sent_{0}, video_replaced_{0};
};

}  // namespace cox::net
