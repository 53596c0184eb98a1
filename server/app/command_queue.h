#pragma once
/// The mutex-protected hand-over from sessions (io threads) to the real-time
/// loop: instructor commands in arrival order, and the newest controls per
/// boat (older controls for the same boat are superseded, never queued).

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "coxswain.pb.h"
#include "net/hub.h"

namespace cox::app {

/// One instructor command waiting for the next tick.
struct Inbound {
  uint64_t session{0};   ///< who gets the CommandResult
  std::string who;       ///< for the event log
  wire::Command command;
};

/// A session that joined or left.
struct Presence {
  uint64_t session{0};
  std::string who;        ///< "trainee tess (session 4)"
  wire::Role role{wire::ROLE_UNSPECIFIED};
  uint32_t boat{0};       ///< a trainee's boat
  bool joined{true};
};

class CommandQueue : public net::CommandSink {
 public:
  /// Commands beyond this many pending are refused (a runaway script).
  static constexpr size_t kMaxPending = 1024;
  /// Refusals owed beyond that: each overflowed command is kept as its
  /// session and request id alone (no payload) so it is answered; past this
  /// many in one tick a flood is dropped unanswered (64 Ki x ~48 bytes).
  static constexpr size_t kMaxOverflow = 64 * 1024;

  void PushCommand(uint64_t session, const std::string& who, wire::Command cmd) override;
  void PushControls(uint32_t boat, const wire::Controls& controls) override;
  void PushPresence(uint64_t session, const std::string& who, wire::Role role, uint32_t boat,
                    bool joined) override;

  /// Loop thread: takes everything pending. `overflowed` receives the
  /// commands that found the queue full, each with only its request id (to be refused).
  void Drain(std::vector<Inbound>* commands, std::map<uint32_t, wire::Controls>* controls,
             std::vector<Inbound>* overflowed);
  /// Loop thread: the joins and leaves since the last call, in order.
  void DrainPresence(std::vector<Presence>* out);

 private:
  std::mutex mu_;
  std::vector<Inbound> commands_;
  std::vector<Inbound> overflow_;
  std::map<uint32_t, wire::Controls> controls_;
  std::vector<Presence> presence_;
};

}  // namespace cox::app
