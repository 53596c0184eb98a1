#pragma once
/// Framing of the wire protocol on TCP.
///
/// A frame is a 4-byte big-endian unsigned payload length followed by the
/// payload: one serialised cox::wire::ClientMessage or ServerMessage
/// (protocol/coxswain.proto). Over TCP frames follow each other on the
/// stream. Over WebSocket each binary message is one payload WITHOUT the
/// length prefix (the server sends a frame from byte kFrameHeaderBytes).
/// A length above the maximum is refused before any payload is buffered, so a
/// peer cannot make the receiver allocate more than max_frame_bytes.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "coxswain.pb.h"

namespace cox::wire {

/// Bumped when a message changes meaning or a field disappears (docs/protocol.md).
inline constexpr uint32_t kProtocolVersion = 1;
inline constexpr size_t kFrameHeaderBytes = 4;
/// Default maximum payload size [bytes]; a full State of 64 boats is ~40 KiB.
inline constexpr size_t kDefaultMaxFrameBytes = size_t{1} << 20;

/// Returns the frame (header + payload). Throws std::length_error if the
/// payload does not fit in 32 bits.
std::string EncodeFrame(std::string_view payload);
/// Serialises a message and frames it. Throws std::length_error as above.
std::string EncodeMessage(const google::protobuf::MessageLite& message);

/// Reads the length prefix of a 4-byte header.
uint32_t ReadFrameLength(const unsigned char* header);

/// Incremental decoder for a byte stream of frames: Feed() what the socket
/// delivered, then call Next() until it says kNeedMore. After kOversized the
/// stream cannot be resynchronised and every later call says kOversized.
class FrameDecoder {
 public:
  enum class Status {
    kFrame,      ///< *payload holds the next complete payload
    kNeedMore,   ///< no complete frame buffered yet
    kOversized,  ///< the length prefix exceeds max_frame_bytes (fatal)
  };

  explicit FrameDecoder(size_t max_frame_bytes = kDefaultMaxFrameBytes);

  /// Appends stream bytes.
  void Feed(const char* data, size_t n);
  /// Extracts the next payload into *payload (replacing its contents).
  Status Next(std::string* payload);
  /// True if the stream ended now would cut a frame (header or payload) short.
  bool HasPartialFrame() const { return buffered() != 0; }
  /// Bytes buffered and not yet returned.
  size_t buffered() const { return buf_.size() - pos_; }
  size_t max_frame_bytes() const { return max_; }
  /// Length announced by the oversized header (for the error message).
  uint64_t oversized_length() const { return oversized_len_; }

 private:
  size_t max_;
  std::string buf_;
  size_t pos_{0};
  bool oversized_{false};
  uint64_t oversized_len_{0};
};

/// Parses a payload as a ClientMessage. A payload that does not parse, or
/// parses to a message with no body set, is malformed: returns false and puts
/// a human-readable reason in *why.
bool ParseClientMessage(std::string_view payload, ClientMessage* out, std::string* why);
/// Same for the server -> client direction.
bool ParseServerMessage(std::string_view payload, ServerMessage* out, std::string* why);

/// Builds the common server messages.
ServerMessage MakeError(ErrorCode code, const std::string& reason, uint64_t request_id = 0);
ServerMessage MakeRefused(RefusalCode code, const std::string& reason);

/// "instructor", "trainee", ... for logs and messages.
const char* RoleName(Role role);

}  // namespace cox::wire
