#include "web/web_listener.h"

#include <filesystem>

#include "web/http_session.h"

namespace cox::web {

WebListener::WebListener(boost::asio::io_context& ioc, net::Hub& hub, const std::string& address,
                         uint16_t port, WebOptions options)
    : options_(std::make_shared<const WebOptions>(std::move(options))) {
  listener_ = std::make_shared<net::Listener>(
      ioc, address, port, [&hub, opts = options_](boost::asio::ip::tcp::socket s) {
        std::make_shared<HttpSession>(std::move(s), hub, opts)->Start();
      });
  listener_->SetGate(&hub.gate());
}

bool WebListener::console_built() const {
  std::error_code ec;
  return std::filesystem::is_regular_file(std::filesystem::path(options_->web_root) / "index.html",
                                          ec);
}

}  // namespace cox::web
