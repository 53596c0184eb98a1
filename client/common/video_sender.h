#pragma once
/// Sends a visual channel's frames to coxswain-server without ever making the
/// caller wait: Offer() hands a frame over and returns at once. A sender
/// thread writes one frame at a time; a frame offered while the previous one
/// is still being written REPLACES the one waiting (never queued), and a
/// --send-fps cap drops frames that come too soon after the last one taken.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "coxswain.pb.h"

namespace cox::client {

class Connection;

struct VideoSenderStats {
  uint64_t offered{0};
  uint64_t sent{0};
  uint64_t replaced{0};  ///< waiting frames replaced by a newer one (previous still in flight)
  uint64_t capped{0};    ///< dropped by the frame-rate cap
  uint64_t offline{0};   ///< dropped because no connection was attached
  uint64_t failed{0};    ///< sends that found the connection gone
};

class VideoSender {
 public:
  /// `max_fps` <= 0: no cap.
  explicit VideoSender(double max_fps);
  /// Stops the thread (waits for a write in flight).
  ~VideoSender();
  VideoSender(const VideoSender&) = delete;
  VideoSender& operator=(const VideoSender&) = delete;

  /// Attaches a connection (nullptr detaches). Waits for a write in flight,
  /// so after Attach(nullptr) the old connection may be destroyed.
  void Attach(Connection* connection);
  /// Any thread, never blocks on the network: a frame to send. False if it
  /// was dropped (rate cap, no connection).
  bool Offer(wire::ChannelFrame frame);
  VideoSenderStats stats() const;

 private:
  void Run();

  const double min_interval_s_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  Connection* connection_{nullptr};
  std::optional<wire::ClientMessage> pending_;
  bool sending_{false};
  bool stop_{false};
  bool have_last_{false};
  uint64_t last_taken_ns_{0};
  VideoSenderStats stats_;
  std::thread worker_;
};

}  // namespace cox::client
