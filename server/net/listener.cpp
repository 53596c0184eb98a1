#include "net/listener.h"

#include <boost/asio/strand.hpp>
#include <stdexcept>
#include <string>
#include <spdlog/spdlog.h>

#include "net/tcp_session.h"

namespace cox::net {

namespace asio = boost::asio;
using asio::ip::tcp;

Listener::Listener(asio::io_context& ioc, Hub& hub, const std::string& address, uint16_t port)
    : Listener(ioc, address, port, [&hub](tcp::socket s) {
        std::make_shared<TcpSession>(std::move(s), hub)->Start();
      }) {}

Listener::Listener(asio::io_context& ioc, const std::string& address, uint16_t port,
                   OnAccept on_accept)
    : ioc_(ioc), acceptor_(ioc), on_accept_(std::move(on_accept)) {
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
  });
}

void Listener::DoAccept() {
  // Each session gets its own strand.
  acceptor_.async_accept(asio::make_strand(ioc_),
                         [self = shared_from_this()](boost::system::error_code ec, tcp::socket s) {
                           if (ec) {
                             if (ec != asio::error::operation_aborted) {
                               spdlog::warn("accept: {}", ec.message());
                               self->DoAccept();
                             }
                             return;
                           }
                           self->on_accept_(std::move(s));
                           self->DoAccept();
                         });
}

}  // namespace cox::net
