#pragma once
// What a browser does, for the web server tests: a Beast WebSocket client
// speaking the wire protocol on /ws (one binary message per protobuf
// message) and a one-request Beast HTTP client.

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "coxswain.pb.h"
#include "wire/framing.h"

namespace cox::testing {

namespace beast = boost::beast;
namespace websocket = beast::websocket;

/// A WebSocket connection to ws://127.0.0.1:PORT/ws.
class WsClient {
 public:
  /// Connects and upgrades. `receive_buffer` > 0 shrinks the socket's
  /// receive buffer (a client that stops reading fills it sooner).
  explicit WsClient(uint16_t port, int receive_buffer = 0) : ws_(ioc_) {
    auto& tcp = beast::get_lowest_layer(ws_).socket();
    tcp.open(boost::asio::ip::tcp::v4());
    if (receive_buffer > 0) {
      tcp.set_option(boost::asio::socket_base::receive_buffer_size(receive_buffer));
    }
    tcp.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    ws_.handshake("127.0.0.1:" + std::to_string(port), "/ws");
    ws_.binary(true);
  }

  /// One protobuf message = one binary WebSocket message.
  void Send(const wire::ClientMessage& m) { SendBinary(m.SerializeAsString()); }
  void SendBinary(const std::string& bytes) {
    ws_.binary(true);
    ws_.write(boost::asio::buffer(bytes));
  }
  void SendText(const std::string& text) {
    ws_.text(true);
    ws_.write(boost::asio::buffer(text));
    ws_.binary(true);
  }
  /// Hello with `role`; returns the server's answer (Welcome or Refused).
  std::optional<wire::ServerMessage> Hello(wire::Role role, const std::string& identity,
                                           const std::string& token = "",
                                           const std::string& boat = "") {
    wire::ClientMessage m;
    auto* h = m.mutable_hello();
    h->set_protocol_version(wire::kProtocolVersion);
    h->set_role(role);
    h->set_identity(identity);
    h->set_token(token);
    h->set_software("web-server-test");
    if (!boat.empty()) h->mutable_claim()->set_boat_name(boat);
    Send(m);
    return Read();
  }

  /// The next message, or nothing if the connection closed (closed() and
  /// close_code() say how) or nothing came within `timeout_s`.
  std::optional<wire::ServerMessage> Read(double timeout_s = 5.0) {
    if (closed_) return std::nullopt;
    beast::flat_buffer buffer;
    boost::system::error_code ec;
    bool done = false;
    ws_.async_read(buffer, [&](boost::system::error_code e, size_t) {
      ec = e;
      done = true;
    });
    ioc_.restart();
    ioc_.run_for(std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(timeout_s)));
    if (!done) {
      // Timed out: the stream cannot be used after a cancelled read.
      beast::get_lowest_layer(ws_).cancel();
      ioc_.restart();
      ioc_.run();
      closed_ = true;
      return std::nullopt;
    }
    if (ec) {
      closed_ = true;
      error_ = ec;
      return std::nullopt;
    }
    ++messages_;
    if (!ws_.got_binary()) ++text_messages_;
    wire::ServerMessage m;
    const auto data = buffer.cdata();
    if (!m.ParseFromArray(data.data(), static_cast<int>(data.size()))) ++unparsed_;
    return m;
  }
  /// Reads until `pred` holds (returns that message) or the timeout.
  std::optional<wire::ServerMessage> ReadUntil(
      const std::function<bool(const wire::ServerMessage&)>& pred, double timeout_s = 10.0) {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(timeout_s));
    while (std::chrono::steady_clock::now() < until) {
      auto m =
          Read(std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count());
      if (!m) return std::nullopt;
      if (pred(*m)) return m;
    }
    return std::nullopt;
  }

  /// Whether the connection ended; the read error and the close frame's code.
  bool closed() const { return closed_; }
  boost::system::error_code error() const { return error_; }
  websocket::close_code close_code() const {
    return static_cast<websocket::close_code>(ws_.reason().code);
  }
  uint64_t messages() const { return messages_; }
  uint64_t text_messages() const { return text_messages_; }
  uint64_t unparsed() const { return unparsed_; }

 private:
  boost::asio::io_context ioc_;
  websocket::stream<beast::tcp_stream> ws_;
  bool closed_{false};
  boost::system::error_code error_;
  uint64_t messages_{0}, text_messages_{0}, unparsed_{0};
};

/// An HTTP answer as a browser sees it.
struct HttpReply {
  unsigned status{0};
  std::string content_type;
  std::string cache_control;
  std::string allow;
  std::string content_length;
  std::string content_disposition;
  std::string body;
};

/// One request to http://127.0.0.1:PORT`target` with `method`; `header`
/// adds a header line (name, value) when its name is not empty.
inline HttpReply HttpRequest(uint16_t port, beast::http::verb method, const std::string& target,
                             std::pair<std::string, std::string> header = {}) {
  namespace http = beast::http;
  boost::asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> req{method, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  req.set(http::field::user_agent, "web-server-test");
  if (!header.first.empty()) req.set(header.first, header.second);
  req.prepare_payload();
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(16u << 20);
  // A HEAD answer announces a length but carries no body.
  if (method == http::verb::head) parser.skip(true);
  http::read(stream, buffer, parser);
  const auto& res = parser.get();
  HttpReply r;
  r.status = res.result_int();
  r.content_type = std::string(res[http::field::content_type]);
  r.cache_control = std::string(res[http::field::cache_control]);
  r.content_disposition = std::string(res[http::field::content_disposition]);
  r.allow = std::string(res[http::field::allow]);
  r.content_length = std::string(res[http::field::content_length]);
  r.body = res.body();
  return r;
}

}  // namespace cox::testing
