#pragma once
/// Accepts TCP connections, each on its own strand, and hands each to a
/// callback: by default one TcpSession per client (the wire protocol port);
/// the web port starts an HTTP session instead (web/web_listener.h).

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "net/hub.h"

namespace cox::net {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  /// Called on the connection's strand with each accepted socket.
  using OnAccept = std::function<void(boost::asio::ip::tcp::socket)>;

  /// Binds and listens on address:port (port 0 = any free port); starts a
  /// TcpSession on `hub` per connection.
  /// Throws boost::system::system_error if the address cannot be bound.
  Listener(boost::asio::io_context& ioc, Hub& hub, const std::string& address, uint16_t port);
  /// The same, handing each connection to `on_accept`.
  Listener(boost::asio::io_context& ioc, const std::string& address, uint16_t port,
           OnAccept on_accept);

  void Start();
  void Stop();
  /// Out of file descriptors, the listener evicts the oldest silent
  /// connection of `gate` (set before Start) and pauses accepting briefly
  /// instead of spinning on EMFILE.
  void SetGate(ConnectionGate* gate) { gate_ = gate; }
  /// The bound port (useful with port 0).
  uint16_t port() const { return port_; }

 private:
  void DoAccept();
  /// accept() failed for want of resources: back off, then accept again.
  void BackOff(const boost::system::error_code& ec);

  boost::asio::io_context& ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer backoff_;
  OnAccept on_accept_;
  ConnectionGate* gate_{nullptr};
  uint64_t failures_{0};  ///< accept failures since the last log line
  std::chrono::steady_clock::time_point last_log_{};
  uint16_t port_{0};
};

}  // namespace cox::net
