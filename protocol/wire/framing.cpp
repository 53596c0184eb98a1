#include "wire/framing.h"

#include "wire/utf8.h"

#include <limits>
#include <stdexcept>

namespace cox::wire {

std::string EncodeFrame(std::string_view payload) {
  if (payload.size() > std::numeric_limits<uint32_t>::max()) {
    throw std::length_error("frame payload of " + std::to_string(payload.size()) +
                            " bytes does not fit a 32-bit length");
  }
  // Big-endian length, then the payload.
  const auto n = static_cast<uint32_t>(payload.size());
  std::string out;
  out.reserve(kFrameHeaderBytes + payload.size());
  out.push_back(static_cast<char>((n >> 24) & 0xff));
  out.push_back(static_cast<char>((n >> 16) & 0xff));
  out.push_back(static_cast<char>((n >> 8) & 0xff));
  out.push_back(static_cast<char>(n & 0xff));
  out.append(payload);
  return out;
}

std::string EncodeMessage(const google::protobuf::MessageLite& message) {
  // Serialise straight behind a placeholder header to avoid a second copy.
  std::string out(kFrameHeaderBytes, '\0');
  message.AppendToString(&out);
  const size_t n = out.size() - kFrameHeaderBytes;
  if (n > std::numeric_limits<uint32_t>::max()) {
    throw std::length_error("message of " + std::to_string(n) + " bytes is too large to frame");
  }
  out[0] = static_cast<char>((n >> 24) & 0xff);
  out[1] = static_cast<char>((n >> 16) & 0xff);
  out[2] = static_cast<char>((n >> 8) & 0xff);
  out[3] = static_cast<char>(n & 0xff);
  return out;
}

uint32_t ReadFrameLength(const unsigned char* h) {
  return (uint32_t{h[0]} << 24) | (uint32_t{h[1]} << 16) | (uint32_t{h[2]} << 8) | uint32_t{h[3]};
}

FrameDecoder::FrameDecoder(size_t max_frame_bytes) : max_(max_frame_bytes) {}

void FrameDecoder::Feed(const char* data, size_t n) {
  // Compact before growing, so the buffer stays within ~2 frames.
  if (pos_ > 0 && pos_ >= buf_.size() / 2) {
    buf_.erase(0, pos_);
    pos_ = 0;
  }
  buf_.append(data, n);
}

FrameDecoder::Status FrameDecoder::Next(std::string* payload) {
  if (oversized_) return Status::kOversized;
  if (buffered() < kFrameHeaderBytes) return Status::kNeedMore;
  // Check the announced length before waiting for (and buffering) the payload.
  const uint32_t n = ReadFrameLength(reinterpret_cast<const unsigned char*>(buf_.data() + pos_));
  if (n > max_) {
    oversized_ = true;
    oversized_len_ = n;
    return Status::kOversized;
  }
  if (buffered() < kFrameHeaderBytes + n) return Status::kNeedMore;
  payload->assign(buf_, pos_ + kFrameHeaderBytes, n);
  pos_ += kFrameHeaderBytes + n;
  if (pos_ == buf_.size()) {
    buf_.clear();
    pos_ = 0;
  }
  return Status::kFrame;
}

namespace {

template <typename M>
bool ParseEnvelope(std::string_view payload, M* out, std::string* why, const char* kind) {
  if (!out->ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    *why = std::string("payload of ") + std::to_string(payload.size()) +
           " bytes is not a valid " + kind;
    return false;
  }
  if (out->body_case() == M::BODY_NOT_SET) {
    *why = std::string(kind) + " of " + std::to_string(payload.size()) +
           " bytes carries no known message (empty, or from a newer protocol)";
    return false;
  }
  return true;
}

}  // namespace

bool ParseClientMessage(std::string_view payload, ClientMessage* out, std::string* why) {
  return ParseEnvelope(payload, out, why, "ClientMessage");
}

bool ParseServerMessage(std::string_view payload, ServerMessage* out, std::string* why) {
  return ParseEnvelope(payload, out, why, "ServerMessage");
}

ServerMessage MakeError(ErrorCode code, const std::string& reason, uint64_t request_id) {
  ServerMessage m;
  auto* e = m.mutable_error();
  e->set_code(code);
  e->set_reason(Utf8Safe(reason));
  e->set_request_id(request_id);
  return m;
}

ServerMessage MakeRefused(RefusalCode code, const std::string& reason) {
  ServerMessage m;
  auto* r = m.mutable_refused();
  r->set_code(code);
  r->set_reason(Utf8Safe(reason));
  r->set_server_protocol_version(kProtocolVersion);
  return m;
}

const char* RoleName(Role role) {
  switch (role) {
    case ROLE_INSTRUCTOR: return "instructor";
    case ROLE_TRAINEE: return "trainee";
    case ROLE_CHANNEL: return "channel";
    case ROLE_OBSERVER: return "observer";
    default: return "unspecified";
  }
}

}  // namespace cox::wire
