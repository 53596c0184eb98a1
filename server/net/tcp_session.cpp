#include "net/tcp_session.h"

#include <spdlog/spdlog.h>

#include <boost/asio/write.hpp>

namespace cox::net {

namespace asio = boost::asio;
using boost::system::error_code;

std::string RemoteOf(const asio::ip::tcp::socket& socket) {
  error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  return ec ? std::string("?") : ep.address().to_string() + ":" + std::to_string(ep.port());
}

TcpSession::TcpSession(asio::ip::tcp::socket socket, Hub& hub)
    : Session(socket.get_executor(), hub, RemoteOf(socket)),
      socket_(std::move(socket)),
      decoder_(hub.options().max_frame_bytes) {
  error_code ec;
  socket_.set_option(asio::ip::tcp::no_delay(true), ec);
  // Bounded, so a slow reader's backlog of old States stays small (hub.h).
  socket_.set_option(asio::socket_base::send_buffer_size(hub.options().socket_send_buffer_bytes), ec);
}

void TcpSession::StartRead() {
  socket_.async_read_some(asio::buffer(rbuf_), [self = shared_from_this(), this](
                                                   error_code ec, size_t n) { OnRead(ec, n); });
}

void TcpSession::OnRead(error_code ec, size_t n) {
  if (!reading()) return;
  if (ec) {
    // The stream ended inside a frame: say so (the peer may only have half-closed).
    if (ec == asio::error::eof && decoder_.HasPartialFrame()) {
      spdlog::warn("session {} ({}): truncated frame ({} bytes buffered) at end of stream", id_,
                   remote_, decoder_.buffered());
      SendAndClose(wire::MakeError(wire::ERROR_TRUNCATED_FRAME,
                                   "the stream ended inside a frame (" +
                                       std::to_string(decoder_.buffered()) +
                                       " bytes of an unfinished frame); closing"));
      return;
    }
    OnReadEnd(ec);
    return;
  }
  // Hand every complete frame on, in order.
  decoder_.Feed(rbuf_.data(), n);
  for (;;) {
    const auto status = decoder_.Next(&payload_);
    if (status == wire::FrameDecoder::Status::kNeedMore) break;
    if (status == wire::FrameDecoder::Status::kOversized) {
      RefuseOversized("frame of " + std::to_string(decoder_.oversized_length()) + " bytes");
      return;
    }
    if (!HandlePayload(payload_)) return;
  }
  StartRead();
}

void TcpSession::AsyncWriteFrame(const std::string& frame) {
  // The hub's frames already carry the length prefix: sent as they are.
  asio::async_write(socket_, asio::buffer(frame),
                    [self = shared_from_this(), this](error_code ec, size_t) { OnWrite(ec); });
}

void TcpSession::BeginLinger() {
  // Half-close, then read and discard until the peer closes: closing with
  // unread input would send a RST that can destroy our last message.
  error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_send, ec);
  Drain();
}

void TcpSession::Drain() {
  socket_.async_read_some(asio::buffer(rbuf_),
                          [self = shared_from_this(), this](error_code ec, size_t) {
                            if (closed()) return;
                            if (ec) {
                              CloseNow();
                              return;
                            }
                            Drain();
                          });
}

void TcpSession::CloseTransport() {
  error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  socket_.close(ec);
}

}  // namespace cox::net
