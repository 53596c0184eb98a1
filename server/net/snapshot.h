#pragma once
/// What the real-time loop publishes at the state rate and every session
/// reads: an immutable snapshot, shared by pointer (`shared_ptr<const>`), so
/// the loop never waits on a socket and no session ever copies the world.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cox::net {

/// A boat as the handshake needs it (claims by id or name).
struct BoatEntry {
  uint32_t id{0};
  std::string name;
};

struct Snapshot {
  uint64_t tick{0};                            ///< state frame counter
  double sim_time_s{0.0};
  uint64_t server_stamp_ns{0};                 ///< steady clock when built
  std::vector<BoatEntry> boats;                ///< boats in the world, by id
  std::shared_ptr<const std::string> frame;    ///< framed ServerMessage{state}, sent as is
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

/// Nanoseconds on the steady clock: the stamp clock of State frames.
uint64_t SteadyNowNs();

}  // namespace cox::net
