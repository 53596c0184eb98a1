// Every message handler through the session state machine: the input is a
// stream of length-prefixed ClientMessages (as a client would send them)
// handed to a Session whose transport is memory, on a Hub with a sink that
// keeps what reaches the "loop". Hello first or not, any role, any command,
// controls, channel frames, subscriptions, lists and pings, in any order.
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <spdlog/spdlog.h>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "fuzz_hub.h"
#include "net/hub.h"
#include "net/session.h"
#include "wire/framing.h"

namespace {

namespace asio = boost::asio;

/// A Session over memory: writes complete at once, reads come from the test.
class MemorySession final : public cox::net::Session {
 public:
  MemorySession(asio::any_io_executor ex, cox::net::Hub& hub) : Session(ex, hub, "fuzz:0"), ex_(ex) {}
  bool Feed(std::string_view payload) { return HandlePayload(payload); }
  void Oversized() { RefuseOversized("frame of 99999 bytes"); }

 private:
  void StartRead() override {}
  void AsyncWriteFrame(const std::string&) override {
    asio::post(ex_, [self = std::static_pointer_cast<MemorySession>(shared_from_this())] {
      self->OnWrite({});
    });
  }
  void BeginLinger() override { CloseNow(); }
  void CloseTransport() override {}
  asio::any_io_executor ex_;
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);  // the sessions' warnings would be most of the time
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  asio::io_context ioc;
  cox::fuzz::CountingSink sink;
  const cox::net::HubOptions o = cox::fuzz::FuzzHubOptions();
  cox::net::Hub hub(ioc, o, &sink);
  const auto snap = cox::fuzz::PublishTwoBoats(hub);
  auto ex = asio::make_strand(ioc);
  auto s = std::make_shared<MemorySession>(ex, hub);
  s->Start();
  ioc.poll();
  cox::wire::FrameDecoder decoder(o.max_frame_bytes);
  decoder.Feed(reinterpret_cast<const char*>(data), size);
  std::string payload;
  for (int n = 0; n < 256; ++n) {
    const auto st = decoder.Next(&payload);
    if (st == cox::wire::FrameDecoder::Status::kNeedMore) break;
    if (st == cox::wire::FrameDecoder::Status::kOversized) {
      asio::post(ex, [s] { s->Oversized(); });
      break;
    }
    bool more = true;
    asio::post(ex, [s, p = payload, &more] { more = s->Feed(p); });
    ioc.poll();
    if (!more) break;
    // States arrive between messages, as from the loop.
    if (n % 4 == 0) hub.PublishSnapshot(snap);
    ioc.poll();
  }
  hub.CloseAll();
  ioc.poll();
  return 0;
}
