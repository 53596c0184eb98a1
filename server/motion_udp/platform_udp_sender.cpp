#include "motion_udp/platform_udp_sender.h"

#include <boost/asio/buffer.hpp>
#include <boost/asio/error.hpp>
#include <stdexcept>
#include <string>

#include "motion_udp/platform_datagram.h"

namespace cox::motion {

namespace {

namespace asio = boost::asio;
using asio::ip::udp;

udp::endpoint Resolve(asio::io_context& io, const UdpOutputConfig& cfg) {
  boost::system::error_code ec;
  udp::resolver resolver(io);
  const auto results = resolver.resolve(cfg.host, std::to_string(cfg.port), ec);
  if (ec || results.empty()) {
    throw std::runtime_error("udp.host: cannot resolve '" + cfg.host +
                             "': " + (ec ? ec.message() : std::string("no address")));
  }
  return *results.begin();
}

}  // namespace

PlatformUdpSender::PlatformUdpSender(asio::io_context& io, const UdpOutputConfig& cfg)
    : socket_(io), cfg_(cfg) {
  if (!(cfg.rate_hz > 0.0)) throw std::invalid_argument("udp.rate_hz: must be > 0");
  period_s_ = 1.0 / cfg.rate_hz;
  remote_ = Resolve(io, cfg);
  boost::system::error_code ec;
  socket_.open(remote_.protocol(), ec);
  if (!ec) socket_.non_blocking(true, ec);
  if (ec) throw std::runtime_error("udp: cannot open socket: " + ec.message());
}

bool PlatformUdpSender::Offer(const PlatformCommand& cmd, double sim_time_s) {
  ++stats_.offered;
  // Why a tolerance of 1e-3 periods: sim times are sums of dt and land a few
  // ulps either side of the schedule; without it a 240 Hz feed would
  // sometimes wait one extra step.
  const double tol = 1e-3 * period_s_;
  if (!started_ || sim_time_s < last_sent_s_) {
    started_ = true;
    next_due_s_ = sim_time_s;  // (re)start the schedule here
  }
  if (sim_time_s + tol < next_due_s_) {
    ++stats_.not_due;
    return false;
  }
  // Fixed schedule; restart it when the feed is slower than the rate.
  next_due_s_ += period_s_;
  if (next_due_s_ <= sim_time_s + tol) next_due_s_ = sim_time_s + period_s_;
  last_sent_s_ = sim_time_s;

  const auto bytes =
      EncodePlatformDatagram(MakePlatformDatagram(cmd, cfg_.platform_id, sequence_, sim_time_s));
  ++sequence_;  // counts datagrams due, so a receiver sees drops as gaps
  boost::system::error_code ec;
  socket_.send_to(asio::buffer(bytes), remote_, 0, ec);
  if (ec == asio::error::would_block || ec == asio::error::try_again) {
    ++stats_.dropped;
    return false;
  }
  if (ec) {
    ++stats_.send_errors;
    return false;
  }
  ++stats_.sent;
  return true;
}

}  // namespace cox::motion
