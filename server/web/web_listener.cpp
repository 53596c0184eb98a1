#include "web/web_listener.h"

#include <spdlog/spdlog.h>

#include <boost/asio/strand.hpp>
#include <filesystem>

namespace cox::web {

namespace asio = boost::asio;
using asio::ip::tcp;

WebListener::WebListener(asio::io_context& ioc, net::Hub& hub, const std::string& address,
                         uint16_t port, WebOptions options)
    : ioc_(ioc),
      acceptor_(ioc),
      hub_(hub),
      options_(std::make_shared<const WebOptions>(std::move(options))) {
  const tcp::endpoint ep(asio::ip::make_address(address), port);
  acceptor_.open(ep.protocol());
  acceptor_.set_option(asio::socket_base::reuse_address(true));
  acceptor_.bind(ep);
  acceptor_.listen(asio::socket_base::max_listen_connections);
  port_ = acceptor_.local_endpoint().port();
}

bool WebListener::console_built() const {
  std::error_code ec;
  return std::filesystem::is_regular_file(std::filesystem::path(options_->web_root) / "index.html",
                                          ec);
}

void WebListener::Start() { DoAccept(); }

void WebListener::Stop() {
  asio::post(acceptor_.get_executor(), [self = shared_from_this()] {
    boost::system::error_code ec;
    self->acceptor_.close(ec);
  });
}

void WebListener::DoAccept() {
  // Each connection gets its own strand (and keeps it as a WebSocket).
  acceptor_.async_accept(asio::make_strand(ioc_), [self = shared_from_this()](
                                                      boost::system::error_code ec, tcp::socket s) {
    if (ec) {
      if (ec != asio::error::operation_aborted) {
        spdlog::warn("web accept: {}", ec.message());
        self->DoAccept();
      }
      return;
    }
    std::make_shared<HttpSession>(std::move(s), self->hub_, self->options_)->Start();
    self->DoAccept();
  });
}

}  // namespace cox::web
