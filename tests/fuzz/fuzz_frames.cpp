// The TCP framing: any bytes, fed in any pieces, give whole frames, a
// refusal of an oversized length, or a wait for more — never a crash or a
// read past the buffer; every whole payload is parsed as a ClientMessage.
#include <cstddef>
#include <cstdint>
#include <string>

#include "coxswain.pb.h"
#include "wire/framing.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  // The first byte chooses the piece size, so frames straddle reads.
  const size_t piece = 1 + data[0] % 64;
  cox::wire::FrameDecoder decoder(4096);
  std::string payload;
  for (size_t at = 1; at < size; at += piece) {
    decoder.Feed(reinterpret_cast<const char*>(data) + at, std::min(piece, size - at));
    for (;;) {
      const auto status = decoder.Next(&payload);
      if (status == cox::wire::FrameDecoder::Status::kNeedMore) break;
      if (status == cox::wire::FrameDecoder::Status::kOversized) return 0;
      cox::wire::ClientMessage m;
      std::string why;
      (void)cox::wire::ParseClientMessage(payload, &m, &why);
    }
  }
  return 0;
}
