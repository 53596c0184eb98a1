#pragma once
// What the session fuzzers (fuzz_session, fuzz_websocket) share: a command
// sink that counts, and a hub with an instructor token, a small frame cap
// and a State with two boats (ids 1 "red" and 2 "blue") for trainees to claim.
#include <boost/asio/io_context.hpp>
#include <memory>
#include <string>

#include "net/hub.h"
#include "wire/framing.h"

namespace cox::fuzz {

class CountingSink : public cox::net::CommandSink {
 public:
  bool PushCommand(uint64_t, const std::string&, cox::wire::Command) override { return ++commands < 1000; }
  void PushControls(uint32_t, const cox::wire::Controls&) override { ++controls; }
  int commands{0}, controls{0};
};

inline cox::net::HubOptions FuzzHubOptions() {
  cox::net::HubOptions o;
  o.instructor_token = "fuzz-token";
  o.max_frame_bytes = 4096;
  return o;
}

/// A State for trainees to claim boats from (ids 1 and 2); returned for publishing again.
inline std::shared_ptr<cox::net::Snapshot> PublishTwoBoats(cox::net::Hub& hub) {
  auto snap = std::make_shared<cox::net::Snapshot>();
  snap->frame = std::make_shared<const std::string>(cox::wire::EncodeMessage(cox::wire::ServerMessage{}));
  snap->boats = {{1, "red"}, {2, "blue"}};
  hub.PublishSnapshot(snap);
  return snap;
}

}  // namespace cox::fuzz
