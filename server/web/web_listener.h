#pragma once
/// The web port: accepts connections (HTTP: the built console, and the
/// WebSocket /ws carrying the wire protocol) and starts one HttpSession per
/// connection, each on its own strand.

#include <boost/asio/io_context.hpp>
#include <memory>
#include <string>

#include "net/hub.h"
#include "net/listener.h"
#include "web/http_session.h"

namespace cox::web {

class WebListener {
 public:
  /// Binds and listens on address:port (port 0 = any free port).
  /// Throws boost::system::system_error if the address cannot be bound.
  WebListener(boost::asio::io_context& ioc, net::Hub& hub, const std::string& address,
              uint16_t port, WebOptions options);

  void Start() { listener_->Start(); }
  void Stop() { listener_->Stop(); }
  /// The bound port (useful with port 0).
  uint16_t port() const { return listener_->port(); }
  /// Whether web_root holds the built console (index.html).
  bool console_built() const;
  const WebOptions& options() const { return *options_; }

 private:
  std::shared_ptr<const WebOptions> options_;
  std::shared_ptr<net::Listener> listener_;
};

}  // namespace cox::web
