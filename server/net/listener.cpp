#include "net/listener.h"

#include <boost/asio/strand.hpp>
#include <stdexcept>
#include <string>
#include <spdlog/spdlog.h>

#include <cerrno>

#include "net/tcp_session.h"

namespace cox::net {

namespace asio = boost::asio;
using asio::ip::tcp;

Listener::Listener(asio::io_context& ioc, Hub& hub, const std::string& address, uint16_t port)
    : Listener(ioc, address, port, [&hub](tcp::socket s) {
        std::make_shared<TcpSession>(std::move(s), hub)->Start();
      }) {
  gate_ = &hub.gate();
}

Listener::Listener(asio::io_context& ioc, const std::string& address, uint16_t port,
                   OnAccept on_accept)
    : ioc_(ioc), acceptor_(ioc), backoff_(ioc), on_accept_(std::move(on_accept)) {
  const tcp::endpoint ep(asio::ip::make_address(address), port);
  // A port taken (another server, a demo already running) names itself.
  try {
    acceptor_.open(ep.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(ep);
    acceptor_.listen(asio::socket_base::max_listen_connections);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " +
                             e.code().message());
  }
  port_ = acceptor_.local_endpoint().port();
}

void Listener::Start() { DoAccept(); }

void Listener::Stop() {
  asio::post(acceptor_.get_executor(), [self = shared_from_this()] {
    boost::system::error_code ec;
    self->acceptor_.close(ec);
    self->backoff_.cancel();
  });
}

void Listener::DoAccept() {
  // Each session gets its own strand.
  acceptor_.async_accept(asio::make_strand(ioc_),
                         [self = shared_from_this()](boost::system::error_code ec, tcp::socket s) {
                           if (ec) {
                             if (ec != asio::error::operation_aborted) self->BackOff(ec);
                             return;
                           }
                           self->on_accept_(std::move(s));
                           self->DoAccept();
                         });
}

}  // namespace cox::net

namespace cox::net {

void Listener::BackOff(const boost::system::error_code& ec) {
  // EMFILE and its kin: the pending connection stays in the backlog, so
  // accepting again at once fails again at once (a spinning core and a
  // flood of log lines). Free a descriptor by closing the oldest silent
  // connection, log at most every 10 s, and retry after a pause.
  const bool resources = ec == asio::error::no_descriptors || ec.value() == ENFILE ||
                         ec == asio::error::no_buffer_space || ec == asio::error::no_memory;
  ++failures_;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_log_ >= std::chrono::seconds(10)) {
    spdlog::warn("accept on port {}: {} ({} failure{} since the last report){}", port_,
                 ec.message(), failures_, failures_ == 1 ? "" : "s",
                 resources ? "; closing the oldest silent connection and pausing 50 ms" : "");
    last_log_ = now;
    failures_ = 0;
  }
  if (resources && gate_) gate_->EvictOldest();
  backoff_.expires_after(std::chrono::milliseconds(resources ? 50 : 5));
  backoff_.async_wait([self = shared_from_this()](boost::system::error_code wec) {
    if (!wec && self->acceptor_.is_open()) self->DoAccept();
  });
}

}  // namespace cox::net
