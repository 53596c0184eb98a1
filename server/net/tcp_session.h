#pragma once
/// The TCP transport of a Session: length-prefixed frames on a byte stream
/// (docs/protocol.md#framing). Decodes the stream incrementally, refuses an
/// oversized length before buffering its payload, reports a stream that ends
/// inside a frame, and closes gracefully (half-close, then drain input until
/// the peer closes) so the peer reads the last message.

#include <array>
#include <boost/asio/ip/tcp.hpp>
#include <string>

#include "net/session.h"
#include "wire/framing.h"

namespace cox::net {

/// "address:port" of the peer ("?" if unknown), for the logs.
std::string RemoteOf(const boost::asio::ip::tcp::socket& socket);

class TcpSession final : public Session {
 public:
  /// `socket` must run on its own strand (accept with make_strand).
  TcpSession(boost::asio::ip::tcp::socket socket, Hub& hub);

 private:
  void StartRead() override;
  void AsyncWriteFrame(const std::string& frame) override;
  void BeginLinger() override;
  void CloseTransport() override;

  void OnRead(boost::system::error_code ec, size_t n);
  void Drain();

  boost::asio::ip::tcp::socket socket_;
  std::array<char, 16 * 1024> rbuf_{};
  wire::FrameDecoder decoder_;
  std::string payload_;
};

}  // namespace cox::net
