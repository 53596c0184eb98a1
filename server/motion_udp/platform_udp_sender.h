#pragma once
/// Sends platform datagrams (platform_datagram.h) over UDP to a motion
/// controller, at a configured rate of sim time (default 100 Hz) whatever
/// step rate feeds it. Owns its socket; the caller owns the io_context.
///
/// The physics thread may call Offer directly: the socket is non-blocking and
/// a datagram that cannot go out at once is dropped and counted, never queued
/// (a stale pose is worse than a missing one), and no error escapes as an
/// exception.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cstdint>

#include "motion/motion_config.h"
#include "motion/motion_cueing.h"

namespace cox::motion {

struct UdpSenderStats {
  uint64_t offered{0};      ///< Offer calls
  uint64_t sent{0};         ///< datagrams handed to the socket
  uint64_t not_due{0};      ///< offers skipped by the rate limit
  uint64_t dropped{0};      ///< due but the socket would have blocked
  uint64_t send_errors{0};  ///< due but the send failed (e.g. network unreachable)
};

class PlatformUdpSender {
 public:
  /// Resolves cfg.host:cfg.port and opens a socket. Throws std::runtime_error
  /// "udp.host: cannot resolve 'HOST': REASON" or "udp: cannot open socket: REASON".
  /// Throws std::invalid_argument when cfg.rate_hz is not > 0.
  PlatformUdpSender(boost::asio::io_context& io, const UdpOutputConfig& cfg);

  /// Offers this step's command at sim time t. Sends it when a datagram is due
  /// (the first offer, then every 1/rate_hz of sim time, on a fixed schedule so
  /// 240 Hz steps give exactly 100 datagrams per second on average). If sim
  /// time jumps back (reset) or the feed is slower than the rate, the schedule
  /// restarts at t. Returns true when a datagram went out.
  bool Offer(const PlatformCommand& cmd, double sim_time_s);

  const UdpSenderStats& stats() const { return stats_; }
  const boost::asio::ip::udp::endpoint& remote() const { return remote_; }
  uint32_t next_sequence() const { return sequence_; }

 private:
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint remote_;
  UdpOutputConfig cfg_;
  double period_s_{0.01};
  double next_due_s_{0.0};
  double last_sent_s_{0.0};
  bool started_{false};
  uint32_t sequence_{0};
  UdpSenderStats stats_{};
};

}  // namespace cox::motion
