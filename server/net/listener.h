#pragma once
/// Accepts TCP connections and starts one Session per client, each on its
/// own strand.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <memory>
#include <string>

#include "net/hub.h"

namespace cox::net {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  /// Binds and listens on address:port (port 0 = any free port).
  /// Throws boost::system::system_error if the address cannot be bound.
  Listener(boost::asio::io_context& ioc, Hub& hub, const std::string& address, uint16_t port);

  void Start();
  void Stop();
  /// The bound port (useful with port 0).
  uint16_t port() const { return port_; }

 private:
  void DoAccept();

  boost::asio::io_context& ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
  Hub& hub_;
  uint16_t port_{0};
};

}  // namespace cox::net
